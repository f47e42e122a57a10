// decal_blend.fx -- a wall with a painted decal, drawn as old engines drew decals: a second pass over the
// same geometry, alpha-blended with ZFunc = LessEqual. Samplers are declared through a token-pasting
// macro and the parameters' UI names through a stringizing one.
//
// (c) 2003 -- Peinture murale, première couche. Fenêtre « décor ».
//
//   ffpipe render decal_blend.fx                      wall and decal
//   ffpipe render decal_blend.fx -D DECAL_PASSES=1    the wall alone
//   ffpipe render decal_blend.fx -D DECAL_ADDITIVE    the decal added (SrcBlend One, DestBlend One)

#include <legacy_stages.fxh>

#ifndef DECAL_PASSES
#  define DECAL_PASSES 2
#endif

#define UI(label) < string UIName = #label; >

float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float    WallTiling UI(Wall repeats) = 3.0;
float4   DecalTint  UI(Decal colour) = {1.0, 0.85, 0.2, 1.0};

float4 WallTexels(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 cell = frac(uv * float2(4.0, 8.0));
    float grout = step(0.05, cell.x) * step(0.08, cell.y);
    return float4(lerp(float3(0.35, 0.35, 0.38), float3(0.62, 0.60, 0.58), grout), 1.0);
}

float4 DecalTexels(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 d = uv - 0.5;
    float ring = step(0.18, length(d)) * (1.0 - step(0.32, length(d)));
    return float4(ring, ring, ring, ring);  // black outside the ring, so that -D DECAL_ADDITIVE adds nothing there
}

LS_PROCEDURAL(Wall, WallTexels, 128)
LS_PROCEDURAL(Decal, DecalTexels, 64)
LS_SAMPLER(Wall, WallMap, Linear, Wrap)
LS_SAMPLER(Decal, DecalMap, Linear, Wrap)

void WallVS(float4 Pos : POSITION, float2 UV : TEXCOORD0, out float4 oPos : POSITION, out float2 oUV : TEXCOORD0)
{
    oPos = mul(Pos, WorldViewProj);
    oUV = UV * WallTiling;
}

void DecalVS(float4 Pos : POSITION, float2 UV : TEXCOORD0, out float4 oPos : POSITION, out float2 oUV : TEXCOORD0)
{
    oPos = mul(Pos, WorldViewProj);
    oUV = UV * 2.0;
}

Technique DecalOnWall
{
    PASS Wall
    {
        LS_FIXED_FUNCTION(WallVS)
        Sampler[0] = (WallSampler);
        LS_COLORSTAGE(0, SelectArg1, Texture, Current)
        LS_ALPHASTAGE(0, SelectArg1, Texture, Current)
        LS_END(1)
    }
#if DECAL_PASSES > 1
    PASS Decal
    {
        LS_FIXED_FUNCTION(DecalVS)
        Sampler[0] = (DecalSampler);
        TextureFactor = <DecalTint>;
        LS_COLORSTAGE(0, Modulate, Texture, TFactor)
        LS_ALPHASTAGE(0, SelectArg1, Texture, Current)
        LS_END(1)
        ZFunc = LessEqual;
        ZWriteEnable = False;
        AlphaBlendEnable = True;
#ifdef DECAL_ADDITIVE
        SrcBlend = One; DestBlend = One;
#else
        SrcBlend = SrcAlpha; DestBlend = InvSrcAlpha;
#endif
    }
#endif
}
