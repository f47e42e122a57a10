// loop_modes.fx -- while, do-while, break, continue and switch, written in the mixed case real effect
// files use (effect keywords are case-insensitive: TECHNIQUE, Pass, compile, Null). Every loop has a trip
// count known when the shader is compiled, so ffpipe unrolls it; the switch on a run-time parameter
// becomes a chain of guarded blocks.
//
//   ffpipe render loop_modes.fx --mesh quad                  stripes (Mode = 0)
//   ffpipe render loop_modes.fx --mesh quad --set Mode=1     rings
//   ffpipe render loop_modes.fx --mesh quad --set Mode=2     both, through the fall-through

float4x4 WorldViewProj : WORLDVIEWPROJECTION;
int      Mode = 0;
float4   Ink   = {0.10, 0.12, 0.30, 1.0};
float4   Paper = {0.95, 0.90, 0.80, 1.0};

struct VS_OUT
{
    float4 Pos : POSITION;
    float2 UV  : TEXCOORD0;
};

VS_OUT PatternVS(float4 Pos : POSITION, float2 UV : TEXCOORD0)
{
    VS_OUT o;
    o.Pos = mul(Pos, WorldViewProj);
    o.UV = UV;
    return o;
}

// The sum of the first n odd numbers is n^2: a while loop counts it, a do-while checks it.
static const int Squares = 4;

// A soft band: 1 near whole values of x, 0 near halves (continuous, so no pixel sits on a hard edge).
float Band(float x)
{
    return smoothstep(0.35, 0.65, abs(frac(x) - 0.5) * 2);
}

float4 PatternPS(float2 UV : TEXCOORD0) : COLOR
{
    int i = 0, odd = 1, total = 0;
    while (i < Squares) { total += odd; odd += 2; i++; }        // 16
    float scale = 0;
    do { scale += 1.0; } while (scale * scale < total);         // 4
    float stripes = 0;
    for (int k = 0; k < 8; k++)
    {
        if (k == 6) break;                                       // k = 0..5
        if (k == 1 || k == 3 || k == 5) continue;                // the odd ones
        stripes += 1;                                            // 3 stripes
    }
    float ink = 0;
    switch (Mode)
    {
    case 2:
        ink = Band(length(UV - 0.5) * scale * 2);
        // fall through: rings and stripes
    case 0:
        ink = max(ink, Band(UV.x * stripes));
        break;
    case 1:
        ink = Band(length(UV - 0.5) * scale * 2);
        break;
    default:
        ink = 0.5;
    }
    return lerp(Paper, Ink, ink);
}

TECHNIQUE Patterns
{
    Pass P0
    {
        VertexShader = Compile vs_3_0 PatternVS();
        PixelShader  = COMPILE ps_3_0 PatternPS();
        CullMode     = None;
        AlphaBlendEnable = false;
        FogEnable    = FALSE;
    }
}
