#version 330 core
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from water.fx:128

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0
in vec2 v_TEXCOORD1;  // TEXCOORD1
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform float u_ffp_bumpenvmat0_00;  // ffp_bumpenvmat0_00
uniform float u_ffp_bumpenvmat0_01;  // ffp_bumpenvmat0_01
uniform float u_ffp_bumpenvmat0_10;  // ffp_bumpenvmat0_10
uniform float u_ffp_bumpenvmat0_11;  // ffp_bumpenvmat0_11
uniform float u_ffp_bumpenvl0_scale;  // ffp_bumpenvl0_scale
uniform float u_ffp_bumpenvl0_offset;  // ffp_bumpenvl0_offset

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0
uniform sampler2D s_ffp_stage1;  // ffp_stage1

void main()
{
    vec4 l_cur = vec4(0.0);
    vec4 l_tex0 = vec4(0.0);
    vec4 l_tex1 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 135
    // stage 0: ColorOp = BUMPENVMAPLUMINANCE
#line 133
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0);
#line 147
    // stage 1: ColorOp = BLENDDIFFUSEALPHA (Texture, Diffuse)
#line 150
    // stage 1: AlphaOp = SELECTARG1 (Texture)
#line 145
    l_tex1 = texture(s_ffp_stage1, v_TEXCOORD1 + (mat2(u_ffp_bumpenvmat0_00, u_ffp_bumpenvmat0_01, u_ffp_bumpenvmat0_10, u_ffp_bumpenvmat0_11) * vec2(((l_tex0.x * 255.0) - 128.0) / 127.0, ((l_tex0.y * 255.0) - 128.0) / 127.0)));
#line 135
    // stage 1: texel scaled by the luminance of stage 0 (BUMPENVMAPLUMINANCE)
    l_tex1 = l_tex1 * clamp((l_tex0.z * u_ffp_bumpenvl0_scale) + u_ffp_bumpenvl0_offset, 0.0, 1.0);
#line 147
    l_cur = vec4((l_tex1.xyz * v_COLOR0.w) + (v_COLOR0.xyz * (1.0 - v_COLOR0.w)), l_tex1.w);
    f_COLOR0 = l_cur;
}
