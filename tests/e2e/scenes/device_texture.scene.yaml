# A draw without an effect: stage 0 selects the texture the device binds (a 2x2 image, point-sampled),
# over a full-screen pre-transformed quad whose texture coordinates run from (0, 0) to (1, 1).
size: [640, 480]
clear: 0xff000000
device:
  Texture[0]: checker2x2.png
  MinFilter[0]: Point
  MagFilter[0]: Point
  AddressU[0]: Clamp
  AddressV[0]: Clamp
  ColorOp[0]: SelectArg1
  ColorArg1[0]: Texture
  AlphaOp[0]: SelectArg1
  AlphaArg1[0]: Texture
draws:
  - primitive: trianglefan
    vertices:
      format: [POSITIONT, TEXCOORD0]
      data:
        - [0, 0, 0.5, 1, 0, 0]
        - [640, 0, 0.5, 1, 1, 0]
        - [640, 480, 0.5, 1, 1, 1]
        - [0, 480, 0.5, 1, 0, 1]
