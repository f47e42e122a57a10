#version 330 core
// ffpipe 0.1.0: vertex program 'ffp_vertex' of pass 'P0'
// from blend_lit.fx:10

// Mesh attributes by semantic
in vec4 a_BLENDWEIGHT0;  // BLENDWEIGHT0
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0

// Uniforms (effect parameters and ffp_ constants)
uniform mat4 u_ffp_projection;  // ffp_projection
uniform mat4 u_ffp_worldview0;  // ffp_worldview0
uniform mat4 u_ffp_worldview1;  // ffp_worldview1
uniform mat3 u_ffp_normalmatrix0;  // ffp_normalmatrix0
uniform mat3 u_ffp_normalmatrix1;  // ffp_normalmatrix1
uniform vec3 u_ffp_light0_direction;  // ffp_light0_direction
uniform vec4 u_ffp_light0_ambient;  // ffp_light0_ambient
uniform vec4 u_ffp_light0_diffuse;  // ffp_light0_diffuse
uniform vec4 u_ffp_material_diffuse;  // ffp_material_diffuse
uniform vec4 u_ffp_material_ambient;  // ffp_material_ambient
uniform vec4 u_ffp_material_emissive;  // ffp_material_emissive
uniform vec4 u_ffp_ambient;  // ffp_ambient

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    float l_blend_last_weight = 0.0;
    vec3 l_eye_pos = vec3(0.0);
    vec4 l_light_ambient = vec4(0.0);
    vec4 l_light_diffuse = vec4(0.0);
    vec3 l_eye_normal = vec3(0.0);
    vec3 l_light0_l = vec3(0.0);
    float l_light0_ndotl = 0.0;
    vec4 l_lit_diffuse = vec4(0.0);
    v_COLOR0 = vec4(0.0);

    l_light_ambient = vec4(0.0);
    l_light_diffuse = vec4(0.0);
    // fixed-function vertex stage: POSITION0 * World * View * Projection
#line 15
    // vertex blending over 2 world matrices
    l_blend_last_weight = 1.0 - a_BLENDWEIGHT0.x;
    l_eye_pos = ((u_ffp_worldview0 * vec4(a_POSITION0.xyz, 1.0)).xyz * a_BLENDWEIGHT0.x) + ((u_ffp_worldview1 * vec4(a_POSITION0.xyz, 1.0)).xyz * l_blend_last_weight);
    o_POSITION0 = u_ffp_projection * vec4(l_eye_pos, 1.0);
    // Lighting: lights 0 DIRECTIONAL; SpecularEnable off
    l_eye_normal = (((u_ffp_normalmatrix0 * a_NORMAL0) * a_BLENDWEIGHT0.x) + ((u_ffp_normalmatrix1 * a_NORMAL0) * l_blend_last_weight)) * inversesqrt(max(dot(((u_ffp_normalmatrix0 * a_NORMAL0) * a_BLENDWEIGHT0.x) + ((u_ffp_normalmatrix1 * a_NORMAL0) * l_blend_last_weight), ((u_ffp_normalmatrix0 * a_NORMAL0) * a_BLENDWEIGHT0.x) + ((u_ffp_normalmatrix1 * a_NORMAL0) * l_blend_last_weight)), 1.0e-30));
#line 21
    // light 0: DIRECTIONAL
    l_light0_l = -u_ffp_light0_direction;
    l_light0_ndotl = dot(l_eye_normal, l_light0_l);
    l_light_ambient = l_light_ambient + u_ffp_light0_ambient;
    l_light_diffuse = l_light_diffuse + (u_ffp_light0_diffuse * max(l_light0_ndotl, 0.0));
    // COLOR0 = (sat(Me + Ma * Ambient + Ma * ambient + Md * diffuse).rgb, Md.a)
    l_lit_diffuse = vec4(clamp((u_ffp_material_emissive + (u_ffp_material_ambient * u_ffp_ambient)) + ((u_ffp_material_ambient * l_light_ambient) + (u_ffp_material_diffuse * l_light_diffuse)), 0.0, 1.0).xyz, u_ffp_material_diffuse.w);
    v_COLOR0 = l_lit_diffuse;
    // ffp vertex epilogue
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
