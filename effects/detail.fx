// Detail texturing: a low-frequency base texture, then MODULATE2X with a high-frequency detail texture
// whose mean is 0.5, so that the detail brightens and darkens without changing the overall tone.

float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float DetailScale < string UIName = "Detail repeats"; > = 8.0;

float4 MakeMarble(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float v = sin((uv.x + 0.35 * sin(uv.y * 6.2831)) * 12.566);
    float3 c = lerp(float3(0.30, 0.42, 0.38), float3(0.80, 0.86, 0.82), v * 0.5 + 0.5);
    return float4(c, 1.0);
}

float4 MakeGrain(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float n = frac(sin(dot(floor(uv * 64.0), float2(12.9898, 78.233))) * 43758.5453);
    float g = 0.5 + (n - 0.5) * 0.5;
    return float4(g, g, g, 1.0);
}

texture BaseMap   < string function = "MakeMarble"; int width = 256; int height = 256; >;
texture DetailMap < string function = "MakeGrain";  int width = 64;  int height = 64;  >;

struct VS_OUTPUT
{
    float4 Position : POSITION;
    float2 BaseUV   : TEXCOORD0;
    float2 DetailUV : TEXCOORD1;
};

VS_OUTPUT DetailVS(float4 Position : POSITION, float2 UV : TEXCOORD0)
{
    VS_OUTPUT Out = (VS_OUTPUT)0;
    Out.Position = mul(Position, WorldViewProj);
    Out.BaseUV = UV;
    Out.DetailUV = UV * DetailScale;
    return Out;
}

technique DetailModulate2X
{
    pass P0
    {
        VertexShader = compile vs_1_1 DetailVS();
        PixelShader = Null;

        Texture[0] = <BaseMap>;
        MINFILTER[0] = LINEAR; MAGFILTER[0] = LINEAR;
        Texture[1] = <DetailMap>;
        MinFilter[1] = Linear; MagFilter[1] = Linear; MipFilter[1] = Linear;
        AddressU[1] = Wrap; AddressV[1] = Wrap;

        COLOROP[0] = SELECTARG1;
        COLORARG1[0] = TEXTURE;
        TEXCOORDINDEX[1] = 1;
        COLOROP[1] = MODULATE2X;
        COLORARG1[1] = TEXTURE;
        COLORARG2[1] = CURRENT;
    }
}
