"""Texture coordinates of a stage: TexCoordIndex, TextureTransformFlags COUNTn / PROJECTED."""

from __future__ import annotations

import numpy as np
import pytest
from ffp_kit import SOURCE, Recorder, hlsl_vertex, lower, make_pass, run_fragment, run_vertex

from ffpipe.diagnostics import Diagnostics
from ffpipe.ffp import lower_pass
from ffpipe.ir.module import Effect, Parameter, ParamRef
from ffpipe.ir.types import FLOAT2, FLOAT3, FLOAT4, FLOAT4X4

SELECT_TEX = {"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "AlphaOp[0]": "SELECTARG1"}
COORDS = {"TEXCOORD0": [0.1, 0.1], "TEXCOORD1": [0.2, 0.9], "TEXCOORD2": [0.3, 0.7]}
# Row vector * M: u' = 2u + 0.1 (row 2 carries the translation of a 2D coordinate, padded (u, v, 1, 0)),
# v' = 3v + 0.2, the third column gives 2 (the divisor for COUNT3 | PROJECTED).
MATRIX = (2.0, 0.0, 0.0, 0.0,
          0.0, 3.0, 0.0, 0.0,
          0.1, 0.2, 2.0, 0.0,
          0.0, 0.0, 0.0, 1.0)
IDENTITY = tuple(float(i == j) for i in range(4) for j in range(4))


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


def test_count2_matrix_is_applied_in_the_fixed_vertex_stage_not_the_fragment() -> None:
    # Mesh TEXCOORD2 = (0.3, 0.7): (0.3, 0.7, 1, 0) * M = (0.6 + 0.1, 2.1 + 0.2) = (0.7, 2.3); padding with
    # (.., 0, 1) would give (0.6, 2.1).
    states = {**SELECT_TEX, "TexCoordIndex[0]": 2, "TextureTransformFlags[0]": "COUNT2",
              "TextureTransform[0]": MATRIX}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], **COORDS})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.7, 2.3], rtol=1e-6)
    assert p.vertex.uniforms and any(u.name == "ffp_textransform0" for u in p.vertex.uniforms)
    assert not any(u.name == "ffp_textransform0" for u in p.fragment.uniforms)
    # The fragment samples the vertex output as it is: COORDS' TEXCOORD0 (0.1, 0.1), not times M again.
    coord, mode = sampled(states, vertex=None)
    assert mode == "plain"
    np.testing.assert_allclose(coord, [0.1, 0.1])


def test_count3_projected_with_the_fixed_vertex_stage_divides_by_the_third_component() -> None:
    # Vertex: (0.3, 0.7, 1, 0) * M = (0.7, 2.3, 2) (float3); fragment: Sample 'proj' with (x, y, 0, z).
    states = {**SELECT_TEX, "TexCoordIndex[0]": 2, "TextureTransformFlags[0]": "COUNT3 | PROJECTED",
              "TextureTransform[0]": MATRIX}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], **COORDS})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.7, 2.3, 2.0], rtol=1e-6)
    rec = Recorder(lambda c, m: np.zeros((c.shape[0], 4)))
    effect, p, _ = lower(states, vertex=None)
    run_fragment(effect, p, {0: rec}, {"TEXCOORD0": [0.7, 2.3, 2.0]})
    coord, mode = rec.calls[0]
    assert mode == "proj"
    np.testing.assert_allclose(coord[0], [0.7, 2.3, 0.0, 2.0], rtol=1e-6)


def test_generated_coordinate_is_padded_with_w_one_before_the_matrix() -> None:
    # CAMERASPACEPOSITION of the origin is (0, 0, 5, 1) (WV translates by 5 in z). M scales by 0.1 and row 3
    # translates by (0.5, 0.25, 0): (0, 0, 5, 1) * M = (0.5, 0.25, 0.5).
    m = (0.1, 0, 0, 0, 0, 0.1, 0, 0, 0, 0, 0.1, 0, 0.5, 0.25, 0, 1)
    _, p, _ = lower({**SELECT_TEX, "TexCoordIndex[0]": "CAMERASPACEPOSITION",
                     "TextureTransformFlags[0]": "COUNT3", "TextureTransform[0]": m}, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1]})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.5, 0.25, 0.5], rtol=1e-6)


def test_count1_applies_no_matrix() -> None:
    _, p, _ = lower({**SELECT_TEX, "TexCoordIndex[0]": 2, "TextureTransformFlags[0]": "COUNT1",
                     "TextureTransform[0]": MATRIX}, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], **COORDS})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.3, 0.7])


