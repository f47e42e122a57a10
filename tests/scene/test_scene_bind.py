"""Uniform binding: semantic (case-insensitive, all variants), then initializer, then --set over both."""

import numpy as np
import pytest

from ffpipe.diagnostics import Source, UsageError
from ffpipe.ir.module import Effect, Parameter, ParamRef, Pass
from ffpipe.ir.nodes import UNIFORM, Program, Var
from ffpipe.ir.types import FLOAT, FLOAT3, FLOAT4, FLOAT4X4, Type
from ffpipe.scene.bind import bind_pass
from ffpipe.scene.camera import SceneMatrices
from ffpipe.scene.semantics import SceneContext

FLOAT3X3 = Type("float", (3, 3))

# A world matrix whose inverse is known by hand: scale x by 2, then translate by (1, 2, 3).
WORLD = np.array([[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1, 2, 3, 1]], dtype=np.float32)
WORLD_INV = np.array([[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [-0.5, -2, -3, 1]], dtype=np.float32)
# View: a pure translation by (0, 0, 5) (camera at (0, 0, -5)); projection: some fixed numbers.
VIEW = np.eye(4, dtype=np.float32)
VIEW[3, 2] = 5.0
PROJ = np.array([[1.5, 0, 0, 0], [0, 2, 0, 0], [0, 0, 1.001, 1], [0, 0, -0.1, 0]], dtype=np.float32)
CTX = SceneContext(SceneMatrices(WORLD, VIEW, PROJ), time=2.5)


def _effect(*params):
    return Effect(Source("t.fx", ""), parameters={p.name: p for p in params})


def _pass(*uniforms, constants=None):
    vs = Program("vertex", "vs", uniforms=list(uniforms))
    return Pass("P0", vertex=vs, fragment=Program("fragment", "fs"), constants=constants or {})


def _u(name, type_, semantic=None):
    return Var(name, type_, UNIFORM, semantic)


def _bind(params, uniforms, sets=None, constants=None):
    return bind_pass(_effect(*params), _pass(*uniforms, constants=constants), CTX, sets)


def test_matrix_semantics_compose_in_row_vector_order():
    params = [Parameter("Wvp", FLOAT4X4, "WorldViewProjection"), Parameter("Vp", FLOAT4X4, "VIEWPROJ"),
              Parameter("Wv", FLOAT4X4, "worldview")]
    out = _bind(params, [_u(p.name, p.type) for p in params])
    np.testing.assert_allclose(out["Wvp"], WORLD @ VIEW @ PROJ, rtol=1e-6)
    np.testing.assert_allclose(out["Vp"], VIEW @ PROJ, rtol=1e-6)
    np.testing.assert_allclose(out["Wv"], WORLD @ VIEW, rtol=1e-6)
    assert all(v.dtype == np.float32 for v in out.values())


@pytest.mark.parametrize("semantic", ["WORLDVIEWPROJ", "worldviewprojection", "WorldViewProj",
                                      "WORLDVIEWPROJECTION0"])
def test_worldviewproj_spellings_bind_the_same_matrix(semantic):
    out = _bind([Parameter("M", FLOAT4X4, semantic)], [_u("M", FLOAT4X4)])
    np.testing.assert_allclose(out["M"], WORLD @ VIEW @ PROJ, rtol=1e-6)


@pytest.mark.parametrize("semantic, expected", [
    ("WORLDINVERSE", WORLD_INV), ("WorldI", WORLD_INV),
    ("WORLDTRANSPOSE", WORLD.T), ("WorldT", WORLD.T),
    ("WORLDINVERSETRANSPOSE", WORLD_INV.T), ("WorldIT", WORLD_INV.T),
    ("ViewI", np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, -5, 1]])),
])
def test_inverse_and_transpose_variants(semantic, expected):
    out = _bind([Parameter("M", FLOAT4X4, semantic)], [_u("M", FLOAT4X4)])
    np.testing.assert_allclose(out["M"], expected, atol=1e-6)


def test_float3x3_takes_the_upper_left_block():
    out = _bind([Parameter("N", FLOAT3X3, "WorldIT")], [_u("N", FLOAT3X3)])
    np.testing.assert_allclose(out["N"], np.diag([0.5, 1, 1]), atol=1e-6)


def test_camera_position_is_the_world_space_eye_and_a_float3_takes_xyz():
    params = [Parameter("Eye", FLOAT3, "CAMERAPOSITION"), Parameter("Eye4", FLOAT4, "ViewPosition")]
    out = _bind(params, [_u("Eye", FLOAT3), _u("Eye4", FLOAT4)])
    np.testing.assert_allclose(out["Eye"], [0, 0, -5], atol=1e-6)
    np.testing.assert_allclose(out["Eye4"], [0, 0, -5, 1], atol=1e-6)
    assert out["Eye"].shape == (3,)


def test_time_binds_the_frame_time():
    out = _bind([Parameter("T", FLOAT, "TIME")], [_u("T", FLOAT)])
    assert out["T"].shape == () and float(out["T"]) == 2.5


def test_semantic_wins_over_initializer():
    out = _bind([Parameter("W", FLOAT4X4, "WORLD", value=tuple(np.eye(4).ravel()))], [_u("W", FLOAT4X4)])
    np.testing.assert_allclose(out["W"], WORLD)


