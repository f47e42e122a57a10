"""The frame of a scene: device state across draws, effects on top of it, textures, parameters and matrices."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from ffpipe import api
from ffpipe.diagnostics import EffectError, FfpipeError, UsageError
from ffpipe.load import load_text
from ffpipe.scene.camera import look_at_lh, perspective_fov_lh
from ffpipe.scene.meshes import make_mesh, scene_for
from ffpipe.scene.scene_file import scene_from_text
from ffpipe.scene.scene_frame import CommandEffect, build_scene_frame

CULL_NONE, CULL_CW, CULL_CCW = 1, 2, 3

EFFECT = """
float4 Tint = {1, 1, 1, 1};
float4x4 W : WORLD;
float4x4 V : VIEW;
float4x4 P : PROJECTION;
float4 vs(float4 p : POSITION) : POSITION { return mul(mul(mul(p, W), V), P) * Tint.w; }
technique Culls { pass A { CullMode = None; TextureFactor = 0xff00ff00; } }
technique Shader { pass A { VertexShader = compile vs_2_0 vs(); ColorOp[0] = SelectArg1; ColorArg1[0] = TFactor; } }
"""

TRIANGLE = """
    vertices:
      format: [POSITION, COLOR0]
      data: [[-1, 1, 0.5, 0xffffffff], [1, 1, 0.5, 0xffffffff], [-1, -1, 0.5, 0xffffffff]]
"""


@pytest.fixture
def folder(tmp_path):
    (tmp_path / "e.fx").write_text(EFFECT)
    texels = np.array([[[255, 0, 0, 255], [0, 255, 0, 255]], [[0, 0, 255, 255], [255, 255, 255, 128]]], np.uint8)
    Image.fromarray(texels, "RGBA").save(tmp_path / "base.png")
    return tmp_path


def _frame(text, folder, command=None):
    return build_scene_frame(scene_from_text(text, folder / "s.yaml"), command)


def test_draw_states_persist_to_later_draws(folder):
    text = "draws:\n" + "\n".join(f"  - effect: null{TRIANGLE}{extra}" for extra in (
        "    states: {CullMode: None}\n", "", "    states: {CullMode: CW}\n", ""))
    frame = _frame(text, folder)
    assert [d.passes[0].pass_.render.cull_mode for d in frame.draws] == [CULL_NONE, CULL_NONE, CULL_CW, CULL_CW]


def test_an_effects_own_states_end_with_its_draw(folder):
    # D3DX saves the device state before an effect and restores it after: the draw after the effect's draw
    # sees D3D9's default CullMode (CCW) and TextureFactor (white), not the pass's None and green.
    text = f"device: {{Lighting: false}}\ndraws:\n  - effect: e.fx\n    technique: Culls{TRIANGLE}" \
           f"  - effect: null\n    states: {{'ColorOp[0]': SelectArg1, 'ColorArg1[0]': TFactor}}{TRIANGLE}"
    frame = _frame(text, folder)
    first, second = (d.passes[0] for d in frame.draws)
    assert first.pass_.render.cull_mode == CULL_NONE and second.pass_.render.cull_mode == CULL_CCW
    np.testing.assert_array_equal(first.uniforms.get("ffp_tfactor", [0, 1, 0, 1]), [0, 1, 0, 1])
    np.testing.assert_array_equal(second.uniforms["ffp_tfactor"], [1, 1, 1, 1])


def test_a_draw_without_an_effect_reads_textures_from_the_device(folder):
    text = f"""device:
  Lighting: false
  Texture[0]: base.png
  ColorOp[0]: SelectArg1
  MinFilter[0]: Linear
  AddressU[0]: Clamp
draws:
  - effect: null{TRIANGLE}"""
    (draw,) = _frame(text, folder).draws
    (sampler,) = draw.passes[0].samplers.values()
    np.testing.assert_array_equal(sampler.image.levels[0], np.asarray(Image.open(folder / "base.png")))
    assert sampler.state.min_filter == 2 and sampler.state.address_u == 3  # D3DTEXF_LINEAR, D3DTADDRESS_CLAMP
    assert sampler.state.mag_filter == 1  # unset: D3D9's POINT


def test_parameters_and_the_commands_sets(folder):
    text = f"draws:\n  - effect: e.fx\n    technique: Shader\n    parameters: {{Tint: 0xff336699}}{TRIANGLE}"
    (draw,) = _frame(text, folder).draws
    # 0xff336699 -> (0x33, 0x66, 0x99, 0xff) / 255
    np.testing.assert_array_equal(draw.passes[0].uniforms["Tint"], np.float32([0x33, 0x66, 0x99, 0xFF]) / 255)
    # The command's --set wins over the scene for the draws that take the command's effect.
    command = CommandEffect(load_text(EFFECT, str(folder / "cmd.fx")), "Shader", sets={"Tint": "0,0,0,0.5"})
    (draw,) = _frame(f"draws:\n  - parameters: {{Tint: [1, 1, 1, 1]}}{TRIANGLE}", folder, command).draws
    np.testing.assert_array_equal(draw.passes[0].uniforms["Tint"], [0, 0, 0, 0.5])


def test_parameter_mistakes_are_located(folder):
    text = f"draws:\n  - effect: e.fx\n    technique: Shader\n    parameters: {{Tnit: 1}}{TRIANGLE}"
    with pytest.raises(EffectError) as info:
        _frame(text, folder)
    assert info.value.render().startswith(
        f"{folder}/s.yaml:4:18: error: the effect has no parameter 'Tnit' (did you mean 'Tint'?)")
    text = f"draws:\n  - effect: e.fx\n    technique: Shader\n    parameters: {{Tint: [1, 2]}}{TRIANGLE}"
    with pytest.raises(FfpipeError, match=r"s.yaml:4:24: error: parameter Tint: a float4 takes 4 number"):
        _frame(text, folder)
    text = f"draws:\n  - effect: e.fx\n    technique: Nope{TRIANGLE}"
    with pytest.raises(FfpipeError, match=r"s.yaml:3:16: error: no technique 'Nope'; available: Culls, Shader"):
        _frame(text, folder)


def test_camera_block_and_device_transforms_feed_the_semantics(folder):
    text = f"""size: [200, 100]
