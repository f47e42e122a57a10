"""The one table of D3D9 shader assembly instructions: name, operand count, the models that have it, and
what it computes as IR.

Arithmetic formulas take the lowering context (`lower.Lowering`) and return the float4 value written to
the destination; the context applies write mask, instruction modifiers, ps_1_x's range and predication.
`src(i)` is source i as float4 with its swizzle and source modifiers applied. A formula of a scalar
instruction reads the first component of the swizzled source: with the replicate swizzle D3D9 asks
for (`.w`) that component, and without a swizzle `.x`, as the D3D9 reference says. Instructions without
a formula are declarations, texture kills or flow control, which `lower.py` handles by `kind`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ...ffp import build as b
from ...ir.nodes import Const, Construct, Expr, Select, Swizzle
from ...ir.types import FLOAT4, Type, vec
from .profiles import ALL, DYNAMIC, FLOW, PS, PS1, PS2, VS, VS2

if TYPE_CHECKING:
    from .lower import Lowering

# A formula gives the value written to the destination (None: the instruction writes nothing readable).
Formula = Callable[["Lowering"], "Expr | None"]

ARITH, TEX, DECL, DEF, FLOWCTL, PHASE, NOP = "arith", "tex", "decl", "def", "flow", "phase", "nop"


@dataclass(frozen=True)
class OpDef:
    """One instruction. `operands` counts every operand (destination first); a mapping gives the count per
    model family, and `compared` the count with a comparison suffix (`if_gt a, b`, `break_ge a, b`). `dest`:
    the first operand is written. `mask`: the components a destination may have (and gets when written
    without a mask). `formula`: what an arithmetic or texture instruction computes. `refused`: why ffpipe
    does not run it."""

    name: str
    operands: int | Mapping[str, int]
    families: frozenset[str]
    formula: Formula | None = None
    kind: str = ARITH
    dest: bool = True
    mask: str = "xyzw"
    refused: str | None = None
    compared: int | None = None

    def operand_count(self, family: str) -> int:
        if isinstance(self.operands, int):
            return self.operands
        return self.operands[family]


# ---------------------------------------------------------------- formula helpers


def pick(value: Expr, comps: tuple[int, ...]) -> Expr:
    """Components `comps` of a float4 value, looking through swizzles and replicated scalars, so a masked
    write of `dp3`'s replicated result reads the dot product once (`r0.w = dot(...)`, not `vec4(dot).w`)."""
    while isinstance(value, Swizzle):
        comps = tuple(value.comps[c] for c in comps)
        value = value.base
    if isinstance(value, Const) and value.type.base == "float" and not value.type.is_matrix:
        numbers = value.value if value.type.shape else value.value * 4
        return Const(vec(len(comps)), tuple(numbers[c] for c in comps))
    if value.type.shape == ():
        return value if len(comps) == 1 else Swizzle(value, comps, vec(len(comps)))
    if isinstance(value, Construct) and len(comps) == 1 and all(a.type.shape == () for a in value.args) \
            and len(value.args) == value.type.size:
        return value.args[comps[0]]
    return b.swz(value, "".join("xyzw"[c] for c in comps))


def _x(v: Expr) -> Expr:
    return pick(v, (0,))


def _y(v: Expr) -> Expr:
    return pick(v, (1,))


def _z(v: Expr) -> Expr:
    return pick(v, (2,))


def _w(v: Expr) -> Expr:
    return pick(v, (3,))


def _scalar(v: Expr) -> Expr:
    """The scalar a scalar instruction reads: the first component of its swizzled source."""
    return pick(v, (0,))


def _xyz(v: Expr) -> Expr:
    return b.swz(v, "xyz")


def _rep(s: Expr) -> Expr:
    """A scalar in all four components."""
    return b.swz(s, "xxxx")


def _f4(*parts) -> Expr:
    return b.float4(*parts)


def _select(cond: Expr, a: Expr | float, c: Expr | float, t: Type = FLOAT4) -> Expr:
    """Per component `cond ? a : c`; a number stands for itself in every component."""
    return Select(cond, *(v if isinstance(v, Expr) else b.splat(v, t) for v in (a, c)))


def _cmp(op: str, a: Expr, c: Expr | float) -> Expr:
    return b.binary(op, a, c)