def test_initializer_binds_a_parameter_without_semantic_or_with_an_unknown_one():
    params = [Parameter("L", FLOAT3, value=(1.0, 0.0, -1.0)),
              Parameter("K", FLOAT, "MYSEMANTIC", value=(0.5,))]
    out = _bind(params, [_u("L", FLOAT3), _u("K", FLOAT)])
    np.testing.assert_allclose(out["L"], [1, 0, -1])
    assert float(out["K"]) == 0.5


def test_set_wins_over_semantic_and_initializer():
    params = [Parameter("L", FLOAT3, value=(1.0, 0.0, -1.0)), Parameter("W", FLOAT4X4, "WORLD")]
    sets = {"L": "0.7071,0,-0.7071", "W": ",".join(["2"] * 16)}
    out = _bind(params, [_u("L", FLOAT3), _u("W", FLOAT4X4)], sets)
    np.testing.assert_allclose(out["L"], [0.7071, 0, -0.7071], rtol=1e-6)
    np.testing.assert_allclose(out["W"], np.full((4, 4), 2.0))


def test_unbound_parameter_error_names_it_and_says_how_to_bind_it():
    with pytest.raises(UsageError) as info:
        _bind([Parameter("Tint", FLOAT4)], [_u("Tint", FLOAT4)])
    text = info.value.render()
    assert "'Tint'" in text and "--set Tint=" in text and "semantic" in text


def test_unknown_semantic_without_initializer_says_the_semantic_is_not_bound():
    with pytest.raises(UsageError, match="'WORLDVIEWPROJECTON' is not one ffpipe binds"):
        _bind([Parameter("M", FLOAT4X4, "WORLDVIEWPROJECTON")], [_u("M", FLOAT4X4)])


def test_set_of_an_unknown_parameter_suggests_the_nearest():
    with pytest.raises(UsageError, match="did you mean 'LightDir'"):
        _bind([Parameter("LightDir", FLOAT3, value=(0.0, 0.0, 1.0))], [_u("LightDir", FLOAT3)],
              {"LightDr": "1,0,0"})


def test_internal_constants_bind_from_tuples_and_param_refs():
    params = [Parameter("Factor", FLOAT4, value=(0.25, 0.5, 0.75, 1.0))]
    constants = {"ffp_tfactor": (1.0, 0.0, 0.0, 1.0), "ffp_ref": ParamRef("Factor")}
    out = _bind(params, [_u("ffp_tfactor", FLOAT4), _u("ffp_ref", FLOAT4)], constants=constants)
    np.testing.assert_allclose(out["ffp_tfactor"], [1, 0, 0, 1])
    np.testing.assert_allclose(out["ffp_ref"], [0.25, 0.5, 0.75, 1])
    out = _bind(params, [_u("ffp_ref", FLOAT4)], {"Factor": "0xFF000000"}, constants=constants)
    np.testing.assert_allclose(out["ffp_ref"], [0, 0, 0, 1])  # --set reaches a constant through its ParamRef


def test_internal_uniform_with_a_semantic_binds_from_the_scene():
    out = _bind([], [_u("ffp_worldviewproj", FLOAT4X4, "WORLDVIEWPROJECTION0")])
    np.testing.assert_allclose(out["ffp_worldviewproj"], WORLD @ VIEW @ PROJ, rtol=1e-6)


# ---- uniform arrays: initializer and --set fill elements in order


def test_array_initializer_fills_elements_in_order():
    from ffpipe.ir.types import array

    c = array(FLOAT4, 2)
    out = _bind([Parameter("C", c, value=(1, 2, 3, 4, 5, 6, 7, 8))], [_u("C", c)])
    assert out["C"].shape == (2, 4) and out["C"].tolist() == [[1, 2, 3, 4], [5, 6, 7, 8]]


def test_array_of_matrices_from_set_takes_rows_element_after_element():
    from ffpipe.ir.types import array

    bones = array(Type("float", (2, 2)), 2)
    out = _bind([Parameter("B", bones)], [_u("B", bones)], sets={"B": "1,2,3,4,5,6,7,8"})
    assert out["B"].tolist() == [[[1, 2], [3, 4]], [[5, 6], [7, 8]]]


def test_array_set_with_the_wrong_count_names_the_count():
    from ffpipe.ir.types import array

    c = array(FLOAT4, 2)
    with pytest.raises(UsageError, match=r"a float4\[2\] takes 8 number\(s\) \(element after element"):
        _bind([Parameter("C", c)], [_u("C", c)], sets={"C": "1,2,3,4"})
    with pytest.raises(UsageError, match="got 1$"):  # a D3DCOLOR is one number here, not a colour
        _bind([Parameter("C", c)], [_u("C", c)], sets={"C": "0xff00ff00"})


def test_viewportpixelsize_is_the_frame_size_in_pixels():
    ctx = SceneContext(SceneMatrices(), viewport=(640, 480))
    p = Parameter("Vp", Type("float", (2,)), "ViewportPixelSize")
    out = bind_pass(_effect(p), _pass(_u("Vp", Type("float", (2,)))), ctx)
    np.testing.assert_array_equal(out["Vp"], [640.0, 480.0])
