// Per-vertex lighting written by hand in vs_1_1 assembly, as DirectX 8 era effects did it: the transform
// and a directional light with a Blinn-Phong highlight (lit), fed through VertexShaderConstant registers.
// The ps_1_1 pixel shader adds the specular colour to the diffuse one, the alpha co-issued.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 World         : World;
float4   EyePosition   : CameraPosition;
float4   LightDir      = float4(-0.48, 0.6, -0.64, 0.0);   // towards the light, unit length
float4   Diffuse       = float4(0.80, 0.45, 0.20, 0.0);
float4   Ambient       = float4(0.10, 0.08, 0.12, 1.0);
float4   Specular      = float4(0.90, 0.90, 0.80, 1.0);
float4   Power         = float4(0.0, 0.0, 0.0, 24.0);       // the exponent in w, for lit

technique LitByHand
{
    pass P0
    {
        VertexShaderConstant4[0] = <WorldViewProj>;   // c0..c3: columns of the matrix
        VertexShaderConstant4[4] = <World>;           // c4..c7
        VertexShaderConstant[8]  = <LightDir>;
        VertexShaderConstant[9]  = <Diffuse>;
        VertexShaderConstant[10] = <Ambient>;
        VertexShaderConstant[11] = <Specular>;
        VertexShaderConstant[12] = <EyePosition>;
        VertexShaderConstant[13] = <Power>;

        VertexShader = asm
        {
            vs_1_1
            dcl_position v0
            dcl_normal   v3

            m4x4 oPos, v0, c0            // clip position
            m3x3 r1.xyz, v3, c4          // world normal ...
            dp3  r1.w, r1, r1
            rsq  r1.w, r1.w
            mul  r1.xyz, r1, r1.w        // ... normalised
            m4x3 r2.xyz, v0, c4          // world position
            sub  r3.xyz, c12, r2         // towards the eye ...
            dp3  r3.w, r3, r3
            rsq  r3.w, r3.w
            mul  r3.xyz, r3, r3.w
            add  r4.xyz, r3, c8          // half vector ...
            dp3  r4.w, r4, r4
            rsq  r4.w, r4.w
            mul  r4.xyz, r4, r4.w
            dp3  r5.x, r1, c8            // N.L
            dp3  r5.y, r1, r4            // N.H
            mov  r5.w, c13.w             // exponent
            lit  r6, r5                  // (1, max(N.L, 0), N.H ^ power where lit, 1)
            mad  oD0, r6.y, c9, c10      // diffuse * N.L + ambient (alpha 1 from the ambient)
            mul  oD1, r6.z, c11          // the highlight
        };

        PixelShader = asm
        {
            ps_1_1
            add r0.rgb, v0, v1
          + mov r0.a, v0.a
        };
    }
}
