"""build_frame: mesh + camera + every pass bound, and the user mistakes it turns into UsageErrors."""

import numpy as np
import pytest

from ffpipe.diagnostics import EffectError, Source, UsageError
from ffpipe.ir.module import Effect, Parameter, Pass, Technique
from ffpipe.ir.nodes import INPUT, UNIFORM, Program, Var
from ffpipe.ir.types import FLOAT3, FLOAT4, FLOAT4X4
from ffpipe.scene.frame_builder import build_frame


def _effect(vertex_inputs=("POSITION0",), lowered=True):
    vs = Program("vertex", "vs", inputs=[Var(s.lower(), FLOAT4, INPUT, s) for s in vertex_inputs],
                 uniforms=[Var("Wvp", FLOAT4X4, UNIFORM), Var("Light", FLOAT3, UNIFORM)])
    fs = Program("fragment", "fs", uniforms=[Var("ffp_tfactor", FLOAT4, UNIFORM)])
    p0 = Pass("P0", vertex=vs, fragment=fs if lowered else None,
              constants={"ffp_tfactor": (1.0, 1.0, 1.0, 1.0)})
    p1 = Pass("P1", vertex=vs, fragment=fs, constants={"ffp_tfactor": (0.5, 0.5, 0.5, 0.5)})
    params = {"Wvp": Parameter("Wvp", FLOAT4X4, "WORLDVIEWPROJECTION"),
              "Light": Parameter("Light", FLOAT3, value=(1.0, 0.0, -1.0))}
    return Effect(Source("e.fx", ""), parameters=params,
                  techniques=[Technique("Main", [p0, p1]), Technique("Other", [p1])])


def test_frame_has_one_bound_draw_pass_per_pass():
    frame = build_frame(_effect(), "Main", "quad", (8, 4), {"Light": "0,1,0"}, pixel_center="gl",
                        clear_color=(0.1, 0.2, 0.3, 1.0))
    assert frame.size == (8, 4) and frame.pixel_center == "gl" and frame.clear_color == (0.1, 0.2, 0.3, 1.0)
    assert [d.pass_.name for d in frame.draws[0].passes] == ["P0", "P1"]
    np.testing.assert_array_equal(frame.draws[0].passes[0].uniforms["Wvp"], np.eye(4))  # the quad's identity camera
    np.testing.assert_array_equal(frame.draws[0].passes[1].uniforms["Light"], [0, 1, 0])
    np.testing.assert_array_equal(frame.draws[0].passes[1].uniforms["ffp_tfactor"], [0.5] * 4)
    assert len(frame.draws[0].geometry.indices) == 2


def test_first_technique_when_none_is_named_and_pass_subset():
    effect = _effect()
    assert [d.pass_.name for d in build_frame(effect, None, "quad", (4, 4)).draws[0].passes] == ["P0", "P1"]
    tech = effect.techniques[0]
    frame = build_frame(effect, tech, "quad", (4, 4), passes=[tech.passes[1]])
    assert [d.pass_.name for d in frame.draws[0].passes] == ["P1"]


def test_sphere_frame_binds_the_perspective_camera():
    frame = build_frame(_effect(), "Main", "sphere", (64, 32))
    wvp = frame.draws[0].passes[0].uniforms["Wvp"].astype(np.float64)
    clip = np.array([0, 0, -1, 1]) @ wvp  # the sphere's point nearest the camera: centre of the screen
    assert clip[3] == pytest.approx(2.2, rel=1e-5)  # 3.2 - 1 in front of the eye
    assert abs(clip[0]) < 1e-5 and abs(clip[1]) < 1e-5


def test_unknown_technique_lists_the_available_ones():
    with pytest.raises(UsageError, match="no technique 'Mian'; available: Main, Other"):
        build_frame(_effect(), "Mian", "quad", (4, 4))


def test_attribute_the_mesh_lacks_is_a_usage_error():
    with pytest.raises(UsageError, match="reads TEXCOORD1, which mesh 'quad' does not have"):
        build_frame(_effect(("POSITION0", "TEXCOORD1")), "Main", "quad", (4, 4))


def test_unlowered_pass_is_reported():
    with pytest.raises(EffectError, match="must be lowered"):
        build_frame(_effect(lowered=False), "Main", "quad", (4, 4))


@pytest.mark.parametrize("kwargs, message", [
    ({"pixel_center": "dx"}, "pixel centre mode"),
    ({"size": (0, 4)}, "positive"),
    ({"sets": {"Nope": "1"}}, "no parameter 'Nope'"),
    ({"textures": {"Nope": "x.png"}}, "no texture 'Nope'"),
])
def test_user_mistakes_are_usage_errors(kwargs, message):
    args = {"size": (4, 4), **kwargs}
    with pytest.raises(UsageError, match=message):
        build_frame(_effect(), "Main", "quad", **args)


def test_an_unnamed_technique_is_picked_by_its_index_label():
    effect = _effect()
    effect.techniques[1].name = ""
    frame = build_frame(effect, "technique1", "quad", (4, 4))
    assert [d.pass_.name for d in frame.draws[0].passes] == ["P1"]
    with pytest.raises(UsageError, match="no technique 'Other'; available: Main, technique1"):
        build_frame(effect, "Other", "quad", (4, 4))


def test_a_missing_diffuse_colour_is_white_for_every_vertex():
    from ffpipe.frame import Geometry
    from ffpipe.scene.frame_builder import with_default_colors

    geometry = Geometry({"POSITION0": np.zeros((3, 4), np.float32)}, np.array([[0, 1, 2]], np.int32))
    assert geometry.vertex_count == 3
    tech = _effect(("POSITION0", "COLOR0")).techniques[0]
    colors = with_default_colors(geometry, tech.passes).attributes["COLOR0"]
    np.testing.assert_array_equal(colors, np.ones((3, 4)))
    assert "COLOR0" not in geometry.attributes  # the mesh itself is unchanged
