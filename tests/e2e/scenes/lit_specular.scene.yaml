# Specular from a directional light shining straight at the quad, with a non-local viewer (V = (0, 0, -1)):
# the half vector is the normal, so N.H = 1 and the specular is the light's times the material's. The
# specular colour is added after the texture stages.
size: [640, 480]
clear: 0xff000000
device:
  Lighting: true
  SpecularEnable: true
  LocalViewer: false
  MaterialDiffuse: [0.2, 0.2, 0.2, 1]
  MaterialSpecular: [0.2, 0.4, 0.6, 1]
  MaterialPower: 10
  LightType[0]: Directional
  LightDirection[0]: [0, 0, 1]
  LightDiffuse[0]: [1, 1, 1, 1]
  LightSpecular[0]: [1, 1, 1, 1]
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
