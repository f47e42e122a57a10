#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: vertex program 'asm_vs_62' of pass 'P0'
// from asm_water.fx:62

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec4 a_NORMAL0;  // NORMAL0
in vec4 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_TEXCOORD0;  // TEXCOORD0
out vec4 v_TEXCOORD1;  // TEXCOORD1
out vec4 v_COLOR0;  // COLOR0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_WorldView;  // WorldView
uniform vec4 u_Tiling;  // Tiling
uniform vec4 u_SphereScale;  // SphereScale
uniform vec4 u_SphereCentre;  // SphereCentre
uniform vec4 u_FresnelTerms;  // FresnelTerms
uniform vec4 u_DeepWater;  // DeepWater

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_r0 = vec4(0.0);
    vec4 l_r1 = vec4(0.0);
    v_TEXCOORD0 = vec4(0.0);
    v_TEXCOORD1 = vec4(0.0);
    v_COLOR0 = vec4(0.0);

    o_POSITION0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_TEXCOORD0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_TEXCOORD1 = vec4(0.0, 0.0, 0.0, 1.0);
    v_COLOR0 = vec4(0.0, 0.0, 0.0, 1.0);
#line 69
    o_POSITION0 = vec4(dot(a_POSITION0, transpose(u_WorldViewProj)[0]), dot(a_POSITION0, transpose(u_WorldViewProj)[1]), dot(a_POSITION0, transpose(u_WorldViewProj)[2]), dot(a_POSITION0, transpose(u_WorldViewProj)[3]));
#line 70
    l_r0.xyz = vec4(dot(a_NORMAL0.xyz, transpose(u_WorldView)[0].xyz), dot(a_NORMAL0.xyz, transpose(u_WorldView)[1].xyz), dot(a_NORMAL0.xyz, transpose(u_WorldView)[2].xyz), 0.0).xyz;
#line 71
    v_TEXCOORD0.xy = (a_TEXCOORD0 * u_Tiling.xxxx).xy;
#line 72
    v_TEXCOORD1.xy = ((l_r0 * u_SphereScale) + u_SphereCentre).xy;
#line 73
    l_r1.x = (u_FresnelTerms.xxxx + l_r0.zzzz).x;
#line 74
    l_r1.y = (l_r1.xxxx * l_r1.xxxx).y;
#line 75
    l_r1.y = (l_r1.yyyy * l_r1.xxxx).y;
#line 76
    v_COLOR0.w = ((l_r1.yyyy * u_FresnelTerms.yyyy) + u_FresnelTerms.zzzz).w;
#line 77
    v_COLOR0.xyz = u_DeepWater.xyz;
    // ffp vertex epilogue
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
