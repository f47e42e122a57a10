// Vertex fog: the vertex program writes the fog factor to the FOG output (1 = no fog, 0 = all fog), the
// fixed-function pipeline blends the stage result towards FogColor by it after the stages and after the
// specular add: rgb = f * rgb + (1 - f) * FogColor. Linear fog over the view-space depth d between
// FogStart and FogEnd, as D3DFOG_LINEAR computes it, with d measured from the depth of the object's
// origin (so one setting frames the sphere and the torus alike). The layered technique also thickens the
// fog below a height in world space, a ground mist that shows on the screen quad too (whose depth is
// constant: the quad is drawn with identity matrices, its origin at depth 0 and its plane at 0.1).

float4x4 WorldViewProj : WorldViewProjection;
float4x4 WorldView     : WorldView;
float4x4 World         : World;
float4x4 WorldIT       : WorldInverseTranspose;
float3   EyePos        : CameraPosition;

float3 LightDir   < string UIName = "Direction to the light (world)"; > = {-0.5, 0.7, -0.5};
float4 Material   = float4(1.0, 1.0, 1.0, 1.0);
float  Ambient    = 0.25;
float4 SpecColor  = float4(0.9, 0.9, 0.85, 1.0);
float  SpecPower  = 24.0;
float2 Tiling     = {4.0, 2.0};
float  FogStart   < string UIName = "View depth where fog begins"; > = -0.9;
float  FogEnd     < string UIName = "View depth of full fog"; > = 0.6;
float  MistTop    < string UIName = "World height above which there is no mist"; > = 0.6;
float  MistBottom < string UIName = "World height of full mist"; > = -1.2;
float4 FogTint    = float4(0.72, 0.77, 0.84, 1.0);

// Soft-edged tiles: two glazes blended by a smoothed checker, so that no texel edge is a hard step.
float4 MakeTiles(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 a = 6.2831853 * uv * 2.0;
    float checker = smoothstep(-0.3, 0.3, sin(a.x) * sin(a.y));
    float3 c = lerp(float3(0.82, 0.44, 0.20), float3(0.20, 0.46, 0.60), checker);
    float grain = 0.92 + 0.08 * sin(uv.x * 25.1327 + 2.0 * sin(uv.y * 12.5664));
    return float4(c * grain, 1.0);
}

texture TileMap < string function = "MakeTiles"; int width = 128; int height = 128; >;

sampler TileSampler = sampler_state
{
    Texture = <TileMap>;
    MinFilter = Linear; MagFilter = Linear; MipFilter = None;
    AddressU = Wrap; AddressV = Wrap;
};

struct VS_OUT
{
    float4 Position : POSITION;
    float4 Diffuse  : COLOR0;
    float4 Specular : COLOR1;
    float2 UV       : TEXCOORD0;
    float  Fog      : FOG;
};

VS_OUT FogVS(float4 pos : POSITION, float3 normal : NORMAL, float2 uv : TEXCOORD0, uniform bool layered)
{
    VS_OUT o;
    o.Position = mul(pos, WorldViewProj);
    float3 P = mul(pos, World).xyz;
    float3 N = normalize(mul(normal, (float3x3)WorldIT));
    float3 L = normalize(LightDir);
    float3 V = normalize(EyePos - P);
    float3 H = normalize(L + V);
    float diffuse = saturate(dot(N, L));
    o.Diffuse = float4(Material.rgb * (Ambient + (1.0 - Ambient) * diffuse), Material.a);
    float highlight = diffuse > 0.0 ? pow(saturate(dot(N, H)), SpecPower) : 0.0;
    o.Specular = float4(SpecColor.rgb * highlight, 1.0);
    o.UV = uv * Tiling;
    // D3DFOG_LINEAR: f = (end - d) / (end - start), d = view depth relative to the object's origin.
    float depth = mul(pos, WorldView).z - WorldView[3].z;
    float f = saturate((FogEnd - depth) / (FogEnd - FogStart));
    if (layered)
    {
        f = f * saturate((P.y - MistBottom) / (MistTop - MistBottom));
    }
    o.Fog = f;
    return o;
}

technique LinearFog
{
    pass P0
    {
        VertexShader = compile vs_1_1 FogVS(false);
        PixelShader = NULL;
        FogEnable = TRUE;
        FogColor = <FogTint>;
        Sampler[0] = (TileSampler);
        ColorOp[0] = Modulate;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = Texture;
        ColorOp[1] = Disable;
        AlphaOp[1] = Disable;
    }
}

// The specular highlight (COLOR1) is added after the stages and fogged with the rest.
technique LinearFogSpecular
{
    pass P0
    {
        VertexShader = compile vs_1_1 FogVS(false);
        PixelShader = NULL;
        FogEnable = TRUE;
        FogColor = <FogTint>;
        SpecularEnable = TRUE;
        Sampler[0] = (TileSampler);
        ColorOp[0] = Modulate;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = Texture;
        ColorOp[1] = Disable;
        AlphaOp[1] = Disable;
    }
}

technique LayeredFog
{
    pass P0
    {
        VertexShader = compile vs_2_0 FogVS(true);
        PixelShader = NULL;
        FogEnable = TRUE;
        FogColor = <FogTint>;
        SpecularEnable = TRUE;
        Sampler[0] = (TileSampler);
        ColorOp[0] = Modulate;
        ColorArg1[0] = Texture;
        ColorArg2[0] = Diffuse;
        AlphaOp[0] = SelectArg1;
        AlphaArg1[0] = Texture;
        ColorOp[1] = Disable;
        AlphaOp[1] = Disable;
    }
}
