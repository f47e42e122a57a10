#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: vertex program 'WallVS' of pass 'Wall'
// from decal_blend.fx:58

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec2 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform float u_WallTiling;  // WallTiling

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    v_TEXCOORD0 = vec2(0.0);

#line 42
    o_POSITION0 = vec4(0.0);
    v_TEXCOORD0 = vec2(0.0);
#line 44
    o_POSITION0 = u_WorldViewProj * a_POSITION0;
#line 45
    v_TEXCOORD0 = a_TEXCOORD0 * u_WallTiling;
    // ffp vertex epilogue

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
