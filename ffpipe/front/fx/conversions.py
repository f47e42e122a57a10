"""HLSL's implicit conversions and constant folding, shared by every expression the front end lowers.

HLSL converts silently where GLSL would not: int literals to float, a scalar to any vector (broadcast), a
longer vector to a shorter one (truncation, with a warning). The IR makes each of these explicit as a
Convert (or folds it into a Const) so that back ends never guess.
"""

from __future__ import annotations

import math
import operator

from ...diagnostics import Diagnostics, EffectError, Span
from ...ir.nodes import Binary, Call, Const, Convert, Expr, Index, Unary, reshape_allowed
from ...ir.types import BOOL, Type

ARITHMETIC = ("+", "-", "*", "/")
LOGIC = ("&&", "||")


def _cast_number(value: float, base: str) -> float:
    if base == "bool":
        return 1.0 if value != 0 else 0.0
    if base == "int":
        return float(math.trunc(value))
    return float(value)


def _reshape_values(values: tuple[float, ...], src: Type, dst: Type) -> tuple[float, ...]:
    """The components a Convert keeps: broadcast a scalar, or the leading block of a vector/matrix."""
    if src.shape == dst.shape:
        return values
    if src.shape == ():
        return values * dst.size
    if src.is_vector and (dst.is_vector or dst.shape == ()):
        return values[: dst.size]
    if src.is_matrix and dst.is_matrix:
        return tuple(values[r * src.cols + c] for r in range(dst.rows) for c in range(dst.cols))
    raise ValueError(f"cannot reshape {src} to {dst}")


def convert(expr: Expr, to: Type) -> Expr:
    """A Convert of `expr` to `to` (no checks), folded when `expr` is a constant."""
    if expr.type == to:
        return expr
    if isinstance(expr, Const):
        values = _reshape_values(expr.value, expr.type, to)
        return Const(to, tuple(_cast_number(v, to.base) for v in values))
    if expr.type.is_vector and to.shape == ():
        first = Index(expr, 0, Type(expr.type.base))
        return first if first.type == to else Convert(first, to)
    return Convert(expr, to)


def with_base(expr: Expr, base: str) -> Expr:
    return convert(expr, expr.type.with_base(base))


def components(expr: Expr) -> list[Expr]:
    """The scalar components of a value in order (row-major for a matrix), folded for a constant."""
    t = expr.type
    if isinstance(expr, Const):
        return [Const(Type(t.base), (v,)) for v in expr.value]
    if t.shape == ():
        return [expr]
    if t.is_vector:
        return [Index(expr, i, Type(t.base)) for i in range(t.size)]
    rows = [Index(expr, r, Type(t.base, (t.cols,))) for r in range(t.rows)]
    return [Index(row, c, Type(t.base)) for row in rows for c in range(t.cols)]


def _describe(t: Type) -> str:
    return "a sampler" if t.is_sampler else str(t)


def check_numeric(expr: Expr, span: Span, what: str) -> None:
    if expr.type.is_sampler:
        raise EffectError(f"{what} needs a number, vector or matrix, not a sampler", span)
    if expr.type.is_array:
        raise EffectError(f"{what} needs a number, vector or matrix, not the array {expr.type}; "
                          "index it (A[i])", span)


def coerce(expr: Expr, to: Type, span: Span, diagnostics: Diagnostics, what: str = "value") -> Expr:
    """Implicit conversion as HLSL assigns: same shape, scalar broadcast, or truncation with a warning."""
    src = expr.type
    if src == to:
        return expr
    if src.is_sampler or to.is_sampler or src.is_array or to.is_array:
        raise EffectError(f"cannot use {_describe(src)} as {_describe(to)} ({what})", span)
    if src.shape == to.shape or src.shape == ():
        return convert(expr, to)
    if reshape_allowed(src, to):  # what is left is a truncation (the front end makes no 1-vectors)
        diagnostics.warn(f"implicit truncation of {src} to {to} ({what})", span)
        return convert(expr, to)
    raise EffectError(f"cannot convert {src} to {to} ({what})", span)


def cast(expr: Expr, to: Type, span: Span) -> Expr:
    """An explicit `(type)x`: like `coerce` but truncation is intended, so no warning."""
    src = expr.type
    if src.is_sampler or to.is_sampler or src.is_array or to.is_array:
        raise EffectError(f"cannot cast {_describe(src)} to {_describe(to)}", span)
    if not reshape_allowed(src, to):
        raise EffectError(f"cannot cast {src} to {to}", span)
    return convert(expr, to)


def arithmetic_base(*types: Type) -> str:
    """The base type an arithmetic expression computes in: float if any operand is float, else int."""
    return "float" if any(t.base == "float" for t in types) else "int"


