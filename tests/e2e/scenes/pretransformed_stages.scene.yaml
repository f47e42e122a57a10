# A pre-transformed quad (POSITIONT: pixels 100..300 in x and y, z 0.5, rhw 1) with a diffuse colour,
# modulated by the texture factor on stage 0 and drawn without an effect.
size: [640, 480]
clear: 0xff000000
device:
  TextureFactor: 0x80808080
  ColorOp[0]: Modulate
  ColorArg1[0]: Diffuse
  ColorArg2[0]: TFactor
  AlphaOp[0]: SelectArg1
  AlphaArg1[0]: Diffuse
draws:
  - primitive: trianglestrip
    vertices:
      format: [POSITIONT, COLOR0]
      data:
        - [100, 100, 0.5, 1, 0xff336699]
        - [300, 100, 0.5, 1, 0xff336699]
        - [100, 300, 0.5, 1, 0xff336699]
        - [300, 300, 0.5, 1, 0xff336699]
