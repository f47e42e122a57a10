#version 330 core
// ffpipe 0.1.0: vertex program 'ChromeVS' of pass 'P0'
// from chrome.fx:52

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec2 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_WorldViewIT;  // WorldViewIT
uniform mat4 u_WorldView;  // WorldView
uniform vec4 u_Tint;  // Tint

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_o_Position = vec4(0.0);
    vec4 l_o_Diffuse = vec4(0.0);
    vec2 l_o_SphereUV = vec2(0.0);
    vec3 l_N = vec3(0.0);
    vec3 l_E = vec3(0.0);
    vec3 l_R = vec3(0.0);
    float l_m = 0.0;
    v_COLOR0 = vec4(0.0);
    v_TEXCOORD0 = vec2(0.0);

#line 36
    l_o_Position = vec4(0.0);
    l_o_Diffuse = vec4(0.0);
    l_o_SphereUV = vec2(0.0);
#line 37
    l_o_Position = u_WorldViewProj * a_POSITION0;
#line 38
    l_N = normalize(mat3(u_WorldViewIT) * a_NORMAL0);
#line 39
    l_E = normalize((u_WorldView * a_POSITION0).xyz);
#line 40
    l_R = reflect(l_E, l_N);
#line 42
    l_m = 2.0 * sqrt(((l_R.x * l_R.x) + (l_R.y * l_R.y)) + ((l_R.z - 1.0) * (l_R.z - 1.0)));
#line 43
    l_o_SphereUV = vec2((l_R.x / l_m) + 0.5, 0.5 - (l_R.y / l_m));
#line 44
    l_o_Diffuse = u_Tint;
#line 45
    o_POSITION0 = l_o_Position;
    v_COLOR0 = l_o_Diffuse;
    v_TEXCOORD0 = l_o_SphereUV;
    // ffp vertex epilogue
#line 30
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
