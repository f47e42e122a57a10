# Three pre-transformed quads in draw order: red at depth 0.3, then green at depth 0.6 overlapping it (the
# depth test, LessEqual, keeps red where they overlap), then blue at 0.9 with the depth test switched off by
# the draw's states, which stay set for the fourth draw (white at 0.95, over everything).
size: [640, 480]
clear: 0xff000000
device:
  ColorOp[0]: SelectArg1
  ColorArg1[0]: Diffuse
  AlphaOp[0]: SelectArg1
  AlphaArg1[0]: Diffuse
draws:
  - primitive: trianglestrip
    vertices:
      format: [POSITIONT, COLOR0]
      data: [[100, 100, 0.3, 1, 0xffff0000], [400, 100, 0.3, 1, 0xffff0000],
             [100, 300, 0.3, 1, 0xffff0000], [400, 300, 0.3, 1, 0xffff0000]]
  - primitive: trianglestrip
    vertices:
      format: [POSITIONT, COLOR0]
      data: [[200, 150, 0.6, 1, 0xff00ff00], [500, 150, 0.6, 1, 0xff00ff00],
             [200, 350, 0.6, 1, 0xff00ff00], [500, 350, 0.6, 1, 0xff00ff00]]
  - states: {ZEnable: false}
    primitive: trianglestrip
    vertices:
      format: [POSITIONT, COLOR0]
      data: [[450, 250, 0.9, 1, 0xff0000ff], [600, 250, 0.9, 1, 0xff0000ff],
             [450, 400, 0.9, 1, 0xff0000ff], [600, 400, 0.9, 1, 0xff0000ff]]
  - primitive: trianglelist
    vertices:
      format: [POSITIONT, COLOR0]
      data: [[0, 0, 0.95, 1, 0xffffffff], [60, 0, 0.95, 1, 0xffffffff], [0, 60, 0.95, 1, 0xffffffff]]
