#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'asm_ps_55' of pass 'P0'
// from asm_lighting.fx:55

// Interpolated vertex outputs by semantic
in vec4 v_COLOR0;  // COLOR0
in vec4 v_COLOR1;  // COLOR1

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

void main()
{
    vec4 l_pair0 = vec4(0.0);
    vec4 l_pair1 = vec4(0.0);
    vec4 l_r0 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 58
    l_pair0 = v_COLOR0 + v_COLOR1;
#line 59
    l_pair1 = v_COLOR0.wwww;
#line 58
    l_r0.xyz = clamp(l_pair0, vec4((-1.0)), vec4(1.0)).xyz;
#line 59
    l_r0.w = clamp(l_pair1, vec4((-1.0)), vec4(1.0)).w;
    f_COLOR0 = l_r0;
}
