// Two-matrix vertex blending (VertexBlend = 1WEIGHTS) under fixed-function lighting: each vertex is
// w * (P * WorldTransform[0]) + (1 - w) * (P * WorldTransform[1]) with w its BLENDWEIGHT, and its normal
// blends the same way. WorldTransform[1] turns the model by 40 degrees about y and lifts it a little.
// The built-in meshes carry no BLENDWEIGHT, so there w reads 0 and every vertex takes WorldTransform[1];
// a mesh or scene with weights bends between the two: effects/blend_lit.scene.yaml draws a ribbon whose
// weight runs from 1 to 0 along it (`ffpipe render --scene effects/blend_lit.scene.yaml`).

technique BlendLit
{
    pass P0
    {
        VertexShader = NULL;
        PixelShader = NULL;

        VertexBlend = 1Weights;
        WorldTransform[0] = float4x4(1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1);
        WorldTransform[1] = float4x4(0.766044, 0, -0.642788, 0,  0, 1, 0, 0,  0.642788, 0, 0.766044, 0,
                                     0, 0.15, 0, 1);
        NormalizeNormals = TRUE;

        LightEnable[0] = TRUE;
        LightDirection[0] = float3(0.4, -0.3, 0.87);
        LightDiffuse[0] = float4(0.9, 0.9, 0.85, 1.0);
        Ambient = 0x00202020;
        ColorVertex = FALSE;
        MaterialDiffuse = float4(0.35, 0.75, 0.4, 1.0);
        MaterialAmbient = float4(0.35, 0.75, 0.4, 1.0);

        ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse;
        AlphaOp[0] = SelectArg1; AlphaArg1[0] = Diffuse;
        ColorOp[1] = Disable;
    }
}
