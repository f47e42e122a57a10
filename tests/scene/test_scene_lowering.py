"""Passes are lowered again for the device a draw sits on, once per (effect, passes, device state)."""

from __future__ import annotations

from ffpipe.diagnostics import Diagnostics
from ffpipe.ffp.device import DEFAULT_DEVICE
from ffpipe.ir.module import StateValue
from ffpipe.load import load_text
from ffpipe.scene.frame_builder import build_frame
from ffpipe.scene.lowering import lowered_passes

EFFECT = "technique T { pass A { ColorOp[0] = SelectArg1; ColorArg1[0] = TFactor; } pass B { CullMode = None; } }"


def test_equal_keys_give_the_same_lowered_passes_and_other_devices_other_ones():
    effect = load_text(EFFECT, "t.fx")
    tech = effect.techniques[0]
    device = DEFAULT_DEVICE.with_vertex_format(["POSITION0", "COLOR0"])
    first = lowered_passes(effect, tech, None, device, Diagnostics())
    assert lowered_passes(effect, tech, None, DEFAULT_DEVICE.with_vertex_format(["COLOR0", "POSITION0"])) is first
    other = lowered_passes(effect, tech, None, device.with_states({("TextureFactor", None): StateValue(0)}))
    assert other is not first
    # The effect's own passes are not the ones drawn, and lowering left them alone.
    assert all(a is not b for a, b in zip(first, tech.passes, strict=True))
    assert tech.passes[1].states.keys() == {("CullMode", None)}


def test_the_device_state_is_under_the_passes():
    # TextureFactor 0xff336699 on the device: pass A selects it, so its uniform is (0x33, 0x66, 0x99, 0xff) / 255.
    effect = load_text(EFFECT, "t.fx")
    device = DEFAULT_DEVICE.with_states({("TextureFactor", None): StateValue(0xFF336699)})
    (a,) = lowered_passes(effect, effect.techniques[0], effect.techniques[0].passes[:1], device)
    assert a.constants["ffp_tfactor"] == (0x33 / 255, 0x66 / 255, 0x99 / 255, 1.0)


def test_a_command_without_a_scene_draws_passes_lowered_for_the_mesh():
    effect = load_text(EFFECT, "t.fx")
    frame = build_frame(effect, None, "quad", (4, 4))
    drawn = [d.pass_ for d in frame.draws[0].passes]
    quad = DEFAULT_DEVICE.with_vertex_format(frame.draws[0].geometry.attributes)
    cached = lowered_passes(effect, effect.techniques[0], None, quad)
    assert all(a is b for a, b in zip(drawn, cached, strict=True))
    assert drawn[1].render.cull_mode == 1 and drawn[0].render.cull_mode == 3  # CULL_NONE = 1, CCW = 3
