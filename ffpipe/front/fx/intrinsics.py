"""Type rules of the HLSL intrinsics ffpipe supports: check each call and build its IR node.

Arguments are converted to float and brought to one shape before the Call is built, so every Call in the
IR has arguments of exactly the shapes its result implies (back ends need not broadcast).
"""

from __future__ import annotations

from collections.abc import Callable

from ...diagnostics import Diagnostics, EffectError, Span
from ...ir.nodes import COMPONENTWISE, UNARY_COMPONENTWISE, Binary, Call, Expr, Sample, Var
from ...ir.types import BOOL, FLOAT, Type, mat, vec
from .conversions import check_numeric, convert, match_shapes, with_base

SAMPLE_FUNCTIONS = {"tex2D": "plain", "tex2Dproj": "proj", "tex2Dbias": "bias", "tex2Dlod": "lod"}


class CallSite:
    """What a checker needs to report errors at the right argument."""

    def __init__(self, name: str, span: Span, arg_spans: list[Span], diagnostics: Diagnostics):
        self.name = name
        self.span = span
        self.arg_spans = arg_spans
        self.diagnostics = diagnostics

    def arity(self, args: list[Expr], *counts: int) -> None:
        if len(args) not in counts:
            want = " or ".join(str(c) for c in counts)
            plural = "" if counts == (1,) else "s"
            raise EffectError(f"'{self.name}' takes {want} argument{plural}, got {len(args)}", self.span)

    def floats(self, args: list[Expr], allow_matrix: bool = False) -> list[Expr]:
        out = []
        for i, a in enumerate(args):
            check_numeric(a, self.arg_spans[i], f"argument {i + 1} of '{self.name}'")
            if a.type.is_matrix and not allow_matrix:
                raise EffectError(
                    f"argument {i + 1} of '{self.name}' must be a scalar or vector, got {a.type}",
                    self.arg_spans[i],
                )
            out.append(with_base(a, "float"))
        return out

    def vectors(self, args: list[Expr], size: int | None = None) -> list[Expr]:
        args = self.floats(args)
        for i, a in enumerate(args):
            if not a.type.is_vector or (size is not None and a.type.size < size):
                need = f"float{size}" if size else "a vector"
                raise EffectError(
                    f"argument {i + 1} of '{self.name}' must be {need}, got {a.type}", self.arg_spans[i]
                )
        if size is not None:
            args = [self._truncate(a, vec(size), i) for i, a in enumerate(args)]
        return args

    def _truncate(self, a: Expr, t: Type, i: int) -> Expr:
        if a.type == t:
            return a
        self.diagnostics.warn(
            f"implicit truncation of {a.type} to {t} in argument {i + 1} of '{self.name}'", self.arg_spans[i]
        )
        return convert(a, t)


def _unary(site: CallSite, args: list[Expr]) -> Expr:
    site.arity(args, 1)
    (a,) = site.floats(args)
    if site.name == "normalize" and not a.type.is_vector:
        raise EffectError(f"argument 1 of 'normalize' must be a vector, got {a.type}", site.arg_spans[0])
    return Call(site.name, (a,), a.type)


def _same_shape_floats(site: CallSite, args: list[Expr], count: int, name: str) -> list[Expr]:
    """`count` float arguments of one shape, scalars broadcast (`name` is the function the user sees)."""
    site.arity(args, count)
    return match_shapes(site.floats(args), site.span, site.diagnostics, f"'{name}'", broadcast=True)


def _componentwise(site: CallSite, args: list[Expr]) -> Expr:
    args = _same_shape_floats(site, args, COMPONENTWISE[site.name], site.name)
    return Call(site.name, tuple(args), args[0].type)


def _dot(site: CallSite, args: list[Expr]) -> Expr:
    return Call("dot", tuple(_same_shape_floats(site, args, 2, "dot")), FLOAT)


def _cross(site: CallSite, args: list[Expr]) -> Expr:
    site.arity(args, 2)
    a, b = site.vectors(args, 3)
    return Call("cross", (a, b), a.type)


