// registers.fx -- an effect written against fixed constant and sampler registers, as code that also
// bound its shaders without the effect framework did: every parameter names its register (recorded by
// ffpipe; binding is still by name and semantic), the shaders are named VertexShader/PixelShader
// variables, and a fallback technique replaces the pixel shader by texture stages (PixelShader = 0).
//
//   ffpipe render registers.fx --mesh sphere
//   ffpipe render registers.fx -t Stages

float4x4 WorldViewProj : WORLDVIEWPROJECTION : register(c0);
float4x4 World         : WORLD               : register(c4);
float4   LightPos      : register(vs, c8)    = {2.0, 3.0, -4.0, 1.0};
float4   Ambient       : register(c10)       = {0.15, 0.15, 0.2, 1.0};
float    Tiling        : packoffset(c9.x)    = 4.0;
bool     UseChecker    : register(b0)        = true;

float4 CheckerTexels(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 cell = floor(uv * 8);
    float on = frac((cell.x + cell.y) * 0.5) * 2;
    return lerp(float4(0.9, 0.5, 0.2, 1), float4(0.95, 0.92, 0.85, 1), on);
}

texture Checker < string function = "CheckerTexels"; int width = 64; int height = 64; >;

sampler2D CheckerSampler : register(s0) = sampler_state
{
    Texture   = <Checker>;
    MinFilter = Linear;
    MagFilter = Linear;
    MipFilter = Linear;
};

struct VS_OUT
{
    float4 Pos     : POSITION;
    float4 Diffuse : COLOR0;
    float2 UV      : TEXCOORD0;
};

VS_OUT LitVS(float4 Pos : POSITION, float3 Normal : NORMAL, float2 UV : TEXCOORD0)
{
    VS_OUT o;
    o.Pos = mul(Pos, WorldViewProj);
    float3 wp = mul(Pos, World).xyz;
    float3 n = normalize(mul(Normal, (float3x3)World));
    float ndl = saturate(dot(n, normalize(LightPos.xyz - wp)));
    o.Diffuse = float4(saturate(Ambient.rgb + ndl), 1);
    o.UV = UV * Tiling;
    return o;
}

float4 TexturedPS(float4 Diffuse : COLOR0, float2 UV : TEXCOORD0) : COLOR
{
    float4 base = UseChecker ? tex2D(CheckerSampler, UV) : float4(0.8, 0.8, 0.8, 1);
    return base * Diffuse;
}

VertexShader LitShader      = compile vs_2_0 LitVS();
PixelShader  TexturedShader = compile ps_2_0 TexturedPS();

technique Shaders
{
    pass P0
    {
        VertexShader = <LitShader>;
        PixelShader  = (TexturedShader);
    }
}

technique Stages
{
    pass P0
    {
        VertexShader = (LitShader);
        PixelShader  = 0;
        Sampler[0]   = (CheckerSampler);
        ColorOp[0]   = Modulate;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
    }
}