def _dot3(a: Expr, c: Expr) -> Expr:
    return b.dot(_xyz(a), _xyz(c))


def _matrix(rows: int, dot: Callable[[Expr, Expr], Expr]) -> Formula:
    """m4x4 and friends: component i is dot(src0, the register src1 + i)."""
    def formula(c: Lowering) -> Expr:
        v = c.src(0)
        parts = [dot(v, c.src_register(1, i)) for i in range(rows)]
        return _f4(*parts, *([0.0] * (4 - rows)))
    return formula


def _dot4(a: Expr, c: Expr) -> Expr:
    return b.dot(a, c)


def _expp(c: Lowering) -> Expr:
    w = _scalar(c.src(0))
    if c.profile.family != "vs_1":
        return _rep(b.call("exp2", w))
    whole = b.call("floor", w)
    return _f4(b.call("exp2", whole), b.sub(w, whole), b.call("exp2", w), 1.0)


def _logp(c: Lowering) -> Expr:
    v = b.call("abs", _scalar(c.src(0)))
    if c.profile.family != "vs_1":
        return _rep(b.call("log2", v))
    exponent = b.call("floor", b.call("log2", v))
    return _f4(exponent, b.div(v, b.call("exp2", exponent)), b.call("log2", v), 1.0)


def _lit(c: Lowering) -> Expr:
    s = c.src(0)
    power = b.call("clamp", _w(s), b.const(-127.9961), b.const(127.9961))
    lit = b.binary("&&", _cmp(">", _x(s), 0.0), _cmp(">", _y(s), 0.0))
    spec = Select(lit, b.call("pow", _y(s), power), b.const(0.0))
    return _f4(1.0, b.call("max", _x(s), b.const(0.0)), spec, 1.0)


def _cnd(c: Lowering) -> Expr:
    if c.profile.family == "ps_1_4":
        return _select(_cmp(">", c.src(0), 0.5), c.src(1), c.src(2))
    return Select(_cmp(">", _w(c.src(0)), 0.5), c.src(1), c.src(2))


def _sincos(c: Lowering) -> Expr:
    a = _scalar(c.src(0))
    return _f4(b.call("cos", a), b.call("sin", a), 0.0, 0.0)


def _nrm(c: Lowering) -> Expr:
    v = c.src(0)
    return b.mul(v, b.call("rsqrt", _dot3(v, v)))


def _crs(c: Lowering) -> Expr:
    return _f4(b.call("cross", _xyz(c.src(0)), _xyz(c.src(1)), type_=vec(3)), 0.0)


# ---------------------------------------------------------------- texture formulas (ps_1_x stage reads)


def _tex(c: Lowering) -> Expr:
    n = c.dest_number
    return c.sample(n, *c.stage_coordinate(n))


def _texcoord(c: Lowering) -> Expr:
    return _f4(b.sat(_xyz(c.texcoord(c.dest_number))), 1.0)


def _texbem(luminance: bool) -> Formula:
    def formula(c: Lowering) -> Expr:
        m = c.dest_number
        bump = c.src(0)
        uv = b.add(b.swz(c.texcoord(m), "xy"), c.bump_offset(m, bump))
        texel = c.sample(m, uv)
        if not luminance:
            return texel
        scale, offset = c.bump_luminance(m)
        return b.mul(texel, b.sat(b.add(b.mul(_z(bump), scale), offset)))
    return formula


def _texreg(first: int, second: int) -> Formula:
    def formula(c: Lowering) -> Expr:
        t = c.src(0)
        return c.sample(c.dest_number, b.float2(b.comp(t, first), b.comp(t, second)))
    return formula


def _row_dot(c: Lowering) -> Expr:
    """dot(texture coordinate set m, t(n).rgb), the row of a texm3x2 / texm3x3 / texdp3 matrix."""
    return _dot3(c.texcoord(c.dest_number), c.src(0))


def _pad(c: Lowering) -> None:
    """texm3x2pad / texm3x3pad: a row of the matrix for the instruction that ends it; t<m> is not written."""
    c.push_pad(_row_dot(c))


def _texm_rows(c: Lowering, count: int) -> list[Expr]:
    return [*c.take_pads(count - 1), _row_dot(c)]


def _texm3x2tex(c: Lowering) -> Expr:
    u, v = _texm_rows(c, 2)
    return c.sample(c.dest_number, b.float2(u, v))


