#version 330 core
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from dot3.fx:135

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform vec4 u_ffp_tfactor;  // ffp_tfactor

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0
uniform sampler2D s_ffp_stage2;  // ffp_stage2

void main()
{
    vec4 l_cur = vec4(0.0);
    vec4 l_tex0 = vec4(0.0);
    float l_s0_dot = 0.0;
    vec4 l_tex2 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 142
    // stage 0: ColorOp = DOTPRODUCT3 (Texture, Diffuse)
#line 141
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0);
#line 142
    l_s0_dot = clamp(4.0 * dot(l_tex0.xyz - 0.5, v_COLOR0.xyz - 0.5), 0.0, 1.0);
    l_cur = vec4(vec3(l_s0_dot), l_s0_dot);
#line 146
    // stage 1: ColorOp = ADD (TFactor, Current)
#line 149
    // stage 1: AlphaOp = SELECTARG1 (TFactor)
#line 146
    l_cur = vec4(clamp(clamp(u_ffp_tfactor, 0.0, 1.0).xyz + l_cur.xyz, 0.0, 1.0), clamp(u_ffp_tfactor, 0.0, 1.0).w);
#line 154
    // stage 2: ColorOp = MODULATE (Texture, Current)
#line 157
    // stage 2: AlphaOp = SELECTARG1 (Texture)
#line 152
    l_tex2 = texture(s_ffp_stage2, v_TEXCOORD0);
#line 154
    l_cur = vec4(clamp(l_tex2.xyz * l_cur.xyz, 0.0, 1.0), l_tex2.w);
    f_COLOR0 = l_cur;
}
