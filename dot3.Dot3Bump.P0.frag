#version 330 core
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from dot3.fx:109

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0
uniform sampler2D s_ffp_stage1;  // ffp_stage1

void main()
{
    vec4 l_cur = vec4(0.0);
    vec4 l_tex0 = vec4(0.0);
    float l_s0_dot = 0.0;
    vec4 l_tex1 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 115
    // stage 0: ColorOp = DOTPRODUCT3 (Texture, Diffuse)
#line 114
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0);
#line 115
    l_s0_dot = clamp(4.0 * dot(l_tex0.xyz - 0.5, v_COLOR0.xyz - 0.5), 0.0, 1.0);
    l_cur = vec4(vec3(l_s0_dot), l_s0_dot);
#line 121
    // stage 1: ColorOp = MODULATE (Texture, Current)
#line 124
    // stage 1: AlphaOp = SELECTARG1 (Texture)
#line 119
    l_tex1 = texture(s_ffp_stage1, v_TEXCOORD0);
#line 121
    l_cur = vec4(clamp(l_tex1.xyz * l_cur.xyz, 0.0, 1.0), l_tex1.w);
    f_COLOR0 = l_cur;
}
