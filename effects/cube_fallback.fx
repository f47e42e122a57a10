// Chrome with a fallback, as 2004 games shipped it: the first technique reflects a cube map in a ps_2_0
// pixel shader; the second, for hardware without cube maps, uses the fixed-function sphere map. The
// application draws the first technique that validates (D3DX FindNextValidTechnique).
//
// ffpipe samples cube maps, so CubeReflection is valid and drawn: the reflected eye ray reads env_cube.dds
// (six A8R8G8B8 faces, one flat colour each, so the face a pixel reads shows). SphereFallback, which reads
// env_sphere.dds (X8R8G8B8), is kept for `--technique SphereFallback` and is verified too.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 World         : World;
float3   EyePos        : CameraPosition;
float4   Tint = float4(0.9, 0.92, 1.0, 1.0);

texture EnvCube   < string ResourceName = "env_cube.dds"; >;
texture EnvSphere < string ResourceName = "env_sphere.dds"; >;

sampler CubeSampler = sampler_state   // untyped, as texCUBE accepts
{
    Texture = <EnvCube>;
    MinFilter = Linear; MagFilter = Linear;
};

struct VS_OUT
{
    float4 Position : POSITION;
    float3 Reflect  : TEXCOORD0;
};

VS_OUT CubeVS(float4 pos : POSITION, float3 normal : NORMAL)
{
    VS_OUT o;
    o.Position = mul(pos, WorldViewProj);
    float3 P = mul(pos, World).xyz;
    float3 N = normalize(mul(normal, (float3x3)World));
    o.Reflect = reflect(normalize(P - EyePos), N);
    return o;
}

float4 CubePS(float3 r : TEXCOORD0) : COLOR
{
    return texCUBE(CubeSampler, r) * Tint;
}

technique CubeReflection
{
    pass P0
    {
        VertexShader = compile vs_2_0 CubeVS();
        PixelShader  = compile ps_2_0 CubePS();
    }
}

technique SphereFallback
{
    pass P0
    {
        // The fixed-function vertex stage generates sphere-map coordinates from the view-space normal.
        VertexShader = NULL;
        PixelShader  = NULL;
        WorldTransform[0] = <World>;
        TexCoordIndex[0] = SphereMap;
        Texture[0]   = <EnvSphere>;
        MinFilter[0] = Linear;  MagFilter[0] = Linear;
        AddressU[0]  = Clamp;   AddressV[0]  = Clamp;
        TextureFactor = <Tint>;
        ColorOp[0]   = Modulate;  ColorArg1[0] = Texture;  ColorArg2[0] = TFactor;
        AlphaOp[0]   = SelectArg1;  AlphaArg1[0] = TFactor;
        ColorOp[1]   = Disable;
    }
}
