// Bump-environment-mapped water, the DirectX 6 era ripple effect: stage 0 (BUMPENVMAP) reads a ripple
// texture whose red/green hold the slope (du, dv) biased around 128; the texture unit perturbs stage 1's
// coordinate by BumpEnvMat * (du, dv) before it samples a sky reflection, sphere-mapped as for chrome.
// Stage 1 blends the reflection over a deep-water colour by a per-vertex Fresnel term in DIFFUSE alpha.
// The BumpEnvMapLuminance technique also darkens the troughs and brightens the crests with the ripple
// texture's blue channel (BumpEnvLScale * L + BumpEnvLOffset).

float4x4 WorldViewProj : WorldViewProjection;
float4x4 WorldView     : WorldView;
float4x4 WorldViewIT   : WorldViewInverseTranspose;

float  RippleTiling < string UIName = "Ripple repeats"; > = 4.0;
float  BumpScale    < string UIName = "Ripple strength (BumpEnvMat diagonal)"; > = 0.08;
float  LumScale     < string UIName = "BumpEnvLScale"; > = 0.9;
float  LumOffset    < string UIName = "BumpEnvLOffset"; > = 0.45;
float  FresnelBias  < string UIName = "Reflection facing the viewer"; > = 0.5;
float4 DeepWater    = float4(0.02, 0.16, 0.22, 1.0);

// Ripples: a height field of a few travelling-wave sines with whole frequencies, so the tile repeats
// seamlessly. R/G = the negated slope (du, dv), stored 128 + 127 * slope; B = luminance 0.5 + 0.5 * height.
float4 MakeRipples(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 k0 = float2(2.0, 1.0);
    float2 k1 = float2(-1.0, 3.0);
    float2 k2 = float2(4.0, -2.0);
    float p0 = 6.2831853 * dot(uv, k0);
    float p1 = 6.2831853 * dot(uv, k1) + 1.3;
    float p2 = 6.2831853 * dot(uv, k2) + 2.1;
    float h = 0.45 * sin(p0) + 0.35 * sin(p1) + 0.20 * sin(p2);
    // d(height)/d(uv) divided by the largest it can be (2*pi*(0.45*2 + 0.35*3 + 0.20*4)), so |slope| <= 1.
    float2 slope = (0.45 * cos(p0) * k0 + 0.35 * cos(p1) * k1 + 0.20 * cos(p2) * k2) / 2.75;
    float2 dudv = -slope;
    return float4((128.0 + 127.0 * dudv) / 255.0, 0.5 + 0.5 * h, 1.0);
}

// A sky seen in a sphere map (centre = towards the viewer): a blue zenith, a pale horizon band, a low sun
// and a dark sea below; smooth everywhere (perturbed lookups may leave the unit circle).
float4 MakeSky(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 p = uv * 2.0 - 1.0;
    float up = -p.y;
    float3 zenith  = float3(0.18, 0.36, 0.72);
    float3 horizon = float3(0.78, 0.86, 0.92);
    float3 sea     = lerp(float3(0.20, 0.44, 0.46), float3(0.03, 0.12, 0.18), saturate(-up * 1.2));
    sea = sea * (0.85 + 0.15 * sin(p.x * 9.0 + p.y * 4.0));
    float3 sky = lerp(horizon, zenith, smoothstep(0.0, 0.9, up));
    float3 c = lerp(sea, sky, smoothstep(-0.25, 0.05, up));
    float2 sun = p - float2(0.35, -0.40);
    c = c + float3(1.0, 0.85, 0.55) * exp(-dot(sun, sun) * 14.0);
    float cloud = 0.5 + 0.5 * sin(p.x * 7.0 + sin(p.y * 5.0) * 1.5);
    c = lerp(c, float3(0.92, 0.94, 0.97), 0.25 * cloud * smoothstep(0.1, 0.6, up));
    return float4(saturate(c), 1.0);
}

texture RippleMap < string function = "MakeRipples"; int width = 128; int height = 128; >;
texture SkyMap    < string function = "MakeSky";     int width = 256; int height = 256; >;

sampler RippleSampler = sampler_state
{
    Texture = <RippleMap>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
    AddressU = Wrap; AddressV = Wrap;
};

sampler SkySampler = sampler_state
{
    Texture = <SkyMap>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
    AddressU = Clamp; AddressV = Clamp;
};

struct VS_OUT
{
    float4 Position : POSITION;
    float4 Diffuse  : COLOR0;    // rgb = deep-water colour, a = Fresnel reflectance
    float2 Ripple   : TEXCOORD0; // the bump stage's coordinate
    float2 SphereUV : TEXCOORD1; // the reflection lookup, before the perturbation
};

VS_OUT WaterVS(float4 pos : POSITION, float3 normal : NORMAL, float2 uv : TEXCOORD0)
{
    VS_OUT o;
    o.Position = mul(pos, WorldViewProj);
    float3 N = normalize(mul(normal, (float3x3)WorldViewIT));
    float3 E = normalize(mul(pos, WorldView).xyz);
    float3 R = reflect(E, N);
    float m = 2.0 * sqrt(R.x * R.x + R.y * R.y + (R.z - 1.0) * (R.z - 1.0));
    o.SphereUV = float2(R.x / m + 0.5, 0.5 - R.y / m);
    o.Ripple = uv * RippleTiling;
    float facing = saturate(-dot(E, N));
    float fresnel = FresnelBias + (1.0 - FresnelBias) * pow(1.0 - facing, 3.0);
    o.Diffuse = float4(DeepWater.rgb, fresnel);
    return o;
}

technique BumpEnvMap
{
    pass P0
    {
        VertexShader = compile vs_1_1 WaterVS();
        PixelShader = NULL;

        Sampler[0] = (RippleSampler);
        TexCoordIndex[0] = 0;
        ColorOp[0] = BumpEnvMap;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Current;
        BumpEnvMat00[0] = <BumpScale>;
        BumpEnvMat01[0] = 0.0;
        BumpEnvMat10[0] = 0.0;
        BumpEnvMat11[0] = <BumpScale>;

        Sampler[1] = (SkySampler);
        TexCoordIndex[1] = 1;
        ColorOp[1] = BlendDiffuseAlpha;
        ColorArg1[1] = Texture;
        ColorArg2[1] = Diffuse;
        AlphaOp[1] = SelectArg1;
        AlphaArg1[1] = Texture;

        ColorOp[2] = Disable;
        AlphaOp[2] = Disable;
    }
}

technique BumpEnvMapLuminance
{
    pass P0
    {
        VertexShader = compile vs_1_1 WaterVS();
        PixelShader = NULL;

        Sampler[0] = (RippleSampler);
        TexCoordIndex[0] = 0;
        ColorOp[0] = BumpEnvMapLuminance;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Current;
        BumpEnvMat00[0] = <BumpScale>;
        BumpEnvMat01[0] = 0.0;
        BumpEnvMat10[0] = 0.0;
        BumpEnvMat11[0] = <BumpScale>;
        BumpEnvLScale[0] = <LumScale>;
        BumpEnvLOffset[0] = <LumOffset>;

        Sampler[1] = (SkySampler);
        TexCoordIndex[1] = 1;
        ColorOp[1] = BlendDiffuseAlpha;
        ColorArg1[1] = Texture;
        ColorArg2[1] = Diffuse;
        AlphaOp[1] = SelectArg1;
        AlphaArg1[1] = Texture;

        ColorOp[2] = Disable;
        AlphaOp[2] = Disable;
    }
}