def _texm3x3tex(c: Lowering) -> Expr:
    u, v, _w3 = _texm_rows(c, 3)
    return c.sample(c.dest_number, b.float2(u, v))


def _texm3x3(c: Lowering) -> Expr:
    u, v, w = _texm_rows(c, 3)
    return _f4(u, v, w, 1.0)


def _reflect_sample(c: Lowering, eye: Expr) -> Expr:
    """Sample at R = 2 N (N.E) / (N.N) - E, the eye vector reflected about the normal the rows give."""
    normal = b.float4(*_texm_rows(c, 3), 0.0)
    n3 = _xyz(normal)
    r = b.sub(b.mul(n3, b.div(b.mul(b.dot(n3, eye), 2.0), b.dot(n3, n3))), eye)
    return c.sample(c.dest_number, b.swz(r, "xy"))


def _texm3x3spec(c: Lowering) -> Expr:
    return _reflect_sample(c, _xyz(c.src(1)))


def _texm3x3vspec(c: Lowering) -> Expr:
    m = c.dest_number
    eye = b.construct(vec(3), *(_w(c.texcoord(m - k)) for k in (2, 1, 0)))
    return _reflect_sample(c, eye)


def _texdp3(c: Lowering) -> Expr:
    return _rep(_row_dot(c))


def _texdp3tex(c: Lowering) -> Expr:
    return c.sample(c.dest_number, b.float2(_row_dot(c), 0.0))


def _texcrd(c: Lowering) -> Expr:
    return _f4(_xyz(c.src(0)), 1.0)


def _texld(c: Lowering) -> Expr:
    """ps_1_4: sample stage <dest number> at src.xy; ps_2_0 on: sample s<n> at src.xy."""
    if c.profile.family == "ps_1_4":
        return c.sample(c.dest_number, b.swz(c.src(0), "xy"))
    return c.sample(c.sampler_number(1), b.swz(c.src(0), "xy"))


def _texld_mode(mode: str) -> Formula:
    def formula(c: Lowering) -> Expr:
        coord = c.src(0)
        if mode == "proj":
            coord = _f4(b.swz(coord, "xy"), 0.0, _w(coord))
        return c.sample(c.sampler_number(1), coord, mode)
    return formula


# ---------------------------------------------------------------- the table

PS11_13 = frozenset({"ps_1_1", "ps_1_2"})
PS12_13 = frozenset({"ps_1_2"})
PS12_ON = frozenset({"ps_1_2", "ps_1_4"}) | PS2
VS2X = frozenset({"vs_2x", "vs_3"})
_SINCOS = {"vs_2": 4, "vs_2x": 4, "ps_2": 4, "ps_2x": 4, "vs_3": 2, "ps_3": 2}
_TEXLD = {"ps_1_4": 2, "ps_2": 3, "ps_2x": 3, "ps_3": 3}


def _ops(*defs: OpDef) -> dict[str, OpDef]:
    return {d.name: d for d in defs}