def test_texture_transform_is_a_vertex_uniform_that_may_name_a_parameter() -> None:
    _, p, _ = lower({**SELECT_TEX, "TextureTransformFlags[0]": "COUNT2", "TextureTransform[0]": ParamRef("M")},
                    vertex=None)
    assert p.constants["ffp_textransform0"] == ParamRef("M")
    _, p, _ = lower({**SELECT_TEX, "TextureTransformFlags[0]": "COUNT2"}, vertex=None)
    assert p.constants["ffp_textransform0"] == tuple(float(i == j) for i in range(4) for j in range(4))


# -- under a vertex shader: no matrix; PROJECTED divides by the component COUNTn names -----------------------

def test_vertex_shader_ignores_the_matrix_and_warns() -> None:
    states = {**SELECT_TEX, "TexCoordIndex[0]": 2, "TextureTransformFlags[0]": "COUNT2",
              "TextureTransform[0]": MATRIX}
    coord, mode = sampled(states)
    assert mode == "plain"
    np.testing.assert_allclose(coord, [0.3, 0.7])  # as the vertex shader wrote it
    _, p, diags = lower(states)
    assert "ffp_textransform0" not in p.constants
    assert any("TextureTransform[0] is ignored under a vertex shader" in w for w in diags.warnings)


def test_vertex_shader_with_an_identity_transform_does_not_warn() -> None:
    effect = Effect(SOURCE)
    effect.parameters["I"] = Parameter("I", FLOAT4X4, value=IDENTITY)
    effect.parameters["Unset"] = Parameter("Unset", FLOAT4X4)
    for matrix, warns in ((None, False), (IDENTITY, False), (ParamRef("I"), False), (ParamRef("Unset"), True)):
        states = {**SELECT_TEX, "TextureTransformFlags[0]": "COUNT3"}
        if matrix is not None:
            states["TextureTransform[0]"] = matrix
        effect_, p = make_pass(states, effect=effect)
        diags = Diagnostics()
        lower_pass(effect_, p, diags)
        assert any("ignored under a vertex shader" in w for w in diags.warnings) == warns, matrix


VS4 = hlsl_vertex({"POSITION0": FLOAT4, "TEXCOORD0": FLOAT4})
T4 = [0.4, 0.6, 0.5, 2.0]


@pytest.mark.parametrize(("flags", "coord"), [
    ("COUNT3 | PROJECTED", [0.4, 0.6, 0.0, 0.5]),  # divides by .z = 0.5
    ("COUNT4 | PROJECTED", [0.4, 0.6, 0.0, 2.0]),  # divides by .w = 2
    ("COUNT2 | PROJECTED", [0.4, 0.6, 0.0, 0.6]),  # divides by .y = 0.6
    ("PROJECTED", [0.4, 0.6, 0.0, 2.0]),           # no count: the last component written (.w)
])
def test_vertex_shader_projected_divides_by_the_counted_component(flags: str, coord: list[float]) -> None:
    rec = Recorder(lambda c, m: np.zeros((c.shape[0], 4)))
    effect, p, _ = lower({**SELECT_TEX, "TextureTransformFlags[0]": flags}, vertex=VS4)
    run_fragment(effect, p, {0: rec}, {"TEXCOORD0": T4})
    got, mode = rec.calls[0]
    assert mode == "proj"
    np.testing.assert_allclose(got[0], coord)


def test_projected_without_count_divides_by_the_last_component_of_a_float3() -> None:
    vs = hlsl_vertex({"POSITION0": FLOAT4, "TEXCOORD0": FLOAT3})
    rec = Recorder(lambda c, m: np.zeros((c.shape[0], 4)))
    effect, p, _ = lower({**SELECT_TEX, "TextureTransformFlags[0]": "PROJECTED"}, vertex=vs)
    run_fragment(effect, p, {0: rec}, {"TEXCOORD0": [0.4, 0.6, 0.5]})
    np.testing.assert_allclose(rec.calls[0][0][0], [0.4, 0.6, 0.0, 0.5])


def test_projected_by_a_component_the_vertex_shader_does_not_write_warns_and_does_not_project() -> None:
    rec = Recorder(lambda c, m: np.zeros((c.shape[0], 4)))
    effect, p, diags = lower({**SELECT_TEX, "TextureTransformFlags[0]": "COUNT3 | PROJECTED"})  # float2
    run_fragment(effect, p, {0: rec}, COORDS)
    coord, mode = rec.calls[0]
    assert mode == "plain"
    np.testing.assert_allclose(coord[0], [0.1, 0.1])
    assert any("divides by .z" in w and "ffpipe does not project" in w for w in diags.warnings)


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
