#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'MarblePS' of pass 'P0'
// from solid_marble.fx:47

// Interpolated vertex outputs by semantic
in vec3 v_TEXCOORD0;  // TEXCOORD0
in float v_TEXCOORD1;  // TEXCOORD1

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Samplers (keys of the pass's sampler bindings)
uniform highp sampler3D s_Marble;  // Marble

void main()
{
    vec4 l_stone = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 38
    l_stone = texture(s_Marble, v_TEXCOORD0);
#line 39
    f_COLOR0 = vec4(l_stone.xyz * v_TEXCOORD1, 1.0);
}
