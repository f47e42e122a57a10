#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'MaterialPS' of pass 'P0'
// from unassigned.fx:52

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0
in float v_TEXCOORD1;  // TEXCOORD1

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_DiffuseSampler;  // DiffuseSampler
uniform sampler2D s_DetailSampler;  // DetailSampler

void main()
{
    vec4 l_base = vec4(0.0);
    float l_detail = 0.0;
    f_COLOR0 = vec4(0.0);

#line 42
    l_base = texture(s_DiffuseSampler, v_TEXCOORD0 * vec2(2.0, 1.0));
#line 43
    l_detail = texture(s_DetailSampler, v_TEXCOORD0 * 8.0).x;
#line 44
    f_COLOR0 = vec4((l_base.xyz * v_TEXCOORD1) * mix(0.8, 1.0, l_detail), 1.0);
}
