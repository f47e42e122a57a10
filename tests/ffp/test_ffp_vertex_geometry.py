"""Pre-transformed vertices, vertex blending, tweening, user clip planes and point sizes of the
fixed-function vertex stage, each expected value worked by hand (the kit's camera: World = identity,
View = translate (0, 0, 5), World * View * Projection = scale (2, 3, 4) then translate (1, 2, 3); so
Projection maps an eye point (x, y, z) to (2x + 1, 3y + 2, 4z - 17, 1))."""

from __future__ import annotations

import numpy as np
import pytest
from ffp_kit import hlsl_vertex, lower, run_fragment, run_vertex

from ffpipe.frame import DrawPass, Frame, Geometry
from ffpipe.ir.module import ParamRef
from ffpipe.ir.nodes import OUTPUT, VERTEX, Assign, Const, Program, Var
from ffpipe.ir.types import FLOAT4
from ffpipe.load import load_text
from ffpipe.raster import InterpBackend
from ffpipe.scene.bind import UniformBinder
from ffpipe.scene.camera import SceneMatrices
from ffpipe.scene.frame_builder import build_frame
from ffpipe.scene.semantics import SceneContext
from tests.environment import require_gl

SHOW = {"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "DIFFUSE",
        "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "DIFFUSE", "Lighting": False}


def translate(x: float, y: float, z: float) -> tuple[float, ...]:
    return (1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, x, y, z, 1.0)


# -- pre-transformed vertices ----------------------------------------------------------------------------------

VIEWPORT = {"ffp_viewport": np.array([8.0, 4.0], np.float32)}


@pytest.mark.parametrize(("rhw", "clip"), [
    # (x, y) = (2, 1) in an 8x4 viewport: ndc = (2*2/8 - 1, 1 - 2*1/4) = (-0.5, 0.5); rhw 0.25: w = 4,
    # clip = (-0.5*4, 0.5*4, 0.5*4, 4) = (-2, 2, 2, 4).
    (0.25, [-2, 2, 2, 4]),
    # rhw 0, negative or NaN: w = 1 (ffpipe's choice): clip = (-0.5, 0.5, 0.5, 1).
    (0.0, [-0.5, 0.5, 0.5, 1]), (-1.0, [-0.5, 0.5, 0.5, 1]), (float("nan"), [-0.5, 0.5, 0.5, 1]),
])
def test_pretransformed_position(rhw: float, clip: list[float]) -> None:
    _, p, _ = lower({**SHOW, "Lighting": True, "FVF": "XYZRHW | DIFFUSE"}, vertex=None)
    out = run_vertex(p, {"POSITIONT0": [2, 1, 0.5, rhw], "COLOR0": [0.2, 0.4, 0.6, 1]}, VIEWPORT)
    np.testing.assert_allclose(out["POSITION0"][0], clip, rtol=1e-6)
    # Not lit, though Lighting is TRUE: the vertex diffuse passes through.
    np.testing.assert_allclose(out["COLOR0"][0], [0.2, 0.4, 0.6, 1])


def test_pretransformed_rectangle_covers_d3d9_pixel_centres_on_both_back_ends() -> None:
    # A rectangle from window (2, 2) to (6, 6): D3D9 covers the pixels whose centres (integers) lie inside
    # with the top-left rule, x and y in 2..5: 16 pixels, and nothing else.
    effect = load_text("technique T { pass P { Lighting = FALSE; FVF = XYZRHW | DIFFUSE; CullMode = None;"
                       " ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse; } }", "rhw.fx")
    pass_ = effect.techniques[0].passes[0]
    pos = np.array([[2, 2, 0.5, 1], [6, 2, 0.5, 1], [6, 6, 0.5, 1], [2, 6, 0.5, 1]], np.float32)
    geometry = Geometry({"POSITIONT0": pos, "COLOR0": np.ones((4, 4), np.float32)},
                        np.array([[0, 1, 2], [0, 2, 3]], np.int32))
    uniforms = UniformBinder(effect, SceneContext(SceneMatrices(), viewport=(8, 8))).pass_(pass_)
    frame = Frame.single((8, 8), geometry, [DrawPass(pass_, uniforms, {})])
    expected = np.zeros((8, 8), bool)
    expected[2:6, 2:6] = True
    images = [InterpBackend().render(frame)]
    require_gl()
    from ffpipe.gpu import GpuBackend

    images.append(GpuBackend().render(frame))
    for image in images:
        np.testing.assert_array_equal(image[..., 0] == 255, expected)


# -- vertex blending and tweening ----------------------------------------------------------------------------

def test_one_weight_blends_two_world_matrices() -> None:
    # World0 = translate (1, 0, 0), World1 = translate (0, 2, 0), weight 0.25 (the last one 0.75): the
    # origin goes to 0.25*(1, 0, 0) + 0.75*(0, 2, 0) = (0.25, 1.5, 0), eye (0.25, 1.5, 5), clip
    # (2*0.25 + 1, 3*1.5 + 2, 4*5 - 17, 1) = (1.5, 6.5, 3, 1).
    states = {**SHOW, "VertexBlend": "1WEIGHTS", "WorldTransform[0]": translate(1, 0, 0),
              "WorldTransform[1]": translate(0, 2, 0)}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "BLENDWEIGHT0": [0.25, 0, 0, 0]})
    np.testing.assert_allclose(out["POSITION0"][0], [1.5, 6.5, 3, 1], rtol=1e-6)


