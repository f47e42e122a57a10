#version 330 core
// ffpipe 0.1.0: vertex program 'GlowVS' of pass 'Halo'
// from glow.fx:144

// Mesh attributes by semantic
in vec4 a_POSITION0;  // POSITION0
in vec3 a_NORMAL0;  // NORMAL0

// Vertex outputs, linked to fragment inputs by semantic
out vec4 v_COLOR0;  // COLOR0

// Uniforms (effect parameters and ffp_ constants)
uniform float u_HaloThickness;  // HaloThickness
uniform mat4 u_WorldViewProj;  // WorldViewProj
uniform mat4 u_WorldIT;  // WorldIT
uniform vec3 u_EyePos;  // EyePos
uniform mat4 u_World;  // World
uniform float u_GlowStrength;  // GlowStrength
uniform float u_GlowPower;  // GlowPower
uniform float u_HaloStrength;  // HaloStrength
uniform vec4 u_GlowColor;  // GlowColor

// D3D9 pixel centres: clip-space offset per unit w (ffpipe.frame.half_pixel_offset)
uniform vec2 u_half_pixel;

void main()
{
    vec4 o_POSITION0 = vec4(0.0);  // D3D clip space
    vec4 l_o_Position = vec4(0.0);
    vec4 l_o_Glow = vec4(0.0);
    float l_thickness = 0.0;
    vec3 l_N = vec3(0.0);
    vec3 l_V = vec3(0.0);
    float l_facing = 0.0;
    float l_rim = 0.0;
    float l_ring = 0.0;
    v_COLOR0 = vec4(0.0);

#line 68
    l_o_Position = vec4(0.0);
    l_o_Glow = vec4(0.0);
#line 69
    l_thickness = u_HaloThickness;
#line 70
    l_o_Position = u_WorldViewProj * vec4(a_POSITION0.xyz + (a_NORMAL0 * l_thickness), 1.0);
#line 71
    l_N = normalize(mat3(u_WorldIT) * a_NORMAL0);
#line 72
    l_V = normalize(u_EyePos - (u_World * a_POSITION0).xyz);
#line 73
    l_facing = dot(l_N, l_V);
#line 77
    l_rim = clamp(u_GlowStrength * pow(1.0 - clamp(l_facing, 0.0, 1.0), u_GlowPower), 0.0, 1.0);
#line 78
    l_ring = clamp((l_facing * l_facing) * u_HaloStrength, 0.0, 1.0);
#line 80
    l_o_Glow = vec4(u_GlowColor.xyz * l_ring, 1.0);
#line 81
    o_POSITION0 = l_o_Position;
    v_COLOR0 = l_o_Glow;
    // ffp vertex epilogue
#line 62
    v_COLOR0 = clamp(v_COLOR0, 0.0, 1.0);

    // D3D clip space (z in [0, w]) to GL (z in [-w, w]), then D3D9 pixel centres
    gl_Position = o_POSITION0;
    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;
    gl_Position.xy += u_half_pixel * gl_Position.w;
}
