"""Vertex fog: the FOG0 factor the fixed-function vertex stage writes (LINEAR, EXP, EXP2 of the eye depth,
or of the eye distance with RangeFogEnable)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...ir.nodes import Assign, Comment, Expr
from ...ir.types import FLOAT
from .. import build as b
from ..states import ENUMS, enum_name

if TYPE_CHECKING:
    from .program import FixedVertex

FOG = ENUMS["FOG"]


def emit_vertex_fog(fv: FixedVertex) -> None:
    st, v = fv.states, fv.v
    table, vertex = st.integer("FogTableMode"), st.integer("FogVertexMode")
    mode = table or vertex
    if mode == FOG["NONE"]:
        return
    span = st.first_span([("FogTableMode", None), ("FogVertexMode", None), ("FogEnable", None)])
    if table:
        st.diagnostics.warn("FogTableMode (pixel fog) is evaluated per vertex from the eye-space depth "
                            "and interpolated", span)
    p = fv.eye_position()
    d = b.call("length", p, type_=FLOAT) if st.boolean("RangeFogEnable") else b.swz(p, "z")

    def param(name: str, uniform: str) -> Expr:
        return b.ref(v.scalar_uniform(uniform, st.number_or_ref(name)))

    if mode == FOG["LINEAR"]:
        start, end = param("FogStart", "ffp_fogstart"), param("FogEnd", "ffp_fogend")
        factor: Expr = b.sat(b.div(b.sub(end, d), b.sub(end, start)))
    else:
        x = b.mul(d, param("FogDensity", "ffp_fogdensity"))
        if mode == FOG["EXP2"]:
            x = b.mul(x, x)
        factor = b.call("exp", b.binary("-", 0.0, x))
    v.emit(Comment(f"fog factor ({'table' if table else 'vertex'} mode {enum_name('FOG', mode)})", span))
    v.emit(Assign(v.output("FOG0", FLOAT), factor, span=span))
