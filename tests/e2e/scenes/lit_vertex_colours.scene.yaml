# The same lit device state over two vertex formats: each draw is lowered for the elements its vertices
# carry. DiffuseMaterialSource is COLOR1 (D3D9's default): the left quad has no colour, so the material's
# diffuse is used; the right quad's COLOR0 (green) is the diffuse reflectance instead.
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
        - [-0.9, 0.5, 0.5,  0, 0, -1]
        - [-0.1, 0.5, 0.5,  0, 0, -1]
        - [-0.9, -0.5, 0.5,  0, 0, -1]
        - [-0.1, -0.5, 0.5,  0, 0, -1]
  - primitive: trianglestrip
    vertices:
      format: [POSITION, NORMAL, COLOR0]
      data:
        - [0.1, 0.5, 0.5,  0, 0, -1,  0xff00ff00]
        - [0.9, 0.5, 0.5,  0, 0, -1,  0xff00ff00]
        - [0.1, -0.5, 0.5,  0, 0, -1,  0xff00ff00]
        - [0.9, -0.5, 0.5,  0, 0, -1,  0xff00ff00]
