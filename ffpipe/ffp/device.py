"""Device state: what the host application set before a pass, which the pass's own states sit on top of.

D3D9 keeps every state until something sets it again, and D3DX sets only the states a pass names, so a
state a pass leaves alone keeps the value the host (or an earlier pass of the same technique) gave it. With
no host state a state has its D3D9 creation default (the tables of states.py). ffpipe's host is the scene:
`DeviceState` holds what a scene file's `device:` block and its draws' `states:` set, and `lower_technique`
lowers each pass of a technique on top of the state the passes before it left.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace

from ..diagnostics import Diagnostics
from ..ir import validate
from ..ir.module import Effect, Pass, StateValue, Technique
from .lower import lower_pass
from .read import Key


@dataclass(frozen=True)
class DeviceState:
    """Device states by (canonical state name, index or None); absent states have their D3D9 default.

    `vertex_format` is the vertex declaration the host draws with: the canonical semantics its vertices
    carry (POSITION0, NORMAL0, COLOR0, TEXCOORD0, ...), or None when it is not known (then the
    fixed-function stage assumes every element it reads is present). A pass's `FVF` state replaces it.
    """

    states: Mapping[Key, StateValue] = field(default_factory=dict)
    vertex_format: frozenset[str] | None = None

    def get(self, name: str, index: int | None = None) -> StateValue | None:
        """The value the device holds, accepting `State` for `State[0]` and `State[0]` for an unindexed one."""
        found = self.states.get((name, index))
        if found is None and index == 0:
            found = self.states.get((name, None))
        if found is None and index is None:
            found = self.states.get((name, 0))
        return found

    def indices(self, name: str) -> set[int]:
        """The indices of an indexed state (LightEnable[n], ...) the device holds a value for."""
        return {0 if index is None else index for (state, index) in self.states if state == name}

    def with_states(self, states: Mapping[Key, StateValue]) -> DeviceState:
        """The device after `states` are set on top of it (what SetRenderState and friends do)."""
        if not states:
            return self
        merged = dict(self.states)
        merged.update(states)
        return replace(self, states=merged)

    def with_vertex_format(self, semantics: Iterable[str] | None) -> DeviceState:
        """The device drawing vertices that carry `semantics` (None: not known)."""
        return replace(self, vertex_format=None if semantics is None else frozenset(semantics))

    def key(self) -> tuple:
        """A hashable summary of the values (not their spans), for caching what was lowered under it."""
        values = tuple(sorted(((name, -1 if index is None else index), _value_key(sv.value))
                              for (name, index), sv in self.states.items()))
        return values, None if self.vertex_format is None else tuple(sorted(self.vertex_format))


def _value_key(value: object) -> object:
    if isinstance(value, (bool, int, float, str, tuple)) or value is None:
        return (type(value).__name__, value)
    return (type(value).__name__, id(value))


DEFAULT_DEVICE = DeviceState()


def lower_passes(effect: Effect, passes: Iterable[Pass], device: DeviceState, diagnostics: Diagnostics) -> None:
    """Lower and validate `passes` in place, in order, each on top of the device state the host gave and the
    states the passes before it set (D3DX resets nothing between passes)."""
    for pass_ in passes:
        lower_pass(effect, pass_, diagnostics, device)
        validate.validate_pass(pass_)  # validates the vertex and fragment programs first
        device = device.with_states(pass_.states)


def lower_technique(effect: Effect, technique: Technique, device: DeviceState, diagnostics: Diagnostics,
                    passes: Iterable[Pass] | None = None) -> list[Pass]:
    """Lowered, validated copies of the technique's passes (or of `passes`, in that order), as
    `lower_passes` lowers them. The effect's own passes are not changed."""
    copies = [replace(p, states=dict(p.states), samplers={}, constants={})
              for p in (technique.passes if passes is None else passes)]
    lower_passes(effect, copies, device, diagnostics)
    return copies
