// Two-stage lightmap, the classic Quake III era combination: a tiling base texture on TEXCOORD0
// modulated by a soft lightmap addressed by TEXCOORD1 (TexCoordIndex[1] = 1).

float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float    BaseTiling = 4.0;

float4 MakeBricks(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 brick = uv * float2(4.0, 8.0);
    float row = floor(brick.y);
    brick.x = brick.x + 0.5 * frac(row * 0.5) * 2.0;
    float2 cell = frac(brick);
    float mortar = step(0.06, cell.x) * step(0.08, cell.y);
    float3 clay = lerp(float3(0.45, 0.20, 0.14), float3(0.72, 0.36, 0.24), frac(sin(row * 12.9898) * 43758.5453));
    return float4(lerp(float3(0.78, 0.76, 0.70), clay, mortar), 1.0);
}

float4 MakeLightmap(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 d0 = uv - float2(0.30, 0.35);
    float2 d1 = uv - float2(0.75, 0.70);
    float light = 0.20 + 0.9 * exp(-dot(d0, d0) * 18.0) + 0.6 * exp(-dot(d1, d1) * 30.0);
    return float4(saturate(light * float3(1.0, 0.92, 0.80)), 1.0);
}

texture BaseTexture < string function = "MakeBricks"; int width = 128; int height = 128; >;
texture LightmapTexture < string function = "MakeLightmap"; int width = 64; int height = 64; >;

sampler BaseSampler = sampler_state
{
    Texture = <BaseTexture>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
    AddressU = Wrap; AddressV = Wrap;
};

sampler LightmapSampler = sampler_state
{
    Texture = <LightmapTexture>;
    MinFilter = Linear; MagFilter = Linear;
    AddressU = Clamp; AddressV = Clamp;
};

void LightmapVS(float4 pos : POSITION, float2 uv : TEXCOORD0,
                out float4 oPos : POSITION, out float2 oBase : TEXCOORD0, out float2 oLight : TEXCOORD1)
{
    oPos = mul(pos, WorldViewProj);
    oBase = uv * BaseTiling;
    oLight = uv;
}

technique Lightmapped
{
    pass P0
    {
        VertexShader = compile vs_1_1 LightmapVS();
        PixelShader = NULL;
        Sampler[0] = (BaseSampler);
        Sampler[1] = (LightmapSampler);

        ColorOp[0] = SelectArg1;  ColorArg1[0] = Texture;
        AlphaOp[0] = SelectArg1;  AlphaArg1[0] = Texture;
        TexCoordIndex[1] = 1;
        ColorOp[1] = Modulate;    ColorArg1[1] = Texture; ColorArg2[1] = Current;
        AlphaOp[1] = SelectArg1;  AlphaArg1[1] = Current;
        ColorOp[2] = Disable;
    }
}