def test_three_weights_blend_four_world_matrices() -> None:
    # Weights 0.1, 0.2, 0.3 and 1 - 0.6 = 0.4 over translate x, y, z by 1 and World3 unset (identity):
    # (0.1, 0.2, 0.3), eye (0.1, 0.2, 5.3), clip (1.2, 2.6, 21.2 - 17, 1) = (1.2, 2.6, 4.2, 1).
    states = {**SHOW, "VertexBlend": "3WEIGHTS", "WorldTransform[0]": translate(1, 0, 0),
              "WorldTransform[1]": translate(0, 1, 0), "WorldTransform[2]": translate(0, 0, 1)}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "BLENDWEIGHT0": [0.1, 0.2, 0.3, 0]})
    np.testing.assert_allclose(out["POSITION0"][0], [1.2, 2.6, 4.2, 1], rtol=1e-5)


def test_indexed_blending_picks_world_matrices_by_blendindices() -> None:
    # Indices (3, 7): World3 = translate (0, 0, 1), World7 is set by no state (identity); weight 0.5:
    # (0, 0, 0.5), eye (0, 0, 5.5), clip (1, 2, 22 - 17, 1) = (1, 2, 5, 1). World0 (translate x) is not
    # picked.
    states = {**SHOW, "VertexBlend": "1WEIGHTS", "IndexedVertexBlendEnable": True,
              "WorldTransform[0]": translate(1, 0, 0), "WorldTransform[3]": translate(0, 0, 1)}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "BLENDWEIGHT0": [0.5, 0, 0, 0],
                         "BLENDINDICES0": [3, 7, 0, 0]})
    np.testing.assert_allclose(out["POSITION0"][0], [1, 2, 5, 1], rtol=1e-6)


def test_blended_normals() -> None:
    # World0 = scale (2, 1, 1): its normal matrix scales x by 0.5; World1 = identity; weight 0.5:
    # N = (1, 0, 0) -> 0.5*(0.5, 0, 0) + 0.5*(1, 0, 0) = (0.75, 0, 0) (CAMERASPACENORMAL shows it).
    states = {**SHOW, "ColorArg1[0]": "TEXTURE", "TexCoordIndex[0]": "CAMERASPACENORMAL",
              "VertexBlend": "1WEIGHTS", "WorldTransform[0]": (2.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0),
              "WorldTransform[1]": translate(0, 0, 0)}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "NORMAL0": [1, 0, 0], "BLENDWEIGHT0": [0.5, 0, 0, 0]})
    np.testing.assert_allclose(out["TEXCOORD0"][0], [0.75, 0, 0, 1], rtol=1e-6)


def test_tweening_blends_position0_and_position1() -> None:
    # TweenFactor 0.25: (0, 0, 0) + 0.25 * ((4, 0, 0) - (0, 0, 0)) = (1, 0, 0); * WVP = (2 + 1, 2, 3, 1).
    _, p, _ = lower({**SHOW, "VertexBlend": "TWEENING", "TweenFactor": 0.25}, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "POSITION1": [4, 0, 0, 1]})
    np.testing.assert_allclose(out["POSITION0"][0], [3, 2, 3, 1])


# -- user clip planes ------------------------------------------------------------------------------------------

@pytest.mark.parametrize(("world", "distance"), [
    # ClipPlane[0] = (0, 0, 1, -1): world z - 1. The origin: -1 (its eye z, 5, would give 4); world
    # (0, 0, 3): 2.
    ((0, 0, 0), -1.0), ((0, 0, 3), 2.0)])
def test_clip_plane_distance_is_taken_in_world_space(world, distance: float) -> None:
    _, p, _ = lower({**SHOW, "ClipPlaneEnable": "CLIPPLANE0", "ClipPlane[0]": (0.0, 0.0, 1.0, -1.0)}, vertex=None)
    out = run_vertex(p, {"POSITION0": [*world, 1]})
    np.testing.assert_allclose(out["CLIPDISTANCE0"][0], distance, rtol=1e-6)


