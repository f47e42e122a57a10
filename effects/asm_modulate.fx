// The smallest textured assembly pair: a DirectX 8 `vs.1.1` vertex shader without dcl (its inputs come
// from the fixed v0 = position, v3 = normal, v7 = texture coordinate 0 mapping), a wrapping diffuse term,
// and the ps_1_1 classic `tex t0` / `mul r0, t0, v0`.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 WorldView     : WorldView;

float4 MakeChecks(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 cell = floor(uv * 8.0);
    float check = fmod(cell.x + cell.y, 2.0);
    float3 warm = float3(0.95, 0.78, 0.42);
    float3 cool = float3(0.25, 0.42, 0.70);
    return float4(lerp(cool, warm, check), 1.0);
}

texture Checks < string function = "MakeChecks"; int width = 64; int height = 64; >;

technique TexModulate
{
    pass P0
    {
        VertexShaderConstant4[0] = <WorldViewProj>;
        VertexShaderConstant4[4] = <WorldView>;
        VertexShaderConstant[8]  = {0.5, 0.5, 0.5, 1.0};     // wrap: 0.5 N.z_view + 0.5

        Texture[0] = <Checks>;
        MinFilter[0] = Linear;
        MagFilter[0] = Linear;

        VertexShader = asm
        {
            vs.1.1
            m4x4 oPos, v0, c0
            m3x3 r0.xyz, v3, c4          // view-space normal
            mad  r1, -r0.z, c8.x, c8.y   // facing the viewer (view space looks down +z)
            mov  oD0.xyz, r1
            mov  oD0.w, c8.w
            mov  oT0.xy, v7
        };

        PixelShader = asm
        {
            ps.1.1
            tex t0
            mul r0, t0, v0
        };
    }
}
