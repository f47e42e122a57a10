#version 330 core
// ffpipe 0.1.0: vertex program 'BaseVS' of pass 'Base'
// from glow.fx:88

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec2 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_WorldIT;  // WorldIT
uniform float u_Ambient;  // Ambient
uniform vec3 u_LightDir;  // LightDir

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_o_Position = vec4(0.0);
    vec4 l_o_Diffuse = vec4(0.0);
    vec2 l_o_UV = vec2(0.0);
    vec3 l_N = vec3(0.0);
    float l_lit = 0.0;
    v_COLOR0 = vec4(0.0);
    v_TEXCOORD0 = vec2(0.0);

#line 50
    l_o_Position = vec4(0.0);
    l_o_Diffuse = vec4(0.0);
    l_o_UV = vec2(0.0);
#line 51
    l_o_Position = u_WorldViewProj * a_POSITION0;
#line 52
    l_N = normalize(mat3(u_WorldIT) * a_NORMAL0);
#line 53
    l_lit = u_Ambient + ((1.0 - u_Ambient) * clamp(dot(l_N, normalize(u_LightDir)), 0.0, 1.0));
#line 54
    l_o_Diffuse = vec4(l_lit, l_lit, l_lit, 1.0);
#line 55
    l_o_UV = a_TEXCOORD0;
#line 56
    o_POSITION0 = l_o_Position;
    v_COLOR0 = l_o_Diffuse;
    v_TEXCOORD0 = l_o_UV;
    // ffp vertex epilogue
#line 44
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
