// Bump-environment-mapped water written in assembly: texbem, the ps_1_1 instruction behind the DirectX 6
// ripple effect, perturbs stage 1's coordinate by BumpEnvMat[1] * (du, dv) of the ripple texel on stage 0
// before it reads a sky. The vs_1_1 vertex shader gives the ripple coordinate, a normal-based sky lookup and
// a Fresnel term in the diffuse alpha, which the pixel shader blends the reflection over deep water by.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 WorldView     : WorldView;
float    BumpScale     = 0.08;
float4   Tiling        = float4(4.0, 0.0, 0.0, 0.0);
float4   SphereScale   = float4(0.5, -0.5, 0.0, 0.0);
float4   SphereCentre  = float4(0.5, 0.5, 0.0, 0.0);
float4   FresnelTerms  = float4(1.0, 0.6, 0.4, 0.0);      // (1, 1 - bias, bias, -)
float4   DeepWater     = float4(0.02, 0.16, 0.22, 1.0);

// Ripples: R/G hold the slope (du, dv) stored 128 + 127 * slope, B a luminance.
float4 MakeRipples(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float p0 = 6.2831853 * (2.0 * uv.x + uv.y);
    float p1 = 6.2831853 * (3.0 * uv.y - uv.x) + 1.3;
    float2 slope = (0.6 * cos(p0) * float2(2.0, 1.0) + 0.4 * cos(p1) * float2(-1.0, 3.0)) / 2.4;
    return float4((128.0 - 127.0 * slope) / 255.0, 0.5 + 0.25 * (sin(p0) + sin(p1)), 1.0);
}

// A sky with a horizon band and a sun, smooth everywhere (perturbed reads leave the unit circle).
float4 MakeSky(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 p = uv * 2.0 - 1.0;
    float up = -p.y;
    float3 sky = lerp(float3(0.78, 0.86, 0.92), float3(0.18, 0.36, 0.72), smoothstep(0.0, 0.9, up));
    float3 sea = lerp(float3(0.20, 0.44, 0.46), float3(0.03, 0.12, 0.18), saturate(-up * 1.2));
    float3 c = lerp(sea, sky, smoothstep(-0.25, 0.05, up));
    float2 sun = p - float2(0.35, -0.40);
    c = c + float3(1.0, 0.85, 0.55) * exp(-dot(sun, sun) * 14.0);
    return float4(saturate(c), 1.0);
}

texture RippleMap < string function = "MakeRipples"; int width = 128; int height = 128; >;
texture SkyMap    < string function = "MakeSky";     int width = 256; int height = 256; >;

technique TexBem
{
    pass P0
    {
        VertexShaderConstant4[0] = <WorldViewProj>;
        VertexShaderConstant4[4] = <WorldView>;
        VertexShaderConstant[8]  = <Tiling>;
        VertexShaderConstant[9]  = <SphereScale>;
        VertexShaderConstant[10] = <SphereCentre>;
        VertexShaderConstant[11] = <FresnelTerms>;
        VertexShaderConstant[12] = <DeepWater>;

        Texture[0] = <RippleMap>;
        MinFilter[0] = Linear; MagFilter[0] = Linear;
        Texture[1] = <SkyMap>;
        MinFilter[1] = Linear; MagFilter[1] = Linear;
        AddressU[1] = Clamp; AddressV[1] = Clamp;
        BumpEnvMat00[1] = <BumpScale>;
        BumpEnvMat01[1] = 0.0;
        BumpEnvMat10[1] = 0.0;
        BumpEnvMat11[1] = <BumpScale>;

        VertexShader = asm
        {
            vs_1_1
            dcl_position  v0
            dcl_normal    v3
            dcl_texcoord0 v2

            m4x4 oPos, v0, c0
            m3x3 r0.xyz, v3, c4          // view-space normal
            mul  oT0.xy, v2, c8.x        // the ripple repeats
            mad  oT1.xy, r0, c9, c10     // sky lookup: (0.5 + 0.5 N.x, 0.5 - 0.5 N.y)
            add  r1.x, c11.x, r0.z       // 1 - facing (the view looks down +z)
            mul  r1.y, r1.x, r1.x
            mul  r1.y, r1.y, r1.x        // (1 - facing)^3
            mad  oD0.w, r1.y, c11.y, c11.z
            mov  oD0.xyz, c12
        };

        PixelShader = asm
        {
            ps_1_1
            tex    t0                    // ripple slope
            texbem t1, t0                // sky at the perturbed coordinate
            lrp    r0, v0.a, t1, v0      // reflection over deep water by the Fresnel alpha
        };
    }
}
