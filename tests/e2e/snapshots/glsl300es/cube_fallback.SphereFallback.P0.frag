#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from cube_fallback.fx:55

// Interpolated vertex outputs by semantic
in vec4 v_TEXCOORD0;  // TEXCOORD0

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

#line 66
    // stage 0: ColorOp = MODULATE (Texture, TFactor)
#line 67
    // stage 0: AlphaOp = SELECTARG1 (TFactor)
#line 62
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0.xy);
#line 66
    l_cur = vec4(clamp(l_tex0.xyz * clamp(u_ffp_tfactor, 0.0, 1.0).xyz, 0.0, 1.0), clamp(u_ffp_tfactor, 0.0, 1.0).w);
    f_COLOR0 = l_cur;
}
