"""Lit, fogged fixed-function frames on both back ends: the full-screen quad (clip space, identity camera,
normal (0, 0, -1) at every corner) lit so that every pixel has the same, hand-worked bytes."""

from __future__ import annotations

import math

import numpy as np

from ffpipe.load import load_text
from ffpipe.raster import InterpBackend
from ffpipe.scene.frame_builder import build_frame
from tests.environment import require_gl

SHOW = "ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse; AlphaOp[0] = SelectArg1; AlphaArg1[0] = Diffuse;"


def backends():
    yield "interp", InterpBackend()
    require_gl()
    from ffpipe.gpu import GpuBackend

    yield "gpu", GpuBackend()


def render_both(states: str) -> dict[str, np.ndarray]:
    effect = load_text(f"technique T {{ pass P {{ {SHOW} {states} }} }}", "lit.fx")
    frame = build_frame(effect, None, "quad", (8, 8))
    return {name: backend.render(frame) for name, backend in backends()}


def test_directional_light_on_both_back_ends() -> None:
    # The default light (direction (0, 0, 1)) meets the normal (0, 0, -1) head on: N.L = 1, so
    # COLOR0 = (Md.rgb, Md.a) = (0.4, 0.2, 0.8, 0.6) -> bytes (102, 51, 204, 153) on every pixel.
    images = render_both("LightEnable[0] = TRUE; DiffuseMaterialSource = Material;"
                         "MaterialDiffuse = float4(0.4, 0.2, 0.8, 0.6);")
    for image in images.values():
        assert np.all(image == [102, 51, 204, 153])


def test_point_light_with_linear_attenuation_on_both_back_ends() -> None:
    # Light at (0, 0, -1); the corners (+-1, +-1, 0.1) are all at D = (-+1, -+1, -1.1), d = sqrt(3.21) =
    # 1.791647, so every vertex (and pixel) has the same colour: atten = 1 / (0 + 1 * d) = 0.558146,
    # N.L = 1.1 / d = 0.613960, COLOR0.rgb = 0.613960 * 0.558146 = 0.342679 -> byte 87 (87.38).
    d = math.sqrt(3.21)
    byte = int(np.floor(1.1 / d / d * 255 + 0.5))
    assert byte == 87
    images = render_both("LightEnable[0] = TRUE; LightType[0] = Point; LightPosition[0] = float3(0, 0, -1);"
                         "LightRange[0] = 10; LightAttenuation1[0] = 1; DiffuseMaterialSource = Material;"
                         "MaterialDiffuse = float4(1, 1, 1, 1);")
    for image in images.values():
        assert np.all(image == [byte, byte, byte, 255])


def test_table_fog_by_the_pixel_w_on_both_back_ends() -> None:
    # Projection (x, y, 0.5 z, z): the quad at eye z = 0.1 has clip w = 0.1 (and covers the screen, x/w = 10).
    # LINEAR table fog, start 0, end 0.4: f = (0.4 - 0.1) / 0.4 = 0.75; white diffuse, fog colour black:
    # rgb = 0.75 -> byte 191 (191.25). Vertex fog EXP would give exp(-0.1) = 0.905 instead.
    images = render_both("Lighting = FALSE; FogEnable = TRUE; FogTableMode = Linear; FogVertexMode = Exp;"
                         "FogStart = 0; FogEnd = 0.4; FogColor = 0xff000000;"
                         "ProjectionTransform = float4x4(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.5, 1, 0, 0, 0, 0);")
    for image in images.values():
        assert np.all(image == [191, 191, 191, 255])
