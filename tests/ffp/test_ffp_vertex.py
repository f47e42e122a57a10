"""The fixed-function vertex program (VertexShader = NULL) and the vertex epilogue every pass gets."""

from __future__ import annotations

import numpy as np
import pytest
from ffp_kit import hlsl_vertex, lower, make_pass, run_vertex

from ffpipe.back.numpy import evaluate
from ffpipe.diagnostics import Diagnostics
from ffpipe.ffp import lower_pass
from ffpipe.ffp.host_values import MatrixProduct
from ffpipe.ir.module import ParamRef
from ffpipe.ir.nodes import FRAGMENT, INPUT, OUTPUT, VERTEX, Assign, Comment, Const, Program, Ref, Var
from ffpipe.ir.types import FLOAT2, FLOAT4

SELECT_TEX = {"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "AlphaOp[0]": "SELECTARG1"}


def test_position_is_transformed_by_the_scene_worldviewprojection_when_no_state_sets_one() -> None:
    _, p, _ = lower(SELECT_TEX, vertex=None)
    assert p.constants["ffp_worldviewproj"] == MatrixProduct(("WORLD", "VIEW", "PROJECTION"))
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
    # r = (0, 0, -1) as above: m = 2*|r - (0, 0, 1)| = 4, (u, v) = (0 / 4 + 0.5, 0.5 - 0 / 4) = (0.5, 0.5)
    _, p, diags = lower({**SELECT_TEX, "TexCoordIndex[0]": "SPHEREMAP"}, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "NORMAL0": [0, 0, -1]})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.5, 0.5, 0, 1])
    assert any("SPHEREMAP" in w and "v = 0.5 - r.y / m" in w for w in diags.warnings)
    assert any(isinstance(s, Comment) and "v = 0.5 - r.y / m" in s.text for s in p.vertex.body)


S = 1.0 / np.sqrt(2.0)


@pytest.mark.parametrize(("normal", "uv"), [
    # Eye direction E = normalize(P_eye) = (0, 0, 1). N = (0, -1, 1)/sqrt(2): dot(E, N) = 1/sqrt(2), so
    # r = E - 2 dot(E, N) N = (0, 0, 1) - (0, -1, 1) = (0, 1, 0), straight up. m = 2 sqrt(0 + 1 + 1) = 2.828427:
    # u = 0.5, v = 0.5 - 1/2.828427 = 0.146447, near the top row of the image (v grows downward).
    ((0.0, -S, S), (0.5, 0.146447)),
    # N = (0, 1, 1)/sqrt(2): r = (0, -1, 0), straight down: v = 0.5 + 0.353553 = 0.853553 (near the bottom).
    ((0.0, S, S), (0.5, 0.853553)),
    # N = (-1, 0, 1)/sqrt(2): r = (1, 0, 0), to the right: u = 0.5 + 0.353553 = 0.853553, v = 0.5.
    ((-S, 0.0, S), (0.853553, 0.5)),
])
def test_spheremap_reflection_up_samples_the_top_of_the_image(normal, uv) -> None:
    _, p, _ = lower({**SELECT_TEX, "TexCoordIndex[0]": "SPHEREMAP"}, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "NORMAL0": list(normal)})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [*uv, 0, 1], atol=1e-6)


def test_linear_vertex_fog_from_eye_depth() -> None:
    # d = P_eye.z = 5: f = (end - d) / (end - start) = (10 - 5) / (10 - 2) = 0.625
    states = {**SELECT_TEX, "FogEnable": True, "FogVertexMode": "LINEAR", "FogStart": 2.0, "FogEnd": 10.0}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1]})
    np.testing.assert_allclose(out["FOG0"][0], 0.625)
    assert p.fragment.input("FOG0") is not None


def test_default_lighting_without_lights_gives_the_emissive_and_ambient_terms_only() -> None:
    # Lighting TRUE (the default), no light enabled, material all 0, Ambient 0: COLOR0.rgb = sat(Me + Ma *
    # Ambient) = 0, alpha = Md.a = the vertex diffuse alpha (DiffuseMaterialSource COLOR1) = 0.5.
    _, p, diags = lower({"Texture[0]": ParamRef("T0"), "ColorArg2[0]": "DIFFUSE"}, vertex=None)
    assert not any("Lighting" in w for w in diags.warnings)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "NORMAL0": [0, 0, -1], "COLOR0": [0.2, 0.4, 0.6, 0.5]})
    np.testing.assert_allclose(out["COLOR0"][0], [0, 0, 0, 0.5])