camera: {{eye: [0, 0, -4], at: [0, 0, 0], up: [0, 1, 0], fov: 90, near: 1, far: 10}}
draws:
  - effect: e.fx
    technique: Shader{TRIANGLE}  - effect: e.fx
    technique: Shader
    states:
      WorldTransform[0]: [2,0,0,0, 0,2,0,0, 0,0,2,0, 1,2,3,1]
      ProjectionTransform: [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]{TRIANGLE}"""
    first, second = (d.passes[0].uniforms for d in _frame(text, folder).draws)
    view = look_at_lh((0, 0, -4), (0, 0, 0), (0, 1, 0))
    np.testing.assert_array_equal(first["W"], np.eye(4))
    np.testing.assert_array_equal(first["V"], view)
    np.testing.assert_array_equal(first["P"], perspective_fov_lh(np.pi / 2, 2.0, 1, 10))
    np.testing.assert_array_equal(second["W"], [[2, 0, 0, 0], [0, 2, 0, 0], [0, 0, 2, 0], [1, 2, 3, 1]])
    np.testing.assert_array_equal(second["V"], view)
    np.testing.assert_array_equal(second["P"], np.eye(4))


def test_without_a_camera_the_first_mesh_gives_the_built_in_one(folder):
    text = "size: [64, 32]\ndraws:\n  - effect: e.fx\n    technique: Shader\n    mesh: torus\n"
    (draw,) = _frame(text, folder).draws
    expected = scene_for("torus", make_mesh("torus"), (64, 32))
    np.testing.assert_array_equal(draw.passes[0].uniforms["W"], expected.world)  # the tilted torus
    np.testing.assert_array_equal(draw.passes[0].uniforms["P"], expected.projection)
    (draw,) = _frame(f"draws:\n  - effect: e.fx\n    technique: Shader{TRIANGLE}", folder).draws
    np.testing.assert_array_equal(draw.passes[0].uniforms["V"], np.eye(4))  # only vertices: D3D9's identity


def test_strips_become_lists_and_the_vertex_format_is_the_draws(folder):
    text = """draws:
  - effect: null
    primitive: linestrip
    vertices: {format: [POSITION, TEXCOORD0], data: [[0, 0, 0, 0, 0], [1, 0, 0, 1, 0], [1, 1, 0, 1, 1]]}
"""
    (draw,) = _frame(text, folder).draws
    assert draw.geometry.primitive == "lines"
    np.testing.assert_array_equal(draw.geometry.indices, [[0, 1], [1, 2]])
    assert {"POSITION0", "TEXCOORD0"} <= set(draw.geometry.attributes)


def test_the_command_effect_goes_to_draws_that_name_none(folder):
    effect = load_text(EFFECT, str(folder / "cmd.fx"))
    text = f"draws:\n  - {TRIANGLE.strip()}\n  - effect: null{TRIANGLE}"
    frame = _frame(text, folder, CommandEffect(effect, "Culls"))
    assert [d.passes[0].pass_.render.cull_mode for d in frame.draws] == [CULL_NONE, CULL_CCW]
    frame = _frame(text, folder)  # no command effect: both draws use the device state
    assert [d.passes[0].pass_.render.cull_mode for d in frame.draws] == [CULL_CCW, CULL_CCW]


def test_api_refuses_an_effect_no_draw_uses_and_options_without_an_effect(folder):
    scene = scene_from_text(f"draws:\n  - effect: e.fx{TRIANGLE}", folder / "s.yaml")
    effect = load_text(EFFECT, "cmd.fx")
    with pytest.raises(UsageError, match="names its own effect"):
        api.render(effect, api.RenderOptions(scene=scene), "interp")
    with pytest.raises(UsageError, match="--set applies to an effect, and none is given"):
        api.render(None, api.RenderOptions(scene=scene, sets={"Tint": "1,1,1,1"}), "interp")
    with pytest.raises(UsageError, match="nothing to draw"):
        api.render(None, api.RenderOptions(), "interp")
