# The fixed-function pipeline from device state alone, with a place for an effect:
#   ffpipe render --scene effects/fixed_function.scene.yaml -o ff.png              (three draws, no effect)
#   ffpipe render effects/velvet.fx --scene effects/fixed_function.scene.yaml -o ff_velvet.png
# In the second form the right-hand sphere, which names no effect, is drawn with velvet.fx.
size: [640, 480]
clear: 0xff000000
camera: {eye: [0, 0.6, -4], at: [0, 0, 0], up: [0, 1, 0], fov: 50, near: 0.1, far: 100}
device:
  Lighting: true
  SpecularEnable: true
  ColorVertex: false           # the spheres' white vertex colours are not reflectances: use the material
  Ambient: 0xff202020
  LightType[0]: Directional
  LightDirection[0]: [-0.5, -0.6, 1]
  LightDiffuse[0]: [1, 0.95, 0.9, 1]
  LightSpecular[0]: [1, 1, 1, 1]
  LightEnable[0]: true
  MaterialDiffuse: [0.8, 0.3, 0.2, 1]
  MaterialAmbient: [0.8, 0.3, 0.2, 1]
  MaterialSpecular: [0.7, 0.7, 0.7, 1]
  MaterialPower: 24
  ColorOp[0]: SelectArg1
  ColorArg1[0]: Diffuse
  AlphaOp[0]: SelectArg1
  AlphaArg1[0]: Diffuse
draws:
  # A backdrop: pre-transformed (pixels, depth 0.999), so lighting skips it and its vertex colours show.
  - effect: null
    primitive: trianglestrip
    vertices:
      format: [POSITIONT, COLOR0]
      data:
        - [0,   0,   0.999, 1, 0xff303848]
        - [640, 0,   0.999, 1, 0xff303848]
        - [0,   480, 0.999, 1, 0xff0c0c12]
        - [640, 480, 0.999, 1, 0xff0c0c12]
  # A lit sphere on the left (the draw's WorldTransform stays set for the next draw unless it sets its own).
  - effect: null
    states:
      WorldTransform[0]: [1,0,0,0, 0,1,0,0, 0,0,1,0, -1.15,0,0,1]
    mesh: sphere
  # The command's effect when one is given, else the device state again, on the right.
  - states:
      WorldTransform[0]: [1,0,0,0, 0,1,0,0, 0,0,1,0, 1.15,0,0,1]
    mesh: sphere
