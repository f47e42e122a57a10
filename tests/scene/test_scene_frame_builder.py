"""build_frame: mesh + camera + every pass bound, and the user mistakes it turns into UsageErrors."""

import numpy as np
import pytest

from ffpipe.diagnostics import Diagnostics, UsageError
from ffpipe.ffp.device import DEFAULT_DEVICE, lower_technique
from ffpipe.frame import Geometry
from ffpipe.load import load_text
from ffpipe.scene.bind import UniformBinder
from ffpipe.scene.camera import SceneMatrices
from ffpipe.scene.frame_builder import bind_draw, build_frame, with_default_elements
from ffpipe.scene.semantics import SceneContext

EFFECT = """
float4x4 Wvp : WORLDVIEWPROJECTION;
float3 Light = {1, 0, -1};
float4 vs(float4 p : POSITION) : POSITION { return mul(p, Wvp) + float4(Light, 0) * 0; }
float4 vs_uv(float4 p : POSITION, float2 uv : TEXCOORD1) : POSITION { return mul(p, Wvp) + uv.xyxy * 0; }
technique Main {
    pass P0 { VertexShader = compile vs_2_0 vs(); TextureFactor = 0xffffffff;
              ColorOp[0] = SelectArg1; ColorArg1[0] = TFactor; }
    pass P1 { TextureFactor = 0x80808080; }
}
technique Other { pass P1 { VertexShader = compile vs_2_0 vs(); ColorOp[0] = SelectArg1; ColorArg1[0] = TFactor; } }
technique Uv { pass P { VertexShader = compile vs_2_0 vs_uv(); } }
"""


def _effect():
    return load_text(EFFECT, "e.fx")


def test_frame_has_one_bound_draw_pass_per_pass():
    frame = build_frame(_effect(), "Main", "quad", (8, 4), {"Light": "0,1,0"}, pixel_center="gl",
                        clear_color=(0.1, 0.2, 0.3, 1.0))
    assert frame.size == (8, 4) and frame.pixel_center == "gl" and frame.clear_color == (0.1, 0.2, 0.3, 1.0)
    assert [d.pass_.name for d in frame.draws[0].passes] == ["P0", "P1"]
    np.testing.assert_array_equal(frame.draws[0].passes[0].uniforms["Wvp"], np.eye(4))  # the quad's identity camera
    # P1 sets TextureFactor 0x80808080 and inherits P0's stage states and vertex shader: 128/255 per channel
    np.testing.assert_array_equal(frame.draws[0].passes[1].uniforms["ffp_tfactor"], [np.float32(128 / 255)] * 4)
    np.testing.assert_array_equal(frame.draws[0].passes[1].uniforms["Light"], [0, 1, 0])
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


def test_an_element_the_mesh_lacks_reads_zero_zero_zero_one():
    # The quad has no TEXCOORD1: the vertex program reads the default (0, 0, 0, 1), cut to its float2.
    frame = build_frame(_effect(), "Uv", "quad", (4, 4))
    np.testing.assert_array_equal(frame.draws[0].geometry.attributes["TEXCOORD1"], [[0, 0]] * 4)


def test_a_mesh_without_a_position_is_a_usage_error():
    effect = _effect()
    passes = lower_technique(effect, effect.techniques[0], DEFAULT_DEVICE, Diagnostics())
    geometry = Geometry({"NORMAL0": np.zeros((3, 3), np.float32)}, np.array([[0, 1, 2]], np.int32))
    with pytest.raises(UsageError, match="pass 'P0' reads POSITION0, which the vertices lack"):
        bind_draw(effect, passes, geometry, UniformBinder(effect, SceneContext(SceneMatrices())), None,
                  "the vertices")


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
    effect = load_text("float4 vs(float4 p : POSITION, float4 c : COLOR0) : POSITION { return p * c; }"
                       "technique T { pass P { VertexShader = compile vs_2_0 vs(); } }", "c.fx")
    geometry = Geometry({"POSITION0": np.zeros((3, 4), np.float32)}, np.array([[0, 1, 2]], np.int32))
    assert geometry.vertex_count == 3
    colors = with_default_elements(geometry, effect.techniques[0].passes).attributes["COLOR0"]
    np.testing.assert_array_equal(colors, np.ones((3, 4)))
    assert "COLOR0" not in geometry.attributes  # the mesh itself is unchanged
