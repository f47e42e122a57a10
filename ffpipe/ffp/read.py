"""Reading a pass's states with the D3D9 defaults of `states.py` filled in, in the typed form lowering needs.

One place decides how an absent state defaults and how a state naming an effect parameter is read, so the
render, sampler and stage lowerings agree.
"""

from __future__ import annotations

from typing import Protocol

from ..diagnostics import Diagnostics, EffectError, Span, suggest
from ..ir.module import Effect, ParamRef, Pass, StateValue
from .states import STATES, StateDef

Key = tuple[str, "int | None"]


class DeviceLike(Protocol):
    """What a pass reads from the device state under it (ffp.device.DeviceState)."""

    def get(self, name: str, index: int | None = None) -> StateValue | None: ...

    def indices(self, name: str) -> set[int]: ...


def _def(name: str) -> StateDef:
    return STATES[name.lower()]


def d3dcolor_to_rgba(value: int) -> tuple[float, float, float, float]:
    """`0xAARRGGBB` as RGBA in [0, 1]."""
    a, r, g, b = ((value >> s) & 0xFF for s in (24, 16, 8, 0))
    return (r / 255.0, g / 255.0, b / 255.0, a / 255.0)


def pad_rgba(values: tuple) -> tuple[float, float, float, float]:
    """Up to four colour components as RGBA floats, the missing ones from (0, 0, 0, 1)."""
    return tuple(float(v) for v in (tuple(values) + (0.0, 0.0, 0.0, 1.0))[:4])  # type: ignore[return-value]


class PassStates:
    """The states of one pass on top of the device state: `get` gives the pass's assignment, else the
    device's, or None; the typed readers give the value, else the default."""

    def __init__(self, effect: Effect, pass_: Pass, diagnostics: Diagnostics, device: DeviceLike | None = None):
        self.effect = effect
        self.pass_ = pass_
        self.diagnostics = diagnostics
        self.device = device

    def own(self, name: str, index: int | None = None) -> StateValue | None:
        """The pass's own assignment, accepting `State` for `State[0]` and `State[0]` for an unindexed state."""
        states = self.pass_.states
        found = states.get((name, index))
        if found is None and index == 0:
            found = states.get((name, None))
        if found is None and index is None:
            found = states.get((name, 0))
        return found

    def get(self, name: str, index: int | None = None) -> StateValue | None:
        """The pass's assignment, else the value the device holds, else None."""
        found = self.own(name, index)
        if found is None and self.device is not None:
            found = self.device.get(name, index)
        return found

    def indices(self, name: str) -> set[int]:
        """The indices of an indexed state (LightEnable[n], WorldTransform[n], ...) the pass or the device sets."""
        own = {0 if index is None else index for (state, index) in self.pass_.states if state == name}
        return own | (self.device.indices(name) if self.device is not None else set())

    def is_set(self, name: str, index: int | None = None) -> bool:
        return self.get(name, index) is not None

    def span(self, name: str, index: int | None = None) -> Span | None:
        sv = self.get(name, index)
        return sv.span if sv is not None else None

    def first_span(self, keys: list[tuple[str, int | None]]) -> Span | None:
        """The span of the first of `keys` the pass sets (statements point at the state that made them)."""
        for name, index in keys:
            span = self.span(name, index)
            if span is not None:
                return span
        return None

    def raw(self, name: str, index: int | None = None) -> object:
        """The resolved value, or the default from states.py."""
        sv = self.get(name, index)
        if sv is not None:
            return sv.value
        return _def(name).default_for(index)

    # -- typed readers --------------------------------------------------------------------------------------

    def parameter_value(self, ref: ParamRef, what: str) -> tuple[float, ...]:
        """The initializer of the parameter a state names: states the lowering needs as numbers read it."""
        param = self.effect.parameters.get(ref.name)
        if param is None:
            raise EffectError(f"{what} names '{ref.name}', which is not a parameter of the effect"
                              + suggest(ref.name, self.effect.parameters), ref.span)
        if param.value is None:
            raise EffectError(f"{what} names parameter '{ref.name}', which has no initializer; this state "
                              "needs a value when the pass is compiled", ref.span)
        return param.value

    def integer(self, name: str, index: int | None = None) -> int:
        value = self.raw(name, index)
        if isinstance(value, ParamRef):
            value = self.parameter_value(value, self._label(name, index))[0]
        if isinstance(value, bool):
            return int(value)
        if isinstance(value, (int, float)):
            return int(value)
        raise EffectError(f"{self._label(name, index)} expects a number, not {value!r}",
                          self.span(name, index))

    def boolean(self, name: str, index: int | None = None) -> bool:
        return self.integer(name, index) != 0

    def number_or_ref(self, name: str, index: int | None = None) -> float | ParamRef:
        """A float state that may stay a parameter reference (it becomes a uniform)."""
        value = self.raw(name, index)
        if isinstance(value, ParamRef):
            return value
        if isinstance(value, (int, float)):
            return float(value)
        raise EffectError(f"{self._label(name, index)} expects a number, not {value!r}",
                          self.span(name, index))

    def color_or_ref(self, name: str, index: int | None = None) -> tuple[float, ...] | ParamRef:
        """A colour as RGBA floats (a D3DCOLOR integer converts), or a parameter reference."""
        value = self.raw(name, index)
        if isinstance(value, ParamRef):
            return value
        if isinstance(value, bool):
            value = int(value)
        if isinstance(value, int):
            return d3dcolor_to_rgba(value)
        if isinstance(value, float):
            return (value,) * 4
        if isinstance(value, tuple) and 1 <= len(value) <= 4:
            return tuple(min(1.0, max(0.0, v)) for v in pad_rgba(value))
        raise EffectError(f"{self._label(name, index)} expects a colour, not {value!r}",
                          self.span(name, index))

    def colorvalue_or_ref(self, name: str, index: int | None = None) -> tuple[float, ...] | ParamRef:
        """A D3DCOLORVALUE (light and material colours): RGBA floats, not clamped (a D3DCOLOR integer
        converts, a missing alpha is 1), or a parameter reference."""
        value = self.raw(name, index)
        if isinstance(value, tuple) and 1 <= len(value) <= 4:
            return pad_rgba(value)
        return self.color_or_ref(name, index)

    def vector_or_ref(self, name: str, index: int | None = None) -> tuple[float, ...] | ParamRef:
        """Up to four floats as written (positions, directions, planes), or a parameter reference."""
        value = self.raw(name, index)
        if isinstance(value, ParamRef):
            return value
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            return (float(value),)
        if isinstance(value, tuple) and 1 <= len(value) <= 4:
            return tuple(float(v) for v in value)
        raise EffectError(f"{self._label(name, index)} expects up to four numbers, not {value!r}",
                          self.span(name, index))

    def matrix_or_ref(self, name: str, index: int | None = None) -> tuple[float, ...] | ParamRef | None:
        """A 4x4 matrix (16 floats, row-major), a parameter reference, or None when unset."""
        value = self.raw(name, index)
        if value is None or isinstance(value, ParamRef):
            return value
        if isinstance(value, tuple) and len(value) == 16:
            return tuple(float(v) for v in value)
        raise EffectError(f"{self._label(name, index)} expects a float4x4 (16 numbers)",
                          self.span(name, index))

    @staticmethod
    def _label(name: str, index: int | None) -> str:
        return name if index is None else f"{name}[{index}]"
