// GLOSS_LEGACY.FX -- a glossy painted metal in the upper-case style of older exporters. The vertex shader
// computes a Blinn-Phong highlight into COLOR1; the build variant decides how it reaches the pixel:
//
//   (default)            SpecularEnable = TRUE: the fixed-function pipeline adds it after the stages
//   -D GLOSS_IN_STAGE    a second texture stage adds it (ColorOp ADD with the SPECULAR argument)
//   -D GLOSS_POWER=64    a tighter highlight (the exponent, default 16)
//   -D GLOSS_MASKED      the highlight is scaled by the flake texture's alpha (a MULTIPLYADD stage)

#include "legacy_stages.fxh"

#ifndef GLOSS_POWER
#define GLOSS_POWER 16
#endif

#if defined(GLOSS_MASKED) && defined(GLOSS_IN_STAGE)
#error GLOSS_MASKED and GLOSS_IN_STAGE cannot be combined: both decide how the highlight is added
#endif

#define BLINN(n, l, v, power) pow(saturate(dot(n, normalize((l) + (v)))), power)

float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float3 LIGHT_DIR = {0.3, 0.8, -0.5};
float3 EYE_DIR = {0.0, 0.0, -1.0};
float4 PAINT = {0.55, 0.08, 0.10, 1.0};

float4 FlakeTexels(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float n = frac(sin(dot(floor(uv * 64.0), float2(12.9898, 78.233))) * 43758.5453);
    float mask = step(0.35, frac(uv.x * 6.0));
    return float4(0.85 + 0.15 * n, 0.85 + 0.15 * n, 0.85 + 0.15 * n, mask);
}

LS_PROCEDURAL(Flake, FlakeTexels, 128)

struct VS_OUTPUT
{
    float4 POS      : POSITION;
    float4 DIFFUSE  : COLOR0;
    float4 SPECULAR : COLOR1;
    float2 UV       : TEXCOORD0;
};

VS_OUTPUT GLOSS_VS(float4 POS : POSITION, float3 NORMAL : NORMAL, float2 UV : TEXCOORD0)
{
    VS_OUTPUT OUT = (VS_OUTPUT)0;
    float3 N = normalize(NORMAL);
    float3 L = normalize(LIGHT_DIR);
    OUT.POS = mul(POS, WorldViewProj);
    OUT.DIFFUSE = float4(PAINT.rgb * (0.25 + 0.75 * saturate(dot(N, L))), 1.0);
    OUT.SPECULAR = float4(BLINN(N, L, -EYE_DIR, GLOSS_POWER).xxx, 1.0);
    OUT.UV = UV * 2.0;
    return OUT;
}

TECHNIQUE GLOSS
{
    PASS P0
    {
        VERTEXSHADER = COMPILE vs_1_1 GLOSS_VS();
        PIXELSHADER = NULL;
        LS_TRILINEAR(0, FlakeMap)
#if defined(GLOSS_MASKED)
        LS_COLORSTAGE(0, Modulate, Texture, Diffuse)
        LS_ALPHASTAGE(0, SelectArg1, Diffuse, Current)
        LS_TRILINEAR(1, FlakeMap)
        TEXCOORDINDEX[1] = 0;
        COLOROP[1] = MultiplyAdd; COLORARG0[1] = Current;     // Current + Specular * Texture.a
        COLORARG1[1] = Specular;  COLORARG2[1] = Texture | AlphaReplicate;
        LS_ALPHASTAGE(1, SelectArg1, Current, Current)
        LS_END(2)
#elif defined(GLOSS_IN_STAGE)
        LS_COLORSTAGE(0, MODULATE, TEXTURE, DIFFUSE)
        LS_ALPHASTAGE(0, SELECTARG1, DIFFUSE, CURRENT)
        LS_COLORSTAGE(1, ADD, CURRENT, SPECULAR)
        LS_ALPHASTAGE(1, SELECTARG1, CURRENT, CURRENT)
        LS_END(2)
#else
        LS_COLORSTAGE(0, MODULATE, TEXTURE, DIFFUSE)
        LS_ALPHASTAGE(0, SELECTARG1, DIFFUSE, CURRENT)
        SPECULARENABLE = TRUE;
        LS_END(1)
#endif
    }
}
