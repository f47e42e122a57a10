#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'asm_ps_80' of pass 'P0'
// from asm_water.fx:80

// Interpolated vertex outputs by semantic
in vec4 v_TEXCOORD0;  // TEXCOORD0
in vec4 v_TEXCOORD1;  // TEXCOORD1
in vec4 v_COLOR0;  // COLOR0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform float u_asm_bumpenvmat1_00;  // asm_bumpenvmat1_00
uniform float u_asm_bumpenvmat1_01;  // asm_bumpenvmat1_01
uniform float u_asm_bumpenvmat1_10;  // asm_bumpenvmat1_10
uniform float u_asm_bumpenvmat1_11;  // asm_bumpenvmat1_11

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0
uniform sampler2D s_ffp_stage1;  // ffp_stage1

void main()
{
    vec4 l_t0 = vec4(0.0);
    vec4 l_t1 = vec4(0.0);
    vec4 l_r0 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 83
    l_t0 = clamp(texture(s_ffp_stage0, v_TEXCOORD0.xy), vec4((-1.0)), vec4(1.0));
#line 84
    l_t1 = clamp(texture(s_ffp_stage1, v_TEXCOORD1.xy + (mat2(u_asm_bumpenvmat1_00, u_asm_bumpenvmat1_01, u_asm_bumpenvmat1_10, u_asm_bumpenvmat1_11) * vec2(((l_t0.x * 255.0) - 128.0) / 127.0, ((l_t0.y * 255.0) - 128.0) / 127.0))), vec4((-1.0)), vec4(1.0));
#line 85
    l_r0 = clamp((v_COLOR0.wwww * (l_t1 - v_COLOR0)) + v_COLOR0, vec4((-1.0)), vec4(1.0));
    f_COLOR0 = l_r0;
}
