#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'LightPS' of pass 'P0'
// from light_array.fx:54

// Interpolated vertex outputs by semantic
in vec3 v_TEXCOORD0;  // TEXCOORD0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform vec3 u_LightDir[4];  // LightDir
uniform float u_Bands;  // Bands
uniform int u_LightCount;  // LightCount
uniform vec4 u_LightColor[4];  // LightColor

void main()
{
    vec3 l_n = vec3(0.0);
    vec3 l_sum = vec3(0.0);
    float l_levels[4] = float[4](0.0, 0.0, 0.0, 0.0);
    float l_ndl = 0.0;
    float l_BandLevels_1[4] = float[4](0.0, 0.0, 0.0, 0.0);
    float l_ndl_1 = 0.0;
    float l_ndl_2 = 0.0;
    float l_ndl_3 = 0.0;
    f_COLOR0 = vec4(0.0);

#line 42
    l_BandLevels_1[0] = 0.15;
    l_BandLevels_1[1] = 0.45;
    l_BandLevels_1[2] = 0.75;
    l_BandLevels_1[3] = 1.0;
#line 36
    l_n = normalize(v_TEXCOORD0);
#line 37
    l_sum = vec3(0.05);
#line 38
    l_levels[0] = 0.0;
    l_levels[1] = 0.0;
    l_levels[2] = 0.0;
    l_levels[3] = 0.0;
#line 41
    l_ndl = clamp(dot(l_n, normalize(u_LightDir[0])), 0.0, 1.0);
#line 42
    l_levels[0] = l_BandLevels_1[clamp(int((l_ndl * (u_Bands - 0.001))), 0, 3)];
#line 43
    if (0 < u_LightCount) {
#line 44
        l_sum = vec3(0.05) + (u_LightColor[0].xyz * l_levels[0]);
    }
#line 41
    l_ndl_1 = clamp(dot(l_n, normalize(u_LightDir[1])), 0.0, 1.0);
#line 42
    l_levels[1] = l_BandLevels_1[clamp(int((l_ndl_1 * (u_Bands - 0.001))), 0, 3)];
#line 43
    if (1 < u_LightCount) {
#line 44
        l_sum = l_sum + (u_LightColor[1].xyz * l_levels[1]);
    }
#line 41
    l_ndl_2 = clamp(dot(l_n, normalize(u_LightDir[2])), 0.0, 1.0);
#line 42
    l_levels[2] = l_BandLevels_1[clamp(int((l_ndl_2 * (u_Bands - 0.001))), 0, 3)];
#line 43
    if (2 < u_LightCount) {
#line 44
        l_sum = l_sum + (u_LightColor[2].xyz * l_levels[2]);
    }
#line 41
    l_ndl_3 = clamp(dot(l_n, normalize(u_LightDir[3])), 0.0, 1.0);
#line 42
    l_levels[3] = l_BandLevels_1[clamp(int((l_ndl_3 * (u_Bands - 0.001))), 0, 3)];
#line 43
    if (3 < u_LightCount) {
#line 44
        l_sum = l_sum + (u_LightColor[3].xyz * l_levels[3]);
    }
#line 46
    f_COLOR0 = vec4(clamp(l_sum, 0.0, 1.0), 1.0);
}
