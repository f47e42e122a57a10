"""Typed IR constructors for the lowering: each helper infers the result type, so op formulas read like math.

Only what the fixed-function lowering needs; every node it returns is an ordinary `ffpipe.ir.nodes` node.
"""

from __future__ import annotations

from ..ir.nodes import (
    Binary,
    Call,
    Const,
    Construct,
    Convert,
    Expr,
    Ref,
    Select,
    Swizzle,
    Unary,
    Var,
)
from ..ir.types import FLOAT, Type, vec

Operand = Expr | float

_COMPONENTS = {"x": 0, "y": 1, "z": 2, "w": 3, "r": 0, "g": 1, "b": 2, "a": 3}


def const(*values: float) -> Const:
    """A float scalar or floatN literal."""
    return Const(vec(len(values)), tuple(float(v) for v in values))


def splat(value: float, type_: Type) -> Const:
    """`value` in every component of a float type."""
    return Const(type_, (float(value),) * type_.size)


def ref(var: Var) -> Ref:
    return Ref(var)


def swz(base: Expr, comps: str) -> Expr:
    """`base.xyz`; a scalar base may be replicated (`s.xxx`). Returns base itself for an identity swizzle."""
    idx = tuple(_COMPONENTS[c] for c in comps)
    width = base.type.shape[0] if base.type.is_vector else 1
    if base.type.is_vector and idx == tuple(range(width)):
        return base
    if not base.type.is_vector and idx == (0,):
        return base
    return Swizzle(base, idx, vec(len(idx), base.type.base))


def comp(base: Expr, index: int) -> Expr:
    """One component of a vector as a scalar (a scalar is returned as is)."""
    if not base.type.is_vector:
        return base
    return Swizzle(base, (index,), vec(1, base.type.base))


def _lift(value: Operand) -> Expr:
    return value if isinstance(value, Expr) else const(float(value))


def _arith_type(a: Expr, b: Expr) -> Type:
    if a.type.shape == b.type.shape:
        return a.type
    if a.type.shape == ():
        return b.type
    if b.type.shape == ():
        return a.type
    raise ValueError(f"shape mismatch: {a.type} and {b.type}")


def binary(op: str, a: Operand, b: Operand) -> Binary:
    left, right = _lift(a), _lift(b)
    t = _arith_type(left, right)
    if op in ("<", "<=", ">", ">=", "==", "!=", "&&", "||"):
        t = t.with_base("bool")
    return Binary(op, left, right, t)


def add(a: Operand, b: Operand) -> Binary:
    return binary("+", a, b)


def sub(a: Operand, b: Operand) -> Binary:
    return binary("-", a, b)


def mul(a: Operand, b: Operand) -> Binary:
    return binary("*", a, b)


def div(a: Operand, b: Operand) -> Binary:
    return binary("/", a, b)


def call(func: str, *args: Operand, type_: Type | None = None) -> Call:
    lifted = tuple(_lift(a) for a in args)
    return Call(func, lifted, type_ or lifted[0].type)


def sat(x: Expr) -> Call:
    """HLSL saturate: clamp to [0, 1] per component."""
    return call("saturate", x)


def dot(a: Expr, b: Expr) -> Call:
    return call("dot", a, b, type_=FLOAT)


def matmul(v: Expr, m: Expr) -> Call:
    """Row vector times matrix (HLSL `mul(v, M)`): result has M's column count."""
    return call("mul", v, m, type_=vec(m.type.cols))


def construct(type_: Type, *parts: Operand) -> Construct:
    return Construct(type_, tuple(_lift(p) for p in parts))


def float4(*parts: Operand) -> Construct:
    return construct(vec(4), *parts)


def float2(*parts: Operand) -> Construct:
    return construct(vec(2), *parts)


def convert(x: Expr, type_: Type) -> Expr:
    return x if x.type == type_ else Convert(x, type_)


def neg(x: Expr) -> Unary:
    return Unary("-", x, x.type)


def select(cond: Expr, if_true: Operand, if_false: Operand) -> Select:
    """`cond ? a : b` (a scalar bool `cond` picks a whole value)."""
    return Select(cond, _lift(if_true), _lift(if_false))


def vmax(a: Operand, b: Operand) -> Call:
    left, right = _lift(a), _lift(b)
    return call("max", left, right, type_=_arith_type(left, right))


# The smallest squared length `safe_normalize` divides by: a zero vector then stays zero, never NaN.
TINY = 1e-30


def safe_normalize(v: Expr) -> Binary:
    """v / |v|, and 0 for a zero vector: v * rsqrt(max(dot(v, v), TINY))."""
    return mul(v, call("rsqrt", vmax(dot(v, v), TINY)))
