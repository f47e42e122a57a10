"""Vertex blending and tweening: the object-space position and normal, and the world matrices they blend.

- VertexBlend nWEIGHTS (n = 1..3) blends over WorldTransform[0..n] with the vertex's BLENDWEIGHT: weights
  w0..w(n-1) from it, the last 1 - (w0 + ... + w(n-1)). The eye position is sum(w_k * (P * World_k * View))
  and the normal sum(w_k * (N * normal matrix_k)).
- IndexedVertexBlendEnable takes matrix k from BLENDINDICES[k] (n + 1 of them; with VertexBlend DISABLE or
  0WEIGHTS one matrix, weight 1). The pick is a chain of selects over the WorldTransform indices the pass or
  the device sets (index 0 is always one of them: the scene's World when unset); any other index is the
  identity World. So no matrix is indexed dynamically.
- TWEENING: P = POSITION0 + TweenFactor * (POSITION1 - POSITION0), the same for NORMAL0 / NORMAL1.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from ...diagnostics import EffectError
from ...ir.nodes import Assign, Comment, Expr, Var
from ...ir.types import FLOAT, FLOAT3, FLOAT4, FLOAT4X4, mat
from .. import build as b
from ..host_values import MatrixProduct
from ..read import PassStates
from ..states import ENUMS

if TYPE_CHECKING:
    from .program import FixedVertex

VBF = ENUMS["VBF"]


@dataclass(frozen=True)
class BlendKey:
    """`matrices` blended (0: no blending), `indexed` (BLENDINDICES picks them), `tween`."""

    matrices: int = 0
    indexed: bool = False
    tween: bool = False


def blend_key(states: PassStates) -> BlendKey:
    mode = states.integer("VertexBlend")
    if mode == VBF["TWEENING"]:
        return BlendKey(tween=True)
    weights = mode if mode in (VBF["1WEIGHTS"], VBF["2WEIGHTS"], VBF["3WEIGHTS"]) else 0
    if mode not in (VBF["DISABLE"], VBF["0WEIGHTS"]) and not weights:
        raise EffectError(f"VertexBlend = {mode} is not a blend mode", states.span("VertexBlend"))
    indexed = states.boolean("IndexedVertexBlendEnable")
    if not weights and not indexed:
        return BlendKey()
    return BlendKey(weights + 1, indexed)


def tweened(fv: FixedVertex, semantic: str, width: int) -> Expr:
    """The semantic's element 0, or with TWEENING element 0 + TweenFactor * (element 1 - element 0)."""
    t = FLOAT4 if width == 4 else FLOAT3
    first = b.ref(fv.v.input(f"{semantic}0", t))
    if not fv.blend.tween:
        return first
    factor = b.ref(fv.v.scalar_uniform("ffp_tweenfactor", fv.states.number_or_ref("TweenFactor")))
    second = b.ref(fv.v.input(f"{semantic}1", t))
    return b.add(first, b.mul(factor, b.sub(second, first)))


class Blend:
    """The blended eye-space position and normal of one vertex (only used when `fv.blend.matrices`)."""

    def __init__(self, fv: FixedVertex):
        self.fv = fv
        key = fv.blend
        v = fv.v
        span = fv.states.first_span([("VertexBlend", None), ("IndexedVertexBlendEnable", None)])
        v.emit(Comment(f"vertex blending over {key.matrices} world matrices"
                       f"{' picked by BLENDINDICES' if key.indexed else ''}", span))
        weights = b.ref(v.input("BLENDWEIGHT0", FLOAT4))
        n = key.matrices
        self.weights: list[Expr] = [b.comp(weights, k) for k in range(n - 1)]
        rest = b.const(1.0)
        for w in self.weights:
            rest = b.sub(rest, w)
        last = v.local("blend_last_weight", FLOAT)
        v.emit(Assign(last, rest))
        self.weights.append(b.ref(last))
        if key.indexed:
            indices = b.ref(v.input("BLENDINDICES0", FLOAT4))
            self.slots = [b.call("floor", b.add(b.comp(indices, k), 0.5)) for k in range(n)]
            sets = fv.states.indices("WorldTransform")
            self.candidates = sorted(sets | {0})
        else:
            self.slots = []
            self.candidates = list(range(n))

    def _pick(self, k: int, table: dict[int, Var], fallback: Var) -> Expr:
        """Matrix k of the blend: the candidate BLENDINDICES[k] names (a select chain; an index no state sets
        is `fallback`), or without indices table[k]."""
        if not self.fv.blend.indexed:
            return b.ref(table[k])
        value: Expr = b.ref(fallback)
        for c in reversed(self.candidates):
            value = b.select(b.binary("==", self.slots[k], float(c)), b.ref(table[c]), value)
        return value

    def _sum(self, terms: list[Expr]) -> Expr:
        total = b.mul(terms[0], self.weights[0])
        for term, weight in zip(terms[1:], self.weights[1:], strict=True):
            total = b.add(total, b.mul(term, weight))
        return total

    def eye_position(self, pos: Expr) -> Expr:
        """sum(w_k * (P * World_k * View))."""
        fv, v = self.fv, self.fv.v
        table = {c: v.uniform(f"ffp_worldview{c}", FLOAT4X4, fv.transforms.world_view(c)) for c in self.candidates}
        fallback = v.uniform("ffp_view", FLOAT4X4, MatrixProduct((fv.transforms.view,)))
        n = len(self.weights)
        return self._sum([b.swz(b.matmul(pos, self._pick(k, table, fallback)), "xyz") for k in range(n)])

    def eye_normal(self, normal: Expr) -> Expr:
        """sum(w_k * (N * normal matrix_k))."""
        fv, v = self.fv, self.fv.v
        table = {c: v.uniform(f"ffp_normalmatrix{c}", mat(3, 3), fv.transforms.normal_matrix(c))
                 for c in self.candidates}
        fallback = v.uniform("ffp_viewnormal", mat(3, 3), MatrixProduct((fv.transforms.view,), normal_matrix=True))
        n = len(self.weights)
        return self._sum([b.matmul(normal, self._pick(k, table, fallback)) for k in range(n)])
