#version 330 core
// ffpipe 0.1.0: vertex program 'asm_vs_27' of pass 'P0'
// from asm_lighting.fx:27

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec4 a_NORMAL0;  // NORMAL0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec4 v_COLOR1;  // COLOR1

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_World;  // World
uniform vec4 u_EyePosition;  // EyePosition
uniform vec4 u_LightDir;  // LightDir
uniform vec4 u_Power;  // Power
uniform vec4 u_Diffuse;  // Diffuse
uniform vec4 u_Ambient;  // Ambient
uniform vec4 u_Specular;  // Specular

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_r1 = vec4(0.0);
    vec4 l_r2 = vec4(0.0);
    vec4 l_r3 = vec4(0.0);
    vec4 l_r4 = vec4(0.0);
    vec4 l_r5 = vec4(0.0);
    vec4 l_r6 = vec4(0.0);
    v_COLOR0 = vec4(0.0);
    v_COLOR1 = vec4(0.0);

    o_POSITION0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_COLOR0 = vec4(0.0, 0.0, 0.0, 1.0);
    v_COLOR1 = vec4(0.0, 0.0, 0.0, 1.0);
#line 33
    o_POSITION0 = vec4(dot(a_POSITION0, transpose(u_WorldViewProj)[0]), dot(a_POSITION0, transpose(u_WorldViewProj)[1]), dot(a_POSITION0, transpose(u_WorldViewProj)[2]), dot(a_POSITION0, transpose(u_WorldViewProj)[3]));
#line 34
    l_r1.xyz = vec4(dot(a_NORMAL0.xyz, transpose(u_World)[0].xyz), dot(a_NORMAL0.xyz, transpose(u_World)[1].xyz), dot(a_NORMAL0.xyz, transpose(u_World)[2].xyz), 0.0).xyz;
#line 35
    l_r1.w = dot(l_r1.xyz, l_r1.xyz);
#line 36
    l_r1.w = inversesqrt(abs(l_r1.w));
#line 37
    l_r1.xyz = (l_r1 * l_r1.wwww).xyz;
#line 38
    l_r2.xyz = vec4(dot(a_POSITION0, transpose(u_World)[0]), dot(a_POSITION0, transpose(u_World)[1]), dot(a_POSITION0, transpose(u_World)[2]), 0.0).xyz;
#line 39
    l_r3.xyz = (u_EyePosition - l_r2).xyz;
#line 40
    l_r3.w = dot(l_r3.xyz, l_r3.xyz);
#line 41
    l_r3.w = inversesqrt(abs(l_r3.w));
#line 42
    l_r3.xyz = (l_r3 * l_r3.wwww).xyz;
#line 43
    l_r4.xyz = (l_r3 + u_LightDir).xyz;
#line 44
    l_r4.w = dot(l_r4.xyz, l_r4.xyz);
#line 45
    l_r4.w = inversesqrt(abs(l_r4.w));
#line 46
    l_r4.xyz = (l_r4 * l_r4.wwww).xyz;
#line 47
    l_r5.x = dot(l_r1.xyz, u_LightDir.xyz);
#line 48
    l_r5.y = dot(l_r1.xyz, l_r4.xyz);
#line 49
    l_r5.w = u_Power.w;
#line 50
    l_r6 = vec4(1.0, max(l_r5.x, 0.0), ((l_r5.x > 0.0) && (l_r5.y > 0.0)) ? pow(l_r5.y, clamp(l_r5.w, -127.9961, 127.9961)) : 0.0, 1.0);
#line 51
    v_COLOR0 = (l_r6.yyyy * u_Diffuse) + u_Ambient;
#line 52
    v_COLOR1 = l_r6.zzzz * u_Specular;
    // ffp vertex epilogue
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);
    v_COLOR1 = clamp(v_COLOR1, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
