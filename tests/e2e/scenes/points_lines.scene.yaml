# Points and lines from pre-transformed vertices: a point list (PointSize 1 and 4) and a line strip along
# a pixel row, unlit, drawn without an effect.
size: [640, 480]
clear: 0xff000000
device:
  ColorOp[0]: SelectArg1
  ColorArg1[0]: Diffuse
  AlphaOp[0]: SelectArg1
  AlphaArg1[0]: Diffuse
draws:
  - primitive: pointlist
    vertices:
      format: [POSITIONT, COLOR0]
      data: [[100, 100, 0.5, 1, 0xffff0000], [200, 100, 0.5, 1, 0xff00ff00]]
  - primitive: pointlist
    states: {PointSize: 4}
    vertices:
      format: [POSITIONT, COLOR0]
      data: [[300, 100, 0.5, 1, 0xff0000ff]]
  - primitive: linestrip
    states: {PointSize: 1}
    vertices:
      format: [POSITIONT, COLOR0]
      data: [[50, 200, 0.5, 1, 0xffffffff], [250, 200, 0.5, 1, 0xffffffff], [250, 300, 0.5, 1, 0xffffffff]]
