#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'asm_ps_47' of pass 'P0'
// from asm_refract.fx:47

// Interpolated vertex outputs by semantic
in vec4 v_TEXCOORD0;  // TEXCOORD0
in vec4 v_TEXCOORD1;  // TEXCOORD1
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform vec4 u_ps_c1;  // ps_c1

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0
uniform sampler2D s_ffp_stage1;  // ffp_stage1

void main()
{
    vec4 l_r0 = vec4(0.0);
    vec4 l_r1 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 50
    l_r0 = clamp(texture(s_ffp_stage0, v_TEXCOORD0.xy), vec4((-1.0)), vec4(1.0));
#line 51
    l_r1.xyz = clamp(vec4(v_TEXCOORD1.xyz, 1.0), vec4((-1.0)), vec4(1.0)).xyz;
#line 53
    l_r1.xy = clamp((((l_r0 - 0.5) * 2.0) * clamp(u_ps_c1, vec4((-1.0)), vec4(1.0))) + l_r1, vec4((-1.0)), vec4(1.0)).xy;
#line 54
    l_r1 = clamp(texture(s_ffp_stage1, l_r1.xy), vec4((-1.0)), vec4(1.0));
#line 55
    l_r0 = clamp(l_r1 * v_COLOR0, vec4((-1.0)), vec4(1.0));
    f_COLOR0 = l_r0;
}
