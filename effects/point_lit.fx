// A point light beside the model, no vertex shader: D3D9's fixed-function lighting with distance
// attenuation 1 / (a0 + a1 d + a2 d^2) and a Range, a material whose diffuse comes from the vertex colour
// (DiffuseMaterialSource = Color1, the default), plus emissive and global ambient.

float3 LightPos = float3(-2.0, 1.5, -2.5);   // world space, beside and in front of the model

technique PointLit
{
    pass P0
    {
        VertexShader = NULL;
        PixelShader = NULL;

        LightEnable[0] = TRUE;
        LightType[0] = Point;
        LightPosition[0] = <LightPos>;
        LightDiffuse[0] = float4(1.0, 0.85, 0.6, 1.0);
        LightAmbient[0] = float4(0.05, 0.05, 0.08, 1.0);
        LightRange[0] = 20.0;
        LightAttenuation0[0] = 0.5;
        LightAttenuation1[0] = 0.25;
        LightAttenuation2[0] = 0.05;

        Ambient = 0x00101018;
        MaterialAmbient = float4(1.0, 1.0, 1.0, 1.0);
        MaterialEmissive = float4(0.02, 0.0, 0.04, 0.0);

        ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse;
        AlphaOp[0] = SelectArg1; AlphaArg1[0] = Diffuse;
        ColorOp[1] = Disable;
    }
}
