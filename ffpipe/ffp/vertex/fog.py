"""Fog in the fixed-function vertex stage: the FOG0 factor of vertex fog, or the depth table fog reads.

- Table fog (FogTableMode not NONE) wins: D3D9 computes it per pixel, so the vertex program hands the
  fragment program a depth to interpolate, FOGDEPTH0: clip w (the eye-space z for a perspective
  projection; perspective-correct interpolation gives the pixel's own w exactly) or, for an orthogonal
  projection (last column (0, 0, 0, 1)), clip z, which is then the depth after projection. RangeFogEnable
  does not apply. The factor itself is computed in the fragment program (pixel/after_pixel.py).
- Vertex fog (FogVertexMode) with d = eye z, or |P_eye| with RangeFogEnable: LINEAR (end - d) / (end - start),
  EXP exp(-density d), EXP2 exp(-(density d)^2), clamped to [0, 1] and interpolated.
- Both NONE: the factor is the alpha of the specular colour the vertex stage hands on.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...ir.nodes import Assign, Comment, Expr, Program
from ...ir.types import FLOAT, FLOAT4
from .. import build as b
from ..fog import FOG_DEPTH, fog_factor, fog_mode
from ..program_builder import ProgramBuilder, UniformValue
from ..read import PassStates
from ..states import enum_name
from .transform import Transforms

if TYPE_CHECKING:
    from .program import FixedVertex

def emit_vertex_fog(fv: FixedVertex, clip: Expr, specular: Expr | None) -> None:
    st, v = fv.states, fv.v
    span = st.first_span([("FogTableMode", None), ("FogVertexMode", None), ("FogEnable", None)])
    mode = fog_mode(st)
    if mode is None or (mode[0] == "vertex" and fv.pretransformed):
        assert specular is not None
        v.emit(Comment("fog factor: the specular alpha (no fog mode, or pre-transformed vertices)", span))
        v.emit(Assign(v.output("FOG0", FLOAT), b.sat(b.swz(specular, "w")), span=span))
        return
    kind, value = mode
    if kind == "table":
        ortho = False if fv.pretransformed else fv.transforms.is_orthogonal()
        if ortho is None:
            st.diagnostics.warn("table fog: ProjectionTransform names a parameter without an initializer, so "
                                "ffpipe cannot tell whether it is orthogonal; it fogs by w (perspective)",
                                st.span("ProjectionTransform"))
        v.emit(Comment(f"table fog ({enum_name('FOG', value)}): the pixel's {'z' if ortho else 'w'}, "
                       "interpolated for the fragment program", span))
        v.emit(Assign(v.output(FOG_DEPTH, FLOAT), b.swz(clip, "z" if ortho else "w"), span=span))
        return
    p = fv.eye_position()
    d = b.call("length", p, type_=FLOAT) if st.boolean("RangeFogEnable") else b.swz(p, "z")

    def uniform(name: str, state: str) -> Expr:
        return b.ref(v.scalar_uniform(name, st.number_or_ref(state)))

    v.emit(Comment(f"fog factor (vertex mode {enum_name('FOG', value)})", span))
    v.emit(Assign(v.output("FOG0", FLOAT), fog_factor(uniform, value, d), span=span))


def with_fog_depth(states: PassStates, program: Program, constants: dict[str, UniformValue]) -> Program:
    """A copy of a compiled vertex shader that also hands table fog its depth: the w of its POSITION output,
    or z when ProjectionTransform is orthogonal (D3D9 decides by that state even under a vertex shader)."""
    out = program.output("POSITION0")
    mode = fog_mode(states)
    if not states.boolean("FogEnable") or mode is None or mode[0] != "table" or out is None \
            or out.type != FLOAT4 or program.output(FOG_DEPTH) is not None:
        return program
    ortho = Transforms(states).is_orthogonal()
    v = ProgramBuilder.extending(program, constants)
    v.emit(Comment(f"table fog: the pixel's {'z' if ortho else 'w'} (POSITION.{'z' if ortho else 'w'})",
                   states.span("FogTableMode")))
    v.emit(Assign(v.output(FOG_DEPTH, FLOAT), b.swz(b.ref(out), "z" if ortho else "w")))
    return v.finish()
