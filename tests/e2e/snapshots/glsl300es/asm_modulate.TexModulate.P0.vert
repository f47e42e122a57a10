#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: vertex program 'asm_vs_31' of pass 'P0'
// from asm_modulate.fx:31

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec4 a_NORMAL0;  // NORMAL0
in vec4 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec4 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_WorldView;  // WorldView
uniform vec4 u_vs_c8;  // vs_c8

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_r0 = vec4(0.0);
    vec4 l_r1 = vec4(0.0);
    v_COLOR0 = vec4(0.0);
    v_TEXCOORD0 = vec4(0.0);

    o_POSITION0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_COLOR0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_TEXCOORD0 = vec4(0.0, 0.0, 0.0, 1.0);
#line 34
    o_POSITION0 = vec4(dot(a_POSITION0, transpose(u_WorldViewProj)[0]), dot(a_POSITION0, transpose(u_WorldViewProj)[1]), dot(a_POSITION0, transpose(u_WorldViewProj)[2]), dot(a_POSITION0, transpose(u_WorldViewProj)[3]));
#line 35
    l_r0.xyz = vec4(dot(a_NORMAL0.xyz, transpose(u_WorldView)[0].xyz), dot(a_NORMAL0.xyz, transpose(u_WorldView)[1].xyz), dot(a_NORMAL0.xyz, transpose(u_WorldView)[2].xyz), 0.0).xyz;
#line 36
    l_r1 = ((-l_r0.zzzz) * u_vs_c8.xxxx) + u_vs_c8.yyyy;
#line 37
    v_COLOR0.xyz = l_r1.xyz;
#line 38
    v_COLOR0.w = u_vs_c8.w;
#line 39
    v_TEXCOORD0.xy = a_TEXCOORD0.xy;
    // ffp vertex epilogue
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
