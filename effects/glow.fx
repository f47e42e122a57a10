// A two-pass additive glow. Pass 0 draws the object lit and textured, writing depth. Pass 1 draws it again
// pushed out along its normals by a little, blended with SrcBlend = ONE, DestBlend = ONE (frame buffer +=
// glow), tested with ZFunc = LESSEQUAL against pass 0's depth but writing none. Its colour is a rim
// (Fresnel-like) term: GlowColor * sat(GlowStrength * (1 - N.V)^GlowPower), bright where the surface turns
// away from the viewer. The Halo technique draws the back faces of a thicker shell instead (CullMode =
// CW), which the object hides everywhere but in a ring around its silhouette.

float4x4 WorldViewProj : WorldViewProjection;
float4x4 World         : World;
float4x4 WorldIT       : WorldInverseTranspose;
float3   EyePos        : CameraPosition;

float3 LightDir      < string UIName = "Direction to the light (world)"; > = {-0.4, 0.8, -0.45};
float  Ambient       = 0.2;
float4 GlowColor     < string UIName = "Glow colour"; > = float4(0.30, 0.75, 1.00, 1.0);
float  GlowStrength  = 1.5;
float  GlowPower     = 2.0;
float  RimThickness  < string UIName = "Rim shell offset along the normal"; > = 0.03;
float  HaloThickness < string UIName = "Halo shell offset along the normal"; > = 0.12;
float  HaloStrength  = 4.0;

// Dark veined stone, so that the glow has something to shine over.
float4 MakeStone(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 a = 6.2831853 * uv;
    float w = sin(a.x * 3.0 + 2.5 * sin(a.y * 2.0) + 1.5 * sin(a.x * 5.0 + a.y * 3.0));
    float vein = pow(1.0 - abs(w), 6.0);
    float3 stone = lerp(float3(0.16, 0.13, 0.20), float3(0.30, 0.26, 0.34), 0.5 + 0.5 * sin(a.y * 4.0 + a.x));
    return float4(lerp(stone, float3(0.62, 0.58, 0.70), vein), 1.0);
}

texture StoneMap < string function = "MakeStone"; int width = 256; int height = 256; >;

sampler StoneSampler = sampler_state
{
    Texture = <StoneMap>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
    AddressU = Wrap; AddressV = Wrap;
};

struct VS_BASE
{
    float4 Position : POSITION;
    float4 Diffuse  : COLOR0;
    float2 UV       : TEXCOORD0;
};

VS_BASE BaseVS(float4 pos : POSITION, float3 normal : NORMAL, float2 uv : TEXCOORD0)
{
    VS_BASE o;
    o.Position = mul(pos, WorldViewProj);
    float3 N = normalize(mul(normal, (float3x3)WorldIT));
    float lit = Ambient + (1.0 - Ambient) * saturate(dot(N, normalize(LightDir)));
    o.Diffuse = float4(lit, lit, lit, 1.0);
    o.UV = uv;
    return o;
}

struct VS_GLOW
{
    float4 Position : POSITION;
    float4 Glow     : COLOR0;
};

// The shell: the surface moved out along the object-space normal; the rim term uses the unmoved surface.
VS_GLOW GlowVS(float4 pos : POSITION, float3 normal : NORMAL, uniform bool halo)
{
    VS_GLOW o;
    float thickness = halo ? HaloThickness : RimThickness;
    o.Position = mul(float4(pos.xyz + normal * thickness, 1.0), WorldViewProj);
    float3 N = normalize(mul(normal, (float3x3)WorldIT));
    float3 V = normalize(EyePos - mul(pos, World).xyz);
    float facing = dot(N, V);
    // Front faces: bright at grazing angles. Back faces (halo): brightest next to the silhouette, where the
    // shell's back turns most towards the viewer; N.V squared falls off linearly in the squared distance
    // from the centre of a sphere, to nothing at the shell's own outline.
    float rim = saturate(GlowStrength * pow(1.0 - saturate(facing), GlowPower));
    float ring = saturate(facing * facing * HaloStrength);
    // Alpha 1: the blend adds it too, so every shell pixel shows in the alpha of the frame buffer.
    o.Glow = float4(GlowColor.rgb * (halo ? ring : rim), 1.0);
    return o;
}

technique RimGlow
{
    pass Base
    {
        VertexShader = compile vs_1_1 BaseVS();
        PixelShader = NULL;
        ZEnable = TRUE;
        ZWriteEnable = TRUE;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = FALSE;
        Sampler[0] = (StoneSampler);
        ColorOp[0] = Modulate;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = Texture;
        ColorOp[1] = Disable;
    }
    pass Glow
    {
        VertexShader = compile vs_1_1 GlowVS(false);
        PixelShader = NULL;
        ZEnable = TRUE;
        ZWriteEnable = FALSE;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = TRUE;
        SrcBlend = One;
        DestBlend = One;
        BlendOp = Add;
        ColorOp[0] = SelectArg1;
        ColorArg1[0] = Diffuse;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = Diffuse;
        ColorOp[1] = Disable;
    }
}

technique Halo
{
    pass Base
    {
        VertexShader = compile vs_1_1 BaseVS();
        PixelShader = NULL;
        ZEnable = TRUE;
        ZWriteEnable = TRUE;
        ZFunc = LessEqual;
        CullMode = CCW;
        AlphaBlendEnable = FALSE;
        Sampler[0] = (StoneSampler);
        ColorOp[0] = Modulate;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = Texture;
        ColorOp[1] = Disable;
    }
    pass Halo
    {
        VertexShader = compile vs_1_1 GlowVS(true);
        PixelShader = NULL;
        ZEnable = TRUE;
        ZWriteEnable = FALSE;
        ZFunc = LessEqual;
        CullMode = CW;
        AlphaBlendEnable = TRUE;
        SrcBlend = One;
        DestBlend = One;
        BlendOp = Add;
        ColorOp[0] = SelectArg1;
        ColorArg1[0] = Diffuse;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = Diffuse;
        ColorOp[1] = Disable;
    }
}
