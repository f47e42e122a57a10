// light_array.fx -- four directional lights from uniform arrays, summed in an unrolled loop, with a
// static weight table read by a run-time index: the way mid-2000s engines packed their light lists into
// constant registers.
//
//   ffpipe render light_array.fx --mesh sphere
//   ffpipe render light_array.fx --set LightCount=2          only the first two lights
//   ffpipe render light_array.fx --set "LightColor=1,0,0,1, 0,1,0,1, 0,0,1,1, 1,1,1,1"

#define MAX_LIGHTS 4

float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float3   LightDir[MAX_LIGHTS]   : register(c8) = { {0, 0.7, -0.7}, {0.8, 0.2, -0.5}, {-0.8, 0.2, -0.5}, {0, -1, 0} };
float4   LightColor[MAX_LIGHTS] : register(c12) = { {0.9, 0.85, 0.7, 1}, {0.2, 0.35, 0.8, 1},
                                                     {0.7, 0.25, 0.2, 1}, {0.1, 0.15, 0.1, 1} };
int      LightCount = MAX_LIGHTS;
float    Bands = 3;

static const float BandLevels[4] = { 0.15, 0.45, 0.75, 1.0 };

struct VS_OUT
{
    float4 Pos    : POSITION;
    float3 Normal : TEXCOORD0;
};

VS_OUT LightVS(float4 Pos : POSITION, float3 Normal : NORMAL)
{
    VS_OUT o;
    o.Pos = mul(Pos, WorldViewProj);
    o.Normal = Normal;
    return o;
}

float4 LightPS(float3 Normal : TEXCOORD0) : COLOR
{
    float3 n = normalize(Normal);
    float3 sum = 0.05;
    float levels[MAX_LIGHTS];
    [unroll] for (int i = 0; i < MAX_LIGHTS; i++)
    {
        float ndl = saturate(dot(n, normalize(LightDir[i])));
        levels[i] = BandLevels[ndl * (Bands - 0.001)];      // a cel band from the table
        if (i < LightCount)
            sum += LightColor[i].rgb * levels[i];
    }
    return float4(saturate(sum), 1);
}

technique Lights
{
    pass P0
    {
        VertexShader = compile vs_2_0 LightVS();
        PixelShader  = compile ps_2_0 LightPS();
    }
}
