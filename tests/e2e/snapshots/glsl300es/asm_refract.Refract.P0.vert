#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: vertex program 'asm_vs_36' of pass 'P0'
// from asm_refract.fx:36

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec4 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_TEXCOORD0;  // TEXCOORD0
out vec4 v_TEXCOORD1;  // TEXCOORD1
out vec4 v_COLOR0;  // COLOR0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform vec4 u_vs_c4;  // vs_c4

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    v_TEXCOORD0 = vec4(0.0);
    v_TEXCOORD1 = vec4(0.0);
    v_COLOR0 = vec4(0.0);

    o_POSITION0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_TEXCOORD0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(0.0, 0.0, 0.0, 1.0);
    v_COLOR0 = vec4(0.0, 0.0, 0.0, 1.0);
#line 41
    o_POSITION0 = vec4(dot(a_POSITION0, transpose(u_WorldViewProj)[0]), dot(a_POSITION0, transpose(u_WorldViewProj)[1]), dot(a_POSITION0, transpose(u_WorldViewProj)[2]), dot(a_POSITION0, transpose(u_WorldViewProj)[3]));
#line 42
    v_TEXCOORD0.xy = a_TEXCOORD0.xy;
#line 43
    v_TEXCOORD1.xy = a_TEXCOORD0.xy;
#line 44
    v_COLOR0 = u_vs_c4;
    // ffp vertex epilogue
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
