#version 330 core
// ffpipe 0.1.0: vertex program 'DetailVS' of pass 'P0'
// from detail.fx:44

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec2 v_TEXCOORD0;  // TEXCOORD0
out vec2 v_TEXCOORD1;  // TEXCOORD1

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform float u_DetailScale;  // DetailScale

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_Out_Position = vec4(0.0);
    vec2 l_Out_BaseUV = vec2(0.0);
    vec2 l_Out_DetailUV = vec2(0.0);
    v_TEXCOORD0 = vec2(0.0);
    v_TEXCOORD1 = vec2(0.0);

#line 33
    l_Out_Position = vec4(0.0);
    l_Out_BaseUV = vec2(0.0);
    l_Out_DetailUV = vec2(0.0);
#line 34
    l_Out_Position = u_WorldViewProj * a_POSITION0;
#line 35
    l_Out_BaseUV = a_TEXCOORD0;
#line 36
    l_Out_DetailUV = a_TEXCOORD0 * u_DetailScale;
#line 37
    o_POSITION0 = l_Out_Position;
    v_TEXCOORD0 = l_Out_BaseUV;
    v_TEXCOORD1 = l_Out_DetailUV;
    // ffp vertex epilogue

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
