#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: vertex program 'WallVS' of pass 'P0'
// from dds_wall.fx:33

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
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
    vec4 l_o_Position = vec4(0.0);
    vec2 l_o_Base = vec2(0.0);
    vec2 l_o_Light = vec2(0.0);
    vec2 l_o_Decal = vec2(0.0);
    v_TEXCOORD0 = vec2(0.0);
    v_TEXCOORD1 = vec2(0.0);
    v_TEXCOORD2 = vec2(0.0);

#line 21
    l_o_Position = vec4(0.0);
    l_o_Base = vec2(0.0);
    l_o_Light = vec2(0.0);
    l_o_Decal = vec2(0.0);
#line 22
    l_o_Position = u_WorldViewProj * a_POSITION0;
#line 23
    l_o_Base = a_TEXCOORD0 * vec2(4.0, 2.0);
#line 24
    l_o_Light = a_TEXCOORD0;
#line 25
    l_o_Decal = (a_TEXCOORD0 * 2.0) - 0.5;
#line 26
    o_POSITION0 = l_o_Position;
    v_TEXCOORD0 = l_o_Base;
    v_TEXCOORD1 = l_o_Light;
    v_TEXCOORD2 = l_o_Decal;
    // ffp vertex epilogue

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
