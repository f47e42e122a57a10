#version 330 core
// ffpipe 0.1.0: vertex program 'MarbleVS' of pass 'P0'
// from solid_marble.fx:46

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0

// Vertex outputs, linked to fragment inputs by semantic
out vec3 v_TEXCOORD0;  // TEXCOORD0
out float v_TEXCOORD1;  // TEXCOORD1

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform float u_Scale;  // Scale
uniform mat4 u_World;  // World
uniform vec3 u_LightDir;  // LightDir

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_o_Position = vec4(0.0);
    vec3 l_o_Solid = vec3(0.0);
    float l_o_Diffuse = 0.0;
    vec3 l_N = vec3(0.0);
    v_TEXCOORD0 = vec3(0.0);
    v_TEXCOORD1 = 0.0;

#line 28
    l_o_Position = vec4(0.0);
    l_o_Solid = vec3(0.0);
    l_o_Diffuse = 0.0;
#line 29
    l_o_Position = u_WorldViewProj * a_POSITION0;
#line 30
    l_o_Solid = (a_POSITION0.xyz * u_Scale) + 0.5;
#line 31
    l_N = normalize(mat3(u_World) * a_NORMAL0);
#line 32
    l_o_Diffuse = 0.35 + (0.65 * clamp(dot(l_N, normalize(u_LightDir)), 0.0, 1.0));
#line 33
    o_POSITION0 = l_o_Position;
    v_TEXCOORD0 = l_o_Solid;
    v_TEXCOORD1 = l_o_Diffuse;
    // ffp vertex epilogue

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
