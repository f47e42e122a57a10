// DOT3 bump mapping, the GeForce 256 era per-pixel light: the vertex program turns the direction to the
// light into tangent space (TANGENT, BINORMAL, NORMAL) and packs it as a colour, 0.5 + 0.5 * L, in
// COLOR0; stage 0 takes DOTPRODUCT3 of a normal map (n packed the same way) with DIFFUSE, which is
// sat(4 * (n - 0.5) . (L - 0.5)) = sat(n . L); stage 1 modulates the light by a base colour texture.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 World         : World;
float4x4 WorldIT       : WorldInverseTranspose;

float3 LightDir < string UIName = "Direction to the light (world)"; > = {-0.70, 0.55, -0.45};
float2 Tiling   < string UIName = "Brick tiles per uv"; > = {4.0, 2.0};
float4 Ambient  < string UIName = "Ambient (TextureFactor)"; > = {0.18, 0.19, 0.22, 1.0};

// Height of one brick tile, 4 bricks across and 8 rows, every other row shifted by half a brick; the
// mortar grooves have a smoothstep profile of width 0.12 (of a brick), so the slope is continuous.
// The normal map stores n = normalize(-dh/du, -dh/dv, 1) in tangent space as 0.5 + 0.5 * n.
float4 MakeBrickNormals(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 cells = float2(4.0, 8.0);
    float2 brick = uv * cells;
    float row = floor(brick.y);
    brick.x = brick.x + 0.5 * fmod(row, 2.0);
    float2 c = frac(brick);
    float w = 0.12;
    float2 x0 = saturate(c / w);
    float2 x1 = saturate((1.0 - c) / w);
    float2 s0 = x0 * x0 * (3.0 - 2.0 * x0);
    float2 s1 = x1 * x1 * (3.0 - 2.0 * x1);
    float2 d0 = 6.0 * x0 * (1.0 - x0) / w;
    float2 d1 = 6.0 * x1 * (1.0 - x1) / w;
    float2 g = s0 * s1;              // the groove profile per axis
    float2 dg = d0 * s1 - s0 * d1;   // its derivative per brick
    float depth = 0.018;             // groove depth in uv units of the tile
    float2 grad = depth * float2(dg.x * g.y, g.x * dg.y) * cells;
    // A gentle unevenness of the brick faces (whole frequencies, so the tile repeats).
    float2 a = 6.2831853 * uv;
    grad = grad + 0.06 * float2(cos(a.x * 8.0 + sin(a.y * 3.0)), cos(a.y * 12.0 + 2.0 * sin(a.x * 4.0)));
    float3 n = normalize(float3(-grad, 1.0));
    return float4(0.5 + 0.5 * n, 1.0);
}

// The colour of the same bricks: warm clay varying per brick, pale mortar in the grooves.
float4 MakeBrickColor(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 brick = uv * float2(4.0, 8.0);
    float row = floor(brick.y);
    brick.x = brick.x + 0.5 * fmod(row, 2.0);
    float2 c = frac(brick);
    float2 x0 = saturate(c / 0.12);
    float2 x1 = saturate((1.0 - c) / 0.12);
    float2 g = x0 * x0 * (3.0 - 2.0 * x0) * x1 * x1 * (3.0 - 2.0 * x1);
    float face = g.x * g.y;
    float id = frac(sin(floor(brick.x) * 12.9898 + row * 78.233) * 43758.5453);
    float3 clay = lerp(float3(0.62, 0.28, 0.18), float3(0.86, 0.46, 0.30), id);
    float3 mortar = float3(0.74, 0.72, 0.66);
    return float4(lerp(mortar, clay, face), 1.0);
}

texture NormalMap < string function = "MakeBrickNormals"; int width = 128; int height = 128; >;
texture BaseMap   < string function = "MakeBrickColor";   int width = 128; int height = 128; >;

sampler NormalSampler = sampler_state
{
    Texture = <NormalMap>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
    AddressU = Wrap; AddressV = Wrap;
};

sampler BaseSampler = sampler_state
{
    Texture = <BaseMap>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
    AddressU = Wrap; AddressV = Wrap;
};

struct VS_IN
{
    float4 Position : POSITION;
    float3 Normal   : NORMAL;
    float3 Tangent  : TANGENT;
    float3 Binormal : BINORMAL;
    float2 UV       : TEXCOORD0;
};

struct VS_OUT
{
    float4 Position : POSITION;
    float4 Light    : COLOR0;    // tangent-space direction to the light, 0.5 + 0.5 * L
    float2 UV       : TEXCOORD0;
};

VS_OUT Dot3VS(VS_IN IN)
{
    VS_OUT OUT;
    OUT.Position = mul(IN.Position, WorldViewProj);
    float3 T = normalize(mul(IN.Tangent, (float3x3)World));
    float3 B = normalize(mul(IN.Binormal, (float3x3)World));
    float3 N = normalize(mul(IN.Normal, (float3x3)WorldIT));
    float3 L = normalize(LightDir);
    float3 Lt = float3(dot(L, T), dot(L, B), dot(L, N));
    OUT.Light = float4(0.5 + 0.5 * Lt, 1.0);
    OUT.UV = IN.UV * Tiling;
    return OUT;
}

// The classic two stages: (N . L) from the normal map, times the base colour.
technique Dot3Bump
{
    pass P0
    {
        VertexShader = compile vs_1_1 Dot3VS();
        PixelShader = NULL;

        Sampler[0] = (NormalSampler);
        ColorOp[0] = DotProduct3;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;

        Sampler[1] = (BaseSampler);
        TexCoordIndex[1] = 0;
        ColorOp[1] = Modulate;
        ColorArg1[1] = Texture;
        ColorArg2[1] = Current;
        AlphaOp[1] = SelectArg1;
        AlphaArg1[1] = Texture;

        ColorOp[2] = Disable;
        AlphaOp[2] = Disable;
    }
}

// With an ambient term from TextureFactor between the two: base * sat(N . L + ambient).
technique Dot3BumpAmbient
{
    pass P0
    {
        VertexShader = compile vs_1_1 Dot3VS();
        PixelShader = NULL;
        TextureFactor = <Ambient>;

        Sampler[0] = (NormalSampler);
        ColorOp[0] = DotProduct3;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;

        ColorOp[1] = Add;
        ColorArg1[1] = TFactor;
        ColorArg2[1] = Current;
        AlphaOp[1] = SelectArg1;
        AlphaArg1[1] = TFactor;

        Sampler[2] = (BaseSampler);
        TexCoordIndex[2] = 0;
        ColorOp[2] = Modulate;
        ColorArg1[2] = Texture;
        ColorArg2[2] = Current;
        AlphaOp[2] = SelectArg1;
        AlphaArg1[2] = Texture;

        ColorOp[3] = Disable;
        AlphaOp[3] = Disable;
    }
}

// The per-pixel light term alone.
technique Dot3LightOnly
{
    pass P0
    {
        VertexShader = compile vs_1_1 Dot3VS();
        PixelShader = NULL;

        Sampler[0] = (NormalSampler);
        ColorOp[0] = DotProduct3;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;

        ColorOp[1] = Disable;
        AlphaOp[1] = Disable;
    }
}
