#version 330 core
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'Wall'
// from decal_blend.fx:56

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0

void main()
{
    vec4 l_cur = vec4(0.0);
    vec4 l_tex0 = vec4(0.0);
    f_COLOR0 = vec4(0.0);

#line 60
    // stage 0: ColorOp = SELECTARG1 (Texture)
#line 61
    // stage 0: AlphaOp = SELECTARG1 (Texture)
#line 59
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0);
#line 60
    l_cur = vec4(l_tex0.xyz, l_tex0.w);
    f_COLOR0 = l_cur;
}
