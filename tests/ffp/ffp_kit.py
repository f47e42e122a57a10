"""Build passes from state assignments, lower them, and run the fragment program in the NumPy evaluator.

States are written as in an effect (`"ColorArg2[0]": "TEXTURE | ALPHAREPLICATE"`) and resolved with the
enum tables of ffpipe.ffp.states, which is what the front end does before lowering.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ffpipe.back.numpy import evaluate
from ffpipe.diagnostics import Diagnostics, Source, Span
from ffpipe.ffp import lower_pass
from ffpipe.ffp.states import ENUMS, lookup_state
from ffpipe.ir.module import Effect, ParamRef, Pass, StateValue, TextureDecl
from ffpipe.ir.nodes import OUTPUT, VERTEX, Program, Var
from ffpipe.ir.types import FLOAT, FLOAT2, FLOAT4, Type
from ffpipe.ir.validate import validate_pass

SOURCE = Source("test.fx", "technique t { pass p { } }\n")


def b255(*values: float) -> np.ndarray:
    """Byte values as the float colour they encode."""
    return np.array(values, dtype=np.float32) / np.float32(255)


def resolve(name: str, value: object) -> object:
    """'MODULATE4X' -> 6, 'TEXTURE | COMPLEMENT' -> 0x12, numbers, tuples and ParamRefs as they are."""
    if not isinstance(value, str):
        return value
    d = lookup_state(name)
    assert d is not None and d.enum is not None, name
    total = 0
    for word in (w.strip() for w in value.split("|")):
        total |= int(word) if word.isdigit() else ENUMS[d.enum][word.upper()]
    return total


def key(text: str) -> tuple[str, int | None]:
    if "[" in text:
        name, index = text.rstrip("]").split("[")
        return (lookup_state(name).name, int(index))
    return (lookup_state(text).name, None)


def hlsl_vertex(outputs: dict[str, Type] | None = None) -> Program:
    """A stand-in for a compiled vertex shader: only its outputs matter to the fragment lowering."""
    outputs = outputs if outputs is not None else {
        "POSITION0": FLOAT4, "COLOR0": FLOAT4, "COLOR1": FLOAT4, "FOG0": FLOAT,
        **{f"TEXCOORD{i}": FLOAT2 for i in range(4)}}
    return Program(VERTEX, "vs", outputs=[Var(f"o_{s.lower()}", t, OUTPUT, s) for s, t in outputs.items()])


def make_pass(states: dict[str, object], textures: int = 8, vertex: Program | None | str = "hlsl",
              effect: Effect | None = None) -> tuple[Effect, Pass]:
    """An effect with textures T0..T{n-1} and one pass with `states` (line numbers give each a Span)."""
    effect = effect or Effect(SOURCE)
    for i in range(textures):
        effect.textures.setdefault(f"T{i}", TextureDecl(f"T{i}"))
    p = Pass("p", span=Span(SOURCE, 1, 1))
    for line, (k, v) in enumerate(states.items(), start=2):
        p.states[key(k)] = StateValue(resolve(k.split("[")[0], v), Span(SOURCE, line, 1, len(k)))
    if vertex == "hlsl":
        vertex = hlsl_vertex()
    if vertex is not None:
        p.states[("VertexShader", None)] = StateValue(vertex)
        p.vertex = vertex
    return effect, p


def lower(states: dict[str, object], **kw) -> tuple[Effect, Pass, Diagnostics]:
    strict = kw.pop("strict", False)
    effect, p = make_pass(states, **kw)
    diags = Diagnostics(strict=strict)
    lower_pass(effect, p, diags)
    validate_pass(p)  # every lowered pass is valid IR, whatever its states
    return effect, p, diags


def constant_texel(texel: np.ndarray) -> Callable[[np.ndarray, str], np.ndarray]:
    t = np.asarray(texel, dtype=np.float32)

    def sample(coord: np.ndarray, mode: str) -> np.ndarray:
        return np.broadcast_to(t, (coord.shape[0], 4)).astype(np.float32)
    return sample


class Recorder:
    """A SampleFn that returns `fn(coord, mode)` and remembers what it was asked."""

    def __init__(self, fn: Callable[[np.ndarray, str], np.ndarray]):
        self.fn = fn
        self.calls: list[tuple[np.ndarray, str]] = []

    def __call__(self, coord: np.ndarray, mode: str) -> np.ndarray:
        self.calls.append((np.array(coord), mode))
        return np.asarray(self.fn(coord, mode), dtype=np.float32)


def uniforms_of(effect: Effect, p: Pass) -> dict[str, np.ndarray]:
    out = {}
    for name, value in p.constants.items():
        if isinstance(value, ParamRef):
            value = effect.parameters[value.name].value
        out[name] = np.array(value, dtype=np.float32)
    return out


def run_fragment(effect: Effect, p: Pass, textures: dict[int, object] | None = None,
                 inputs: dict[str, np.ndarray] | None = None) -> tuple[np.ndarray, np.ndarray | None]:
    """Evaluate the lowered fragment program; returns (bytes (N, 4), killed)."""
    samplers = {}
    for n, t in (textures or {}).items():
        samplers[f"ffp_stage{n}"] = t if callable(t) else constant_texel(t)
    ins = {k: np.atleast_2d(np.asarray(v, dtype=np.float32)) if np.ndim(v) else np.asarray(v, np.float32)
           for k, v in (inputs or {}).items()}
    result = evaluate(p.fragment, ins, uniforms_of(effect, p), samplers)
    color = result.outputs["COLOR0"]
    return np.floor(np.clip(color, 0, 1) * 255 + 0.5).astype(int), result.killed


def fragment_bytes(states: dict[str, object], textures: dict[int, object] | None = None,
                   inputs: dict[str, np.ndarray] | None = None, **kw) -> np.ndarray:
    """Lower `states` and return the one pixel's RGBA bytes."""
    effect, p, _ = lower(states, **kw)
    out, _ = run_fragment(effect, p, textures, inputs)
    return out[0]


# A world-view-projection that scales by (2, 3, 4) and translates by (1, 2, 3) (D3DX rows: translation in row 3).
WVP = np.array([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [1, 2, 3, 1]], np.float32)
# World-view: translate by (0, 0, 5), so the eye sees the origin 5 units ahead (down +z).
WV = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 5, 1]], np.float32)


def run_vertex(p: Pass, inputs: dict[str, object], uniforms: dict[str, np.ndarray] | None = None,
               effect: Effect | None = None) -> dict[str, np.ndarray]:
    """Evaluate the lowered vertex program (matrices WVP / WV, constants from the pass)."""
    u = {"ffp_worldviewproj": WVP, "ffp_worldview": WV, "ffp_worldviewit": WV, **(uniforms or {})}
    consts = uniforms_of(effect, p) if effect is not None else \
        {k: np.array(v, np.float32) for k, v in p.constants.items() if not isinstance(v, ParamRef)}
    needed = {v.name: u[v.name] if v.name in u else consts[v.name] for v in p.vertex.uniforms}
    return evaluate(p.vertex, {k: np.atleast_2d(np.asarray(v, np.float32)) for k, v in inputs.items()},
                    needed).outputs
