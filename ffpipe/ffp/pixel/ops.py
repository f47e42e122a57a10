"""The texture-stage operations (D3DTOP_*) as one table: which arguments each reads and the IR it emits.

Each emitter gets the already-modified arguments of one channel group (colour: float3, alpha: float) and
returns an expression of the same shape, written as the op's formula in docs/effect-format.md. `a.alpha` is the
alpha of a modified argument, which the colour-only ops read; in the alpha group it is the value itself.
DISABLE and the bump-mapping ops change no register and are handled by the stage chain (stages.py).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ...ir.nodes import Expr
from .. import build as b
from ..states import ENUMS


@dataclass(frozen=True)
class Arg:
    """One argument after COMPLEMENT / ALPHAREPLICATE: `value` in the group's shape, `alpha` a scalar."""

    value: Expr
    alpha: Expr


@dataclass(frozen=True)
class OpInputs:
    """What an op formula may read: its arguments by number (0, 1, 2) and the blend alphas (raw `.a` of
    DIFFUSE, this stage's TEXTURE, TFACTOR, CURRENT)."""

    args: dict[int, Arg]
    blend_alpha: dict[str, Callable[[], Expr]]
    is_color: bool

    @property
    def a0(self) -> Expr:
        return self.args[0].value

    @property
    def a1(self) -> Expr:
        return self.args[1].value

    @property
    def a2(self) -> Expr:
        return self.args[2].value


@dataclass(frozen=True)
class OpDef:
    """`args`: the arguments the formula reads; `blend`: the source whose alpha it blends by (or None);
    `emit`: the formula (None for DISABLE / BUMPENVMAP*, which the chain handles)."""

    name: str
    args: tuple[int, ...]
    emit: Callable[[OpInputs], Expr] | None
    blend: str | None = None


def _blend(source: str) -> Callable[[OpInputs], Expr]:
    def emit(o: OpInputs) -> Expr:
        al = o.blend_alpha[source]()
        return b.add(b.mul(o.a1, al), b.mul(o.a2, b.sub(1.0, al)))
    return emit


def _blend_texture_pm(o: OpInputs) -> Expr:
    return b.sat(b.add(o.a1, b.mul(o.a2, b.sub(1.0, o.blend_alpha["texture"]()))))


def _dot3(o: OpInputs) -> Expr:
    if o.is_color:
        d = b.sat(b.mul(4.0, b.dot(b.sub(o.a1, 0.5), b.sub(o.a2, 0.5))))
        return b.swz(d, "xxx")
    # As an AlphaOp the formula reads the .a of each argument, like every alpha op.
    return b.sat(b.mul(4.0, b.mul(b.sub(o.a1, 0.5), b.sub(o.a2, 0.5))))


def _a1_alpha(o: OpInputs) -> Expr:
    return o.args[1].alpha


_OPS: list[OpDef] = [
    OpDef("DISABLE", (), None),
    OpDef("SELECTARG1", (1,), lambda o: o.a1),
    OpDef("SELECTARG2", (2,), lambda o: o.a2),
    OpDef("MODULATE", (1, 2), lambda o: b.sat(b.mul(o.a1, o.a2))),
    OpDef("MODULATE2X", (1, 2), lambda o: b.sat(b.mul(2.0, b.mul(o.a1, o.a2)))),
    OpDef("MODULATE4X", (1, 2), lambda o: b.sat(b.mul(4.0, b.mul(o.a1, o.a2)))),
    OpDef("ADD", (1, 2), lambda o: b.sat(b.add(o.a1, o.a2))),
    OpDef("ADDSIGNED", (1, 2), lambda o: b.sat(b.sub(b.add(o.a1, o.a2), 0.5))),
    OpDef("ADDSIGNED2X", (1, 2), lambda o: b.sat(b.mul(2.0, b.sub(b.add(o.a1, o.a2), 0.5)))),
    OpDef("SUBTRACT", (1, 2), lambda o: b.sat(b.sub(o.a1, o.a2))),
    OpDef("ADDSMOOTH", (1, 2), lambda o: b.sat(b.add(o.a1, b.mul(o.a2, b.sub(1.0, o.a1))))),
    OpDef("BLENDDIFFUSEALPHA", (1, 2), _blend("diffuse"), blend="diffuse"),
    OpDef("BLENDTEXTUREALPHA", (1, 2), _blend("texture"), blend="texture"),
    OpDef("BLENDFACTORALPHA", (1, 2), _blend("tfactor"), blend="tfactor"),
    OpDef("BLENDTEXTUREALPHAPM", (1, 2), _blend_texture_pm, blend="texture"),
    OpDef("BLENDCURRENTALPHA", (1, 2), _blend("current"), blend="current"),
    OpDef("PREMODULATE", (1,), lambda o: o.a1),
    OpDef("MODULATEALPHA_ADDCOLOR", (1, 2), lambda o: b.sat(b.add(o.a1, b.mul(_a1_alpha(o), o.a2)))),
    OpDef("MODULATECOLOR_ADDALPHA", (1, 2), lambda o: b.sat(b.add(b.mul(o.a1, o.a2), _a1_alpha(o)))),
    OpDef("MODULATEINVALPHA_ADDCOLOR", (1, 2),
          lambda o: b.sat(b.add(b.mul(b.sub(1.0, _a1_alpha(o)), o.a2), o.a1))),
    OpDef("MODULATEINVCOLOR_ADDALPHA", (1, 2),
          lambda o: b.sat(b.add(b.mul(b.sub(1.0, o.a1), o.a2), _a1_alpha(o)))),
    OpDef("BUMPENVMAP", (), None),
    OpDef("BUMPENVMAPLUMINANCE", (), None),
    OpDef("DOTPRODUCT3", (1, 2), _dot3),
    OpDef("MULTIPLYADD", (0, 1, 2), lambda o: b.sat(b.add(o.a0, b.mul(o.a1, o.a2)))),
    OpDef("LERP", (0, 1, 2), lambda o: b.add(b.mul(o.a0, o.a1), b.mul(b.sub(1.0, o.a0), o.a2))),
]

TOP = ENUMS["TOP"]
OPS: dict[int, OpDef] = {TOP[op.name]: op for op in _OPS}
assert len(OPS) == len(TOP) == 26

DISABLE = TOP["DISABLE"]
SELECTARG1 = TOP["SELECTARG1"]
PREMODULATE = TOP["PREMODULATE"]
DOTPRODUCT3 = TOP["DOTPRODUCT3"]
BUMP_OPS = (TOP["BUMPENVMAP"], TOP["BUMPENVMAPLUMINANCE"])
BUMPENVMAPLUMINANCE = TOP["BUMPENVMAPLUMINANCE"]