INSTRUCTIONS: dict[str, OpDef] = _ops(
    # Arithmetic.
    OpDef("mov", 2, ALL, lambda c: c.src(0)),
    OpDef("add", 3, ALL, lambda c: b.add(c.src(0), c.src(1))),
    OpDef("sub", 3, ALL, lambda c: b.sub(c.src(0), c.src(1))),
    OpDef("mul", 3, ALL, lambda c: b.mul(c.src(0), c.src(1))),
    OpDef("mad", 4, ALL, lambda c: b.add(b.mul(c.src(0), c.src(1)), c.src(2))),
    OpDef("dp3", 3, ALL, lambda c: _rep(_dot3(c.src(0), c.src(1)))),
    OpDef("dp4", 3, VS | PS12_ON, lambda c: _rep(b.dot(c.src(0), c.src(1)))),
    OpDef("rcp", 2, VS | PS2, lambda c: _rep(b.div(1.0, _scalar(c.src(0))))),
    OpDef("rsq", 2, VS | PS2, lambda c: _rep(b.call("rsqrt", b.call("abs", _scalar(c.src(0)))))),
    OpDef("min", 3, VS | PS2, lambda c: b.call("min", c.src(0), c.src(1))),
    OpDef("max", 3, VS | PS2, lambda c: b.call("max", c.src(0), c.src(1))),
    OpDef("slt", 3, VS, lambda c: _select(_cmp("<", c.src(0), c.src(1)), 1.0, 0.0)),
    OpDef("sge", 3, VS, lambda c: _select(_cmp(">=", c.src(0), c.src(1)), 1.0, 0.0)),
    OpDef("exp", 2, VS | PS2, lambda c: _rep(b.call("exp2", _scalar(c.src(0))))),
    OpDef("expp", 2, VS, _expp),
    OpDef("log", 2, VS | PS2, lambda c: _rep(b.call("log2", b.call("abs", _scalar(c.src(0)))))),
    OpDef("logp", 2, VS, _logp),
    OpDef("lit", 2, VS, _lit),
    OpDef("dst", 3, VS, lambda c: _f4(1.0, b.mul(_y(c.src(0)), _y(c.src(1))), _z(c.src(0)), _w(c.src(1)))),
    OpDef("frc", 2, VS | PS2, lambda c: b.call("frac", c.src(0))),
    OpDef("m4x4", 3, VS | PS2, _matrix(4, _dot4)),
    OpDef("m4x3", 3, VS | PS2, _matrix(3, _dot4), mask="xyz"),
    OpDef("m3x4", 3, VS | PS2, _matrix(4, _dot3)),
    OpDef("m3x3", 3, VS | PS2, _matrix(3, _dot3), mask="xyz"),
    OpDef("m3x2", 3, VS | PS2, _matrix(2, _dot3), mask="xy"),
    OpDef("abs", 2, VS2 | PS2, lambda c: b.call("abs", c.src(0))),
    OpDef("nrm", 2, VS2 | PS2, _nrm),
    OpDef("pow", 3, VS2 | PS2,
          lambda c: _rep(b.call("pow", b.call("abs", _scalar(c.src(0))), _scalar(c.src(1))))),
    OpDef("crs", 3, VS2 | PS2, _crs, mask="xyz"),
    OpDef("sincos", _SINCOS, VS2 | PS2, _sincos, mask="xy"),
    OpDef("lrp", 4, VS2 | PS, lambda c: b.add(b.mul(c.src(0), b.sub(c.src(1), c.src(2))), c.src(2))),
    OpDef("cmp", 4, PS12_ON, lambda c: _select(_cmp(">=", c.src(0), 0.0), c.src(1), c.src(2))),
    OpDef("cnd", 4, PS1, _cnd),
    OpDef("dp2add", 4, PS2,
          lambda c: _rep(b.add(b.dot(b.swz(c.src(0), "xy"), b.swz(c.src(1), "xy")), _scalar(c.src(2))))),
    OpDef("sgn", 4, VS2X, lambda c: b.call("sign", c.src(0))),
    OpDef("mova", 2, VS2, lambda c: c.src(0)),  # the write to a0 rounds
    OpDef("nop", 0, ALL, kind=NOP, dest=False),
    OpDef("dsx", 2, frozenset({"ps_2x", "ps_3"}), refused="derivative instructions (dsx, dsy) are not supported"),
    OpDef("dsy", 2, frozenset({"ps_2x", "ps_3"}), refused="derivative instructions (dsx, dsy) are not supported"),
    # Declarations and constants.
    OpDef("dcl", 1, ALL, kind=DECL, dest=False),
    OpDef("def", 5, ALL, kind=DEF, dest=False),
    OpDef("defi", 5, FLOW, kind=DEF, dest=False),
    OpDef("defb", 2, FLOW, kind=DEF, dest=False),
    # ps_1_1 .. ps_1_3 texture addressing: t<m> from texture coordinate set m and stage m.
    OpDef("tex", 1, PS11_13, _tex, kind=TEX),
    OpDef("texcoord", 1, PS11_13, _texcoord, kind=TEX),
    OpDef("texkill", 1, PS, kind=TEX, dest=False),
    OpDef("texbem", 2, PS11_13, _texbem(False), kind=TEX),
    OpDef("texbeml", 2, PS11_13, _texbem(True), kind=TEX),
    OpDef("texreg2ar", 2, PS11_13, _texreg(3, 0), kind=TEX),
    OpDef("texreg2gb", 2, PS11_13, _texreg(1, 2), kind=TEX),
    OpDef("texreg2rgb", 2, PS12_13, _texreg(0, 1), kind=TEX),
    OpDef("texm3x2pad", 2, PS11_13, _pad, kind=TEX),
    OpDef("texm3x2tex", 2, PS11_13, _texm3x2tex, kind=TEX),
    OpDef("texm3x3pad", 2, PS11_13, _pad, kind=TEX),
    OpDef("texm3x3tex", 2, PS11_13, _texm3x3tex, kind=TEX),
    OpDef("texm3x3", 2, PS12_13, _texm3x3, kind=TEX),
    OpDef("texm3x3spec", 3, PS11_13, _texm3x3spec, kind=TEX),
    OpDef("texm3x3vspec", 2, PS11_13, _texm3x3vspec, kind=TEX),
    OpDef("texdp3", 2, PS12_13, _texdp3, kind=TEX),
    OpDef("texdp3tex", 2, PS12_13, _texdp3tex, kind=TEX),
    OpDef("texm3x2depth", 2, PS12_13, kind=TEX, refused="texm3x2depth writes depth, which ffpipe does not"),
    OpDef("texdepth", 1, frozenset({"ps_1_4"}), kind=TEX, refused="texdepth writes depth, which ffpipe does not"),
    # ps_1_4 and later.
    OpDef("texcrd", 2, frozenset({"ps_1_4"}), _texcrd, kind=TEX, mask="xyz"),
    OpDef("texld", _TEXLD, frozenset({"ps_1_4"}) | PS2, _texld, kind=TEX),
    OpDef("texldp", 3, PS2, _texld_mode("proj"), kind=TEX),
    OpDef("texldb", 3, PS2, _texld_mode("bias"), kind=TEX),
    OpDef("texldl", 3, frozenset({"ps_3", "vs_3"}), _texld_mode("lod"), kind=TEX),
    OpDef("texldd", 5, frozenset({"ps_2x", "ps_3"}), kind=TEX,
          refused="texldd (explicit gradients) is not supported"),
    OpDef("phase", 0, frozenset({"ps_1_4"}), kind=PHASE, dest=False),
    # Flow control: structured, unrolled or lowered to IR if/else by lower.py.
    OpDef("if", 1, FLOW, kind=FLOWCTL, dest=False, compared=2),
    OpDef("else", 0, FLOW, kind=FLOWCTL, dest=False),
    OpDef("endif", 0, FLOW, kind=FLOWCTL, dest=False),
    OpDef("rep", 1, FLOW, kind=FLOWCTL, dest=False),
    OpDef("endrep", 0, FLOW, kind=FLOWCTL, dest=False),
    OpDef("loop", 2, FLOW, kind=FLOWCTL, dest=False),
    OpDef("endloop", 0, FLOW, kind=FLOWCTL, dest=False),
    OpDef("break", 0, DYNAMIC, kind=FLOWCTL, dest=False, compared=2),
    OpDef("breakp", 1, DYNAMIC, kind=FLOWCTL, dest=False),
    OpDef("call", 1, FLOW, kind=FLOWCTL, dest=False),
    OpDef("callnz", 2, FLOW, kind=FLOWCTL, dest=False),
    OpDef("label", 1, FLOW, kind=FLOWCTL, dest=False),
    OpDef("ret", 0, FLOW, kind=FLOWCTL, dest=False),
    OpDef("setp", 3, DYNAMIC, lambda c: b.binary(c.comparison, c.src(0), c.src(1))),
)

# Comparison suffixes of if_comp, break_comp and setp_comp -> IR operator.
COMPARISONS = {"gt": ">", "lt": "<", "ge": ">=", "le": "<=", "eq": "==", "ne": "!="}
# Instruction modifiers: result shifts (ps_1_x) and the ones that change nothing ffpipe computes.
SHIFTS = {"x2": 2.0, "x4": 4.0, "x8": 8.0, "d2": 0.5, "d4": 0.25, "d8": 0.125}
NO_EFFECT = ("pp", "centroid")
# Source modifiers and the models that have them.
SOURCE_MODIFIERS = {"bias": PS1, "bx2": PS1, "x2": frozenset({"ps_1_4"}), "abs": frozenset({"vs_3", "ps_3"}),
                    "dz": frozenset({"ps_1_4"}), "db": frozenset({"ps_1_4"}), "dw": frozenset({"ps_1_4"}),
                    "da": frozenset({"ps_1_4"})}
