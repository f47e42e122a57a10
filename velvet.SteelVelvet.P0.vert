#version 330 core
// ffpipe 0.1.0: vertex program 'AnisotropicVS' of pass 'P0'
// from velvet.fx:67

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0

// Vertex outputs, linked to fragment inputs by semantic
out vec2 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_WorldIT;  // WorldIT
uniform mat4 u_World;  // World
uniform vec3 u_LightDir;  // LightDir
uniform vec3 u_EyePos;  // EyePos

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_OUT_Position = vec4(0.0);
    vec2 l_OUT_Lookup = vec2(0.0);
    vec3 l_N = vec3(0.0);
    vec3 l_P = vec3(0.0);
    vec3 l_L = vec3(0.0);
    vec3 l_V = vec3(0.0);
    vec3 l_H = vec3(0.0);
    v_TEXCOORD0 = vec2(0.0);

#line 48
    l_OUT_Position = vec4(0.0);
    l_OUT_Lookup = vec2(0.0);
#line 49
    l_OUT_Position = u_WorldViewProj * a_POSITION0;
#line 51
    l_N = normalize(mat3(u_WorldIT) * a_NORMAL0);
#line 52
    l_P = (u_World * a_POSITION0).xyz;
#line 53
    l_L = normalize(u_LightDir);
#line 54
    l_V = normalize(u_EyePos - l_P);
#line 55
    l_H = normalize(l_L + l_V);
#line 57
    l_OUT_Lookup.x = clamp(dot(l_N, l_L), 0.0, 1.0);
#line 58
    l_OUT_Lookup.y = clamp(dot(l_N, l_H), 0.0, 1.0);
#line 59
    o_POSITION0 = l_OUT_Position;
    v_TEXCOORD0 = l_OUT_Lookup;
    // ffp vertex epilogue

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
