#version 330 core
// ffpipe 0.1.0: fragment program 'SkinPS' of pass 'P0'
// from skinned_bones.fx:64

// Interpolated vertex outputs by semantic
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

void main()
{
    f_COLOR0 = vec4(0.0);

#line 56
    f_COLOR0 = vec4(pow(v_COLOR0.xyz, vec3(0.8)), v_COLOR0.w);
}
