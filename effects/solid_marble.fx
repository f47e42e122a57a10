// Solid texturing, as 2003-era demos did it: the object-space position reads a volume texture, so the
// veins run through the object instead of being wrapped over its surface. marble_volume.dds holds 8x8x4
// A8R8G8B8 texels (one level, four depth slices); AddressW = Wrap repeats it along w as U and V repeat it.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 World         : World;
float3   LightDir = float3(-0.4, 0.7, -0.6);
float    Scale = 0.6;

texture MarbleVolume < string ResourceName = "marble_volume.dds"; >;

sampler3D Marble = sampler_state
{
    Texture = <MarbleVolume>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
    AddressU = Wrap; AddressV = Wrap; AddressW = Wrap;
};

struct VS_OUT
{
    float4 Position : POSITION;
    float3 Solid    : TEXCOORD0;
    float  Diffuse  : TEXCOORD1;
};

VS_OUT MarbleVS(float4 pos : POSITION, float3 normal : NORMAL)
{
    VS_OUT o;
    o.Position = mul(pos, WorldViewProj);
    o.Solid = pos.xyz * Scale + 0.5;
    float3 N = normalize(mul(normal, (float3x3)World));
    o.Diffuse = 0.35 + 0.65 * saturate(dot(N, normalize(LightDir)));
    return o;
}

float4 MarblePS(float3 solid : TEXCOORD0, float diffuse : TEXCOORD1) : COLOR
{
    float4 stone = tex3D(Marble, solid);
    return float4(stone.rgb * diffuse, 1.0);
}

technique SolidMarble
{
    pass P0
    {
        VertexShader = compile vs_2_0 MarbleVS();
        PixelShader  = compile ps_2_0 MarblePS();
    }
}
