# The demo's final figure as a scene: velvet.fx's SteelVelvet on the torus, with the camera and world
# transform written out (the same ones `ffpipe render effects/velvet.fx --mesh torus` uses at 512x512).
#   ffpipe render --scene effects/velvet.scene.yaml -o final.png
size: [512, 512]
clear: [0.09, 0.09, 0.11, 1]
# D3DXMatrixLookAtLH from 4.48 units in front (3.2 x the torus's bounding radius 1.4), 45-degree field of
# view; near and far scaled with the distance.
camera: {eye: [0, 0, -4.48], at: [0, 0, 0], up: [0, 1, 0], fov: 45, near: 0.14, far: 140}
device:
  # D3DXMatrixRotationX(-60 degrees): the torus tilts its top toward the camera to show the hole.
  WorldTransform[0]: [1, 0, 0, 0,
                      0, 0.5, -0.8660254, 0,
                      0, 0.8660254, 0.5, 0,
                      0, 0, 0, 1]
draws:
  - effect: velvet.fx
    technique: SteelVelvet
    mesh: torus
