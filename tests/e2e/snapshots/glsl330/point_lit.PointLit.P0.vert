#version 330 core
// ffpipe 0.1.0: vertex program 'ffp_vertex' of pass 'P0'
// from point_lit.fx:9

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0
in vec4 a_COLOR0;  // COLOR0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_ffp_worldviewproj;  // ffp_worldviewproj
uniform mat3 u_ffp_normalmatrix;  // ffp_normalmatrix
uniform vec3 u_ffp_light0_position;  // ffp_light0_position
uniform mat4 u_ffp_worldview;  // ffp_worldview
uniform float u_ffp_light0_atten0;  // ffp_light0_atten0
uniform float u_ffp_light0_atten1;  // ffp_light0_atten1
uniform float u_ffp_light0_atten2;  // ffp_light0_atten2
uniform float u_ffp_light0_range;  // ffp_light0_range
uniform vec4 u_ffp_light0_ambient;  // ffp_light0_ambient
uniform vec4 u_ffp_light0_diffuse;  // ffp_light0_diffuse
uniform vec4 u_ffp_material_ambient;  // ffp_material_ambient
uniform vec4 u_ffp_material_emissive;  // ffp_material_emissive
uniform vec4 u_ffp_ambient;  // ffp_ambient

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_light_ambient = vec4(0.0);
    vec4 l_light_diffuse = vec4(0.0);
    vec3 l_eye_normal = vec3(0.0);
    vec3 l_light0_l = vec3(0.0);
    vec3 l_light0_delta = vec3(0.0);
    vec3 l_eye_pos = vec3(0.0);
    float l_light0_d = 0.0;
    float l_light0_attsum = 0.0;
    float l_light0_atten = 0.0;
    float l_light0_ndotl = 0.0;
    vec4 l_lit_diffuse = vec4(0.0);
    v_COLOR0 = vec4(0.0);

    l_light_ambient = vec4(0.0);
    l_light_diffuse = vec4(0.0);
    // fixed-function vertex stage: POSITION0 * World * View * Projection
    o_POSITION0 = u_ffp_worldviewproj * vec4(a_POSITION0.xyz, 1.0);
    // Lighting: lights 0 POINT; SpecularEnable off
    l_eye_normal = u_ffp_normalmatrix * a_NORMAL0;
#line 15
    // light 0: POINT
    l_eye_pos = (u_ffp_worldview * vec4(a_POSITION0.xyz, 1.0)).xyz;
    l_light0_delta = u_ffp_light0_position - l_eye_pos;
    l_light0_d = length(l_light0_delta);
    l_light0_l = l_light0_delta / max(l_light0_d, 1.0e-30);
    l_light0_attsum = (u_ffp_light0_atten0 + (u_ffp_light0_atten1 * l_light0_d)) + (u_ffp_light0_atten2 * (l_light0_d * l_light0_d));
    // light 0: atten = 1 / (a0 + a1 d + a2 d^2), 0 beyond Range or for a sum <= 0
    l_light0_atten = ((l_light0_d <= u_ffp_light0_range) && (l_light0_attsum > 0.0)) ? (1.0 / max(l_light0_attsum, 1.0e-30)) : 0.0;
    l_light0_ndotl = dot(l_eye_normal, l_light0_l);
    l_light_ambient = l_light_ambient + (u_ffp_light0_ambient * l_light0_atten);
    l_light_diffuse = l_light_diffuse + ((u_ffp_light0_diffuse * max(l_light0_ndotl, 0.0)) * l_light0_atten);
    // COLOR0 = (sat(Me + Ma * Ambient + Ma * ambient + Md * diffuse).rgb, Md.a)
    l_lit_diffuse = vec4(clamp((u_ffp_material_emissive + (u_ffp_material_ambient * u_ffp_ambient)) + ((u_ffp_material_ambient * l_light_ambient) + (a_COLOR0 * l_light_diffuse)), 0.0, 1.0).xyz, a_COLOR0.w);
    v_COLOR0 = l_lit_diffuse;
    // ffp vertex epilogue
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
