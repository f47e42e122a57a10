#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from blend_lit.fx:10

// Interpolated vertex outputs by semantic
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

void main()
{
    vec4 l_cur = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 29
    // stage 0: ColorOp = SELECTARG1 (Diffuse)
#line 30
    // stage 0: AlphaOp = SELECTARG1 (Diffuse)
#line 29
    l_cur = vec4(v_COLOR0.xyz, v_COLOR0.w);
    f_COLOR0 = l_cur;
}
