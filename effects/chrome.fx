// Sphere-mapped chrome: an HLSL vertex program computes the view-space reflection vector and the
// sphere-map coordinates; the fixed-function stage tints the environment with MODULATE2X.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 WorldView     : WorldView;
float4x4 WorldViewIT   : WorldViewInverseTranspose;
float4   Tint = float4(0.55, 0.58, 0.62, 1.0);

// A studio environment: sky gradient, a bright horizon band, a warm floor and a key light.
float4 MakeEnvironment(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 p = uv * 2.0 - 1.0;
    float r = length(p);
    float up = -p.y;
    float3 sky = lerp(float3(0.55, 0.65, 0.80), float3(0.10, 0.20, 0.45), saturate(up));
    float3 floorColor = lerp(float3(0.35, 0.28, 0.22), float3(0.08, 0.06, 0.05), saturate(-up));
    float3 c = up > 0.0 ? sky : floorColor;
    c = c + float3(1.0, 0.95, 0.85) * pow(saturate(1.0 - abs(up) * 6.0), 3.0);
    float2 key = p - float2(-0.45, -0.45);
    c = c + float3(1.2, 1.1, 1.0) * exp(-dot(key, key) * 40.0);
    c = c * step(r, 1.0);
    return float4(saturate(c), 1.0);
}

texture EnvironmentMap < string function = "MakeEnvironment"; int width = 256; int height = 256; >;

struct VS_OUT
{
    float4 Position : POSITION;
    float4 Diffuse  : COLOR0;
    float2 SphereUV : TEXCOORD0;
};

VS_OUT ChromeVS(float4 pos : POSITION, float3 normal : NORMAL)
{
    VS_OUT o;
    o.Position = mul(pos, WorldViewProj);
    float3 N = normalize(mul(normal, (float3x3)WorldViewIT));
    float3 E = normalize(mul(pos, WorldView).xyz);
    float3 R = reflect(E, N);
    // Left-handed view space looks down +z: the sphere map faces the viewer along -z.
    float m = 2.0 * sqrt(R.x * R.x + R.y * R.y + (R.z - 1.0) * (R.z - 1.0));
    o.SphereUV = float2(R.x / m + 0.5, 0.5 - R.y / m);
    o.Diffuse = Tint;
    return o;
}

technique SphereMappedChrome
{
    pass P0
    {
        VertexShader = compile vs_2_0 ChromeVS();
        PixelShader = NULL;
        Texture[0] = <EnvironmentMap>;
        MinFilter[0] = Linear; MagFilter[0] = Linear;
        AddressU[0] = Clamp;   AddressV[0] = Clamp;
        ColorOp[0] = Modulate2X;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg2;
        AlphaArg2[0] = Diffuse;
    }
}
