// terrain_legacy.fx -- a terrain shader as a 2004 engine shipped it: stage macros from a shared header,
// build variants chosen with -D, CRLF line ends and a Windows-1252 comment.
//
// Réglages (Windows-1252): « herbe » × « lumière ».
//
//   ffpipe render terrain_legacy.fx                       grass modulated by the baked lightmap
//   ffpipe render terrain_legacy.fx -D TERRAIN_DETAIL     ... and a MODULATE2X detail layer
//   ffpipe render terrain_legacy.fx -D TERRAIN_NO_LIGHTMAP  grass lit by the vertex colour only

#include "legacy_stages.fxh"

#ifndef TERRAIN_TILING
#define TERRAIN_TILING 6.0
#endif

#if defined(TERRAIN_DETAIL) && !defined(TERRAIN_NO_LIGHTMAP)
#define TERRAIN_STAGES 3
#elif defined TERRAIN_NO_LIGHTMAP
#define TERRAIN_STAGES 1
#else
#define TERRAIN_STAGES 2
#endif

float4x4 WorldViewProj : WORLDVIEWPROJECTION;

float4 GrassTexels(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float n = frac(sin(dot(floor(uv * 32.0), float2(12.9898, 78.233))) * 43758.5453);
    return float4(lerp(float3(0.20, 0.38, 0.12), float3(0.36, 0.55, 0.20), n), 1.0);
}

float4 LightTexels(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 d = uv - float2(0.4, 0.6);
    float light = saturate(0.35 + 0.9 * exp(-dot(d, d) * 6.0));
    return float4(light * float3(1.0, 0.95, 0.85), 1.0);
}

float4 GrainTexels(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float g = 0.5 + 0.25 * sin(uv.x * 25.1327) * sin(uv.y * 25.1327);
    return float4(g, g, g, 1.0);
}

LS_PROCEDURAL(Grass, GrassTexels, 128)
LS_PROCEDURAL(Light, LightTexels, 64)
LS_PROCEDURAL(Grain, GrainTexels, 64)

struct VS_OUT
{
    float4 Pos     : POSITION;
    float4 Diffuse : COLOR0;
    float2 Base    : TEXCOORD0;
    float2 Light   : TEXCOORD1;
    float2 Detail  : TEXCOORD2;
};

VS_OUT TerrainVS(float4 Pos : POSITION, float3 Normal : NORMAL, float2 UV : TEXCOORD0)
{
    VS_OUT Out = (VS_OUT)0;
    Out.Pos = mul(Pos, WorldViewProj);
    Out.Diffuse = float4(saturate(0.4 + 0.6 * Normal.yyy * Normal.yyy), 1.0);
    Out.Base = UV * TERRAIN_TILING;
    Out.Light = UV;
    Out.Detail = UV * (TERRAIN_TILING * 4.0);
    return Out;
}

TECHNIQUE Terrain
{
    Pass P0
    {
        LS_FIXED_FUNCTION(TerrainVS)
        LS_TRILINEAR(0, GrassMap)
        LS_COLORSTAGE(0, Modulate, Texture, Diffuse)
        LS_ALPHASTAGE(0, SelectArg1, Texture, Diffuse)
#if TERRAIN_STAGES >= 2
        LS_TRILINEAR(1, LightMap)
        TexCoordIndex[1] = 1;
        LS_COLORSTAGE(1, Modulate, Texture, Current)
        LS_ALPHASTAGE(1, SelectArg1, Current, Current)
#endif
#if TERRAIN_STAGES >= 3
        LS_TRILINEAR(2, GrainMap)
        TexCoordIndex[2] = 2;
        LS_COLORSTAGE(2, Modulate2X, Texture, Current)
        LS_PASSTHROUGH(3)
        LS_END(4)
#else
        LS_END(TERRAIN_STAGES)
#endif
    }
}