def test_fixed_vertex_passes_the_mesh_diffuse_through_always() -> None:
    # No vertex_attributes, no knowledge of the mesh: COLOR0 is always read (a mesh without it gets white
    # from the frame builder).
    _, p, _ = lower({**SELECT_TEX, "ColorArg1[0]": "DIFFUSE", "Lighting": False}, vertex=None)
    assert p.vertex.input("COLOR0") is not None
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "COLOR0": [0.2, 1.5, -0.5, 1]})
    np.testing.assert_allclose(out["COLOR0"][0], [0.2, 1.0, 0.0, 1.0])  # clamped by the epilogue


def test_fixed_vertex_reads_specular_only_when_the_pixel_stage_does() -> None:
    _, p, _ = lower({**SELECT_TEX, "ColorArg1[0]": "DIFFUSE", "Lighting": False}, vertex=None)
    assert p.vertex.input("COLOR1") is None and p.fragment.input("COLOR1") is None
    for states in ({"SpecularEnable": True}, {"ColorOp[0]": "ADD", "ColorArg2[0]": "SPECULAR"},
                   {"AlphaArg1[0]": "SPECULAR"}):
        _, p, _ = lower({**SELECT_TEX, **states, "Lighting": False}, vertex=None)
        assert p.vertex.input("COLOR1") is not None and p.fragment.input("COLOR1") is not None
        out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "COLOR1": [0.25, 2.0, 0.5, 0.75]})
        np.testing.assert_allclose(out["COLOR1"][0], [0.25, 1.0, 0.5, 0.75])


def pixel_shader(inputs: dict[str, object]) -> Program:
    """A compiled pixel shader reading `inputs` (COLOR0 = its last colour input; only its interface matters)."""
    ins = [Var(f"i{k}", FLOAT4 if s.startswith("COLOR") else FLOAT2, INPUT, s) for k, s in enumerate(inputs)]
    out = Var("o", FLOAT4, OUTPUT, "COLOR0")
    return Program(FRAGMENT, "ps", inputs=ins, outputs=[out],
                   body=[Assign(out, Const(FLOAT4, (0, 0, 0, 1)))] + [Assign(out, Ref(v)) for v in ins
                                                                       if v.type == FLOAT4])


def test_fixed_vertex_feeds_a_compiled_pixel_shader_its_colours_and_coordinates() -> None:
    # The PS reads COLOR1 and TEXCOORD1: the fixed vertex stage writes COLOR1 and TEXCOORD1 from
    # TexCoordIndex[1] = 0 (the mesh's TEXCOORD0).
    ps = pixel_shader(["COLOR1", "TEXCOORD1"])
    _, p, _ = lower({"PixelShader": ps, "TexCoordIndex[1]": 0}, vertex=None)
    assert p.vertex.input("COLOR1") is not None
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "COLOR1": [0.5, 0.5, 0.5, 1], "TEXCOORD0": [0.3, 0.6]})
    np.testing.assert_allclose(out["TEXCOORD1"][0], [0.3, 0.6])
    assert "TEXCOORD0" not in out


def test_fixed_vertex_with_a_pixel_shader_that_reads_no_specular_reads_no_color1() -> None:
    _, p, _ = lower({"PixelShader": pixel_shader(["COLOR0"])}, vertex=None)
    assert p.vertex.input("COLOR0") is not None and p.vertex.input("COLOR1") is None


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


def test_fixed_vertex_matrices_default_to_the_scene_camera_products() -> None:
    _, p, _ = lower({**SELECT_TEX, "TexCoordIndex[0]": "CAMERASPACENORMAL", "Lighting": False}, vertex=None)
    assert {v.name for v in p.vertex.uniforms} == {"ffp_worldviewproj", "ffp_normalmatrix"}
    assert p.constants["ffp_normalmatrix"] == MatrixProduct(("WORLD", "VIEW"), normal_matrix=True)


def test_exp_and_exp2_vertex_fog() -> None:
    # d = 5, density 0.1: EXP exp(-0.5) = 0.606531, EXP2 exp(-0.25) = 0.778801
    for mode, f in (("EXP", 0.606531), ("EXP2", 0.778801)):
        states = {**SELECT_TEX, "FogEnable": True, "FogVertexMode": mode, "FogDensity": 0.1}
        _, p, _ = lower(states, vertex=None)
        out = run_vertex(p, {"POSITION0": [0, 0, 0, 1]})
        np.testing.assert_allclose(out["FOG0"][0], f, rtol=1e-5)
