#version 330 core
// ffpipe 0.1.0: vertex program 'GLOSS_VS' of pass 'P0'
// from gloss_legacy.fx:59

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0
in vec2 a_TEXCOORD0;  // TEXCOORD0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec4 v_COLOR1;  // COLOR1
out vec2 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform vec3 u_LIGHT_DIR;  // LIGHT_DIR
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform vec4 u_PAINT;  // PAINT
uniform vec3 u_EYE_DIR;  // EYE_DIR

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_OUT_POS = vec4(0.0);
    vec4 l_OUT_DIFFUSE = vec4(0.0);
    vec4 l_OUT_SPECULAR = vec4(0.0);
    vec2 l_OUT_UV = vec2(0.0);
    vec3 l_N = vec3(0.0);
    vec3 l_L = vec3(0.0);
    v_COLOR0 = vec4(0.0);
    v_COLOR1 = vec4(0.0);
    v_TEXCOORD0 = vec2(0.0);

#line 45
    l_OUT_POS = vec4(0.0);
    l_OUT_DIFFUSE = vec4(0.0);
    l_OUT_SPECULAR = vec4(0.0);
    l_OUT_UV = vec2(0.0);
#line 46
    l_N = normalize(a_NORMAL0);
#line 47
    l_L = normalize(u_LIGHT_DIR);
#line 48
    l_OUT_POS = u_WorldViewProj * a_POSITION0;
#line 49
    l_OUT_DIFFUSE = vec4(u_PAINT.xyz * (0.25 + (0.75 * clamp(dot(l_N, l_L), 0.0, 1.0))), 1.0);
#line 50
    l_OUT_SPECULAR = vec4(vec3(pow(clamp(dot(l_N, normalize(l_L + (-u_EYE_DIR))), 0.0, 1.0), 16.0)), 1.0);
#line 51
    l_OUT_UV = a_TEXCOORD0 * 2.0;
#line 52
    o_POSITION0 = l_OUT_POS;
    v_COLOR0 = l_OUT_DIFFUSE;
    v_COLOR1 = l_OUT_SPECULAR;
    v_TEXCOORD0 = l_OUT_UV;
    // ffp vertex epilogue
#line 38
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);
#line 39
    v_COLOR1 = clamp(v_COLOR1, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
