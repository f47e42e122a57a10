#version 330 core
// ffpipe 0.1.0: fragment program 'asm_ps_47' of pass 'P0'
// from asm_lights.fx:47

// Interpolated vertex outputs by semantic
in vec4 v_TEXCOORD0;  // TEXCOORD0
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0

void main()
{
    vec4 l_r0 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

    f_COLOR0 = vec4(0.0, 0.0, 0.0, 1.0);
#line 53
    l_r0 = texture(s_ffp_stage0, v_TEXCOORD0.xy);
#line 54
    l_r0 = l_r0 * v_COLOR0;
#line 55
    f_COLOR0 = l_r0;
}
