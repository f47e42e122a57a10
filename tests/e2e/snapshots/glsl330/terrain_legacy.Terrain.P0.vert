#version 330 core
// ffpipe 0.1.0: vertex program 'TerrainVS' of pass 'P0'
// from terrain_legacy.fx:73

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec2 v_TEXCOORD0;  // TEXCOORD0
out vec2 v_TEXCOORD1;  // TEXCOORD1
out vec2 v_TEXCOORD2;  // TEXCOORD2

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_Out_Pos = vec4(0.0);
    vec4 l_Out_Diffuse = vec4(0.0);
    vec2 l_Out_Base = vec2(0.0);
    vec2 l_Out_Light = vec2(0.0);
    vec2 l_Out_Detail = vec2(0.0);
    v_COLOR0 = vec4(0.0);
    v_TEXCOORD0 = vec2(0.0);
    v_TEXCOORD1 = vec2(0.0);
    v_TEXCOORD2 = vec2(0.0);

#line 60
    l_Out_Pos = vec4(0.0);
    l_Out_Diffuse = vec4(0.0);
    l_Out_Base = vec2(0.0);
    l_Out_Light = vec2(0.0);
    l_Out_Detail = vec2(0.0);
#line 61
    l_Out_Pos = u_WorldViewProj * a_POSITION0;
#line 62
    l_Out_Diffuse = vec4(clamp(0.4 + ((0.6 * a_NORMAL0.yyy) * a_NORMAL0.yyy), 0.0, 1.0), 1.0);
#line 63
    l_Out_Base = a_TEXCOORD0 * 6.0;
#line 64
    l_Out_Light = a_TEXCOORD0;
#line 65
    l_Out_Detail = a_TEXCOORD0 * 24.0;
#line 66
    o_POSITION0 = l_Out_Pos;
    v_COLOR0 = l_Out_Diffuse;
    v_TEXCOORD0 = l_Out_Base;
    v_TEXCOORD1 = l_Out_Light;
    v_TEXCOORD2 = l_Out_Detail;
    // ffp vertex epilogue
#line 52
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
