// A ps_1_4 dependent read across the phase: phase 1 reads a distortion texture and stage 1's coordinate,
// phase 2 moves that coordinate by the distortion (biased and scaled) and reads stage 1 there, like the
// refraction and heat-haze shaders of the Radeon 8500 era.

float4x4 WorldViewProj : WorldViewProjection;

float4 MakeWaves(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 d = float2(sin(6.2831853 * (uv.y * 3.0 + uv.x)), cos(6.2831853 * (uv.x * 2.0 - uv.y)));
    return float4(0.5 + 0.5 * d, 0.5, 1.0);
}

float4 MakeStripes(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    // Soft stripes: a dependent read magnifies any error in the distortion by the image's gradient.
    float s = 0.5 + 0.5 * sin(6.2831853 * 3.0 * (uv.x + 0.3 * uv.y));
    return float4(lerp(float3(0.12, 0.22, 0.45), float3(0.96, 0.86, 0.55), s), 1.0);
}

texture Waves   < string function = "MakeWaves";   int width = 64;  int height = 64;  >;
texture Stripes < string function = "MakeStripes"; int width = 128; int height = 128; >;

technique Refract
{
    pass P0
    {
        VertexShaderConstant4[0] = <WorldViewProj>;
        VertexShaderConstant[4] = {1.0, 1.0, 1.0, 1.0};
        PixelShaderConstant[1] = {0.05, 0.05, 0.0, 0.0};   // how far the distortion moves the read

        Texture[0] = <Waves>;
        MinFilter[0] = Linear; MagFilter[0] = Linear;
        Texture[1] = <Stripes>;
        MinFilter[1] = Linear; MagFilter[1] = Linear;

        VertexShader = asm
        {
            vs_1_1
            dcl_position  v0
            dcl_texcoord0 v1
            m4x4 oPos, v0, c0
            mov  oT0.xy, v1
            mov  oT1.xy, v1
            mov  oD0, c4
        };

        PixelShader = asm
        {
            ps_1_4
            texld  r0, t0                // the distortion, (0.5, 0.5) for none
            texcrd r1.rgb, t1            // stage 1's coordinate
            phase
            mad    r1.rg, r0_bx2, c1, r1 // moved by 2 (d - 0.5) * strength
            texld  r1, r1                // the dependent read
            mul    r0, r1, v0
        };
    }
}
