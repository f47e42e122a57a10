"""After the last stage: specular add, fog, alpha test."""

from __future__ import annotations

import numpy as np
import pytest
from ffp_kit import b255, hlsl_vertex, lower, run_fragment

from ffpipe.ir.nodes import Discard
from ffpipe.ir.types import FLOAT2, FLOAT4

D = b255(18, 230, 88, 89)
S = b255(200, 40, 100, 77)
SELECT_DIFFUSE = {"ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "DIFFUSE",
                  "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "DIFFUSE"}


def run(states, **inputs):
    effect, p, diags = lower(states, vertex=inputs.pop("vertex", "hlsl"))
    out, killed = run_fragment(effect, p, {}, {"COLOR0": D, "COLOR1": S, **inputs})
    return out, killed, diags


def test_specular_enable_adds_specular_rgb() -> None:
    # D + S = 18+200 = 218, 230+40 = 270 -> 255, 88+100 = 188; alpha stays D.a = 89
    out, _, _ = run({**SELECT_DIFFUSE, "SpecularEnable": True})
    assert tuple(out[0]) == (218, 255, 188, 89)


def test_specular_is_off_by_default() -> None:
    out, _, _ = run(SELECT_DIFFUSE)
    assert tuple(out[0]) == (18, 230, 88, 89)


FOG = {"FogEnable": True, "FogColor": (0.2, 0.4, 0.6, 1.0)}  # bytes 51, 102, 153


def test_fog_blends_towards_the_fog_colour_by_the_fog_factor() -> None:
    # f = 0.25: rgb = f*colour + (1-f)*fog = 0.25*18 + 0.75*51 = 42.75, 0.25*230 + 0.75*102 = 134,
    # 0.25*88 + 0.75*153 = 136.75 (the reverse blend would give 26.25, ...); alpha untouched.
    out, _, _ = run({**SELECT_DIFFUSE, **FOG}, FOG0=np.array([0.25], np.float32))
    assert tuple(out[0]) == (43, 134, 137, 89)


def test_fog_applies_after_the_clamped_specular_add() -> None:
    # sat(D + S) = 218, 255, 188; fog: 0.25*218 + 38.25 = 92.75, 0.25*255 + 76.5 = 140.25 (an unclamped
    # 270 would give 144), 0.25*188 + 114.75 = 161.75
    out, _, _ = run({**SELECT_DIFFUSE, **FOG, "SpecularEnable": True}, FOG0=np.array([0.25], np.float32))
    assert tuple(out[0]) == (93, 140, 162, 89)


def test_fog_without_a_fog0_output_uses_factor_one_and_warns() -> None:
    vs = hlsl_vertex({"POSITION0": FLOAT4, "COLOR0": FLOAT4, "TEXCOORD0": FLOAT2})
    out, _, diags = run({**SELECT_DIFFUSE, **FOG}, vertex=vs)
    assert tuple(out[0]) == (18, 230, 88, 89)
    assert any("FOG0" in w for w in diags.warnings)


# Five pixels with diffuse alpha 33, 34, 35, 34.4 and 34.6 (bytes); AlphaRef = 34. The test compares
# round(alpha * 255): 34.4 -> 34 and 34.6 -> 35.
ALPHAS = np.array([33, 34, 35, 34.4, 34.6], np.float32) / np.float32(255)


@pytest.mark.parametrize(("func", "killed"), [
    ("NEVER", [1, 1, 1, 1, 1]),
    ("LESS", [0, 1, 1, 1, 1]),
    ("EQUAL", [1, 0, 1, 0, 1]),
    ("LESSEQUAL", [0, 0, 1, 0, 1]),
    ("GREATER", [1, 1, 0, 1, 0]),
    ("NOTEQUAL", [0, 1, 0, 1, 0]),
    ("GREATEREQUAL", [1, 0, 0, 0, 0]),
])
def test_alpha_test_discards_failing_pixels(func: str, killed: list[int]) -> None:
    diffuse = np.tile(D, (5, 1))
    diffuse[:, 3] = ALPHAS
    states = {**SELECT_DIFFUSE, "AlphaTestEnable": True, "AlphaFunc": func, "AlphaRef": 34}
    effect, p, _ = lower(states)
    _, got = run_fragment(effect, p, {}, {"COLOR0": diffuse})
    assert got is not None
    assert got.tolist() == [bool(k) for k in killed]


def test_alpha_test_always_and_disabled_emit_no_discard() -> None:
    for states in ({**SELECT_DIFFUSE, "AlphaTestEnable": True, "AlphaFunc": "ALWAYS"},
                   {**SELECT_DIFFUSE, "AlphaFunc": "NEVER"}):
        _, p, _ = lower(states)
        assert not any(isinstance(s, Discard) for s in p.fragment.body)


def test_alpha_ref_is_a_uniform_so_programs_are_shared_across_values() -> None:
    _, p, _ = lower({**SELECT_DIFFUSE, "AlphaTestEnable": True, "AlphaFunc": "LESS", "AlphaRef": 0x80})
    assert p.constants["ffp_alpharef"] == (128.0,)


def test_table_fog_under_a_vertex_shader_fogs_by_the_pixel_w() -> None:
    # D3D9 computes table fog per pixel even with a vertex shader: the vertex program's copy hands its
    # POSITION w on (the scene's perspective camera), and the fragment program fogs by it, not by FOG0.
    # LINEAR, start 0, end 1: w = 0.75 gives f = 0.25, the same bytes as the FOG0 test above:
    # 0.25*18 + 0.75*51 = 42.75 -> 43, 0.25*230 + 0.75*102 = 134, 0.25*88 + 0.75*153 = 136.75 -> 137.
    out, _, diags = run({**SELECT_DIFFUSE, **FOG, "FogTableMode": "LINEAR"}, FOG0=np.array([0.9], np.float32),
                        FOGDEPTH0=np.array([0.75], np.float32))
    assert tuple(out[0]) == (43, 134, 137, 89)
    assert not any("FogTableMode" in w for w in diags.warnings)
