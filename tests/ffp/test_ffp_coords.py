"""Texture coordinates of a stage: TexCoordIndex, TextureTransformFlags COUNTn / PROJECTED (spec.md 3.4)."""

from __future__ import annotations

import numpy as np
from ffp_kit import Recorder, hlsl_vertex, lower, run_fragment

from ffpipe.ir.module import ParamRef
from ffpipe.ir.types import FLOAT2, FLOAT4

SELECT_TEX = {"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "AlphaOp[0]": "SELECTARG1"}
COORDS = {"TEXCOORD0": [0.1, 0.1], "TEXCOORD1": [0.2, 0.9], "TEXCOORD2": [0.3, 0.7]}
# Row vector * M: u' = 2u + 0.1 (row 2 carries the translation of a 2D coordinate, padded (u, v, 1, 0)),
# v' = 3v + 0.2, the third column gives 2 (the divisor for COUNT3 | PROJECTED).
MATRIX = (2.0, 0.0, 0.0, 0.0,
          0.0, 3.0, 0.0, 0.0,
          0.1, 0.2, 2.0, 0.0,
          0.0, 0.0, 0.0, 1.0)


def sampled(states: dict[str, object], vertex="hlsl") -> tuple[np.ndarray, str]:
    rec = Recorder(lambda c, m: np.zeros((c.shape[0], 4)))
    effect, p, _ = lower(states, vertex=vertex)
    run_fragment(effect, p, {0: rec}, COORDS)
    coord, mode = rec.calls[0]
    return coord[0], mode


def test_texcoordindex_picks_the_vertex_texcoord() -> None:
    coord, mode = sampled({**SELECT_TEX, "TexCoordIndex[0]": 2})
    assert mode == "plain"
    np.testing.assert_allclose(coord, [0.3, 0.7])


def test_stage_coordinate_defaults_to_its_own_index() -> None:
    states = {"Texture[1]": ParamRef("T1"), "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "DIFFUSE",
              "ColorOp[1]": "SELECTARG1"}
    rec = Recorder(lambda c, m: np.zeros((c.shape[0], 4)))
    effect, p, _ = lower(states)
    run_fragment(effect, p, {1: rec}, COORDS)
    np.testing.assert_allclose(rec.calls[0][0][0], [0.2, 0.9])


def test_count2_multiplies_by_the_texture_transform() -> None:
    # (0.3, 0.7, 1, 0) * M = (0.6 + 0.1, 2.1 + 0.2) = (0.7, 2.3); padding with (.., 0, 1) would give (0.6, 2.1)
    coord, mode = sampled({**SELECT_TEX, "TexCoordIndex[0]": 2, "TextureTransformFlags[0]": "COUNT2",
                           "TextureTransform[0]": MATRIX})
    assert mode == "plain"
    np.testing.assert_allclose(coord, [0.7, 2.3], rtol=1e-6)


def test_count3_projected_divides_by_the_third_component() -> None:
    # (0.7, 2.3, 2, 0): Sample 'proj' with (x, y, 0, w = 2) -> (0.35, 1.15)
    coord, mode = sampled({**SELECT_TEX, "TexCoordIndex[0]": 2,
                           "TextureTransformFlags[0]": "COUNT3 | PROJECTED", "TextureTransform[0]": MATRIX})
    assert mode == "proj"
    np.testing.assert_allclose(coord, [0.7, 2.3, 0.0, 2.0], rtol=1e-6)


def test_count1_applies_no_matrix() -> None:
    coord, _ = sampled({**SELECT_TEX, "TexCoordIndex[0]": 2, "TextureTransformFlags[0]": "COUNT1",
                        "TextureTransform[0]": MATRIX})
    np.testing.assert_allclose(coord, [0.3, 0.7])


def test_texture_transform_is_a_uniform_that_may_name_a_parameter() -> None:
    _, p, _ = lower({**SELECT_TEX, "TextureTransformFlags[0]": "COUNT2", "TextureTransform[0]": ParamRef("M")})
    assert p.constants["ffp_textransform0"] == ParamRef("M")
    _, p, _ = lower({**SELECT_TEX, "TextureTransformFlags[0]": "COUNT2"})
    assert p.constants["ffp_textransform0"] == tuple(float(i == j) for i in range(4) for j in range(4))


def test_projected_float4_coordinate_without_count_divides_by_w() -> None:
    vs = hlsl_vertex({"POSITION0": FLOAT4, "TEXCOORD0": FLOAT4})
    rec = Recorder(lambda c, m: np.zeros((c.shape[0], 4)))
    effect, p, _ = lower({**SELECT_TEX, "TextureTransformFlags[0]": "PROJECTED"}, vertex=vs)
    run_fragment(effect, p, {0: rec}, {"TEXCOORD0": [0.4, 0.6, 0.5, 2.0]})
    coord, mode = rec.calls[0]
    assert mode == "proj"
    np.testing.assert_allclose(coord[0], [0.4, 0.6, 0.0, 2.0])


def test_a_texcoord_the_vertex_program_does_not_write_reads_zero_and_warns() -> None:
    vs = hlsl_vertex({"POSITION0": FLOAT4, "TEXCOORD0": FLOAT2})
    rec = Recorder(lambda c, m: np.zeros((c.shape[0], 4)))
    effect, p, diags = lower({**SELECT_TEX, "TexCoordIndex[0]": 3}, vertex=vs)
    run_fragment(effect, p, {0: rec}, COORDS)
    np.testing.assert_allclose(rec.calls[0][0][0], [0.0, 0.0])
    assert any("TEXCOORD3" in w for w in diags.warnings)
    assert p.fragment.input("TEXCOORD3") is None


def test_fragment_texcoord_input_takes_the_vertex_output_type() -> None:
    vs = hlsl_vertex({"POSITION0": FLOAT4, "TEXCOORD0": FLOAT4})
    _, p, _ = lower(SELECT_TEX, vertex=vs)
    assert p.fragment.input("TEXCOORD0").type == FLOAT4