def test_fragment_discards_where_the_clip_distance_is_negative() -> None:
    effect, p, _ = lower({**SHOW, "ClipPlaneEnable": 1, "ClipPlane[0]": (1.0, 0.0, 0.0, 0.0)}, vertex=None)
    _, killed = run_fragment(effect, p, inputs={"COLOR0": [1, 1, 1, 1], "CLIPDISTANCE0": [[-0.1], [0.1]]})
    assert list(killed) == [True, False]


def test_clip_planes_under_a_vertex_shader_are_in_clip_space() -> None:
    # The shader writes POSITION (0.5, 0, 0, 1); ClipPlane[1] = (1, 0, 0, -0.25): 0.5 - 0.25 = 0.25.
    pos = Var("o_pos", FLOAT4, OUTPUT, "POSITION0")
    col = Var("o_col", FLOAT4, OUTPUT, "COLOR0")
    vs = Program(VERTEX, "vs", outputs=[pos, col], body=[Assign(pos, Const(FLOAT4, (0.5, 0, 0, 1))),
                                                         Assign(col, Const(FLOAT4, (1, 1, 1, 1)))])
    _, p, _ = lower({**SHOW, "ClipPlaneEnable": 2, "ClipPlane[1]": (1.0, 0.0, 0.0, -0.25)}, vertex=vs)
    np.testing.assert_allclose(run_vertex(p, {})["CLIPDISTANCE1"][0], 0.25)
    assert hlsl_vertex().output("CLIPDISTANCE1") is None  # the shader itself is not changed


def test_clip_plane_on_the_quad_on_both_back_ends() -> None:
    # The quad spans world x in [-1, 1] over 8 columns: column i's centre is at x = 2i/8 - 1. The plane
    # (1, 0, 0, 0.1) keeps x >= -0.1: columns 4..7 (x = 0 ... 0.75), not column 3 (x = -0.25).
    effect = load_text("technique T { pass P { Lighting = FALSE; ClipPlaneEnable = 1;"
                       " ClipPlane[0] = float4(1, 0, 0, 0.1); ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse; } }",
                       "clip.fx")
    frame = build_frame(effect, None, "quad", (8, 8))
    images = [InterpBackend().render(frame)]
    require_gl()
    from ffpipe.gpu import GpuBackend

    images.append(GpuBackend().render(frame))
    expected = np.zeros((8, 8), bool)
    expected[:, 4:] = True
    for image in images:
        np.testing.assert_array_equal(image[..., 0] == 255, expected)


# -- point size ------------------------------------------------------------------------------------------------

def test_point_scale() -> None:
    # PointSize 2, A = B = 0, C = 1: 2 * H * sqrt(1 / d^2) = 2 * 100 / 5 = 40 at the origin (eye distance 5).
    states = {**SHOW, "PointScaleEnable": True, "PointSize": 2.0, "PointScale_A": 0.0, "PointScale_C": 1.0}
    _, p, _ = lower(states, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1]}, {"ffp_viewport": np.array([100.0, 100.0], np.float32)})
    np.testing.assert_allclose(out["PSIZE0"][0], 40.0, rtol=1e-6)


def test_the_vertex_psize_is_used_when_the_vertices_carry_one() -> None:
    _, p, _ = lower({**SHOW, "FVF": "XYZ | PSIZE | DIFFUSE"}, vertex=None)
    out = run_vertex(p, {"POSITION0": [0, 0, 0, 1], "PSIZE0": [7.0], "COLOR0": [1, 1, 1, 1]})
    np.testing.assert_allclose(out["PSIZE0"][0], 7.0)
    _, q, _ = lower(SHOW, vertex=None)
    assert q.vertex.output("PSIZE0") is None  # the render state's PointSize applies


def test_table_fog_under_a_vertex_shader_reads_its_position_w_or_z() -> None:
    # The shader writes POSITION (0.5, 0, 0.25, 2): table fog's depth is w = 2 with the scene's (perspective)
    # camera, z = 0.25 when ProjectionTransform is orthogonal (last column (0, 0, 0, 1)).
    pos = Var("o_pos", FLOAT4, OUTPUT, "POSITION0")
    vs = Program(VERTEX, "vs", outputs=[pos], body=[Assign(pos, Const(FLOAT4, (0.5, 0, 0.25, 2)))])
    fog = {**SHOW, "FogEnable": True, "FogTableMode": "EXP"}
    _, p, diags = lower(fog, vertex=vs)
    np.testing.assert_allclose(run_vertex(p, {})["FOGDEPTH0"][0], 2.0)
    assert p.fragment.input("FOGDEPTH0") is not None and not diags.warnings
    _, q, _ = lower({**fog, "ProjectionTransform": (1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0)},
                    vertex=vs)
    np.testing.assert_allclose(run_vertex(q, {})["FOGDEPTH0"][0], 0.25)
