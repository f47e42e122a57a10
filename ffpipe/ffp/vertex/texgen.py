"""Texture coordinates of the fixed-function vertex stage: TexCoordIndex's generation modes (camera-space
normal, position, reflection vector, sphere map) and the TextureTransform[n] product (COUNT2..COUNT4)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from ...diagnostics import EffectError
from ...ir.nodes import Assign, Comment, Expr
from ...ir.types import FLOAT, FLOAT2, FLOAT4X4, vec
from .. import build as b
from ..states import ENUMS, enum_name
from ..texcoord import CoordSet, has_matrix, pad_coord, texture_matrix, transform_count, ttff_span

if TYPE_CHECKING:
    from .program import FixedVertex

TCI = ENUMS["TSS_TCI"]


def generated(fv: FixedVertex, st: CoordSet) -> Expr:
    """The float4 a TexCoordIndex generation mode gives."""
    gen = st.texgen
    if gen == TCI["CAMERASPACENORMAL"]:
        return b.float4(fv.eye_normal(), 1.0)
    if gen == TCI["CAMERASPACEPOSITION"]:
        return b.float4(fv.eye_position(), 1.0)
    r = b.call("reflect", b.call("normalize", fv.eye_position()), fv.eye_normal())
    if gen == TCI["CAMERASPACEREFLECTIONVECTOR"]:
        return b.float4(r, 1.0)
    # SPHEREMAP: the references give no formula for D3D9's conventions, so this is ffpipe's choice (the
    # one effects/chrome.fx computes in HLSL). D3D eye space has y up and looks down +z, so the sphere
    # faces the eye along -z: m = 2 |r - (0, 0, 1)| = 2 sqrt(rx^2 + ry^2 + (rz - 1)^2). Texture v grows
    # downward, so a reflection pointing up samples the top of the image: v = 0.5 - ry / m.
    states, v = fv.states, fv.v
    span = states.span("TexCoordIndex", st.index)
    states.diagnostics.warn(
        f"TexCoordIndex[{st.index}] = SPHEREMAP: D3D9 documents no formula; ffpipe uses "
        "u = r.x / m + 0.5, v = 0.5 - r.y / m, m = 2 |r - (0, 0, 1)| with r the eye-space reflection "
        "(the eye looks down +z, y up; texture v grows downward)", span)
    v.emit(Comment("SPHEREMAP: m = 2 |r - (0, 0, 1)|, u = r.x / m + 0.5, v = 0.5 - r.y / m "
                   "(eye space y up, texture v down)", span))
    rv = v.local(f"sphere_r{st.index}", vec(3))
    v.emit(Assign(rv, r))
    m = b.mul(2.0, b.call("length", b.sub(b.ref(rv), b.const(0.0, 0.0, 1.0)), type_=FLOAT))
    u = b.add(b.div(b.swz(b.ref(rv), "x"), m), 0.5)
    vv = b.sub(0.5, b.div(b.swz(b.ref(rv), "y"), m))
    return b.float4(u, vv, 0.0, 1.0)


def emit_texcoord(fv: FixedVertex, cs: CoordSet) -> None:
    """TEXCOORDn for coordinate set n: passed through or generated, then times TextureTransform[n]."""
    st, v = fv.states, fv.v
    n = cs.index
    span = st.span("TexCoordIndex", n)
    if cs.texgen and fv.pretransformed:
        st.diagnostics.warn(f"TexCoordIndex[{n}] generates coordinates from camera space, which pre-transformed "
                            f"vertices do not have; ffpipe passes TEXCOORD{cs.coord_index} on", span)
        coord, width = b.ref(v.input(f"TEXCOORD{cs.coord_index}", FLOAT2)), 2
    elif cs.texgen:
        if cs.texgen not in TCI.values():
            raise EffectError(f"TexCoordIndex[{n}] has unknown generation flags {cs.texgen:#x}", span)
        v.emit(Comment(f"stage {n}: TexCoordIndex = {enum_name('TSS_TCI', cs.texgen)}", span))
        coord, width = generated(fv, cs), 4
    else:
        coord, width = b.ref(v.input(f"TEXCOORD{cs.coord_index}", FLOAT2)), 2
    count = transform_count(st, cs)
    if has_matrix(count):
        tspan = ttff_span(st, n)
        m = v.uniform(f"ffp_textransform{n}", FLOAT4X4, texture_matrix(st, n))
        v.emit(Comment(f"stage {n}: TextureTransformFlags COUNT{count}: coordinate (padded with 1) "
                       f"* TextureTransform[{n}]", tspan))
        coord, width = b.swz(b.matmul(pad_coord(coord, width), b.ref(m)), "xyzw"[:count]), count
        span = tspan
    v.emit(Assign(v.output(f"TEXCOORD{n}", vec(width)), coord, span=span))
