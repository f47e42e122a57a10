#version 330 core
// ffpipe 0.1.0: fragment program 'PatternPS' of pass 'P0'
// from loop_modes.fx:74

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform int u_Mode;  // Mode
uniform vec4 u_Paper;  // Paper
uniform vec4 u_Ink;  // Ink

void main()
{
    int l_i = 0;
    int l_odd = 0;
    int l_total = 0;
    float l_scale = 0.0;
    float l_stripes = 0.0;
    bool l_loop_broke = false;
    bool l_loop_continued = false;
    float l_ink = 0.0;
    int l_switch_value = 0;
    bool l_switch_broke = false;
    bool l_switch_matched = false;
    float l_Band_x = 0.0;
    float l_Band_result = 0.0;
    float l_Band_x_1 = 0.0;
    float l_Band_result_1 = 0.0;
    float l_Band_x_2 = 0.0;
    float l_Band_result_2 = 0.0;
    f_COLOR0 = vec4(0.0);

#line 40
    l_i = 0;
    l_odd = 1;
    l_total = 0;
#line 41
    l_total = 1;
    l_odd = 3;
    l_i = 1;
    l_total = 4;
    l_odd = 5;
    l_i = 2;
    l_total = 9;
    l_odd = 7;
    l_i = 3;
    l_total = 16;
    l_odd = 9;
    l_i = 4;
#line 42
    l_scale = 0.0;
#line 43
    l_scale = 1.0;
    l_scale = 2.0;
    l_scale = 3.0;
    l_scale = 4.0;
#line 44
    l_stripes = 0.0;
#line 45
    l_loop_broke = false;
    l_loop_continued = false;
    l_loop_continued = false;
#line 49
    l_stripes = 1.0;
#line 45
    l_loop_continued = false;
#line 48
    l_loop_continued = true;
#line 45
    l_loop_continued = false;
#line 49
    l_stripes = 2.0;
#line 45
    l_loop_continued = false;
#line 48
    l_loop_continued = true;
#line 45
    l_loop_continued = false;
#line 49
    l_stripes = 3.0;
#line 45
    l_loop_continued = false;
#line 48
    l_loop_continued = true;
#line 45
    l_loop_continued = false;
#line 47
    l_loop_broke = true;
#line 51
    l_ink = 0.0;
#line 52
    l_switch_value = u_Mode;
    l_switch_broke = false;
    l_switch_matched = false;
#line 54
    if (l_switch_value == 2) {
        l_switch_matched = true;
#line 55
        l_Band_x = (length(v_TEXCOORD0 - 0.5) * 4.0) * 2.0;
#line 35
        l_Band_result = smoothstep(0.35, 0.65, abs(fract(l_Band_x) - 0.5) * 2.0);
#line 55
        l_ink = l_Band_result;
    }
#line 57
    if (l_switch_matched || (l_switch_value == 0)) {
        l_switch_matched = true;
#line 58
        l_Band_x_1 = v_TEXCOORD0.x * 3.0;
#line 35
        l_Band_result_1 = smoothstep(0.35, 0.65, abs(fract(l_Band_x_1) - 0.5) * 2.0);
#line 58
        l_ink = max(l_ink, l_Band_result_1);
#line 59
        l_switch_broke = true;
    }
#line 60
    if (!l_switch_broke) {
        if (l_switch_matched || (l_switch_value == 1)) {
            l_switch_matched = true;
#line 61
            l_Band_x_2 = (length(v_TEXCOORD0 - 0.5) * 4.0) * 2.0;
#line 35
            l_Band_result_2 = smoothstep(0.35, 0.65, abs(fract(l_Band_x_2) - 0.5) * 2.0);
#line 61
            l_ink = l_Band_result_2;
#line 62
            l_switch_broke = true;
        }
    }
#line 63
    if (!l_switch_broke) {
        if (l_switch_matched || (((l_switch_value != 2) && (l_switch_value != 0)) && (l_switch_value != 1))) {
            l_switch_matched = true;
#line 64
            l_ink = 0.5;
        }
    }
#line 66
    f_COLOR0 = mix(u_Paper, u_Ink, vec4(l_ink));
}
