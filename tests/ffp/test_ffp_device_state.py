"""A pass sets states on top of the device state: what it leaves alone comes from the passes before it in
its technique, then from the host (the scene), then from D3D9's creation defaults."""

from __future__ import annotations

from ffpipe.diagnostics import Diagnostics, Span
from ffpipe.ffp import DEFAULT_DEVICE, DeviceState, lower_technique
from ffpipe.ffp.states import ENUMS
from ffpipe.ir.module import StateValue
from ffpipe.load import load_text

CULL = ENUMS["CULL"]
BLEND = ENUMS["BLEND"]

EFFECT = """
technique T {
    pass Opaque { AlphaBlendEnable = FALSE; CullMode = CW; }
    pass Blended { AlphaBlendEnable = TRUE; SrcBlend = SrcAlpha; }
    pass Inherits { DestBlend = One; }
}
"""


def test_a_pass_inherits_what_the_passes_before_it_set():
    opaque, blended, inherits = load_text(EFFECT, "t.fx").techniques[0].passes
    assert not opaque.render.alpha_blend and opaque.render.cull_mode == CULL["CW"]
    # Blended sets blending on and keeps Opaque's CullMode = CW.
    assert blended.render.alpha_blend and blended.render.cull_mode == CULL["CW"]
    assert blended.render.src_blend == BLEND["SRCALPHA"] and blended.render.dest_blend == BLEND["ZERO"]
    # Inherits sets only DestBlend: blending, SrcBlend and CullMode come from the passes before it.
    r = inherits.render
    assert r.alpha_blend and r.src_blend == BLEND["SRCALPHA"] and r.dest_blend == BLEND["ONE"]
    assert r.cull_mode == CULL["CW"]


def test_the_first_pass_reads_the_host_device_state_and_its_own_states_win():
    effect = load_text(EFFECT, "t.fx")
    technique = effect.techniques[0]
    host = DeviceState({("CullMode", None): StateValue(CULL["NONE"], Span(None, 1, 1)),
                        ("ZFunc", None): StateValue(ENUMS["CMP"]["GREATER"])})
    opaque, blended, inherits = lower_technique(effect, technique, host, Diagnostics())
    assert opaque.render.cull_mode == CULL["CW"]  # the pass's own state wins over the host's
    assert all(p.render.z_func == ENUMS["CMP"]["GREATER"] for p in (opaque, blended, inherits))
    # The effect's own lowered passes (the default device) are untouched by a lowering for a host.
    assert technique.passes[0].render.z_func == ENUMS["CMP"]["LESSEQUAL"]
    assert technique.passes[0] is not opaque


def test_with_states_layers_later_values_over_earlier_ones_and_keys_ignore_spans():
    a = DEFAULT_DEVICE.with_states({("Lighting", None): StateValue(False, Span(None, 3, 1))})
    b = a.with_states({("Lighting", None): StateValue(True)})
    assert a.get("Lighting").value is False and b.get("Lighting").value is True
    assert DEFAULT_DEVICE.get("Lighting") is None
    same_as_a = DeviceState({("Lighting", None): StateValue(False, Span(None, 9, 9))})
    assert same_as_a.key() == a.key() != b.key()
    # An indexed state written without its index is index 0, as in an effect.
    c = DEFAULT_DEVICE.with_states({("ColorOp", 0): StateValue(ENUMS["TOP"]["ADD"])})
    assert c.get("ColorOp", None).value == ENUMS["TOP"]["ADD"]


def test_the_vertex_format_travels_with_the_device_state_and_is_part_of_its_key():
    host = DEFAULT_DEVICE.with_vertex_format(["POSITION0", "NORMAL0"])
    assert host.vertex_format == frozenset({"POSITION0", "NORMAL0"}) and DEFAULT_DEVICE.vertex_format is None
    lit = host.with_states({("Lighting", None): StateValue(True)})
    assert lit.vertex_format == host.vertex_format  # setting states keeps the declaration
    assert host.key() != DEFAULT_DEVICE.key() and host.key() == DEFAULT_DEVICE.with_vertex_format(
        ["NORMAL0", "POSITION0"]).key()
