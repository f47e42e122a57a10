#version 330 core
// ffpipe 0.1.0: vertex program 'LitVS' of pass 'P0'
// from registers.fx:58

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec2 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_World;  // World
uniform vec4 u_LightPos;  // LightPos
uniform vec4 u_Ambient;  // Ambient
uniform float u_Tiling;  // Tiling

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_o_Pos = vec4(0.0);
    vec4 l_o_Diffuse = vec4(0.0);
    vec2 l_o_UV = vec2(0.0);
    vec3 l_wp = vec3(0.0);
    vec3 l_n = vec3(0.0);
    float l_ndl = 0.0;
    v_COLOR0 = vec4(0.0);
    v_TEXCOORD0 = vec2(0.0);

#line 42
    l_o_Pos = vec4(0.0);
    l_o_Diffuse = vec4(0.0);
    l_o_UV = vec2(0.0);
#line 43
    l_o_Pos = u_WorldViewProj * a_POSITION0;
#line 44
    l_wp = (u_World * a_POSITION0).xyz;
#line 45
    l_n = normalize(mat3(u_World) * a_NORMAL0);
#line 46
    l_ndl = clamp(dot(l_n, normalize(u_LightPos.xyz - l_wp)), 0.0, 1.0);
#line 47
    l_o_Diffuse = vec4(clamp(u_Ambient.xyz + l_ndl, 0.0, 1.0), 1.0);
#line 48
    l_o_UV = a_TEXCOORD0 * u_Tiling;
#line 49
    o_POSITION0 = l_o_Pos;
    v_COLOR0 = l_o_Diffuse;
    v_TEXCOORD0 = l_o_UV;
    // ffp vertex epilogue
#line 36
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
