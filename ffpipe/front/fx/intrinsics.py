"""Type rules of the HLSL intrinsics ffpipe supports: check each call and build its IR node.

Arguments are converted to float and brought to one shape before the Call is built, so every Call in the
IR has arguments of exactly the shapes its result implies (back ends need not broadcast).
"""

from __future__ import annotations

import math
from collections.abc import Callable

from ...diagnostics import Diagnostics, EffectError, Span
from ...ir.nodes import (
    COMPONENTWISE,
    UNARY_COMPONENTWISE,
    Binary,
    Call,
    Const,
    Construct,
    Expr,
    Index,
    Sample,
    Select,
    Var,
)
from ...ir.types import BOOL, FLOAT, Type, mat, vec
from .conversions import binary, check_numeric, convert, match_shapes, unary, with_base

SAMPLE_FUNCTIONS = {"tex2D": "plain", "tex2Dproj": "proj", "tex2Dbias": "bias", "tex2Dlod": "lod"}
CUBE_FUNCTIONS = {"texCUBE": "plain", "texCUBEproj": "proj", "texCUBEbias": "bias", "texCUBElod": "lod"}
VOLUME_FUNCTIONS = {"tex3D": "plain", "tex3Dproj": "proj", "tex3Dbias": "bias", "tex3Dlod": "lod"}
# The sampler type each family of texture reads takes, and its functions' modes.
SAMPLE_FAMILIES = {"sampler": SAMPLE_FUNCTIONS, "samplerCUBE": CUBE_FUNCTIONS, "sampler3D": VOLUME_FUNCTIONS}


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
    return [*CHECKERS, *SAMPLE_FUNCTIONS, *TEX1D_FUNCTIONS, *CUBE_FUNCTIONS, *VOLUME_FUNCTIONS]


def lower_intrinsic(site: CallSite, args: list[Expr]) -> Expr | None:
    """The IR for an intrinsic call, or None when `site.name` is not an intrinsic."""
    checker = CHECKERS.get(site.name)
    return checker(site, args) if checker else None


def lower_sample(site: CallSite, sampler: Var, coord: Expr) -> Sample:
    """tex2D & co.: plain takes float2 (a longer vector is truncated, as HLSL does), the others float4;
    texCUBE & co. and tex3D & co. likewise with a float3 direction / (u, v, w) for plain."""
    want = next(base for base, family in SAMPLE_FAMILIES.items() if site.name in family)
    if sampler.type.base != want:
        raise EffectError(f"'{site.name}' reads a {Type(want)}, but '{sampler.name}' is a {sampler.type}",
                          site.arg_spans[0])
    mode = SAMPLE_FAMILIES[want][site.name]
    check_numeric(coord, site.arg_spans[1], f"the coordinate of '{site.name}'")
    coord = with_base(coord, "float")
    need = (2 if want == "sampler" else 3) if mode == "plain" else 4
    if not coord.type.is_vector or coord.type.size < need:
        raise EffectError(
            f"the coordinate of '{site.name}' must be float{need}, got {coord.type}", site.arg_spans[1]
        )
    coord = site._truncate(coord, vec(need), 1)
    return Sample(sampler, coord, mode)


# ---------------------------------------------------------------- intrinsics written with others
#
# HLSL functions without an IR intrinsic of their own, expanded here into the ones there are, with the
# formulas of their HLSL definitions.


def _call(name: str, *args: Expr) -> Expr:
    """An IR Call of a per-component intrinsic, typed as its first argument."""
    return Call(name, tuple(args), args[0].type)


def _scaled(site: CallSite, args: list[Expr], factor: float) -> Expr:
    site.arity(args, 1)
    (a,) = site.floats(args)
    return binary("*", a, Const(FLOAT, (factor,)), site.span, site.diagnostics)


def _degrees(site: CallSite, args: list[Expr]) -> Expr:
    return _scaled(site, args, 180.0 / math.pi)


def _radians(site: CallSite, args: list[Expr]) -> Expr:
    return _scaled(site, args, math.pi / 180.0)


def _log10(site: CallSite, args: list[Expr]) -> Expr:
    """log10(x) = log2(x) * log10(2)."""
    site.arity(args, 1)
    (a,) = site.floats(args)
    return binary("*", _call("log2", a), Const(FLOAT, (math.log10(2.0),)), site.span, site.diagnostics)


