// Specular highlights and fog from the fixed-function stages alone: a directional key light with
// SpecularEnable (Blinn half vector, Power 24, local viewer), the specular added after the texture stages,
// then LINEAR table fog (per pixel, from the pixel's w) toward a grey-blue fog colour.

technique SpecularFog
{
    pass P0
    {
        VertexShader = NULL;
        PixelShader = NULL;

        LightEnable[0] = TRUE;
        LightType[0] = Directional;
        LightDirection[0] = float3(0.5, -0.6, 0.62);
        LightDiffuse[0] = float4(0.8, 0.8, 0.75, 1.0);
        LightSpecular[0] = float4(1.0, 1.0, 1.0, 1.0);
        LightAmbient[0] = float4(0.1, 0.1, 0.12, 1.0);

        SpecularEnable = TRUE;
        LocalViewer = TRUE;
        ColorVertex = FALSE;
        MaterialDiffuse = float4(0.2, 0.45, 0.8, 1.0);
        MaterialAmbient = float4(0.2, 0.45, 0.8, 1.0);
        MaterialSpecular = float4(0.9, 0.9, 0.9, 1.0);
        MaterialPower = 24.0;

        FogEnable = TRUE;
        FogTableMode = Linear;
        FogStart = 3.0;
        FogEnd = 4.5;
        FogColor = 0xff8090a0;

        ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse;
        AlphaOp[0] = SelectArg1; AlphaArg1[0] = Diffuse;
        ColorOp[1] = Disable;
    }
}
