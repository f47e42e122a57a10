#version 330 core
// ffpipe 0.1.0: vertex program 'ffp_vertex' of pass 'P0'
// from specular_fog.fx:7

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0
out vec4 v_COLOR1;  // COLOR1
out float v_FOGDEPTH0;  // FOGDEPTH0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_ffp_worldviewproj;  // ffp_worldviewproj
uniform mat3 u_ffp_normalmatrix;  // ffp_normalmatrix
uniform vec3 u_ffp_light0_direction;  // ffp_light0_direction
uniform vec4 u_ffp_light0_ambient;  // ffp_light0_ambient
uniform vec4 u_ffp_light0_diffuse;  // ffp_light0_diffuse
uniform mat4 u_ffp_worldview;  // ffp_worldview
uniform float u_ffp_material_power;  // ffp_material_power
uniform vec4 u_ffp_light0_specular;  // ffp_light0_specular
uniform vec4 u_ffp_material_diffuse;  // ffp_material_diffuse
uniform vec4 u_ffp_material_ambient;  // ffp_material_ambient
uniform vec4 u_ffp_material_emissive;  // ffp_material_emissive
uniform vec4 u_ffp_ambient;  // ffp_ambient
uniform vec4 u_ffp_material_specular;  // ffp_material_specular

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_light_ambient = vec4(0.0);
    vec4 l_light_diffuse = vec4(0.0);
    vec4 l_light_specular = vec4(0.0);
    vec3 l_eye_normal = vec3(0.0);
    vec3 l_light0_l = vec3(0.0);
    float l_light0_ndotl = 0.0;
    vec3 l_eye_pos = vec3(0.0);
    vec3 l_light0_h = vec3(0.0);
    vec4 l_lit_diffuse = vec4(0.0);
    v_COLOR0 = vec4(0.0);
    v_COLOR1 = vec4(0.0);
    v_FOGDEPTH0 = 0.0;

    l_light_ambient = vec4(0.0);
    l_light_diffuse = vec4(0.0);
    l_light_specular = vec4(0.0);
    // fixed-function vertex stage: POSITION0 * World * View * Projection
    o_POSITION0 = u_ffp_worldviewproj * vec4(a_POSITION0.xyz, 1.0);
    // Lighting: lights 0 DIRECTIONAL; SpecularEnable on
    l_eye_normal = u_ffp_normalmatrix * a_NORMAL0;
#line 13
    // light 0: DIRECTIONAL
    l_light0_l = -u_ffp_light0_direction;
    l_light0_ndotl = dot(l_eye_normal, l_light0_l);
    l_light_ambient = l_light_ambient + u_ffp_light0_ambient;
    l_light_diffuse = l_light_diffuse + (u_ffp_light0_diffuse * max(l_light0_ndotl, 0.0));
    l_eye_pos = (u_ffp_worldview * vec4(a_POSITION0.xyz, 1.0)).xyz;
    l_light0_h = (l_light0_l + ((-l_eye_pos) * inversesqrt(max(dot(-l_eye_pos, -l_eye_pos), 1.0e-30)))) * inversesqrt(max(dot(l_light0_l + ((-l_eye_pos) * inversesqrt(max(dot(-l_eye_pos, -l_eye_pos), 1.0e-30))), l_light0_l + ((-l_eye_pos) * inversesqrt(max(dot(-l_eye_pos, -l_eye_pos), 1.0e-30)))), 1.0e-30));
#line 19
    // light 0: specular only where dot(N, L) > 0
    l_light_specular = (l_light0_ndotl > 0.0) ? (l_light_specular + (u_ffp_light0_specular * ((u_ffp_material_power > 0.0) ? pow(max(dot(l_eye_normal, l_light0_h), 0.0), u_ffp_material_power) : 1.0))) : l_light_specular;
    // COLOR0 = (sat(Me + Ma * Ambient + Ma * ambient + Md * diffuse).rgb, Md.a)
    l_lit_diffuse = vec4(clamp((u_ffp_material_emissive + (u_ffp_material_ambient * u_ffp_ambient)) + ((u_ffp_material_ambient * l_light_ambient) + (u_ffp_material_diffuse * l_light_diffuse)), 0.0, 1.0).xyz, u_ffp_material_diffuse.w);
    // COLOR1 = sat(Ms * specular)
    v_COLOR0 = l_lit_diffuse;
    v_COLOR1 = clamp(u_ffp_material_specular * l_light_specular, 0.0, 1.0);
#line 28
    // table fog (LINEAR): the pixel's w, interpolated for the fragment program
    v_FOGDEPTH0 = o_POSITION0.w;
    // ffp vertex epilogue
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);
    v_COLOR1 = clamp(v_COLOR1, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
