#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'CubePS' of pass 'P0'
// from cube_fallback.fx:49

// Interpolated vertex outputs by semantic
in vec3 v_TEXCOORD0;  // TEXCOORD0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform vec4 u_Tint;  // Tint

// Samplers (keys of the pass's sampler bindings)
uniform samplerCube s_CubeSampler;  // CubeSampler

void main()
{
    f_COLOR0 = vec4(0.0);

#line 41
    f_COLOR0 = texture(s_CubeSampler, v_TEXCOORD0) * u_Tint;
}