def _round(site: CallSite, args: list[Expr]) -> Expr:
    """round(x) = floor(x + 0.5): halves round up, as the D3D9 compilers expand it."""
    site.arity(args, 1)
    (a,) = site.floats(args)
    return _call("floor", binary("+", a, Const(FLOAT, (0.5,)), site.span, site.diagnostics))


def _ldexp(site: CallSite, args: list[Expr]) -> Expr:
    """ldexp(x, e) = x * exp2(e)."""
    x, e = _same_shape_floats(site, args, 2, "ldexp")
    return binary("*", x, _call("exp2", e), site.span, site.diagnostics)


def _fwidth(site: CallSite, args: list[Expr]) -> Expr:
    """fwidth(x) = abs(ddx(x)) + abs(ddy(x))."""
    site.arity(args, 1)
    (a,) = site.floats(args)
    return binary("+", _call("abs", _call("ddx", a)), _call("abs", _call("ddy", a)), site.span, site.diagnostics)


def _lit(site: CallSite, args: list[Expr]) -> Expr:
    """lit(n.l, n.h, m) = (1, max(n.l, 0), n.l < 0 || n.h < 0 ? 0 : pow(n.h, m), 1)."""
    site.arity(args, 3)
    for i, a in enumerate(args):
        if a.type.shape != ():
            raise EffectError(f"argument {i + 1} of 'lit' must be a scalar, got {a.type}", site.arg_spans[i])
    n_l, n_h, m = site.floats(args)
    zero, one = Const(FLOAT, (0.0,)), Const(FLOAT, (1.0,))
    d = site.diagnostics
    dark = binary("||", binary("<", n_l, zero, site.span, d), binary("<", n_h, zero, site.span, d), site.span, d)
    specular = Select(dark, zero, Call("pow", (n_h, m), FLOAT))
    return Construct(vec(4), (one, Call("max", (n_l, zero), FLOAT), specular, one))


def _faceforward(site: CallSite, args: list[Expr]) -> Expr:
    """faceforward(n, i, ng) = -n * sign(dot(i, ng))."""
    site.arity(args, 3)
    n, i, ng = match_shapes(site.vectors(args), site.span, site.diagnostics, "'faceforward'")
    flip = unary("-", Call("sign", (Call("dot", (i, ng), FLOAT),), FLOAT), site.span)
    return binary("*", n, flip, site.span, site.diagnostics)


def _refract(site: CallSite, args: list[Expr]) -> Expr:
    """refract(i, n, eta): k = 1 - eta^2 (1 - dot(n, i)^2); 0 where k < 0, else eta i - (eta dot(n, i) + sqrt(k)) n."""
    site.arity(args, 3)
    i, n = match_shapes(site.vectors(args[:2]), site.span, site.diagnostics, "'refract'")
    (eta,) = site.floats(args[2:])
    if eta.type.shape != ():
        raise EffectError(f"argument 3 of 'refract' must be a scalar, got {eta.type}", site.arg_spans[2])
    d, s = site.diagnostics, site.span
    cos = Call("dot", (n, i), FLOAT)
    k = binary("-", Const(FLOAT, (1.0,)),
               binary("*", binary("*", eta, eta, s, d), binary("-", Const(FLOAT, (1.0,)),
                                                             binary("*", cos, cos, s, d), s, d), s, d), s, d)
    bent = binary("-", binary("*", i, eta, s, d),
                  binary("*", n, binary("+", binary("*", eta, cos, s, d), Call("sqrt", (k,), FLOAT), s, d), s, d),
                  s, d)
    return Select(binary("<", k, Const(FLOAT, (0.0,)), s, d), convert(Const(FLOAT, (0.0,)), i.type), bent)


def _dst(site: CallSite, args: list[Expr]) -> Expr:
    """dst(a, b) = (1, a.y * b.y, a.z, b.w), the distance vector of the D3D9 `dst` instruction."""
    site.arity(args, 2)
    a, b = site.vectors(args, 4)
    y = binary("*", Index(a, 1, FLOAT), Index(b, 1, FLOAT), site.span, site.diagnostics)
    return Construct(vec(4), (Const(FLOAT, (1.0,)), y, Index(a, 2, FLOAT), Index(b, 3, FLOAT)))


