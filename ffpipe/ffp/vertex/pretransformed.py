"""Pre-transformed vertices (POSITIONT, FVF XYZRHW): the position is already in D3D9 window space and skips
the transform, lighting and clip planes.

(x, y) are window pixels with pixel centres on integers (y down), z the depth in [0, 1] and rhw = 1 / w. The
program rebuilds a clip-space position whose perspective divide gives them back and whose w makes
interpolation perspective-correct: ndc = (2x / W - 1, 1 - 2y / H), clip = (ndc * w, z * w, w) with w = 1 / rhw
(W, H: the viewport in pixels, the VIEWPORTPIXELSIZE semantic). ffpipe's half-pixel offset then puts D3D9's
pixel centres where the rasterizers sample. An rhw that is not a finite number above 1e-30 (0, negative,
NaN, infinite, or so small that 1 / rhw would overflow) gives w = 1, as if the vertex had rhw = 1.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...ir.nodes import Assign, Comment, Expr
from ...ir.types import FLOAT, FLOAT2, FLOAT4
from .. import build as b
from .points import VIEWPORT_SEMANTIC

if TYPE_CHECKING:
    from .program import FixedVertex

MIN_RHW, MAX_RHW = 1e-30, 3.4028234663852886e38


def pretransformed_clip(fv: FixedVertex) -> Expr:
    v = fv.v
    p = b.ref(v.input("POSITIONT0", FLOAT4))
    size = b.ref(v.bound_uniform("ffp_viewport", FLOAT2, VIEWPORT_SEMANTIC))
    rhw = b.swz(p, "w")
    v.emit(Comment("POSITIONT: window (x, y) pixels, z depth, rhw = 1 / w -> clip (ndc * w, z * w, w)"))
    w = v.local("pretransformed_w", FLOAT)
    valid = b.binary("&&", b.binary(">", rhw, MIN_RHW), b.binary("<=", rhw, MAX_RHW))
    v.emit(Assign(w, b.select(valid, b.div(1.0, b.vmax(rhw, MIN_RHW)), 1.0)))
    ndc_x = b.sub(b.div(b.mul(2.0, b.swz(p, "x")), b.swz(size, "x")), 1.0)
    ndc_y = b.sub(1.0, b.div(b.mul(2.0, b.swz(p, "y")), b.swz(size, "y")))
    wr = b.ref(w)
    return b.float4(b.mul(ndc_x, wr), b.mul(ndc_y, wr), b.mul(b.swz(p, "z"), wr), wr)
