// skinned_bones.fx -- bone palettes in the style of the DirectX SDK's SkinnedMesh sample: an array of
// float4x3 bone matrices in constant registers, one vertex shader per bone count compiled into a shader
// array, and the technique picking one by the CurNumBones parameter. Fallback techniques follow for
// older hardware: vs_1_1 with a single bone, then the fixed-function pipeline.
//
//   ffpipe render skinned_bones.fx --mesh torus                       two bones (CurNumBones = 1)
//   ffpipe render skinned_bones.fx -t Skinned_vs11                    one bone, texture stages
//   ffpipe render skinned_bones.fx -t FixedFunction                   no vertex shader at all

float4x4 ViewProj : VIEWPROJECTION : register(c0);
float4x4 World    : WORLD;

// Bone 0 leaves the mesh; bone 1 turns it 30 degrees about y and lifts it; bone 2 squashes it.
float4x3 Bones[3] : register(c20) = {
    { 1, 0, 0,   0, 1, 0,   0, 0, 1,   0, 0, 0 },
    { 0.866, 0, -0.5,   0, 1, 0,   0.5, 0, 0.866,   0, 0.15, 0 },
    { 1.2, 0, 0,   0, 0.6, 0,   0, 0, 1.2,   0, -0.1, 0 },
};
int    CurNumBones = 1;
float3 LightDir = {0.3, 0.8, -0.5};
float4 SkinTone = {0.85, 0.62, 0.48, 1.0};

struct VS_OUTPUT
{
    float4 Pos     : POSITION;
    float4 Diffuse : COLOR0;
};

// The mesh carries no blend weights, so each vertex weighs its bones by height: bone k gets the weight of
// the band the vertex lies in.
VS_OUTPUT SkinVS(float4 Pos : POSITION, float3 Normal : NORMAL, uniform int NumBones)
{
    VS_OUTPUT o;
    float3 p = 0, n = 0;
    float total = 0;
    for (int k = 0; k < NumBones; k++)
    {
        float w = saturate(1.0 - abs(Pos.y * NumBones - (k - (NumBones - 1) * 0.5)));
        p += mul(Pos, Bones[k]) * w;
        n += mul(Normal, (float3x3)Bones[k]) * w;
        total += w;
    }
    p /= max(total, 0.001);
    o.Pos = mul(mul(float4(p, 1), World), ViewProj);
    float ndl = saturate(dot(normalize(n + 0.0001), normalize(LightDir)));
    o.Diffuse = SkinTone * (0.25 + 0.75 * ndl);
    return o;
}

VertexShader vsArray[3] = { compile vs_1_1 SkinVS(1),
                            compile vs_2_0 SkinVS(2),
                            compile vs_2_0 SkinVS(3) };

float4 SkinPS(float4 Diffuse : COLOR0) : COLOR
{
    return float4(pow(Diffuse.rgb, 0.8), Diffuse.a);
}

technique Skinned
{
    pass P0
    {
        VertexShader = (vsArray[CurNumBones]);
        PixelShader  = compile ps_2_0 SkinPS();
    }
}

technique Skinned_vs11
{
    pass P0
    {
        VertexShader = <vsArray[0]>;
        PixelShader  = 0;
        ColorOp[0]   = SelectArg1;
        ColorArg1[0] = Diffuse;
    }
}

technique FixedFunction
{
    pass P0
    {
        VertexShader = NULL;
        PixelShader  = NULL;
        ColorOp[0]   = SelectArg1;
        ColorArg1[0] = TFactor;
        TextureFactor = 0xffd99e7a;
    }
}
