#version 330 core
// ffpipe 0.1.0: vertex program 'ToonVS' of pass 'P0'
// from toon_ramp.fx:60

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR1;  // COLOR1
out vec2 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform vec3 u_LightDir;  // LightDir
uniform vec3 u_EyeDir;  // EyeDir

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_Out_Pos = vec4(0.0);
    vec4 l_Out_Rim = vec4(0.0);
    vec2 l_Out_Ramp = vec2(0.0);
    vec3 l_n = vec3(0.0);
    v_COLOR1 = vec4(0.0);
    v_TEXCOORD0 = vec2(0.0);

#line 48
    l_Out_Pos = vec4(0.0);
    l_Out_Rim = vec4(0.0);
    l_Out_Ramp = vec2(0.0);
#line 49
    l_n = normalize(a_NORMAL0);
#line 50
    l_Out_Pos = u_WorldViewProj * a_POSITION0;
#line 51
    l_Out_Ramp = vec2((dot(l_n, normalize(u_LightDir)) * 0.5) + 0.5, 0.5);
#line 52
    l_Out_Rim = vec4((((1.0 - clamp(dot(l_n, -u_EyeDir), 0.0, 1.0)) * (1.0 - clamp(dot(l_n, -u_EyeDir), 0.0, 1.0))) * ((1.0 - clamp(dot(l_n, -u_EyeDir), 0.0, 1.0)) * (1.0 - clamp(dot(l_n, -u_EyeDir), 0.0, 1.0)))) * vec3(0.3, 0.35, 0.45), 1.0);
#line 53
    o_POSITION0 = l_Out_Pos;
    v_COLOR1 = l_Out_Rim;
    v_TEXCOORD0 = l_Out_Ramp;
    // ffp vertex epilogue
#line 42
    v_COLOR1 = clamp(v_COLOR1, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