def match_shapes(
    exprs: list[Expr], span: Span, diagnostics: Diagnostics, what: str, broadcast: bool = False
) -> list[Expr]:
    """Bring operands to one shape: truncate longer vectors (warning); with `broadcast`, widen scalars too."""
    shapes = [e.type.shape for e in exprs if e.type.shape != ()]
    if not shapes:
        return exprs
    if any(len(s) != len(shapes[0]) for s in shapes):
        kinds = " and ".join(str(e.type) for e in exprs)
        raise EffectError(f"cannot combine {kinds} in {what}", span)
    target = tuple(min(s[i] for s in shapes) for i in range(len(shapes[0])))
    out = []
    for e in exprs:
        t = Type(e.type.base, target)
        if e.type.shape == ():
            out.append(convert(e, t) if broadcast else e)
        elif e.type.shape != target:
            diagnostics.warn(f"implicit truncation of {e.type} to {t} in {what}", span)
            out.append(convert(e, t))
        else:
            out.append(e)
    return out


def _result_shape(*exprs: Expr) -> tuple[int, ...]:
    return next((e.type.shape for e in exprs if e.type.shape != ()), ())


def binary(op: str, left: Expr, right: Expr, span: Span, diagnostics: Diagnostics) -> Expr:
    """A typed Binary with HLSL's promotions, folded when both sides are constants."""
    for side in (left, right):
        check_numeric(side, span, f"'{op}'")
    if op == "%":
        return _remainder(left, right, span, diagnostics)
    base = "bool" if op in LOGIC else arithmetic_base(left.type, right.type)
    left, right = with_base(left, base), with_base(right, base)
    left, right = match_shapes([left, right], span, diagnostics, f"'{op}'")
    shape = _result_shape(left, right)
    result = Type("bool" if op not in ARITHMETIC else base, shape)
    if isinstance(left, Const) and isinstance(right, Const):
        folded = _fold_binary(op, left, right, result)
        if folded is not None:
            return folded
    if op in LOGIC and result.shape == ():  # true && x is x, false || x is x; false && x, true || x fold
        for known, other in ((left, right), (right, left)):
            if isinstance(known, Const):
                return other if bool(known.value[0]) == (op == "&&") else known
    return Binary(op, left, right, result)


def _remainder(left: Expr, right: Expr, span: Span, diagnostics: Diagnostics) -> Expr:
    """`a % b` with the sign of a, as in C: fmod for floats, a - trunc(a / b) * b for ints."""
    if arithmetic_base(left.type, right.type) == "float":
        left, right = match_shapes([with_base(left, "float"), with_base(right, "float")], span, diagnostics,
                                   "'%'", broadcast=True)
        if isinstance(left, Const) and isinstance(right, Const) and all(v != 0 for v in right.value):
            return Const(left.type, tuple(math.fmod(x, y) for x, y in
                                          zip(left.value, right.value * (len(left.value) // len(right.value)),
                                              strict=True)))
        return Call("fmod", (left, right), left.type)
    quotient = binary("/", left, right, span, diagnostics)
    return binary("-", left, binary("*", quotient, right, span, diagnostics), span, diagnostics)


# How a constant operand pair folds, per component (division is special: see _fold_binary).
_FOLD = {
    "+": operator.add,
    "-": operator.sub,
    "*": operator.mul,
    "<": operator.lt,
    "<=": operator.le,
    ">": operator.gt,
    ">=": operator.ge,
    "==": operator.eq,
    "!=": operator.ne,
    "&&": lambda x, y: bool(x) and bool(y),
    "||": lambda x, y: bool(x) or bool(y),
}


def _fold_binary(op: str, left: Const, right: Const, result: Type) -> Const | None:
    """The constant `left op right`, or None for a division by zero (left for the GPU to do)."""
    n = result.size
    a = left.value * n if len(left.value) == 1 else left.value
    b = right.value * n if len(right.value) == 1 else right.value
    if op == "/":
        if any(y == 0 for y in b):
            return None
        if result.base == "int":
            return Const(result, tuple(float(math.trunc(x / y)) for x, y in zip(a, b, strict=True)))
        return Const(result, tuple(x / y for x, y in zip(a, b, strict=True)))
    fold = _FOLD[op]
    return Const(result, tuple(float(fold(x, y)) for x, y in zip(a, b, strict=True)))


def unary(op: str, operand: Expr, span: Span) -> Expr:
    check_numeric(operand, span, f"'{op}'")
    if op == "!":
        operand = with_base(operand, "bool")
        if isinstance(operand, Const):
            return Const(operand.type, tuple(0.0 if v else 1.0 for v in operand.value))
        return Unary("!", operand, operand.type)
    if operand.type.base == "bool":
        operand = with_base(operand, "int")
    if isinstance(operand, Const):
        return Const(operand.type, tuple(-v for v in operand.value))
    return Unary("-", operand, operand.type)


def to_condition(expr: Expr, span: Span, what: str) -> Expr:
    """A scalar bool for `if`: numbers compare against zero, as in HLSL."""
    check_numeric(expr, span, what)
    if expr.type.shape != ():
        raise EffectError(f"{what} must be a scalar, got {expr.type}", span)
    return with_base(expr, "bool") if expr.type != BOOL else expr
