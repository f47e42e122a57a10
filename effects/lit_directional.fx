// Fixed-function lighting (no vertex shader): one directional light from the upper left, a white material
// with a little ambient, modulating a checker texture on stage 0. Nothing here is HLSL vertex code: D3D9's
// fixed-function vertex stage transforms, lights and passes TEXCOORD0 on.

float4 MakeChecker(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 cell = floor(uv * 8.0);
    float on = frac((cell.x + cell.y) * 0.5) * 2.0;
    return float4(lerp(float3(0.85, 0.55, 0.25), float3(0.95, 0.92, 0.85), on), 1.0);
}

texture CheckerTexture < string function = "MakeChecker"; int width = 64; int height = 64; >;

sampler CheckerSampler = sampler_state
{
    Texture = <CheckerTexture>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
    AddressU = Wrap; AddressV = Wrap;
};

technique DirectionalLit
{
    pass P0
    {
        VertexShader = NULL;
        PixelShader = NULL;

        Lighting = TRUE;
        LightEnable[0] = TRUE;
        LightType[0] = Directional;
        LightDirection[0] = float3(0.6, -0.5, 0.62);
        LightDiffuse[0] = float4(1.0, 0.97, 0.9, 1.0);
        LightAmbient[0] = float4(0.15, 0.15, 0.2, 1.0);
        Ambient = 0x00181818;

        ColorVertex = FALSE;
        MaterialDiffuse = float4(1.0, 1.0, 1.0, 1.0);
        MaterialAmbient = float4(1.0, 1.0, 1.0, 1.0);

        Sampler[0] = (CheckerSampler);
        ColorOp[0] = Modulate;  ColorArg1[0] = Texture;  ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg1; AlphaArg1[0] = Diffuse;
        ColorOp[1] = Disable;
    }
}
