"""User clip planes as clip distances: ClipPlaneEnable bit i keeps the points where
a*x + b*y + c*z + d >= 0 for ClipPlane[i] = (a, b, c, d).

The vertex program writes CLIPDISTANCEi, the plane's value at the vertex, and the fragment program discards
a pixel whose interpolated distance is negative (pixel/after_pixel.py). The distance is an affine function
of the position, so perspective-correct interpolation reproduces it at each pixel centre, and both back ends
run the same discard: the covered pixels are those D3D9's geometric clipping keeps. Under the
fixed-function stage the plane is a world-space plane; the binder moves it to eye space once per frame
(plane * inverse-transpose(View)), so the program takes dot((P_eye, 1), plane_eye). Under a vertex shader
the plane is in clip space and meets the shader's POSITION output.
"""

from __future__ import annotations

from ...ir.nodes import Assign, Comment, Expr, Program
from ...ir.types import FLOAT, FLOAT4
from .. import build as b
from ..host_values import MatrixProduct, TransformedVector
from ..pixel.after_pixel import CLIP_DISTANCE_STEM
from ..program_builder import ProgramBuilder, UniformValue
from ..read import PassStates
from ..states import MAX_CLIP_PLANES
from .transform import Transforms

CLIP_DISTANCE = CLIP_DISTANCE_STEM + "{}"


def enabled_planes(states: PassStates) -> list[int]:
    mask = states.integer("ClipPlaneEnable")
    return [i for i in range(MAX_CLIP_PLANES) if mask & (1 << i)]


def emit_clip_distances(states: PassStates, v: ProgramBuilder, position: Expr, eye_space: bool) -> None:
    """CLIPDISTANCEi = dot(position, plane_i) for each enabled plane; `position` is (P_eye, 1) with the
    planes moved to eye space (`eye_space`), else the clip-space position."""
    for i in enabled_planes(states):
        plane = states.vector_or_ref("ClipPlane", i)
        value: UniformValue
        if eye_space:
            view = MatrixProduct((Transforms(states).view,), inverse_transpose=True)
            value = TransformedVector(plane, None, view)
        else:
            value = plane if not isinstance(plane, tuple) else tuple(plane + (0.0,) * (4 - len(plane)))
        uniform = v.uniform(f"ffp_clipplane{i}", FLOAT4, value)
        span = states.first_span([("ClipPlane", i), ("ClipPlaneEnable", None)])
        v.emit(Comment(f"ClipPlaneEnable bit {i}: keep dot(position, ClipPlane[{i}]) >= 0", span))
        v.emit(Assign(v.output(CLIP_DISTANCE.format(i), FLOAT), b.dot(position, b.ref(uniform)), span=span))


def with_clip_distances(states: PassStates, program: Program, constants: dict[str, UniformValue]) -> Program:
    """A copy of a compiled vertex shader that also writes the clip distances of its POSITION output."""
    out = program.output("POSITION0")
    if not enabled_planes(states) or out is None or out.type != FLOAT4:
        return program
    v = ProgramBuilder.extending(program, constants)
    emit_clip_distances(states, v, b.ref(out), eye_space=False)
    return v.finish()
