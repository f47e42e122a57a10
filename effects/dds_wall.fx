// A brick wall in the style of 2003 fixed-function engines, every texture a DDS file: a DXT1 base map
// with its mip chain stored in the file, a luminance (L8) lightmap, and a DXT5 decal whose interpolated
// alpha blends it over the lit wall. Three texture stages, no pixel shader.

float4x4 WorldViewProj : WorldViewProjection;

texture BrickMap    < string ResourceName = "brick_dxt1.dds"; >;   // 32x32, 6 mip levels
texture LightMap    < string ResourceName = "lightmap_l8.dds"; >;  // 16x16 luminance
texture DecalMap    < string ResourceName = "decal_dxt5.dds"; >;   // 32x32, alpha ring

struct VS_OUT
{
    float4 Position : POSITION;
    float2 Base     : TEXCOORD0;
    float2 Light    : TEXCOORD1;
    float2 Decal    : TEXCOORD2;
};

VS_OUT WallVS(float4 pos : POSITION, float2 uv : TEXCOORD0)
{
    VS_OUT o;
    o.Position = mul(pos, WorldViewProj);
    o.Base  = uv * float2(4.0, 2.0);           // the bricks repeat; the lightmap and decal do not
    o.Light = uv;
    o.Decal = uv * 2.0 - 0.5;                  // the emblem in the middle, clamped outside
    return o;
}

technique LitWallWithDecal
{
    pass P0
    {
        VertexShader = compile vs_1_1 WallVS();
        PixelShader  = NULL;

        Texture[0]   = <BrickMap>;
        MinFilter[0] = Linear;  MagFilter[0] = Linear;  MipFilter[0] = Linear;
        ColorOp[0]   = SelectArg1;  ColorArg1[0] = Texture;
        AlphaOp[0]   = SelectArg1;  AlphaArg1[0] = Texture;

        Texture[1]   = <LightMap>;
        MinFilter[1] = Linear;  MagFilter[1] = Linear;
        AddressU[1]  = Clamp;   AddressV[1]  = Clamp;
        TexCoordIndex[1] = 1;
        ColorOp[1]   = Modulate2X;  ColorArg1[1] = Texture;  ColorArg2[1] = Current;
        AlphaOp[1]   = SelectArg1;  AlphaArg1[1] = Current;

        Texture[2]   = <DecalMap>;
        MinFilter[2] = Linear;  MagFilter[2] = Linear;
        AddressU[2]  = Border;  AddressV[2]  = Border;  BorderColor[2] = 0x00000000;
        TexCoordIndex[2] = 2;
        ColorOp[2]   = BlendTextureAlpha;  ColorArg1[2] = Texture;  ColorArg2[2] = Current;
        AlphaOp[2]   = SelectArg1;  AlphaArg1[2] = Current;

        ColorOp[3]   = Disable;
        AlphaOp[3]   = Disable;
    }
}
