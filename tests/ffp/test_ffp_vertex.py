"""The fixed-function vertex program (VertexShader = NULL) and the vertex epilogue every pass gets."""

from __future__ import annotations

import numpy as np
from ffp_kit import hlsl_vertex, lower, make_pass

from ffpipe.back.numpy import evaluate
from ffpipe.diagnostics import Diagnostics
from ffpipe.ffp import lower_pass
from ffpipe.ir.module import ParamRef
from ffpipe.ir.nodes import OUTPUT, UNIFORM, VERTEX, Assign, Const, Program, Var
from ffpipe.ir.types import FLOAT2, FLOAT4

# A world-view-projection that scales by (2, 3, 4) and translates by (1, 2, 3) (D3DX rows: translation in row 3).
WVP = np.array([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [1, 2, 3, 1]], np.float32)
# World-view: translate by (0, 0, 5), so the eye sees the origin 5 units ahead (down +z).
WV = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 5, 1]], np.float32)
SELECT_TEX = {"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "AlphaOp[0]": "SELECTARG1",
              "Lighting": False}


def run_vertex(p, inputs, uniforms=None):
    u = {"ffp_worldviewproj": WVP, "ffp_worldview": WV, "ffp_worldviewit": WV, **(uniforms or {})}
    needed = {v.name: u[v.name] if v.name in u else np.array(p.constants[v.name], np.float32)
              for v in p.vertex.uniforms}
    return evaluate(p.vertex, {k: np.atleast_2d(np.asarray(v, np.float32)) for k, v in inputs.items()},
                    needed).outputs


def test_position_is_transformed_by_the_worldviewprojection_uniform() -> None:
    _, p, _ = lower(SELECT_TEX, vertex=None)
    wvp = next(v for v in p.vertex.uniforms if v.name == "ffp_worldviewproj")
    assert wvp.semantic == "WORLDVIEWPROJECTION"
    out = run_vertex(p, {"POSITION0": [1.0, 1.0, 1.0, 1.0], "TEXCOORD0": [0.25, 0.75]})
    # (1, 1, 1, 1) * WVP = (2 + 1, 3 + 2, 4 + 3, 1)
    np.testing.assert_allclose(out["POSITION0"][0], [3, 5, 7, 1])
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.25, 0.75])


def test_texcoordindex_passes_the_named_mesh_coordinate_to_the_stage() -> None:
    _, p, _ = lower({**SELECT_TEX, "TexCoordIndex[0]": 1}, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "TEXCOORD0": [0.1, 0.2], "TEXCOORD1": [0.3, 0.4]})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.3, 0.4])
    assert p.fragment.input("TEXCOORD0") is not None


def test_camera_space_position_normal_and_reflection() -> None:
    # Vertex at the origin with normal (0, 0, -1), facing the eye: P_eye = (0, 0, 5), N_eye = (0, 0, -1),
    # reflect(normalize(P_eye), N_eye) = (0, 0, 1) - 2*(-1)*(0, 0, -1) = (0, 0, -1).
    states = {**SELECT_TEX, "Texture[1]": ParamRef("T1"), "Texture[2]": ParamRef("T2"),
              "TexCoordIndex[0]": "CAMERASPACEPOSITION",
              "ColorOp[1]": "MODULATE", "TexCoordIndex[1]": "CAMERASPACENORMAL",
              "ColorOp[2]": "MODULATE", "TexCoordIndex[2]": "CAMERASPACEREFLECTIONVECTOR"}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "NORMAL0": [0, 0, -1]})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0, 0, 5, 1])
    np.testing.assert_allclose(out["TEXCOORD1"][0], [0, 0, -1, 1])
    np.testing.assert_allclose(out["TEXCOORD2"][0], [0, 0, -1, 1])


def test_spheremap_centre_maps_to_the_middle_of_the_texture_and_warns() -> None:
    # r = (0, 0, -1) as above: m = 2*|r - (0, 0, 1)| = 4, (u, v) = r.xy / m + 0.5 = (0.5, 0.5)
    _, p, diags = lower({**SELECT_TEX, "TexCoordIndex[0]": "SPHEREMAP"}, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "NORMAL0": [0, 0, -1]})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.5, 0.5, 0, 1])
    assert any("SPHEREMAP" in w for w in diags.warnings)


def test_linear_vertex_fog_from_eye_depth() -> None:
    # d = P_eye.z = 5: f = (end - d) / (end - start) = (10 - 5) / (10 - 2) = 0.625
    states = {**SELECT_TEX, "FogEnable": True, "FogVertexMode": "LINEAR", "FogStart": 2.0, "FogEnd": 10.0}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1]})
    np.testing.assert_allclose(out["FOG0"][0], 0.625)
    assert p.fragment.input("FOG0") is not None


def test_lighting_true_warns_that_it_is_treated_as_false() -> None:
    _, _, diags = lower({"Texture[0]": ParamRef("T0")}, vertex=None)
    assert any("Lighting" in w for w in diags.warnings)


