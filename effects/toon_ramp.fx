// toon_ramp.fx -- cel shading through a ramp texture, with comments in Shift-JIS as a Japanese studio's
// tools wrote them. The vertex shader puts half-Lambert N.L in a texture coordinate; stage 0 looks the
// band up in a three-step ramp and stage 1 tints it with the material colour (TextureFactor).
//
// トゥーン シェーディング: ランプ テクスチャで陰影を三段階にする。
//
//   ffpipe render toon_ramp.fx                  three bands
//   ffpipe render toon_ramp.fx -D TOON_RIM      and a rim light added as specular (SpecularEnable)
//   ffpipe render toon_ramp.fx -D TOON_BANDS=2  two bands

#include "legacy_stages.fxh"

#ifndef TOON_BANDS
#define TOON_BANDS 3
#endif

#if TOON_BANDS < 2 || TOON_BANDS > 8
#error TOON_BANDS must be between 2 and 8
#endif

// 半ランバート: N.L を 0..1 に写す。
#define HALF_LAMBERT(n, l) (dot(n, l) * 0.5 + 0.5)
#define SQUARE(x) ((x) * (x))

float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float3   LightDir  < string UIName = "Light direction (object space)"; > = {0.4, 0.7, -0.6};
float3   EyeDir    < string UIName = "Eye direction (object space)"; > = {0.0, 0.0, -1.0};
float4   Material  < string UIName = "Material colour"; > = {0.95, 0.55, 0.35, 1.0};

// 色の段数は TOON_BANDS。
float4 RampTexels(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float band = floor(uv.x * TOON_BANDS) / (TOON_BANDS - 1);
    return float4(lerp(0.25, 1.0, saturate(band)).xxx, 1.0);
}

LS_PROCEDURAL(Ramp, RampTexels, 64)

struct VS_OUT
{
    float4 Pos  : POSITION;
    float4 Rim  : COLOR1;
    float2 Ramp : TEXCOORD0;
};

VS_OUT ToonVS(float4 Pos : POSITION, float3 Normal : NORMAL)
{
    VS_OUT Out = (VS_OUT)0;
    float3 n = normalize(Normal);
    Out.Pos = mul(Pos, WorldViewProj);
    Out.Ramp = float2(HALF_LAMBERT(n, normalize(LightDir)), 0.5);
    Out.Rim = float4(SQUARE(SQUARE(1.0 - saturate(dot(n, -EyeDir)))) * float3(0.30, 0.35, 0.45), 1.0);
    return Out;
}

technique ToonRamp
{
    pass P0
    {
        LS_FIXED_FUNCTION(ToonVS)
        Texture[0] = <RampMap>;
        MinFilter[0] = Point; MagFilter[0] = Point; MipFilter[0] = None;
        AddressU[0] = Clamp; AddressV[0] = Clamp;
        TextureFactor = <Material>;
        LS_COLORSTAGE(0, SelectArg1, Texture, Current)
        LS_ALPHASTAGE(0, SelectArg1, TFactor, Current)
        LS_COLORSTAGE(1, Modulate, Current, TFactor)
        LS_ALPHASTAGE(1, SelectArg1, Current, Current)
        LS_END(2)
#ifdef TOON_RIM
        SpecularEnable = TRUE;
#endif
    }
}
