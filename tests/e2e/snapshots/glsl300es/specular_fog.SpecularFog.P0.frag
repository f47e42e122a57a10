#version 300 es
precision highp float;
precision highp int;
// ffpipe 0.1.0: fragment program 'ffp_fragment' of pass 'P0'
// from specular_fog.fx:7

// Interpolated vertex outputs by semantic
in vec4 v_COLOR0;  // COLOR0
in vec4 v_COLOR1;  // COLOR1
in float v_FOGDEPTH0;  // FOGDEPTH0

// The fragment colour (COLOR0), before the output merger
layout(location = 0) out vec4 f_COLOR0;

// Uniforms (effect parameters and ffp_ constants)
uniform float u_ffp_fogstart;  // ffp_fogstart
uniform float u_ffp_fogend;  // ffp_fogend
uniform vec4 u_ffp_fogcolor;  // ffp_fogcolor

void main()
{
    vec4 l_cur = vec4(0.0);
    float l_fog = 0.0;
    f_COLOR0 = vec4(0.0);

#line 33
    // stage 0: ColorOp = SELECTARG1 (Diffuse)
#line 34
    // stage 0: AlphaOp = SELECTARG1 (Diffuse)
#line 33
    l_cur = vec4(v_COLOR0.xyz, v_COLOR0.w);
#line 19
    // SpecularEnable: Current.rgb += Specular.rgb
    l_cur.xyz = clamp(l_cur.xyz + v_COLOR1.xyz, 0.0, 1.0);
#line 27
    // table fog (LINEAR) of the pixel's depth
    // FogEnable: rgb = lerp(FogColor, rgb, fog factor)
    l_fog = clamp((u_ffp_fogend - v_FOGDEPTH0) / (u_ffp_fogend - u_ffp_fogstart), 0.0, 1.0);
    l_cur.xyz = (l_cur.xyz * l_fog) + (u_ffp_fogcolor.xyz * (1.0 - l_fog));
    f_COLOR0 = l_cur;
}
