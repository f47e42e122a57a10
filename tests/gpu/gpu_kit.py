"""Small frames for GPU tests: hand-built passes, quads and triangles in D3D clip space."""

from __future__ import annotations

import numpy as np

from ffpipe.frame import BoundSampler, DrawPass, Frame, Geometry, TextureImage
from ffpipe.ir.module import Pass, RenderState, SamplerState
from ffpipe.ir.nodes import (
    FRAGMENT,
    INPUT,
    OUTPUT,
    SAMPLER,
    UNIFORM,
    VERTEX,
    Assign,
    Const,
    Expr,
    Program,
    Ref,
    Sample,
    Stmt,
    Var,
)
from ffpipe.ir.types import FLOAT4, SAMPLER2D, Type, vec
from tests.environment import require_gl

NO_CULL = RenderState(cull_mode=1)


def gpu_backend():
    """The GPU back end, or a skip where this machine has no EGL context (a failure on CI)."""
    from ffpipe.gpu import GpuBackend

    require_gl()
    return GpuBackend()


def const(*values: float) -> Const:
    return Const(vec(len(values)), tuple(float(v) for v in values))


def uniform(name: str, t: Type) -> Var:
    return Var(name, t, UNIFORM)


def sampler_var(name: str = "tex") -> Var:
    return Var(name, SAMPLER2D, SAMPLER)


def vertex_passthrough(varyings: dict[str, Type]) -> Program:
    """POSITION0 (float4, D3D clip space) and each varying copied from the mesh to the fragment stage."""
    sems = {"POSITION0": FLOAT4, **varyings}
    ins = [Var(s.lower(), t, INPUT, s) for s, t in sems.items()]
    outs = [Var("o_" + s.lower(), t, OUTPUT, s) for s, t in sems.items()]
    body = [Assign(o, Ref(i)) for i, o in zip(ins, outs, strict=True)]
    return Program(VERTEX, "passthrough", ins, outs, body=body)


def fragment_input(semantic: str, t: Type) -> Var:
    return Var("in_" + semantic.lower(), t, INPUT, semantic)


def fragment_program(color: Expr | None = None, *, body: list[Stmt] = (), inputs: list[Var] = (),
                     uniforms: list[Var] = (), samplers: list[Var] = (), locals_: list[Var] = ()) -> Program:
    out = Var("color", FLOAT4, OUTPUT, "COLOR0")
    stmts = list(body) + ([Assign(out, color)] if color is not None else [])
    return Program(FRAGMENT, "fs", list(inputs), [out], list(uniforms), list(samplers), list(locals_), stmts)


def make_pass(fragment: Program, varyings: dict[str, Type] | None = None, render: RenderState = NO_CULL,
              vertex: Program | None = None) -> Pass:
    return Pass("P0", vertex=vertex or vertex_passthrough(varyings or {}), fragment=fragment, render=render)


def quad(z: float = 0.5, uv: tuple[tuple[float, float], tuple[float, float]] | None = None,
         x: tuple[float, float] = (-1.0, 1.0), y: tuple[float, float] = (-1.0, 1.0)) -> dict[str, np.ndarray]:
    """A clip-space rectangle; `uv` gives (u, v) at its top-left and bottom-right corners (D3D: v down)."""
    (x0, x1), (y0, y1) = x, y
    corners = [(x0, y1), (x1, y1), (x1, y0), (x0, y0)]  # top-left, top-right, bottom-right, bottom-left
    attrs = {"POSITION0": np.array([[cx, cy, z, 1.0] for cx, cy in corners], np.float32)}
    if uv is not None:
        (u0, v0), (u1, v1) = uv
        attrs["TEXCOORD0"] = np.array([(u0, v0), (u1, v0), (u1, v1), (u0, v1)], np.float32)
    return attrs


QUAD_TRIANGLES = np.array([[0, 1, 2], [0, 2, 3]], np.int32)


def geometry(*quads: dict[str, np.ndarray]) -> Geometry:
    """Quads in draw order (earlier quads are drawn first)."""
    attrs = {k: np.concatenate([q[k] for q in quads]) for k in quads[0]}
    indices = np.concatenate([QUAD_TRIANGLES + 4 * i for i in range(len(quads))])
    return Geometry(attrs, indices)


def frame(pass_: Pass | list[DrawPass], size: tuple[int, int], geom: Geometry | None = None, *,
          uniforms: dict[str, np.ndarray] | None = None, samplers: dict[str, BoundSampler] | None = None,
          clear: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0), pixel_center: str = "gl") -> Frame:
    passes = pass_ if isinstance(pass_, list) else [DrawPass(pass_, uniforms or {}, samplers or {})]
    return Frame.single(size, geom or geometry(quad()), passes, clear_color=clear, pixel_center=pixel_center)


def sample_uv(s: Var) -> tuple[Program, dict[str, Type]]:
    """A fragment program that outputs the texel at TEXCOORD0."""
    from ffpipe.ir.types import FLOAT2

    uv = fragment_input("TEXCOORD0", FLOAT2)
    return fragment_program(Sample(s, Ref(uv)), inputs=[uv], samplers=[s]), {"TEXCOORD0": FLOAT2}


def bound(levels: list[np.ndarray] | None, **state: object) -> BoundSampler:
    return BoundSampler(TextureImage(levels) if levels is not None else None, SamplerState(**state))


def byte(x: float) -> int:
    """The RGBA8 value a float colour is stored as: round(clamp(x, 0, 1) * 255)."""
    return int(np.floor(min(max(x, 0.0), 1.0) * 255.0 + 0.5))
