#version 330 core
// ffpipe 0.1.0: vertex program 'GridVS' of pass 'P0'
// from edge_lines.fx:45

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec2 v_TEXCOORD0;  // TEXCOORD0
out vec2 v_TEXCOORD1;  // TEXCOORD1

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform float u_Cells;  // Cells

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec2 l_out_UV[2] = vec2[2](vec2(0.0), vec2(0.0));
    vec4 l_o_Pos = vec4(0.0);
    vec2 l_o_UV[2] = vec2[2](vec2(0.0), vec2(0.0));
    float l_s = 0.0;
    float l_c = 0.0;
    v_TEXCOORD0 = vec2(0.0);
    v_TEXCOORD1 = vec2(0.0);

#line 21
    l_o_Pos = vec4(0.0);
    l_o_UV[0] = vec2(0.0);
    l_o_UV[1] = vec2(0.0);
#line 22
    l_o_Pos = u_WorldViewProj * a_POSITION0;
#line 23
    l_o_UV[0] = a_TEXCOORD0 * u_Cells;
#line 24
    l_s = 0.0;
    l_c = 0.0;
#line 25
    l_s = sin(a_TEXCOORD0.x * 6.2831855);
    l_c = cos(a_TEXCOORD0.x * 6.2831855);
#line 26
    l_o_UV[1] = vec2(0.5 + (0.5 * l_s), vec4(1.0, max(dot(normalize(a_NORMAL0), vec3(0.0, 0.6, (-0.8))), 0.0), (dot(normalize(a_NORMAL0), vec3(0.0, 0.6, (-0.8))) < 0.0) ? 0.0 : pow(0.5, 8.0), 1.0).y);
#line 27
    o_POSITION0 = l_o_Pos;
    l_out_UV[0] = l_o_UV[0];
    l_out_UV[1] = l_o_UV[1];
#line 16
    v_TEXCOORD0 = l_out_UV[0];
    v_TEXCOORD1 = l_out_UV[1];
    // ffp vertex epilogue

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
