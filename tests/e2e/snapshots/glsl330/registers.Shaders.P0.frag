#version 330 core
// ffpipe 0.1.0: fragment program 'TexturedPS' of pass 'P0'
// from registers.fx:59

// Interpolated vertex outputs by semantic
in vec4 v_COLOR0;  // COLOR0
in vec2 v_TEXCOORD0;  // TEXCOORD0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform bool u_UseChecker;  // UseChecker

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_CheckerSampler;  // CheckerSampler

void main()
{
    vec4 l_base = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 54
    l_base = u_UseChecker ? texture(s_CheckerSampler, v_TEXCOORD0) : vec4(0.8, 0.8, 0.8, 1.0);
#line 55
    f_COLOR0 = l_base * v_COLOR0;
}
