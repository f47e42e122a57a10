#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: vertex program 'PatternVS' of pass 'P0'
// from loop_modes.fx:73

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec2 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_o_Pos = vec4(0.0);
    vec2 l_o_UV = vec2(0.0);
    v_TEXCOORD0 = vec2(0.0);

#line 23
    l_o_Pos = vec4(0.0);
    l_o_UV = vec2(0.0);
#line 24
    l_o_Pos = u_WorldViewProj * a_POSITION0;
#line 25
    l_o_UV = a_TEXCOORD0;
#line 26
    o_POSITION0 = l_o_Pos;
    v_TEXCOORD0 = l_o_UV;
    // ffp vertex epilogue

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
