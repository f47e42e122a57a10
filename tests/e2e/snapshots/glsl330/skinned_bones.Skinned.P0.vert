#version 330 core
// ffpipe 0.1.0: vertex program 'SkinVS' of pass 'P0'
// from skinned_bones.fx:51

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4x3 u_Bones[3];  // Bones
uniform mat4 u_World;  // World
uniform mat4 u_ViewProj;  // ViewProj
uniform vec3 u_LightDir;  // LightDir
uniform vec4 u_SkinTone;  // SkinTone

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_o_Pos = vec4(0.0);
    vec4 l_o_Diffuse = vec4(0.0);
    vec3 l_p = vec3(0.0);
    vec3 l_n = vec3(0.0);
    float l_total = 0.0;
    float l_w = 0.0;
    float l_w_1 = 0.0;
    float l_ndl = 0.0;
    v_COLOR0 = vec4(0.0);

#line 33
    l_o_Pos = vec4(0.0);
    l_o_Diffuse = vec4(0.0);
#line 34
    l_p = vec3(0.0);
    l_n = vec3(0.0);
#line 35
    l_total = 0.0;
#line 38
    l_w = clamp(1.0 - abs((a_POSITION0.y * 2.0) - (-0.5)), 0.0, 1.0);
#line 39
    l_p = vec3(0.0) + ((u_Bones[0] * a_POSITION0) * l_w);
#line 40
    l_n = vec3(0.0) + ((mat3(u_Bones[0]) * a_NORMAL0) * l_w);
#line 41
    l_total = 0.0 + l_w;
#line 38
    l_w_1 = clamp(1.0 - abs((a_POSITION0.y * 2.0) - 0.5), 0.0, 1.0);
#line 39
    l_p = l_p + ((u_Bones[1] * a_POSITION0) * l_w_1);
#line 40
    l_n = l_n + ((mat3(u_Bones[1]) * a_NORMAL0) * l_w_1);
#line 41
    l_total = l_total + l_w_1;
#line 43
    l_p = l_p / max(l_total, 0.001);
#line 44
    l_o_Pos = u_ViewProj * (u_World * vec4(l_p, 1.0));
#line 45
    l_ndl = clamp(dot(normalize(l_n + 1.0e-04), normalize(u_LightDir)), 0.0, 1.0);
#line 46
    l_o_Diffuse = u_SkinTone * (0.25 + (0.75 * l_ndl));
#line 47
    o_POSITION0 = l_o_Pos;
    v_COLOR0 = l_o_Diffuse;
    // ffp vertex epilogue
#line 26
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
