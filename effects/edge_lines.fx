// edge_lines.fx -- screen-space derivatives (ps_2_a/ps_3_0 style): grid lines kept one pixel wide at
// every distance with fwidth, and ddx/ddy of the texture coordinates for a facet normal. The vertex
// shader hands two coordinate sets through one array field (TEXCOORD0 and TEXCOORD1).
//
//   ffpipe render edge_lines.fx --mesh torus
//   ffpipe render edge_lines.fx --mesh quad --set Cells=16

float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float    Cells = 8;
float4   Line  = {0.05, 0.25, 0.35, 1};
float4   Fill  = {0.85, 0.92, 0.95, 1};

struct VS_OUT
{
    float4 Pos   : POSITION;
    float2 UV[2] : TEXCOORD0;       // TEXCOORD0: the grid, TEXCOORD1: the shading ramp
};

VS_OUT GridVS(float4 Pos : POSITION, float3 Normal : NORMAL, float2 UV : TEXCOORD0)
{
    VS_OUT o;
    o.Pos = mul(Pos, WorldViewProj);
    o.UV[0] = UV * Cells;
    float s, c;
    sincos(UV.x * 6.2831853, s, c);
    o.UV[1] = float2(0.5 + 0.5 * s, lit(dot(normalize(Normal), float3(0, 0.6, -0.8)), 0.5, 8).y);
    return o;
}

float4 GridPS(VS_OUT i) : COLOR
{
    float2 cell = i.UV[0];
    float2 width = fwidth(cell);
    float2 near = abs(frac(cell - 0.5) - 0.5) / max(width, 0.0001);
    float line = 1 - saturate(min(near.x, near.y));
    float slope = saturate(abs(ddx(i.UV[1].x)) * 40 + abs(ddy(i.UV[1].y)) * 40);
    float4 base = lerp(Fill, Fill * 0.6, slope) * (0.4 + 0.6 * i.UV[1].y);
    return lerp(base, Line, line);
}

technique Grid
{
    pass P0
    {
        VertexShader = compile vs_3_0 GridVS();
        PixelShader  = compile ps_3_0 GridPS();
    }
}
