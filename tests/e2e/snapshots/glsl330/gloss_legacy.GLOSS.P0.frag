#version 330 core
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from gloss_legacy.fx:57

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0
in vec4 v_COLOR0;  // COLOR0
in vec4 v_COLOR1;  // COLOR1

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0

void main()
{
    vec4 l_cur = vec4(0.0);
    vec4 l_tex0 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 78
    // stage 0: ColorOp = MODULATE (Texture, Diffuse)
#line 79
    // stage 0: AlphaOp = SELECTARG1 (Diffuse)
#line 61
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0);
#line 78
    l_cur = vec4(clamp(l_tex0.xyz * v_COLOR0.xyz, 0.0, 1.0), v_COLOR0.w);
#line 80
    // SpecularEnable: Current.rgb += Specular.rgb
    l_cur.xyz = clamp(l_cur.xyz + v_COLOR1.xyz, 0.0, 1.0);
    f_COLOR0 = l_cur;
}
