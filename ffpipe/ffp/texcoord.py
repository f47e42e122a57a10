"""Texture-coordinate sets: what TexCoordIndex and TextureTransformFlags say about stage n's coordinate,
decoded in one place for the vertex and the fragment lowering.

D3D9 splits the work: the fixed-function vertex stage generates the coordinate and multiplies it by
TextureTransform[n] (COUNT2..COUNT4); the pixel stage only divides (PROJECTED). Under a vertex shader the
matrix is ignored and PROJECTED divides by the component COUNTn names (COUNT3: .z, COUNT4: .w; no count:
the last component the vertex program writes).
"""

from __future__ import annotations

from dataclasses import dataclass

from ..diagnostics import Span
from ..ir.module import ParamRef
from ..ir.nodes import Expr
from . import build as b
from .read import PassStates
from .states import TCI_INDEX_MASK, TTFF_PROJECTED

IDENTITY4 = tuple(float(i == j) for i in range(4) for j in range(4))
COUNT_MASK = 0xFF


@dataclass(frozen=True)
class CoordSet:
    """Stage `index`'s coordinate: TexCoordIndex (`tci`) and TextureTransformFlags (`ttff`)."""

    index: int
    tci: int
    ttff: int

    @property
    def coord_index(self) -> int:
        return self.tci & TCI_INDEX_MASK

    @property
    def texgen(self) -> int:
        return self.tci & ~TCI_INDEX_MASK

    @property
    def projected(self) -> bool:
        return bool(self.ttff & TTFF_PROJECTED)


def coord_set(states: PassStates, index: int) -> CoordSet:
    return CoordSet(index, states.integer("TexCoordIndex", index),
                    states.integer("TextureTransformFlags", index))


def ttff_span(states: PassStates, index: int) -> Span | None:
    return states.first_span([("TextureTransformFlags", index), ("TextureTransform", index),
                              ("TexCoordIndex", index)])


def transform_count(states: PassStates, cs: CoordSet) -> int:
    """The COUNTn of TextureTransformFlags (0 for DISABLE); a count above 4 warns and counts as 0."""
    count = cs.ttff & COUNT_MASK
    if count > 4:
        states.diagnostics.warn(f"TextureTransformFlags[{cs.index}] has a count of {count}; ffpipe applies "
                                "no transform", ttff_span(states, cs.index))
        return 0
    return count


def has_matrix(count: int) -> bool:
    """Whether a transform count (`transform_count`) multiplies the coordinate by TextureTransform[n]
    (COUNT2..COUNT4; COUNT1 and DISABLE apply no matrix)."""
    return 2 <= count <= 4


def texture_matrix(states: PassStates, index: int) -> tuple[float, ...] | ParamRef:
    """TextureTransform[n] as a uniform value (identity when the pass leaves it)."""
    value = states.matrix_or_ref("TextureTransform", index)
    return IDENTITY4 if value is None else value


def matrix_is_identity(states: PassStates, index: int) -> bool:
    """True when TextureTransform[n] is known to be the identity (unset, or a parameter initialised so)."""
    value = states.matrix_or_ref("TextureTransform", index)
    if isinstance(value, ParamRef):
        param = states.effect.parameters.get(value.name)
        value = param.value if param is not None else None
        return value is not None and tuple(float(v) for v in value) == IDENTITY4
    return value is None or tuple(value) == IDENTITY4


def pad_coord(x: Expr, width: int) -> Expr:
    """A coordinate as float4 for a TextureTransform: the first missing component is 1, the rest 0."""
    fill = {1: (1.0, 0.0, 0.0), 2: (1.0, 0.0), 3: (1.0,), 4: ()}[width]
    return b.float4(x, *fill) if fill else x


def divisor_component(count: int, width: int) -> int:
    """The component PROJECTED divides by: the one COUNTn names, else the last the vertex stage writes."""
    return count - 1 if count >= 2 else width - 1
