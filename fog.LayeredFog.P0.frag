#version 330 core
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from fog.fx:122

// Interpolated vertex outputs by semantic
in vec2 v_TEXCOORD0;  // TEXCOORD0
in vec4 v_COLOR0;  // COLOR0
in vec4 v_COLOR1;  // COLOR1
in float v_FOG0;  // FOG0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform vec4 u_ffp_fogcolor;  // ffp_fogcolor

// Samplers (keys of the pass's sampler bindings)
uniform sampler2D s_ffp_stage0;  // ffp_stage0

void main()
{
    vec4 l_cur = vec4(0.0);
    vec4 l_tex0 = vec4(0.0);
    float l_fog = 0.0;
    f_COLOR0 = vec4(0.0);

#line 130
    // stage 0: ColorOp = MODULATE (Texture, Diffuse)
#line 133
    // stage 0: AlphaOp = SELECTARG1 (Texture)
#line 129
    l_tex0 = texture(s_ffp_stage0, v_TEXCOORD0);
#line 130
    l_cur = vec4(clamp(l_tex0.xyz * v_COLOR0.xyz, 0.0, 1.0), l_tex0.w);
#line 128
    // SpecularEnable: Current.rgb += Specular.rgb
    l_cur.xyz = clamp(l_cur.xyz + v_COLOR1.xyz, 0.0, 1.0);
#line 126
    // FogEnable: rgb = lerp(FogColor, rgb, fog factor)
    l_fog = clamp(v_FOG0, 0.0, 1.0);
    l_cur.xyz = (l_cur.xyz * l_fog) + (u_ffp_fogcolor.xyz * (1.0 - l_fog));
    f_COLOR0 = l_cur;
}
