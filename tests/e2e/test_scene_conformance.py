"""D3D9 conformance in the style of a driver test: scene files (tests/e2e/scenes) draw quads with chosen
colours, normals and states into a 640x480 target, and chosen pixels must hold bytes worked out by hand from
the D3D9 formulas, on both back ends.

A colour c in [0, 1] is stored as round(c * 255). Every expected value is worked below from the scene's
numbers; the scenes keep each lit or fogged value the same at every vertex, so interpolation cannot move it.
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
import pytest

from ffpipe import api
from ffpipe.diagnostics import Diagnostics
from ffpipe.scene.model import Scene
from tests.environment import require_gl

SCENES = Path(__file__).parent / "scenes"
BLACK = (0, 0, 0, 255)


def byte(c: float) -> int:
    return int(math.floor(c * 255 + 0.5))


# Spot light (lit_spot.scene.yaml): light at (0, 0, -2) pointing +z; a corner (+-1, +-1, 0.5) is at
# D = (-+1, -+1, -2.5) from the surface to the light, |D| = sqrt(1 + 1 + 6.25) = sqrt(8.25) = 2.8723, so
# L = D / |D| and rho = dot(-L, direction) = 2.5 / 2.8723 = 0.87039. cos(Theta / 2) = cos(0.25) = 0.96891,
# cos(Phi / 2) = cos(0.6) = 0.82534: rho lies between, so with Falloff 1,
# spot = (0.87039 - 0.82534) / (0.96891 - 0.82534) = 0.31379. N = (0, 0, -1): N.L = 2.5 / 2.8723 = 0.87039,
# atten = 1 / Attenuation0 = 1, diffuse = Ld * N.L * spot = Ld * 0.27312: bytes round(69.65) = 70 and, for
# the green 0.5, round(34.82) = 35.
_RHO = 2.5 / math.sqrt(8.25)
_SPOT = (_RHO - math.cos(0.6)) / (math.cos(0.25) - math.cos(0.6))
SPOT = (byte(_RHO * _SPOT), byte(0.5 * _RHO * _SPOT), byte(_RHO * _SPOT), 255)

# (scene file, [(x, y), expected RGBA bytes] ...)
CASES = {
    # Stage 0 MODULATE(Diffuse, TFactor): diffuse 0xff336699 = (51, 102, 153, 255) / 255, TFactor 0x80 = 128:
    # 51 * 128 / 255 = 25.6 -> 26, 102 * 128 / 255 = 51.2 -> 51, 153 * 128 / 255 = 76.8 -> 77; alpha selects
    # the diffuse 255. POSITIONT pixels 100..300: D3D9 covers pixel centres x, y in [100, 300), so (100, 100)
    # and (299, 299) are inside and (300, 300), (300, 200) outside.
    "pretransformed_stages": [((200, 200), (26, 51, 77, 255)), ((100, 100), (26, 51, 77, 255)),
                              ((299, 299), (26, 51, 77, 255)), ((300, 300), BLACK), ((300, 200), BLACK),
                              ((99, 200), BLACK)],
    # Red (depth 0.3) over x 100..400, y 100..300; green (0.6) over 200..500, 150..350 fails LessEqual where
    # red is; blue (ZEnable off by the draw's states) over 450..600, 250..400 covers green; the white triangle
    # (0, 0), (60, 0), (0, 60) at 0.95 still has the depth test off (the state persists): over the clear.
    "depth_test": [((150, 120), (255, 0, 0, 255)), ((300, 200), (255, 0, 0, 255)),
                   ((450, 200), (0, 255, 0, 255)), ((300, 320), (0, 255, 0, 255)),
                   ((500, 300), (0, 0, 255, 255)), ((590, 390), (0, 0, 255, 255)),
                   ((10, 10), (255, 255, 255, 255)), ((620, 460), BLACK)],
    # The device's 2x2 texture, point-sampled over the full screen: uv = pixel / size, so each quarter of the
    # screen shows one texel: red, green / blue, white with alpha 128.
    "device_texture": [((160, 120), (255, 0, 0, 255)), ((480, 120), (0, 255, 0, 255)),
                       ((160, 360), (0, 0, 255, 255)), ((480, 360), (255, 255, 255, 128))],
    # The effect's quad (x 100..300) shows its TextureFactor 0xff00ff00; the next quad (x 350..550), drawn
    # without an effect, shows its diffuse 0xff0000ff: the effect's ColorArg1/TextureFactor did not persist.
    "effect_states": [((200, 200), (0, 255, 0, 255)), ((450, 200), (0, 0, 255, 255)), ((320, 200), BLACK)],
    # Points cover the PointSize x PointSize pixels around their position: size 1 at (100, 100) is that pixel
    # alone; size 4 at (300, 100) covers [298, 302) in x and y. Lines follow the diamond-exit rule: the strip's
    # row segment (50, 200) -> (250, 200) covers x 50..249 of row 200 (the end pixel is left to the next
    # segment), the column segment (250, 200) -> (250, 300) covers y 200..299 of column 250.
    "points_lines": [((100, 100), (255, 0, 0, 255)), ((101, 100), BLACK), ((99, 100), BLACK), ((100, 101), BLACK),
                     ((200, 100), (0, 255, 0, 255)), ((298, 98), (0, 0, 255, 255)), ((301, 101), (0, 0, 255, 255)),
                     ((302, 100), BLACK), ((297, 100), BLACK), ((300, 102), BLACK),
                     ((50, 200), (255, 255, 255, 255)), ((249, 200), (255, 255, 255, 255)),
                     ((250, 200), (255, 255, 255, 255)), ((49, 200), BLACK), ((150, 201), BLACK), ((150, 199), BLACK),
                     ((250, 299), (255, 255, 255, 255)), ((250, 300), BLACK), ((251, 250), BLACK)],
    # Directional light along +z onto a quad whose normal is (0, 0, -1): L = -direction, N.L = 1. No vertex
    # colour, so the material: diffuse = Ma * Ambient + Md * Ld * N.L = 32/255 + (0.4, 0.2, 0.6):
    # 32 + 102 = 134, 32 + 51 = 83, 32 + 153 = 185; alpha Md.a = 1. The quad covers clip x, y in [-0.5, 0.5),
    # pixels 160..480 by 120..360.
    "lit_directional": [((320, 240), (134, 83, 185, 255)), ((165, 125), (134, 83, 185, 255)),
                        ((150, 240), BLACK)],
    # Point light at (0, 0, -1); corner (+-1, +-1, 0.5): D = (-+1, -+1, -1.5), d^2 = 4.25, atten = 1 / d
    # (Attenuation1 = 1), N.L = 1.5 / d, so diffuse = Md * 1.5 / 4.25 = Md * 0.352941 and
    # 255 * 1.5 / 4.25 = 90 exactly: (90, 0.6 * 90, 0.2 * 90) = (90, 54, 18). d = 2.06 < Range 10.
    # The left quad (pixels x 32..288) has no colour: as lit_directional, (134, 83, 185). The right quad
    # (x 352..608) carries COLOR0 = green: Md = (0, 1, 0, 1), so diffuse = 32/255 + (0, 1, 0) ->
    # (32, 255 saturated, 32), alpha Md.a = 255.
    "lit_vertex_colours": [((160, 240), (134, 83, 185, 255)), ((480, 240), (32, 255, 32, 255)),
                           ((320, 240), BLACK)],
    "lit_point": [((320, 240), (90, 54, 18, 255)), ((5, 5), (90, 54, 18, 255)), ((634, 474), (90, 54, 18, 255))],
    "lit_spot": [((320, 240), SPOT), ((10, 470), SPOT)],
    # Specular, non-local viewer: V = (0, 0, -1), L = (0, 0, -1), H = (0, 0, -1), N.H = 1, 1^10 = 1:
    # specular = Ms * Ls = (0.2, 0.4, 0.6) -> (51, 102, 153); diffuse Md * N.L = 0.2 -> 51; the sum after the
    # stages: (102, 153, 204), alpha 255.
    "lit_specular": [((320, 240), (102, 153, 204, 255)), ((150, 240), BLACK)],
    # Linear vertex fog: d = eye z = 0.25, f = (1 - 0.25) / (1 - 0) = 0.75; lerp(FogColor, white, f) =
    # 0.75 * 1 + 0.25 * FogColor: red and green 0.75 -> round(191.25) = 191, blue 0.75 + 0.25 = 1 -> 255.
    "fog_linear": [((320, 240), (191, 191, 255, 255)), ((150, 240), BLACK)],
}


@functools.cache
def _frame_options(name: str) -> api.RenderOptions:
    diagnostics = Diagnostics(strict=True)  # nothing in these scenes may depend on an unemulated state
    return api.RenderOptions(scene=Scene.load(SCENES / f"{name}.scene.yaml", diagnostics=diagnostics))


@functools.cache
def _image(name: str, backend: str) -> np.ndarray:
    return api.render(None, _frame_options(name), backend, diagnostics=Diagnostics(strict=True))


@pytest.mark.parametrize("backend", ["interp", "gpu"])
@pytest.mark.parametrize("name", sorted(CASES))
def test_probed_pixels(name, backend):
    if backend == "gpu":
        require_gl()
    image = _image(name, backend)
    assert image.shape == (480, 640, 4)
    got = {xy: tuple(int(c) for c in image[xy[1], xy[0]]) for xy, _ in CASES[name]}
    assert got == dict(CASES[name])


def test_every_scene_file_has_probes():
    assert sorted(p.name.removesuffix(".scene.yaml") for p in SCENES.glob("*.scene.yaml")) == sorted(CASES)
