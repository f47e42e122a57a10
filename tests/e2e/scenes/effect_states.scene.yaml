# An effect's pass states last only for its draw: the first quad's effect selects a green texture factor;
# the second quad, drawn without an effect, shows the device's stage setup (its blue diffuse colour), as
# D3DX restores the device state when the effect ends.
size: [640, 480]
clear: 0xff000000
device:
  ColorOp[0]: SelectArg1
  ColorArg1[0]: Diffuse
  AlphaOp[0]: SelectArg1
  AlphaArg1[0]: Diffuse
draws:
  - effect: tfactor.fx
    primitive: trianglestrip
    vertices:
      format: [POSITIONT, COLOR0]
      data: [[100, 100, 0.5, 1, 0xff0000ff], [300, 100, 0.5, 1, 0xff0000ff],
             [100, 300, 0.5, 1, 0xff0000ff], [300, 300, 0.5, 1, 0xff0000ff]]
  - primitive: trianglestrip
    vertices:
      format: [POSITIONT, COLOR0]
      data: [[350, 100, 0.5, 1, 0xff0000ff], [550, 100, 0.5, 1, 0xff0000ff],
             [350, 300, 0.5, 1, 0xff0000ff], [550, 300, 0.5, 1, 0xff0000ff]]