def _length(site: CallSite, args: list[Expr]) -> Expr:
    site.arity(args, 1)
    (a,) = site.floats(args)
    return Call("length", (a,), FLOAT)


def _distance(site: CallSite, args: list[Expr]) -> Expr:
    return Call("distance", tuple(_same_shape_floats(site, args, 2, "distance")), FLOAT)


def _reflect(site: CallSite, args: list[Expr]) -> Expr:
    site.arity(args, 2)
    args = match_shapes(site.vectors(args), site.span, site.diagnostics, "'reflect'")
    return Call("reflect", tuple(args), args[0].type)


def _transpose(site: CallSite, args: list[Expr]) -> Expr:
    site.arity(args, 1)
    (a,) = site.floats(args, allow_matrix=True)
    if not a.type.is_matrix:
        raise EffectError(f"argument 1 of 'transpose' must be a matrix, got {a.type}", site.arg_spans[0])
    return Call("transpose", (a,), mat(a.type.cols, a.type.rows))


def _any_all(site: CallSite, args: list[Expr]) -> Expr:
    site.arity(args, 1)
    (a,) = site.floats(args)
    return Call(site.name, (a,), BOOL)


def _mul(site: CallSite, args: list[Expr]) -> Expr:
    """HLSL mul: row vector times matrix, matrix times column vector, matrix product, or a scalar product."""
    site.arity(args, 2)
    a, b = site.floats(args, allow_matrix=True)
    ta, tb = a.type, b.type
    if ta.shape == () or tb.shape == ():
        shape = ta.shape or tb.shape
        return Binary("*", a, b, Type("float", shape))
    if ta.is_vector and tb.is_vector:
        return _dot(site, [a, b])
    if ta.is_vector:  # row vector times matrix
        n = min(ta.size, tb.rows)
        a = site._truncate(a, vec(n), 0)
        b = site._truncate(b, mat(n, tb.cols), 1)
        return Call("mul", (a, b), vec(tb.cols))
    if tb.is_vector:  # matrix times column vector
        n = min(tb.size, ta.cols)
        a = site._truncate(a, mat(ta.rows, n), 0)
        b = site._truncate(b, vec(n), 1)
        return Call("mul", (a, b), vec(ta.rows))
    n = min(ta.cols, tb.rows)
    a = site._truncate(a, mat(ta.rows, n), 0)
    b = site._truncate(b, mat(n, tb.cols), 1)
    return Call("mul", (a, b), mat(ta.rows, tb.cols))


CHECKERS: dict[str, Callable[[CallSite, list[Expr]], Expr]] = {
    **{name: _unary for name in UNARY_COMPONENTWISE},
    **{name: _componentwise for name in COMPONENTWISE},
    "dot": _dot,
    "cross": _cross,
    "length": _length,
    "distance": _distance,
    "reflect": _reflect,
    "transpose": _transpose,
    "any": _any_all,
    "all": _any_all,
    "mul": _mul,
}


def known_functions() -> list[str]:
    return [*CHECKERS, *SAMPLE_FUNCTIONS]


def lower_intrinsic(site: CallSite, args: list[Expr]) -> Expr | None:
    """The IR for an intrinsic call, or None when `site.name` is not an intrinsic."""
    checker = CHECKERS.get(site.name)
    return checker(site, args) if checker else None


def lower_sample(site: CallSite, sampler: Var, coord: Expr) -> Sample:
    """tex2D & co.: plain takes float2 (a longer vector is truncated, as HLSL does), the others float4."""
    mode = SAMPLE_FUNCTIONS[site.name]
    check_numeric(coord, site.arg_spans[1], f"the coordinate of '{site.name}'")
    coord = with_base(coord, "float")
    need = 2 if mode == "plain" else 4
    if not coord.type.is_vector or coord.type.size < need:
        raise EffectError(
            f"the coordinate of '{site.name}' must be float{need}, got {coord.type}", site.arg_spans[1]
        )
    coord = site._truncate(coord, vec(need), 1)
    return Sample(sampler, coord, mode)
