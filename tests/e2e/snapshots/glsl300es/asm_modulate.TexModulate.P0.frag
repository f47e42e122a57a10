#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'asm_ps_42' of pass 'P0'
// from asm_modulate.fx:42

// Interpolated vertex outputs by semantic
in vec4 v_TEXCOORD0;  // TEXCOORD0
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0

void main()
{
    vec4 l_t0 = vec4(0.0);
    vec4 l_r0 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 45
    l_t0 = clamp(texture(s_ffp_stage0, v_TEXCOORD0.xy), vec4((-1.0)), vec4(1.0));
#line 46
    l_r0 = clamp(l_t0 * v_COLOR0, vec4((-1.0)), vec4(1.0));
    f_COLOR0 = l_r0;
}
