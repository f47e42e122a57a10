"""Warnings for states ffpipe accepts but does not emulate (the IGNORED_STATES table of states.py).

A state warns only where an effect sets it to a value that ignoring would get wrong, so an effect that
spells out a harmless value stays quiet; `--strict` turns each warning into an error with the state's span.
"""

from __future__ import annotations

from collections.abc import Iterable

from ..diagnostics import EffectError
from ..ir.module import ParamRef, SamplerDecl, StateValue
from ..ir.nodes import Program
from .read import PassStates
from .states import IGNORED_STATES, lookup_state


def _number(states: PassStates, value: object, what: str) -> float | None:
    """The state's value as a number, or None when it is not one known when the pass is lowered."""
    if isinstance(value, ParamRef):
        try:
            value = states.parameter_value(value, what)[0]
        except EffectError:
            return None
    if isinstance(value, (bool, int, float)):
        return float(value)
    return None


def _check(states: PassStates, name: str, label: str, sv: StateValue, fixed_vertex: bool) -> None:
    entry = IGNORED_STATES.get(name.lower())
    if entry is None or (entry.fixed_vertex_only and not fixed_vertex):
        return
    if entry.enabled_by is not None:
        switch = states.get(entry.enabled_by)
        if switch is None or not _number(states, switch.value, entry.enabled_by):
            return  # D3D9 does not read it either
    if entry.harmless is None or _number(states, sv.value, label) in entry.harmless:
        return
    note = f": {entry.note}" if entry.note else ""
    states.diagnostics.warn(f"{label} is not emulated by ffpipe; ignored{note}", sv.span)


def warn_ignored_states(states: PassStates, samplers: Iterable[SamplerDecl], fixed_vertex: bool,
                        consumed: tuple[str, ...] = ()) -> None:
    """Warn for each ignored state the pass sets, and for each one inside the sampler_state objects it
    binds (`fixed_vertex`: the pass uses the fixed-function vertex stage; `consumed`: name prefixes of states
    the pass's assembly shaders read)."""
    for (name, index), sv in states.pass_.states.items():
        if consumed and name.startswith(consumed):
            continue
        d = lookup_state(name)
        label = f"{name}[{index}]" if d is not None and d.indexed and index is not None else name
        _check(states, name, label, sv, fixed_vertex)
    seen: set[str] = set()
    for decl in samplers:
        if decl.name in seen:
            continue
        seen.add(decl.name)
        for key, sv in decl.states.items():
            d = lookup_state(key)
            if d is not None:
                _check(states, d.name, f"{d.name} (in sampler '{decl.name}')", sv, fixed_vertex)


# Pixel-shader inputs the rasterizers do not produce (they read 0), with what D3D9 gives instead.
UNEMULATED_INPUTS = {"VFACE0": "VFACE (positive on front faces, negative on back faces)"}


def warn_unemulated_inputs(states: PassStates, fragment: Program) -> None:
    """Warn for each system-value input of a compiled pixel shader that both back ends read as 0."""
    for var in fragment.inputs:
        if var.semantic in UNEMULATED_INPUTS:
            states.diagnostics.warn(f"{UNEMULATED_INPUTS[var.semantic]} is not emulated by ffpipe; it reads 0",
                                    var.span)
