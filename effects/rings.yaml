# The YAML form of an effect: HLSL declarations in `code`, techniques as a mapping of name -> passes.
# Concentric rings from a texture shader, tinted through TFACTOR with MODULATE2X.
code: |
  float4x4 WorldViewProj : WORLDVIEWPROJECTION;
  float4   Tint = {1.0, 0.8, 0.6, 1.0};
  float    Tiling = 2.0;

  float4 MakeRings(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
  {
      float r = length(uv - 0.5);
      float g = 0.5 + 0.5 * cos(r * 60.0);
      return float4(g, g, g, 1.0);
  }
  texture Rings < string function = "MakeRings"; int width = 128; int height = 128; >;

  void RingsVS(float4 p : POSITION, float2 uv : TEXCOORD0,
               out float4 oPos : POSITION, out float2 oUV : TEXCOORD0)
  {
      oPos = mul(p, WorldViewProj);
      oUV = uv * Tiling;
  }
techniques:
  Tinted:
    - name: P0
      states:
        VertexShader: compile vs_2_0 RingsVS()
        PixelShader: NULL
        Sampler[0]: "sampler_state { Texture = <Rings>; MinFilter = Linear; MagFilter = Linear; }"
        ColorOp[0]: Modulate2X
        ColorArg1[0]: Texture
        ColorArg2[0]: TFactor
        TextureFactor: (Tint)
        AlphaOp[0]: SelectArg1
        AlphaArg1[0]: TFactor
  Plain:
    - states:
        VertexShader: compile vs_2_0 RingsVS()
        Texture[0]: <Rings>
        MinFilter[0]: Linear
        MagFilter[0]: Linear
        ColorOp[0]: Modulate
        ColorArg1[0]: Texture
        ColorArg2[0]: Constant
        Constant[0]: [0.5, 0.5, 1, 1]
