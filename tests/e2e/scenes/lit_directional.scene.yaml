# A quad facing a directional light, lit by the fixed-function vertex stage. No camera and no transforms:
# World, View and Projection are the identity, so positions are clip coordinates (the quad covers the
# middle of the target at depth 0.5). The vertices have no colour, so the material gives the reflectances.
size: [640, 480]
clear: 0xff000000
device:
  Lighting: true
  Ambient: 0xff202020
  MaterialDiffuse: [0.4, 0.2, 0.6, 1]
  MaterialAmbient: [1, 1, 1, 1]
  LightType[0]: Directional
  LightDirection[0]: [0, 0, 1]
  LightDiffuse[0]: [1, 1, 1, 1]
  LightEnable[0]: true
  ColorOp[0]: SelectArg1
  ColorArg1[0]: Diffuse
  AlphaOp[0]: SelectArg1
  AlphaArg1[0]: Diffuse
draws:
  - primitive: trianglestrip
    vertices:
      format: [POSITION, NORMAL]
      data:
        - [-0.5,  0.5, 0.5,  0, 0, -1]
        - [ 0.5,  0.5, 0.5,  0, 0, -1]
        - [-0.5, -0.5, 0.5,  0, 0, -1]
        - [ 0.5, -0.5, 0.5,  0, 0, -1]