def test_vertex_colours_pass_through_when_the_mesh_has_them() -> None:
    effect, p = make_pass({**SELECT_TEX, "ColorArg1[0]": "DIFFUSE"}, vertex=None)
    lower_pass(effect, p, Diagnostics(), vertex_attributes={"POSITION0", "COLOR0"})
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "COLOR0": [0.2, 1.5, -0.5, 1]})
    np.testing.assert_allclose(out["COLOR0"][0], [0.2, 1.0, 0.0, 1.0])  # clamped by the epilogue


# -- the epilogue ---------------------------------------------------------------------------------------------

def vertex_writing_colour(value: tuple[float, ...]) -> Program:
    pos = Var("pos", FLOAT4, OUTPUT, "POSITION0")
    col = Var("col", FLOAT4, OUTPUT, "COLOR0")
    tc = Var("tc", FLOAT2, OUTPUT, "TEXCOORD0")
    return Program(VERTEX, "vs", outputs=[pos, col, tc],
                   body=[Assign(pos, Const(FLOAT4, (0, 0, 0, 1))), Assign(col, Const(FLOAT4, value)),
                         Assign(tc, Const(FLOAT2, (0, 0)))])


def test_epilogue_clamps_the_vertex_colour_outputs() -> None:
    vs = vertex_writing_colour((1.5, -0.5, 0.25, 2.0))
    _, p, _ = lower({"Texture[0]": ParamRef("T0"), "ColorArg2[0]": "DIFFUSE"}, vertex=vs)
    out = evaluate(p.vertex, {}, {}).outputs
    np.testing.assert_allclose(out["COLOR0"][0], [1.0, 0.0, 0.25, 1.0])


def test_epilogue_supplies_missing_diffuse_and_specular() -> None:
    vs = hlsl_vertex({"POSITION0": FLOAT4, "TEXCOORD0": FLOAT2})
    states = {"Texture[0]": ParamRef("T0"), "ColorOp[0]": "ADD", "ColorArg1[0]": "DIFFUSE",
              "ColorArg2[0]": "SPECULAR"}
    _, p, _ = lower(states, vertex=vs)
    out = evaluate(p.vertex, {}, {}).outputs
    np.testing.assert_allclose(out["COLOR0"][0], [1, 1, 1, 1])
    np.testing.assert_allclose(out["COLOR1"][0], [0, 0, 0, 1])


def test_epilogue_adds_no_colour_the_fragment_does_not_read() -> None:
    vs = hlsl_vertex({"POSITION0": FLOAT4, "TEXCOORD0": FLOAT2})
    _, p, _ = lower({"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "AlphaOp[0]": "SELECTARG1"},
                    vertex=vs)
    assert p.vertex.output("COLOR0") is None and p.vertex.output("COLOR1") is None


def test_a_vertex_program_shared_by_two_passes_is_not_changed() -> None:
    vs = vertex_writing_colour((0.5, 0.5, 0.5, 1.0))
    body, outputs = list(vs.body), list(vs.outputs)
    effect, p1 = make_pass({"Texture[0]": ParamRef("T0"), "ColorArg2[0]": "DIFFUSE"}, vertex=vs)
    _, p2 = make_pass({"Texture[0]": ParamRef("T0"), "ColorOp[0]": "ADD", "ColorArg2[0]": "SPECULAR"},
                      vertex=vs, effect=effect)
    for p in (p1, p2):
        lower_pass(effect, p, Diagnostics())
    assert vs.body == body and vs.outputs == outputs
    assert p1.vertex is not vs and p2.vertex is not vs
    assert p1.vertex.output("COLOR1") is None and p2.vertex.output("COLOR1") is not None


def test_epilogue_is_applied_once_when_lowering_again() -> None:
    vs = vertex_writing_colour((0.5, 0.5, 0.5, 1.0))
    effect, p = make_pass({"Texture[0]": ParamRef("T0"), "ColorArg2[0]": "DIFFUSE"}, vertex=vs)
    lower_pass(effect, p, Diagnostics())
    n = len(p.vertex.body)
    lower_pass(effect, p, Diagnostics())
    assert len(p.vertex.body) == n
    writes = [s for s in p.vertex.body if isinstance(s, Assign) and s.target.semantic == "COLOR0"]
    assert len(writes) == 2  # the program's own write and one clamp


def test_fixed_vertex_matrices_bind_by_semantic() -> None:
    _, p, _ = lower({**SELECT_TEX, "TexCoordIndex[0]": "CAMERASPACENORMAL"}, vertex=None)
    sem = {v.name: v.semantic for v in p.vertex.uniforms if v.kind == UNIFORM}
    assert sem == {"ffp_worldviewproj": "WORLDVIEWPROJECTION", "ffp_worldviewit": "WORLDVIEWINVERSETRANSPOSE"}


def test_exp_and_exp2_vertex_fog() -> None:
    # d = 5, density 0.1: EXP exp(-0.5) = 0.606531, EXP2 exp(-0.25) = 0.778801
    for mode, f in (("EXP", 0.606531), ("EXP2", 0.778801)):
        states = {**SELECT_TEX, "FogEnable": True, "FogVertexMode": mode, "FogDensity": 0.1}
        _, p, _ = lower(states, vertex=None)
        out = run_vertex(p, {"POSITION0": [0, 0, 0, 1]})
        np.testing.assert_allclose(out["FOG0"][0], f, rtol=1e-5)
