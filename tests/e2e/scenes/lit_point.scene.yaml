# A point light in front of a quad, attenuated linearly with distance. Identity transforms: the quad's corners
# are at (+-1, +-1, 0.5), the light at (0, 0, -1); every corner is the same distance from it, so the lit
# colour is the same at every vertex and the interpolated colour is exact.
size: [640, 480]
clear: 0xff000000
device:
  Lighting: true
  MaterialDiffuse: [1, 0.6, 0.2, 1]
  LightType[0]: Point
  LightPosition[0]: [0, 0, -1]
  LightDiffuse[0]: [1, 1, 1, 1]
  LightRange[0]: 10
  LightAttenuation0[0]: 0
  LightAttenuation1[0]: 1
  LightAttenuation2[0]: 0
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
