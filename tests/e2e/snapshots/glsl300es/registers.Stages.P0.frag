#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from registers.fx:72

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0

void main()
{
    vec4 l_cur = vec4(0.0);
    vec4 l_tex0 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 77
    // stage 0: ColorOp = MODULATE (Texture, Diffuse)
    // stage 0: AlphaOp = SELECTARG1 (Texture)
#line 76
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0);
#line 77
    l_cur = vec4(clamp(l_tex0.xyz * v_COLOR0.xyz, 0.0, 1.0), l_tex0.w);
    f_COLOR0 = l_cur;
}
