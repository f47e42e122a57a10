# Linear vertex fog on an unlit white quad at eye depth 0.25 (identity transforms): f = (End - d) /
# (End - Start) at every vertex, and the colour becomes lerp(FogColor, colour, f).
size: [640, 480]
clear: 0xff000000
device:
  Lighting: false
  FogEnable: true
  FogVertexMode: Linear
  FogStart: 0
  FogEnd: 1
  FogColor: 0xff0000ff
  ColorOp[0]: SelectArg1
  ColorArg1[0]: Diffuse
  AlphaOp[0]: SelectArg1
  AlphaArg1[0]: Diffuse
draws:
  - primitive: trianglestrip
    vertices:
      format: [POSITION, COLOR0]
      data:
        - [-0.5,  0.5, 0.25, 0xffffffff]
        - [ 0.5,  0.5, 0.25, 0xffffffff]
        - [-0.5, -0.5, 0.25, 0xffffffff]
        - [ 0.5, -0.5, 0.25, 0xffffffff]
