#version 330 core
// ffpipe 0.1.0: vertex program 'asm_vs_24' of pass 'P0'
// from asm_lights.fx:24

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec4 a_NORMAL0;  // NORMAL0
in vec4 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec4 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_World;  // World
uniform vec4 u_vs_c16;  // vs_c16
uniform vec4 u_vs_c20;  // vs_c20
uniform vec4 u_vs_c17;  // vs_c17
uniform vec4 u_vs_c21;  // vs_c21
uniform vec4 u_vs_c18;  // vs_c18
uniform vec4 u_vs_c22;  // vs_c22

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_r0 = vec4(0.0);
    vec4 l_r1 = vec4(0.0);
    vec4 l_r2 = vec4(0.0);
    vec4 l_r3 = vec4(0.0);
    v_COLOR0 = vec4(0.0);
    v_TEXCOORD0 = vec4(0.0);

    o_POSITION0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_COLOR0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_TEXCOORD0 = vec4(0.0, 0.0, 0.0, 1.0);
#line 34
    o_POSITION0 = vec4(dot(a_POSITION0, transpose(u_WorldViewProj)[0]), dot(a_POSITION0, transpose(u_WorldViewProj)[1]), dot(a_POSITION0, transpose(u_WorldViewProj)[2]), dot(a_POSITION0, transpose(u_WorldViewProj)[3]));
#line 35
    l_r0.xyz = vec4(dot(a_NORMAL0.xyz, transpose(u_World)[0].xyz), dot(a_NORMAL0.xyz, transpose(u_World)[1].xyz), dot(a_NORMAL0.xyz, transpose(u_World)[2].xyz), 0.0).xyz;
#line 36
    l_r1 = l_r0 * inversesqrt(dot(l_r0.xyz, l_r0.xyz));
#line 37
    l_r2 = vec4(0.12, 0.12, 0.14, 1.0);
#line 38
    // loop i0: 3 iterations, unrolled
#line 39
    l_r3.x = dot(l_r1.xyz, u_vs_c16.xyz);
#line 40
    l_r3.x = max(l_r3.xxxx, vec4(0.0).xxxx).x;
#line 41
    l_r2.xyz = ((l_r3.xxxx * u_vs_c20) + l_r2).xyz;
#line 39
    l_r3.x = dot(l_r1.xyz, u_vs_c17.xyz);
#line 40
    l_r3.x = max(l_r3.xxxx, vec4(0.0).xxxx).x;
#line 41
    l_r2.xyz = ((l_r3.xxxx * u_vs_c21) + l_r2).xyz;
#line 39
    l_r3.x = dot(l_r1.xyz, u_vs_c18.xyz);
#line 40
    l_r3.x = max(l_r3.xxxx, vec4(0.0).xxxx).x;
#line 41
    l_r2.xyz = ((l_r3.xxxx * u_vs_c22) + l_r2).xyz;
#line 43
    v_COLOR0 = l_r2;
#line 44
    v_TEXCOORD0.xy = a_TEXCOORD0.xy;
    // ffp vertex epilogue
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
