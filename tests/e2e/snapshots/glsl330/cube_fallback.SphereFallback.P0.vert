#version 330 core
// ffpipe 0.1.0: vertex program 'ffp_vertex' of pass 'P0'
// from cube_fallback.fx:55

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0
in vec4 a_COLOR0;  // COLOR0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec4 v_TEXCOORD0;  // TEXCOORD0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_ffp_worldviewproj;  // ffp_worldviewproj
uniform mat3 u_ffp_normalmatrix;  // ffp_normalmatrix
uniform vec4 u_ffp_material_ambient;  // ffp_material_ambient
uniform vec4 u_ffp_material_emissive;  // ffp_material_emissive
uniform vec4 u_ffp_ambient;  // ffp_ambient
uniform mat4 u_ffp_worldview;  // ffp_worldview

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_light_ambient = vec4(0.0);
    vec4 l_light_diffuse = vec4(0.0);
    vec3 l_eye_normal = vec3(0.0);
    vec4 l_lit_diffuse = vec4(0.0);
    vec3 l_eye_pos = vec3(0.0);
    vec3 l_sphere_r0 = vec3(0.0);
    v_COLOR0 = vec4(0.0);
    v_TEXCOORD0 = vec4(0.0);

    l_light_ambient = vec4(0.0);
    l_light_diffuse = vec4(0.0);
    // fixed-function vertex stage: POSITION0 * World * View * Projection
    o_POSITION0 = u_ffp_worldviewproj * vec4(a_POSITION0.xyz, 1.0);
    // Lighting: lights none; SpecularEnable off
    l_eye_normal = u_ffp_normalmatrix * a_NORMAL0;
    // COLOR0 = (sat(Me + Ma * Ambient + Ma * ambient + Md * diffuse).rgb, Md.a)
    l_lit_diffuse = vec4(clamp((u_ffp_material_emissive + (u_ffp_material_ambient * u_ffp_ambient)) + ((u_ffp_material_ambient * l_light_ambient) + (a_COLOR0 * l_light_diffuse)), 0.0, 1.0).xyz, a_COLOR0.w);
    v_COLOR0 = l_lit_diffuse;
#line 61
    // stage 0: TexCoordIndex = SPHEREMAP
    l_eye_pos = (u_ffp_worldview * vec4(a_POSITION0.xyz, 1.0)).xyz;
    // SPHEREMAP: m = 2 |r - (0, 0, 1)|, u = r.x / m + 0.5, v = 0.5 - r.y / m (eye space y up, texture v down)
    l_sphere_r0 = reflect(normalize(l_eye_pos), l_eye_normal);
    v_TEXCOORD0 = vec4((l_sphere_r0.x / (2.0 * length(l_sphere_r0 - vec3(0.0, 0.0, 1.0)))) + 0.5, 0.5 - (l_sphere_r0.y / (2.0 * length(l_sphere_r0 - vec3(0.0, 0.0, 1.0)))), 0.0, 1.0);
    // ffp vertex epilogue
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
