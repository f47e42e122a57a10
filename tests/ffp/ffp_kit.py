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
from ffpipe.ir.module import Effect, Pass, StateValue, TextureDecl
from ffpipe.ir.nodes import OUTPUT, VERTEX, Program, Var
from ffpipe.ir.types import FLOAT, FLOAT2, FLOAT4, Type
from ffpipe.ir.validate import validate_pass
from ffpipe.scene.bind import UniformBinder
from ffpipe.scene.camera import SceneMatrices
from ffpipe.scene.semantics import SceneContext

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


def run_fragment(effect: Effect, p: Pass, textures: dict[int, object] | None = None,
                 inputs: dict[str, np.ndarray] | None = None) -> tuple[np.ndarray, np.ndarray | None]:
    """Evaluate the lowered fragment program; returns (bytes (N, 4), killed)."""
    samplers = {}
    for n, t in (textures or {}).items():
        samplers[f"ffp_stage{n}"] = t if callable(t) else constant_texel(t)
    ins = {k: np.atleast_2d(np.asarray(v, dtype=np.float32)) if np.ndim(v) else np.asarray(v, np.float32)
           for k, v in (inputs or {}).items()}
    result = evaluate(p.fragment, ins, bound_uniforms(effect, p, p.fragment), samplers)
    color = result.outputs["COLOR0"]
    return np.floor(np.clip(color, 0, 1) * 255 + 0.5).astype(int), result.killed


def fragment_bytes(states: dict[str, object], textures: dict[int, object] | None = None,
                   inputs: dict[str, np.ndarray] | None = None, **kw) -> np.ndarray:
    """Lower `states` and return the one pixel's RGBA bytes."""
    effect, p, _ = lower(states, **kw)
    out, _ = run_fragment(effect, p, textures, inputs)
    return out[0]


# The kit's camera: World = identity, View = translate by (0, 0, 5) (the eye sees the origin 5 units ahead,
# down +z), and a Projection chosen so that World * View * Projection scales by (2, 3, 4) and translates by
# (1, 2, 3) (D3DX rows: translation in row 3). Projection = inverse(View) * WVP: row 3 is
# (0, 0, -5, 1) * WVP = (0, 0, -20, 0) + (1, 2, 3, 1) = (1, 2, -17, 1).
WVP = np.array([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [1, 2, 3, 1]], np.float32)
WV = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 5, 1]], np.float32)
PROJ = np.array([[2, 0, 0, 0], [0, 3, 0, 0], [0, 0, 4, 0], [1, 2, -17, 1]], np.float32)
CAMERA = SceneMatrices(world=np.eye(4, dtype=np.float32), view=WV, projection=PROJ)


def bound_uniforms(effect: Effect | None, p: Pass, program: Program,
                   camera: SceneMatrices = CAMERA) -> dict[str, np.ndarray]:
    """The program's uniforms as the frame builder binds them (parameters by initializer, the kit's camera)."""
    return UniformBinder(effect or Effect(SOURCE), SceneContext(camera)).program(program, p.constants)


def run_vertex(p: Pass, inputs: dict[str, object], uniforms: dict[str, np.ndarray] | None = None,
               effect: Effect | None = None, camera: SceneMatrices = CAMERA) -> dict[str, np.ndarray]:
    """Evaluate the lowered vertex program on the kit's camera; `uniforms` replace bound values by name."""
    needed = {**bound_uniforms(effect, p, p.vertex, camera), **(uniforms or {})}
    needed = {v.name: needed[v.name] for v in p.vertex.uniforms}
    return evaluate(p.vertex, {k: np.atleast_2d(np.asarray(v, np.float32)) for k, v in inputs.items()},
                    needed).outputs
