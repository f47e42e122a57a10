// A spot light from above and in front: the inner cone (Theta) fully lit, the outer cone (Phi) fading
// with Falloff, nothing outside it. A red material (ColorVertex = FALSE: the material, not the vertex
// colour) with a dim blue fill from a second, directional light.

technique SpotLit
{
    pass P0
    {
        VertexShader = NULL;
        PixelShader = NULL;

        LightEnable[0] = TRUE;
        LightType[0] = Spot;
        LightPosition[0] = float3(0.0, 2.5, -3.0);
        LightDirection[0] = float3(0.0, -0.64, 0.77);
        LightDiffuse[0] = float4(1.0, 1.0, 1.0, 1.0);
        LightRange[0] = 50.0;
        LightAttenuation0[0] = 1.0;
        LightTheta[0] = 0.2;
        LightPhi[0] = 0.45;
        LightFalloff[0] = 1.5;

        LightEnable[1] = TRUE;
        LightType[1] = Directional;
        LightDirection[1] = float3(0.7, 0.2, 0.7);
        LightDiffuse[1] = float4(0.1, 0.15, 0.35, 1.0);

        ColorVertex = FALSE;
        MaterialDiffuse = float4(0.9, 0.2, 0.15, 1.0);

        ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse;
        AlphaOp[0] = SelectArg1; AlphaArg1[0] = Diffuse;
        ColorOp[1] = Disable;
    }
}
