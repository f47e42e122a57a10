#version 330 core
// ffpipe 0.1.0: vertex program 'Dot3VS' of pass 'P0'
// from dot3.fx:137

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0
in vec3 a_TANGENT0;  // TANGENT0
in vec3 a_BINORMAL0;  // BINORMAL0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec2 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_World;  // World
uniform mat4 u_WorldIT;  // WorldIT
uniform vec3 u_LightDir;  // LightDir
uniform vec2 u_Tiling;  // Tiling

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_OUT_Position = vec4(0.0);
    vec4 l_OUT_Light = vec4(0.0);
    vec2 l_OUT_UV = vec2(0.0);
    vec3 l_T = vec3(0.0);
    vec3 l_B = vec3(0.0);
    vec3 l_N = vec3(0.0);
    vec3 l_L = vec3(0.0);
    vec3 l_Lt = vec3(0.0);
    v_COLOR0 = vec4(0.0);
    v_TEXCOORD0 = vec2(0.0);

#line 94
    l_OUT_Position = vec4(0.0);
    l_OUT_Light = vec4(0.0);
    l_OUT_UV = vec2(0.0);
#line 95
    l_OUT_Position = u_WorldViewProj * a_POSITION0;
#line 96
    l_T = normalize(mat3(u_World) * a_TANGENT0);
#line 97
    l_B = normalize(mat3(u_World) * a_BINORMAL0);
#line 98
    l_N = normalize(mat3(u_WorldIT) * a_NORMAL0);
#line 99
    l_L = normalize(u_LightDir);
#line 100
    l_Lt = vec3(dot(l_L, l_T), dot(l_L, l_B), dot(l_L, l_N));
#line 101
    l_OUT_Light = vec4(0.5 + (0.5 * l_Lt), 1.0);
#line 102
    l_OUT_UV = a_TEXCOORD0 * u_Tiling;
#line 103
    o_POSITION0 = l_OUT_Position;
    v_COLOR0 = l_OUT_Light;
    v_TEXCOORD0 = l_OUT_UV;
    // ffp vertex epilogue
#line 88
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
