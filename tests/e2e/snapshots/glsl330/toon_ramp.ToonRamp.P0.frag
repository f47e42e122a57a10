#version 330 core
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from toon_ramp.fx:58

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform vec4 u_ffp_tfactor;  // ffp_tfactor

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0

void main()
{
    vec4 l_cur = vec4(0.0);
    vec4 l_tex0 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 65
    // stage 0: ColorOp = SELECTARG1 (Texture)
#line 66
    // stage 0: AlphaOp = SELECTARG1 (TFactor)
#line 61
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0);
#line 65
    l_cur = vec4(l_tex0.xyz, clamp(u_ffp_tfactor, 0.0, 1.0).w);
#line 67
    // stage 1: ColorOp = MODULATE (Current, TFactor)
#line 68
    // stage 1: AlphaOp = SELECTARG1 (Current)
#line 67
    l_cur = vec4(clamp(l_cur.xyz * clamp(u_ffp_tfactor, 0.0, 1.0).xyz, 0.0, 1.0), l_cur.w);
    f_COLOR0 = l_cur;
}
