// An FX Composer material saved before its artist assigned the textures: the diffuse map names a file
// that was never shipped and the detail map has no file at all. D3DX creates the effect anyway (the
// application loads textures); ffpipe binds its placeholder checker to both, with a warning for each.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 WorldIT       : WorldInverseTranspose;
float3   LightDir < string UIName = "Light direction"; > = float3(-0.5, 1.0, -0.75);

texture DiffuseMap : DIFFUSE < string ResourceName = "default_color.dds"; string UIName = "Diffuse"; >;
texture DetailMap < string UIName = "Detail"; >;

sampler DiffuseSampler = sampler_state
{
    Texture = <DiffuseMap>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
};
sampler DetailSampler = sampler_state
{
    Texture = <DetailMap>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = Linear;
};

struct VS_OUT
{
    float4 Position : POSITION;
    float2 UV       : TEXCOORD0;
    float  Light    : TEXCOORD1;
};

VS_OUT MaterialVS(float4 pos : POSITION, float3 normal : NORMAL, float2 uv : TEXCOORD0)
{
    VS_OUT o;
    o.Position = mul(pos, WorldViewProj);
    o.UV = uv;
    float3 N = normalize(mul(normal, (float3x3)WorldIT));
    o.Light = 0.35 + 0.65 * saturate(dot(N, normalize(LightDir)));
    return o;
}

float4 MaterialPS(float2 uv : TEXCOORD0, float light : TEXCOORD1) : COLOR
{
    float4 base = tex2D(DiffuseSampler, uv * float2(2.0, 1.0));
    float detail = tex2D(DetailSampler, uv * 8.0).r;
    return float4(base.rgb * light * lerp(0.8, 1.0, detail), 1.0);
}

technique Material
{
    pass P0
    {
        VertexShader = compile vs_2_0 MaterialVS();
        PixelShader  = compile ps_2_0 MaterialPS();
    }
}
