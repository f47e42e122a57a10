"""Print IR expressions as GLSL.

Every compound result is printed fully parenthesised or as a call, so any printed expression can take a
postfix (`.xy`, `[1]`) or be an operand without precedence rules. Layout-dependent forms (mul, matrix rows
and blocks, constructors) come from `conventions`; HLSL operations GLSL lacks per component use `helpers`.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ...diagnostics import FfpipeError
from ...ir.nodes import (
    COMPARISONS,
    ArrayIndex,
    Binary,
    Call,
    Const,
    Construct,
    Convert,
    Expr,
    Index,
    Ref,
    Sample,
    Select,
    Swizzle,
    Unary,
)
from ...ir.types import Type
from . import conventions
from .helpers import PREFIX
from .names import NameTable
from .syntax import XYZW, arguments, strip_parens

_COMPARE_FUNCS = {"<": "lessThan", "<=": "lessThanEqual", ">": "greaterThan", ">=": "greaterThanEqual",
                  "==": "equal", "!=": "notEqual"}
_RENAMED = {"lerp": "mix", "rsqrt": "inversesqrt", "frac": "fract", "atan2": "atan"}
# Argument positions where GLSL accepts a scalar beside vectors (max(vec3, float) ...); elsewhere a
# scalar argument of a vector call is widened.
_SCALAR_OK = {"max": {1}, "min": {1}, "clamp": {1, 2}, "lerp": {2}, "step": {0}, "smoothstep": {0, 1}}
# Intrinsics that are not per component (their arguments keep their own shapes).
_NOT_PER_COMPONENT = {"mul", "dot", "cross", "normalize", "length", "distance", "reflect", "transpose",
                      "any", "all"}


def float_literal(value: float) -> str:
    """The shortest text that reads back as the same float32 (GLSL has no inf/nan literals)."""
    f = np.float32(value)
    if np.isnan(f):
        return "uintBitsToFloat(0x7fc00000u)"
    if np.isinf(f):
        return "uintBitsToFloat(0x7f800000u)" if f > 0 else "(-uintBitsToFloat(0x7f800000u))"
    a = abs(float(f))
    if a == 0.0 or 1e-4 <= a < 1e8:
        text = np.format_float_positional(f, unique=True, trim="0")
    else:
        text = np.format_float_scientific(f, unique=True, trim="0")
    return f"({text})" if text.startswith("-") else text


def literal(value: float, base: str) -> str:
    if base == "bool":
        return "true" if value else "false"
    if base == "int":
        n = int(value)
        return f"({n})" if n < 0 else str(n)
    return float_literal(value)


def zero_value(t: Type) -> str:
    """The zero of a type, used to initialise locals and outputs deterministically."""
    if t.is_array:
        element = zero_value(t.element)
        return f"{conventions.glsl_type(t)}({arguments([element] * (t.length or 0))})"
    if t.is_scalar:
        return literal(0.0, t.base)
    return f"{conventions.glsl_type(t)}({literal(0.0, t.base)})"  # mat(0.0) is all zeros


class ExprPrinter:
    """Prints expressions of one shader; records the helpers it needed in `helpers`."""

    def __init__(self, names: NameTable, stage: str) -> None:
        self.names = names
        self.stage = stage
        self.helpers: set[str] = set()
        self._dispatch: dict[type, Callable[[Expr], str]] = {
            Const: self._const, Ref: self._ref, Swizzle: self._swizzle, Index: self._index,
            ArrayIndex: self._array_index,
            Unary: self._unary, Binary: self._binary, Call: self._call, Construct: self._construct,
            Convert: self._convert, Select: self._select, Sample: self._sample,
        }

    def __call__(self, e: Expr) -> str:
        try:
            method = self._dispatch[type(e)]
        except KeyError:
            raise FfpipeError(f"the GLSL back end cannot print IR node {type(e).__name__}") from None
        return method(e)

    # -- leaves

    def _const(self, e: Const) -> str:  # type: ignore[override]
        t = e.type
        lits = [literal(v, t.base) for v in e.value]
        if t.is_scalar:
            return lits[0]
        if t.is_matrix:
            return conventions.matrix_constructor(t, lits)
        if len(set(lits)) == 1:
            return f"{conventions.glsl_type(t)}({lits[0]})"
        return f"{conventions.glsl_type(t)}({', '.join(lits)})"

    def _ref(self, e: Ref) -> str:  # type: ignore[override]
        name = self.names.get(e.var)
        if name is None:
            raise FfpipeError(f"variable '{e.var.name}' ({e.var.kind}) is not declared in the program",
                              e.var.span)
        return name

    # -- access

    def _swizzle(self, e: Swizzle) -> str:  # type: ignore[override]
        base = self(e.base)
        if e.base.type.is_scalar:
            if any(c != 0 for c in e.comps):
                raise FfpipeError("swizzle of a scalar may only repeat .x")
            return base if len(e.comps) == 1 else f"{conventions.glsl_type(e.type)}({base})"
        return f"{base}.{''.join(XYZW[c] for c in e.comps)}"

    def _array_index(self, e: ArrayIndex) -> str:  # type: ignore[override]
        return self._ref(Ref(e.array)) + self.subscript(e.index, e.array.type)

    def subscript(self, index: Expr, array: Type) -> str:
        """`[i]` for an element of an array of type `array`, clamped into range."""
        if isinstance(index, Const):
            return conventions.array_subscript(int(index.value[0]), array.length or 0)
        return conventions.array_subscript(strip_parens(self(index)), array.length or 0)

    def _index(self, e: Index) -> str:  # type: ignore[override]
        base = self(e.base)
        if e.base.type.is_matrix:
            return conventions.matrix_row(base, e.index)
        if e.base.type.is_scalar:
            return base
        return f"{base}.{XYZW[e.index]}"

    # -- operators

    def _unary(self, e: Unary) -> str:  # type: ignore[override]
        x = self(e.operand)
        if e.op == "-":
            return f"(-{x})"
        if e.op == "!":
            return f"(!{x})" if e.operand.type.is_scalar else f"not({x})"
        raise FfpipeError(f"unknown unary operator '{e.op}'")

    def _binary(self, e: Binary) -> str:  # type: ignore[override]
        lt, rt = e.left.type, e.right.type
        left, right = self(e.left), self(e.right)
        if e.op in ("+", "-", "*", "/"):
            if e.op == "*" and lt.is_matrix and rt.is_matrix:  # HLSL * is per component, GLSL's the product
                return f"matrixCompMult({arguments([left, right])})"
            return f"({left} {e.op} {right})"  # GLSL broadcasts a scalar operand itself
        if lt.is_scalar and rt.is_scalar:
            return f"({left} {e.op} {right})"
        if lt.is_matrix or rt.is_matrix:
            raise FfpipeError(f"operator '{e.op}' on matrices is not supported by the GLSL back end")
        shape = lt if lt.is_vector else rt
        left, right = self._widen(left, lt, shape), self._widen(right, rt, shape)
        if e.op in COMPARISONS:
            return f"{_COMPARE_FUNCS[e.op]}({arguments([left, right])})"
        if e.op in ("&&", "||"):
            name = "and" if e.op == "&&" else "or"
            self.helpers.add(name)
            return f"{PREFIX}{name}({arguments([left, right])})"
        raise FfpipeError(f"unknown binary operator '{e.op}'")

    def _widen(self, text: str, t: Type, like: Type) -> str:
        """A scalar operand as a vector of `like`'s shape (and its own base type)."""
        if not t.is_scalar or not like.shape:
            return text
        return f"{conventions.glsl_type(Type(t.base, like.shape))}({text})"

    # -- calls

    def _call(self, e: Call) -> str:  # type: ignore[override]
        f, args = e.func, e.args
        printed = [self(a) for a in args]
        if f == "mul":
            return conventions.mul(printed[0], args[0].type, printed[1], args[1].type)
        if f == "transpose":
            return conventions.transpose(printed[0])
        if f in ("ddx", "ddy"):
            return conventions.derivative(f, printed[0])
        if f in ("any", "all"):
            return self._any_all(f, printed[0], args[0].type)
        if f in _NOT_PER_COMPONENT:
            return f"{f}({arguments(printed)})"
        if e.type.is_matrix or any(a.type.is_matrix for a in args):
            raise FfpipeError(f"{f}() on matrices is not supported by the GLSL back end")
        if e.type.is_vector:
            ok = _SCALAR_OK.get(f, set())
            printed = [p if i in ok else self._widen(p, a.type, e.type)
                       for i, (p, a) in enumerate(zip(printed, args, strict=True))]
        if f == "saturate":
            zero, one = literal(0.0, e.type.base), literal(1.0, e.type.base)
            return f"clamp({arguments([printed[0], zero, one])})"
        if f == "fmod":
            self.helpers.add("fmod")
            return f"{PREFIX}fmod({arguments(printed)})"
        text = f"{_RENAMED.get(f, f)}({arguments(printed)})"
        if f == "sign" and e.type.base != args[0].type.base:  # HLSL sign(float) is int
            text = f"{conventions.glsl_type(e.type)}({text})"
        return text

    def _any_all(self, f: str, x: str, t: Type) -> str:
        if t.is_matrix:
            raise FfpipeError(f"{f}() of a matrix is not supported by the GLSL back end")
        if t.base != "bool":
            zero = literal(0.0, t.base)
            x = f"({x} != {zero})" if t.is_scalar else f"notEqual({x}, {conventions.glsl_type(t)}({zero}))"
        return x if t.is_scalar else f"{f}({x})"

    # -- construction and conversion

    def _construct(self, e: Construct) -> str:  # type: ignore[override]
        t = e.type
        printed = [self(a) for a in e.args]
        if t.is_matrix:
            if len(e.args) == 1 and e.args[0].type.is_scalar:  # matN(s) would be a diagonal
                printed = printed * t.size
            return conventions.matrix_constructor(t, printed)
        if t.is_scalar and len(e.args) == 1 and e.args[0].type == t:
            return printed[0]
        return f"{conventions.glsl_type(t)}({arguments(printed)})"

    def _convert(self, e: Convert) -> str:  # type: ignore[override]
        src, dst = e.operand.type, e.type
        x = self(e.operand)
        if src == dst:
            return x
        if dst.is_matrix:
            if src.is_matrix:
                return conventions.matrix_block(x, dst)
            if src.is_scalar:
                return conventions.matrix_constructor(dst, [self._cast(x, src.base, "float")] * dst.size)
            if src.is_vector and src.size == dst.size:
                return conventions.matrix_constructor(dst, [x])
        elif dst.is_vector:
            if src.is_scalar:
                return f"{conventions.glsl_type(dst)}({x})"  # fills every component
            if src.is_vector and src.shape[0] >= dst.shape[0]:
                if src.shape[0] > dst.shape[0]:
                    x = f"{x}.{XYZW[:dst.shape[0]]}"
                return x if src.base == dst.base else f"{conventions.glsl_type(dst)}({x})"
        elif dst.is_scalar:
            if src.is_matrix:
                x = f"{conventions.matrix_row(x, 0)}.x"
            elif src.is_vector:
                x = f"{x}.x"
            return self._cast(x, src.base, dst.base)
        raise FfpipeError(f"cannot convert {src} to {dst} in the GLSL back end")

    @staticmethod
    def _cast(x: str, src_base: str, dst_base: str) -> str:
        return x if src_base == dst_base else f"{dst_base}({x})"

    def _select(self, e: Select) -> str:  # type: ignore[override]
        c, a, b = self(e.cond), self(e.if_true), self(e.if_false)
        t = e.type
        if e.cond.type.is_scalar:
            return f"({c} ? {a} : {b})"
        if t.is_matrix:
            raise FfpipeError("a per-component select of matrices is not supported by the GLSL back end")
        a, b = self._widen(a, e.if_true.type, t), self._widen(b, e.if_false.type, t)
        if t.base == "float":
            return f"mix({arguments([b, a, c])})"  # mix with a bvec selects: false -> first, true -> second
        self.helpers.add(f"select_{t.base}")
        return f"{PREFIX}select({arguments([c, a, b])})"

    def _sample(self, e: Sample) -> str:  # type: ignore[override]
        s = self._ref(Ref(e.sampler))
        coord = self(e.coord)
        if e.sampler.type.base in ("samplerCUBE", "sampler3D"):
            return self._sample_3d(s, coord, e.mode)
        if e.mode == "plain":
            return f"texture({s}, {strip_parens(coord)})"
        if e.mode == "proj":
            return f"textureProj({s}, {strip_parens(coord)})"  # divides .xy by .w
        if e.mode == "bias" and self.stage == "fragment":
            return f"texture({s}, {coord}.xy, {coord}.w)"
        if e.mode in ("bias", "lod"):  # a vertex shader has no derivatives: its bias is a level
            return f"textureLod({s}, {coord}.xy, {coord}.w)"
        raise FfpipeError(f"unknown sample mode '{e.mode}'")

    def _sample_3d(self, s: str, coord: str, mode: str) -> str:
        """A cube map or volume read. GL picks a cube face and its (s, t) by D3D9's rules, so the direction
        passes as is (GLSL has no projective cube read: the direction is divided by w first); a volume's
        (u, v, w) are GL's (s, t, r), slice 0 at w = 0."""
        if mode == "plain":
            return f"texture({s}, {strip_parens(coord)})"
        if mode == "proj":
            return f"texture({s}, {coord}.xyz / {coord}.w)"
        if mode == "bias" and self.stage == "fragment":
            return f"texture({s}, {coord}.xyz, {coord}.w)"
        if mode in ("bias", "lod"):
            return f"textureLod({s}, {coord}.xyz, {coord}.w)"
        raise FfpipeError(f"unknown sample mode '{mode}'")

