#version 330 core
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from dds_wall.fx:31

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0
in vec2 v_TEXCOORD1;  // TEXCOORD1
in vec2 v_TEXCOORD2;  // TEXCOORD2

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0
uniform sampler2D s_ffp_stage1;  // ffp_stage1
uniform sampler2D s_ffp_stage2;  // ffp_stage2

void main()
{
    vec4 l_cur = vec4(0.0);
    vec4 l_tex0 = vec4(0.0);
    vec4 l_tex1 = vec4(0.0);
    vec4 l_tex2 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 38
    // stage 0: ColorOp = SELECTARG1 (Texture)
#line 39
    // stage 0: AlphaOp = SELECTARG1 (Texture)
#line 36
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0);
#line 38
    l_cur = vec4(l_tex0.xyz, l_tex0.w);
#line 45
    // stage 1: ColorOp = MODULATE2X (Texture, Current)
#line 46
    // stage 1: AlphaOp = SELECTARG1 (Current)
#line 41
    l_tex1 = texture(s_ffp_stage1, v_TEXCOORD1);
#line 45
    l_cur = vec4(clamp(2.0 * (l_tex1.xyz * l_cur.xyz), 0.0, 1.0), l_cur.w);
#line 52
    // stage 2: ColorOp = BLENDTEXTUREALPHA (Texture, Current)
#line 53
    // stage 2: AlphaOp = SELECTARG1 (Current)
#line 48
    l_tex2 = texture(s_ffp_stage2, v_TEXCOORD2);
#line 52
    l_cur = vec4((l_tex2.xyz * l_tex2.w) + (l_cur.xyz * (1.0 - l_tex2.w)), l_cur.w);
    f_COLOR0 = l_cur;
}
