#version 330 core
// ffpipe 0.1.0: fragment program 'GridPS' of pass 'P0'
// from edge_lines.fx:46

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0
in vec2 v_TEXCOORD1;  // TEXCOORD1

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform vec4 u_Fill;  // Fill
uniform vec4 u_Line;  // Line

void main()
{
    vec2 l_i_UV[2] = vec2[2](vec2(0.0), vec2(0.0));
    vec2 l_cell = vec2(0.0);
    vec2 l_width = vec2(0.0);
    vec2 l_near = vec2(0.0);
    float l_line = 0.0;
    float l_slope = 0.0;
    vec4 l_base = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 16
    l_i_UV[0] = v_TEXCOORD0;
    l_i_UV[1] = v_TEXCOORD1;
#line 32
    l_cell = l_i_UV[0];
#line 33
    l_width = abs(dFdx(l_cell)) + abs(-dFdy(l_cell));
#line 34
    l_near = abs(fract(l_cell - 0.5) - 0.5) / max(l_width, vec2(1.0e-04));
#line 35
    l_line = 1.0 - clamp(min(l_near.x, l_near.y), 0.0, 1.0);
#line 36
    l_slope = clamp((abs(dFdx(l_i_UV[1].x)) * 40.0) + (abs(-dFdy(l_i_UV[1].y)) * 40.0), 0.0, 1.0);
#line 37
    l_base = mix(u_Fill, u_Fill * 0.6, vec4(l_slope)) * (0.4 + (0.6 * l_i_UV[1].y));
#line 38
    f_COLOR0 = mix(l_base, u_Line, vec4(l_line));
}
