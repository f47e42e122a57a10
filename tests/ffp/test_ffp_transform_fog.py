"""The fixed-function transforms from states (literals, parameters, the host's device state), vertex fog
(eye depth and range), table fog per pixel from the interpolated z or w, and the specular-alpha factor;
each expected value worked by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest
from ffp_kit import lower, make_pass, run_fragment, run_vertex

from ffpipe.diagnostics import Diagnostics
from ffpipe.ffp import DeviceState, lower_pass
from ffpipe.ir.module import Parameter, ParamRef, StateValue
from ffpipe.ir.types import FLOAT4X4

SHOW = {"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "DIFFUSE",
        "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "DIFFUSE", "Lighting": False}


def translate(x: float, y: float, z: float) -> tuple[float, ...]:
    return (1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, x, y, z, 1.0)


SCALE_234 = (2.0, 0, 0, 0, 0, 3.0, 0, 0, 0, 0, 4.0, 0, 0, 0, 0, 1.0)
# A perspective projection: clip = (x, y, 2z - 1, z) for an eye point (x, y, z); last column (0, 0, 1, 0).
PERSPECTIVE = (1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 2.0, 1.0, 0, 0, -1.0, 0)
# An orthogonal one: clip = (x, y, 0.1 z, 1); last column (0, 0, 0, 1).
ORTHOGONAL = (1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 0.1, 0, 0, 0, 0, 1.0)
TRANSFORMS = {"WorldTransform[0]": translate(1, 0, 0), "ViewTransform": translate(0, 0, 5),
              "ProjectionTransform": SCALE_234}


def test_transforms_from_pass_states() -> None:
    # The origin: * World = (1, 0, 0), * View = (1, 0, 5), * Projection = (2, 0, 20, 1). The input's w (0.5)
    # is ignored: the fixed-function stage uses 1.
    _, p, _ = lower({**SHOW, **TRANSFORMS}, vertex=None)
    np.testing.assert_allclose(run_vertex(p, {"POSITION0": [0, 0, 0, 0.5]})["POSITION0"][0], [2, 0, 20, 1])


def test_transforms_from_parameters_and_from_the_device_state() -> None:
    effect, p = make_pass({**SHOW, "WorldTransform[0]": ParamRef("W"), "ProjectionTransform": SCALE_234},
                          vertex=None)
    effect.parameters["W"] = Parameter("W", FLOAT4X4, value=translate(1, 0, 0))
    device = DeviceState({("ViewTransform", None): StateValue(translate(0, 0, 5))})
    lower_pass(effect, p, Diagnostics(), device)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1]}, effect=effect)
    np.testing.assert_allclose(out["POSITION0"][0], [2, 0, 20, 1])


def test_the_normal_matrix_is_the_inverse_transpose_of_world_view() -> None:
    # World = scale (2, 1, 1): inverse-transpose = scale (0.5, 1, 1): N = (1, 0, 0) -> (0.5, 0, 0), not
    # renormalised (CAMERASPACENORMAL shows it).
    states = {**SHOW, "WorldTransform[0]": (2.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0),
              "TexCoordIndex[0]": "CAMERASPACENORMAL", "ColorArg1[0]": "TEXTURE"}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "NORMAL0": [1, 0, 0]})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.5, 0, 0, 1])


# -- vertex fog -----------------------------------------------------------------------------------------------

LINEAR = {**SHOW, "FogEnable": True, "FogVertexMode": "LINEAR", "FogStart": 0.0, "FogEnd": 10.0}


@pytest.mark.parametrize(("range_fog", "factor"), [
    # World (3, 0, -1) = eye (3, 0, 4) (the kit's View moves by 5): eye z = 4 -> (10 - 4) / 10 = 0.6;
    # RangeFogEnable: |P_eye| = 5 -> 0.5.
    (False, 0.6), (True, 0.5)])
def test_vertex_fog_distance_is_eye_z_or_the_range(range_fog: bool, factor: float) -> None:
    _, p, _ = lower({**LINEAR, "RangeFogEnable": range_fog}, vertex=None)
    np.testing.assert_allclose(run_vertex(p, {"POSITION0": [3, 0, -1, 1]})["FOG0"][0], factor, rtol=1e-6)


def test_both_fog_modes_none_fog_by_the_specular_alpha() -> None:
    _, p, _ = lower({**SHOW, "FogEnable": True}, vertex=None)
    assert p.vertex.output("COLOR1") is None  # the pixel stage reads no specular; fog reads its alpha
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "COLOR0": [1, 1, 1, 1], "COLOR1": [0, 0, 0, 0.25]})
    np.testing.assert_allclose(out["FOG0"][0], 0.25)


# -- table fog --------------------------------------------------------------------------------------------------

@pytest.mark.parametrize(("projection", "depth"), [
    # The origin is at eye (0, 0, 5): PERSPECTIVE gives clip (0, 0, 9, 5): w = 5; ORTHOGONAL gives
    # clip (0, 0, 0.5, 1): z = 0.5 (then z / w = z, the depth after projection).
    (PERSPECTIVE, 5.0), (ORTHOGONAL, 0.5)])
def test_table_fog_hands_the_pixel_w_or_z_on(projection: tuple[float, ...], depth: float) -> None:
    states = {**SHOW, "FogEnable": True, "FogTableMode": "LINEAR", "FogVertexMode": "EXP",
              "RangeFogEnable": True, "ProjectionTransform": projection}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1]})
    assert "FOG0" not in out  # table fog wins over vertex fog (and ignores RangeFogEnable)
    np.testing.assert_allclose(out["FOGDEPTH0"][0], depth, rtol=1e-6)


@pytest.mark.parametrize(("mode", "factor"), [
    # The pixel's w = 5: LINEAR (10 - 5) / (10 - 2) = 0.625; EXP exp(-0.1 * 5) = 0.606531;
    # EXP2 exp(-(0.1 * 5)^2) = 0.778801.
    ("LINEAR", 0.625), ("EXP", math.exp(-0.5)), ("EXP2", math.exp(-0.25))])
def test_table_fog_factor_is_computed_per_pixel(mode: str, factor: float) -> None:
    states = {**SHOW, "FogEnable": True, "FogTableMode": mode, "FogStart": 2.0, "FogEnd": 10.0,
              "FogDensity": 0.1, "FogColor": (1.0, 0.0, 0.0, 1.0)}
    effect, p, _ = lower(states, vertex=None)
    out, _ = run_fragment(effect, p, inputs={"COLOR0": [0.0, 0.0, 1.0, 1.0], "FOGDEPTH0": [5.0]})
    # rgb = f * (0, 0, 1) + (1 - f) * (1, 0, 0); e.g. LINEAR: (0.375, 0, 0.625) -> bytes (96, 0, 159)
    expected = np.floor(np.array([1 - factor, 0.0, factor]) * 255 + 0.5)
    np.testing.assert_array_equal(out[0], [*expected, 255])
