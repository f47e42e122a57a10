#version 330 core
// ffpipe 0.1.0: vertex program 'FogVS' of pass 'P0'
// from fog.fx:124

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec4 v_COLOR1;  // COLOR1
out vec2 v_TEXCOORD0;  // TEXCOORD0
out float v_FOG0;  // FOG0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_World;  // World
uniform mat4 u_WorldIT;  // WorldIT
uniform vec3 u_LightDir;  // LightDir
uniform vec3 u_EyePos;  // EyePos
uniform vec4 u_Material;  // Material
uniform float u_Ambient;  // Ambient
uniform float u_SpecPower;  // SpecPower
uniform vec4 u_SpecColor;  // SpecColor
uniform vec2 u_Tiling;  // Tiling
uniform mat4 u_WorldView;  // WorldView
uniform float u_FogEnd;  // FogEnd
uniform float u_FogStart;  // FogStart
uniform float u_MistBottom;  // MistBottom
uniform float u_MistTop;  // MistTop

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_o_Position = vec4(0.0);
    vec4 l_o_Diffuse = vec4(0.0);
    vec4 l_o_Specular = vec4(0.0);
    vec2 l_o_UV = vec2(0.0);
    float l_o_Fog = 0.0;
    vec3 l_P = vec3(0.0);
    vec3 l_N = vec3(0.0);
    vec3 l_L = vec3(0.0);
    vec3 l_V = vec3(0.0);
    vec3 l_H = vec3(0.0);
    float l_diffuse = 0.0;
    float l_highlight = 0.0;
    float l_depth = 0.0;
    float l_f = 0.0;
    v_COLOR0 = vec4(0.0);
    v_COLOR1 = vec4(0.0);
    v_TEXCOORD0 = vec2(0.0);
    v_FOG0 = 0.0;

#line 57
    l_o_Position = vec4(0.0);
    l_o_Diffuse = vec4(0.0);
    l_o_Specular = vec4(0.0);
    l_o_UV = vec2(0.0);
    l_o_Fog = 0.0;
#line 58
    l_o_Position = u_WorldViewProj * a_POSITION0;
#line 59
    l_P = (u_World * a_POSITION0).xyz;
#line 60
    l_N = normalize(mat3(u_WorldIT) * a_NORMAL0);
#line 61
    l_L = normalize(u_LightDir);
#line 62
    l_V = normalize(u_EyePos - l_P);
#line 63
    l_H = normalize(l_L + l_V);
#line 64
    l_diffuse = clamp(dot(l_N, l_L), 0.0, 1.0);
#line 65
    l_o_Diffuse = vec4(u_Material.xyz * (u_Ambient + ((1.0 - u_Ambient) * l_diffuse)), u_Material.w);
#line 66
    l_highlight = (l_diffuse > 0.0) ? pow(clamp(dot(l_N, l_H), 0.0, 1.0), u_SpecPower) : 0.0;
#line 67
    l_o_Specular = vec4(u_SpecColor.xyz * l_highlight, 1.0);
#line 68
    l_o_UV = a_TEXCOORD0 * u_Tiling;
#line 70
    l_depth = (u_WorldView * a_POSITION0).z - u_WorldView[3].z;
#line 71
    l_f = clamp((u_FogEnd - l_depth) / (u_FogEnd - u_FogStart), 0.0, 1.0);
#line 74
    l_f = l_f * clamp((l_P.y - u_MistBottom) / (u_MistTop - u_MistBottom), 0.0, 1.0);
#line 76
    l_o_Fog = l_f;
#line 77
    o_POSITION0 = l_o_Position;
    v_COLOR0 = l_o_Diffuse;
    v_COLOR1 = l_o_Specular;
    v_TEXCOORD0 = l_o_UV;
    v_FOG0 = l_o_Fog;
    // ffp vertex epilogue
#line 49
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);
#line 50
    v_COLOR1 = clamp(v_COLOR1, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
