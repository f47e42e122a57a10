"""The point size the fixed-function vertex stage writes (PSIZE0), for point primitives.

The size is the vertex's PSIZE when the vertices carry one, else PointSize; with PointScaleEnable it is
scaled by H * sqrt(1 / (A + B d + C d^2)) (d the eye-space distance |P_eye|, H the viewport height in
pixels, A, B, C the PointScale_ states; a sum <= 0 counts as the smallest positive one, so the size stays
finite and PointSize_Max bounds it). The rasterizer clamps every size to [PointSize_Min, PointSize_Max].
Without a vertex PSIZE and without scaling nothing is written: the render state's PointSize applies.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...ir.nodes import Assign, Comment, Expr
from ...ir.types import FLOAT, FLOAT2
from .. import build as b

if TYPE_CHECKING:
    from .program import FixedVertex

VIEWPORT_SEMANTIC = "VIEWPORTPIXELSIZE"


def emit_point_size(fv: FixedVertex) -> None:
    st, v = fv.states, fv.v
    own = fv.elements.declared("PSIZE0")
    scale = st.boolean("PointScaleEnable") and not fv.pretransformed
    if not own and not scale:
        return
    span = st.first_span([("PointScaleEnable", None), ("PointSize", None)])
    size: Expr = b.ref(v.input("PSIZE0", FLOAT)) if own else \
        b.ref(v.scalar_uniform("ffp_pointsize", st.number_or_ref("PointSize")))
    if scale:
        d = b.call("length", fv.eye_position(), type_=FLOAT)

        def param(name: str) -> Expr:
            return b.ref(v.scalar_uniform(f"ffp_{name.lower()}", st.number_or_ref(name)))

        total = b.add(b.add(param("PointScale_A"), b.mul(param("PointScale_B"), d)),
                      b.mul(param("PointScale_C"), b.mul(d, d)))
        height = b.swz(b.ref(v.bound_uniform("ffp_viewport", FLOAT2, VIEWPORT_SEMANTIC)), "y")
        v.emit(Comment("PointScaleEnable: size * H * sqrt(1 / (A + B d + C d^2))", span))
        size = b.mul(b.mul(size, height), b.call("sqrt", b.div(1.0, b.vmax(total, b.TINY))))
    v.emit(Assign(v.output("PSIZE0", FLOAT), size, span=span))