def _to_ubyte4(site: CallSite, args: list[Expr]) -> Expr:
    """D3DCOLORtoUBYTE4(c) = int4(c.zyxw * 255.001953): a D3DCOLOR read as bytes, in the order r, g, b, a."""
    site.arity(args, 1)
    (c,) = site.vectors(args, 4)
    swapped = Construct(vec(4), (Index(c, 2, FLOAT), Index(c, 1, FLOAT), Index(c, 0, FLOAT), Index(c, 3, FLOAT)))
    return convert(binary("*", swapped, Const(FLOAT, (255.001953,)), site.span, site.diagnostics), vec(4, "int"))


def _determinant(site: CallSite, args: list[Expr]) -> Expr:
    """The determinant of a square matrix, by cofactor expansion along the first row."""
    site.arity(args, 1)
    (m,) = site.floats(args, allow_matrix=True)
    t = m.type
    if not t.is_matrix or t.rows != t.cols:
        raise EffectError(f"argument 1 of 'determinant' must be a square matrix, got {t}", site.arg_spans[0])
    cells = [[Index(Index(m, r, vec(t.cols)), c, FLOAT) for c in range(t.cols)] for r in range(t.rows)]
    d, s = site.diagnostics, site.span

    def det(rows: list[list[Expr]]) -> Expr:
        if len(rows) == 1:
            return rows[0][0]
        total: Expr | None = None
        for c, cell in enumerate(rows[0]):
            minor = det([row[:c] + row[c + 1:] for row in rows[1:]])
            term = binary("*", cell, minor, s, d)
            total = term if total is None else binary("-" if c % 2 else "+", total, term, s, d)
        assert total is not None
        return total

    return det(cells)


def lower_tex1d(site: CallSite, sampler: Var, coord: Expr) -> Sample:
    """tex1D & co. read row v = 0.5 of the texture (a 1D texture is one row): (u) -> (u, 0.5), and
    (u, _, _, w) -> (u, 0.5 w, 0, w) so that a projected read divides to v = 0.5 too."""
    mode = SAMPLE_FUNCTIONS[site.name.replace("1D", "2D")]
    if sampler.type.base != "sampler":
        raise EffectError(f"'{site.name}' reads a sampler2D, but '{sampler.name}' is a {sampler.type}",
                          site.arg_spans[0])
    check_numeric(coord, site.arg_spans[1], f"the coordinate of '{site.name}'")
    coord = with_base(coord, "float")
    half = Const(FLOAT, (0.5,))
    if mode == "plain":
        u = coord if coord.type.shape == () else Index(coord, 0, FLOAT)
        return Sample(sampler, Construct(vec(2), (u, half)), mode)
    if not coord.type.is_vector or coord.type.size < 4:
        raise EffectError(f"the coordinate of '{site.name}' must be float4, got {coord.type}", site.arg_spans[1])
    w = Index(coord, 3, FLOAT)
    v = binary("*", half, w, site.span, site.diagnostics) if mode == "proj" else half
    return Sample(sampler, Construct(vec(4), (Index(coord, 0, FLOAT), v, Const(FLOAT, (0.0,)), w)), mode)


CHECKERS.update({
    "degrees": _degrees, "radians": _radians, "log10": _log10, "round": _round, "ldexp": _ldexp,
    "fwidth": _fwidth, "lit": _lit, "faceforward": _faceforward, "refract": _refract, "dst": _dst,
    "D3DCOLORtoUBYTE4": _to_ubyte4, "determinant": _determinant,
})
TEX1D_FUNCTIONS = ("tex1D", "tex1Dproj", "tex1Dbias", "tex1Dlod")
# HLSL functions ffpipe does not lower, each named with the reason at its call.
REFUSED = {
    "texCUBEgrad": "sampling with explicit gradients is not supported (use texCUBE or texCUBElod)",
    "tex3Dgrad": "sampling with explicit gradients is not supported (use tex3D or tex3Dlod)",
    "tex2Dgrad": "sampling with explicit gradients is not supported (use tex2D or tex2Dlod)",
    "tex1Dgrad": "sampling with explicit gradients is not supported (use tex1D or tex1Dlod)",
    "noise": "noise is available only to texture shaders compiled for tx_1_0, which ffpipe does not emulate",
    "isnan": "isnan is not supported (D3D9 shader models have no defined NaN behaviour)",
    "isinf": "isinf is not supported (D3D9 shader models have no defined infinity behaviour)",
    "isfinite": "isfinite is not supported (D3D9 shader models have no defined NaN behaviour)",
    "frexp": "frexp is not supported",
}
