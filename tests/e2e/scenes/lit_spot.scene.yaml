# A spot light on the axis in front of a quad, pointing at it; every corner lies between the inner (Theta)
# and outer (Phi) cones, at the same angle, so the falloff gives one colour at every vertex.
size: [640, 480]
clear: 0xff000000
device:
  Lighting: true
  MaterialDiffuse: [1, 1, 1, 1]
  LightType[0]: Spot
  LightPosition[0]: [0, 0, -2]
  LightDirection[0]: [0, 0, 1]
  LightDiffuse[0]: [1, 0.5, 1, 1]
  LightRange[0]: 100
  LightAttenuation0[0]: 1
  LightTheta[0]: 0.5
  LightPhi[0]: 1.2
  LightFalloff[0]: 1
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
        - [-1,  1, 0.5,  0, 0, -1]
        - [ 1,  1, 0.5,  0, 0, -1]
        - [-1, -1, 0.5,  0, 0, -1]
        - [ 1, -1, 0.5,  0, 0, -1]
