"""Error bounds through the IR: a second evaluator over the same compiled semantics, for `ffpipe verify`.

Every value travels as a `Bounded`: the value itself (computed by the same NumPy functions as the plain
evaluator, so it is bit for bit the reference), an absolute error bound `e` per component, and provenance
(`src`: the label of the statement where the largest part of the error entered; `amp`, `gain`: the
statement that amplified it the most, and by how much). Booleans carry `e = 1` where the condition could
go either way within the bounds of its operands ("ambiguous") and `e = 0` where it is certain.

The bound of a component-wise operation is taken from its corners: every operation the IR has is monotone
in each argument separately over a small box (sums, products, quotients away from 0, min/max/clamp, pow,
lerp, step, floor, comparisons...), so its extremes over the box `args +- e` lie at the box's corners.
Evaluating the corners gives a bound that covers both sides of every discontinuity (a step, a floor, a
comparison near its threshold) and is cut by every clamp. A per-operation rounding allowance (`ROUNDING`)
covers the other back end's arithmetic: fused multiply-adds, reciprocal division, polynomial exp2/log2/sin.
Vector operations (dot, mul, normalize, ...) use first-order bounds written out per operation.

The plain evaluator (compile.py, evaluate.py) stays the reference and is not touched by any of this.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ...diagnostics import UsageError
from ...ir import nodes as ir
from ...ir.types import Type
from .compile import _ARITH as ARITH
from .compile import _DDX_FROM, _DDY_FROM, _operand_base, convert_value
from .compile import _int_divide as int_divide
from .evaluate import _count, _fit_input, _fit_uniform
from .intrinsics import INTRINSIC_IMPLS
from .values import align, cast, clamp_index, dtype_of, materialise, rank_of, zeros

F32 = np.float32
INF = F32(np.inf)
NO_LABEL = -1
AMPLIFIES = 1.01  # a statement is named as an amplifier when it multiplies an error by more than this

# Rounding allowance of the other back end per operation: (relative to the result, relative to the
# operands' magnitude, absolute). Sums may be fused with a product (the product is then not rounded:
# 2 ulps of the operands); quotients may go through a reciprocal; exp2/log2/sin/cos are polynomials.
ULP = 2.0 ** -23
ROUNDING: dict[str, tuple[float, float, float]] = {
    "+": (2 * ULP, 2 * ULP, 0.0), "-": (2 * ULP, 2 * ULP, 0.0), "*": (2 * ULP, 0.0, 0.0),
    "/": (4 * ULP, 0.0, 0.0),
    "exp": (2.0 ** -18, 0.0, 0.0), "exp2": (2.0 ** -18, 0.0, 0.0), "pow": (2.0 ** -16, 0.0, 0.0),
    "log": (2.0 ** -20, 0.0, 2.0 ** -20), "log2": (2.0 ** -20, 0.0, 2.0 ** -20),
    "sqrt": (4 * ULP, 0.0, 0.0), "rsqrt": (4 * ULP, 0.0, 0.0),
    "sin": (0.0, 2.0 ** -20, 2.0 ** -20), "cos": (0.0, 2.0 ** -20, 2.0 ** -20), "tan": (2.0 ** -18, 0.0, 2.0 ** -20),
    "lerp": (2 * ULP, 2 * ULP, 0.0), "smoothstep": (8 * ULP, 0.0, 8 * ULP), "fmod": (4 * ULP, 4 * ULP, 0.0),
    "frac": (0.0, 2 * ULP, 0.0),
    **{name: (2.0 ** -18, 0.0, 2.0 ** -20) for name in ("acos", "asin", "atan", "atan2", "sinh", "cosh", "tanh")},
}


@dataclass
class Bounded:
    """A value with its error bound and provenance, all in the evaluator's layout (values.py)."""

    v: np.ndarray
    e: np.ndarray
    src: np.ndarray
    amp: np.ndarray
    gain: np.ndarray

    @staticmethod
    def exact(v: np.ndarray) -> Bounded:
        z = np.zeros(v.shape, dtype=F32)
        lab = np.full(v.shape, NO_LABEL, dtype=np.int32)
        return Bounded(v, z, lab, lab, np.ones(v.shape, dtype=F32))

    def map(self, fn: Callable[[np.ndarray], np.ndarray]) -> Bounded:
        """The same structural change (swizzle, index, reshape) applied to the value and every field."""
        return Bounded(fn(self.v), fn(self.e), fn(self.src), fn(self.amp), fn(self.gain))

    def broadcast(self, shape: tuple[int, ...]) -> Bounded:
        return self.map(lambda a: np.broadcast_to(a, shape))


def dev(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """|a - b| as a float32 bound: 0 where equal (infinities included), inf where exactly one is NaN or
    they are unequal infinities."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    with np.errstate(invalid="ignore", over="ignore"):
        d = np.abs(a - b)
    d = np.where(a == b, 0.0, d)
    d = np.where(np.isnan(a) & np.isnan(b), 0.0, np.where(np.isnan(d), np.inf, d))
    return d.astype(F32)


def combine(shape: tuple[int, ...], label: int, terms: list[tuple[np.ndarray, Bounded]], local: np.ndarray,
            total: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Error and provenance from contributions: each term is (contribution, operand it came from), `local`
    the error this statement adds. The error is `total` (when the caller has a tighter or wider exact
    figure) or the sum of the contributions. src/amp/gain follow the largest contribution."""
    contribs = [np.broadcast_to(np.asarray(c, dtype=F32), shape) for c, _ in terms]
    local = np.broadcast_to(np.asarray(local, dtype=F32), shape)
    err = sum(contribs, local) if total is None else np.broadcast_to(total, shape) + local
    src = np.full(shape, label, dtype=np.int32)
    amp = np.full(shape, NO_LABEL, dtype=np.int32)
    gain = np.ones(shape, dtype=F32)
    best = local.copy()
    for c, (_, op) in zip(contribs, terms, strict=True):
        op = op.broadcast(shape)
        wins = c > best
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            g = np.where(op.e > 0, c / op.e, 1.0).astype(F32)
        amplifies = wins & (g > op.gain) & (g > AMPLIFIES)
        src = np.where(wins, op.src, src)
        amp = np.where(amplifies, label, np.where(wins, op.amp, amp))
        gain = np.where(amplifies, g, np.where(wins, op.gain, gain))
        best = np.where(wins, c, best)
    return np.asarray(err, dtype=F32), src, amp, gain


def rounding(name: str, v: np.ndarray, args: list[np.ndarray]) -> np.ndarray:
    """The rounding allowance of operation `name` at result `v` (0 for an exact operation)."""
    rel, rel_args, absolute = ROUNDING.get(name, (0.0, 0.0, 0.0))
    if rel == rel_args == absolute == 0.0 or v.dtype.kind != "f":
        return np.zeros(v.shape, dtype=F32)
    with np.errstate(over="ignore", invalid="ignore"):
        out = F32(rel) * np.abs(v) + F32(absolute)
        if rel_args:
            out = out + F32(rel_args) * sum(np.abs(a.astype(F32)) for a in args)
    return np.where(np.isfinite(v), out, 0.0).astype(F32)


def corner_bound(fn: Callable[[list[np.ndarray]], np.ndarray], args: list[Bounded], label: int,
                 name: str, aligned: list[Bounded] | None = None) -> Bounded:
    """The bound of a function monotone in each argument separately: extremes over the box of the
    arguments' bounds lie at its corners. Each argument's own contribution (the others held) sets the
    provenance; the corners set the total. `aligned` are the arguments shaped to broadcast against the
    result (when `fn` aligns its arguments itself, as the intrinsics do)."""
    aligned = aligned or args
    v = fn([a.v for a in args])
    movable = [k for k, a in enumerate(args) if np.any(a.e > 0)]
    outs: list[list[np.ndarray]] = []
    for k in movable:
        pair = []
        for sign in (-1.0, 1.0):
            pert = [a.v for a in args]
            pert[k] = _perturb(args[k], sign)
            pair.append(fn(pert))
        outs.append(pair)
    corners = []
    if len(movable) > 1:
        for signs in itertools.product((-1.0, 1.0), repeat=len(movable)):
            pert = [a.v for a in args]
            for k, sign in zip(movable, signs, strict=True):
                pert[k] = _perturb(args[k], sign)
            corners.append(fn(pert))
    shape = np.broadcast_shapes(v.shape, *(o.shape for pair in outs for o in pair), *(c.shape for c in corners),
                                *(a.v.shape for a in aligned))
    v = np.broadcast_to(v, shape)
    terms = [(np.maximum(dev(lo, v), dev(hi, v)), aligned[k]) for k, (lo, hi) in zip(movable, outs, strict=True)]
    total = None
    if corners:
        total = np.zeros(shape, dtype=F32)
        for c in corners:
            total = np.maximum(total, dev(c, v))
    elif terms:
        total = terms[0][0]
    local = rounding(name, v, [a.v for a in aligned])
    nonfinite = ~np.isfinite(v.astype(F32)) if v.dtype.kind == "f" else None
    if nonfinite is not None and nonfinite.any():  # inf/NaN from finite operands: the other side may differ
        finite_in = np.ones(shape, dtype=bool)
        for a in aligned:
            if a.v.dtype.kind == "f":
                finite_in &= np.broadcast_to(np.isfinite(a.v), shape)
        local = np.where(nonfinite & finite_in, INF, local)
    unbounded = np.zeros(shape, dtype=bool)  # an operand without a finite bound leaves none for the result
    for k in movable:
        unbounded |= np.broadcast_to(~np.isfinite(aligned[k].e), shape)
    if nonfinite is not None:  # inf or NaN from operands that may move: the other side may differ
        for k in movable:
            unbounded |= nonfinite & np.broadcast_to(aligned[k].e > 0, shape)
    local = np.where(unbounded, INF, local)
    e, src, amp, gain = combine(shape, label, terms, local, total)
    if v.dtype == np.bool_:
        e = (e > 0).astype(F32)
    return Bounded(v, e, src, amp, gain)


def _rank_align(mask: np.ndarray, arg: np.ndarray, result: np.ndarray) -> np.ndarray:
    return mask.reshape(mask.shape + (1,) * (result.ndim - mask.ndim)) if mask.ndim < result.ndim else mask


def _perturb(a: Bounded, sign: float) -> np.ndarray:
    if a.v.dtype == np.bool_:
        return np.where(a.e > 0, ~a.v if sign > 0 else a.v, a.v)
    with np.errstate(over="ignore", invalid="ignore"):
        return (a.v.astype(np.float64) + sign * a.e).astype(F32) if a.v.dtype.kind == "f" else \
            (a.v + sign * np.ceil(a.e).astype(a.v.dtype))


# ---------------------------------------------------------------- compiling


@dataclass
class BoundContext:
    """One bounded evaluation: values by variable, samplers, kill flags and their ambiguity."""

    n: int
    vals: dict[ir.Var, Bounded]
    samplers: Mapping[str, BoundedSampleFn]
    killed: np.ndarray | None = None
    kill_ambiguous: np.ndarray | None = None
    ambiguous_samples: np.ndarray | None = None  # (N,) bool: some sample had more than one admissible choice
    quads: bool = False  # invocations come in 2x2 quads (ddx/ddy difference within them)


# coord (N, k) float32, its bound (N, k), mode -> (value (N, 4), bound from the coordinate (N,), the filter's
# own bound (N,), ambiguous (N,) bool)
BoundedSampleFn = Callable[[np.ndarray, np.ndarray, str], tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]]
BExpr = Callable[[BoundContext], Bounded]
BStmt = Callable[[BoundContext, "np.ndarray | None"], None]


@dataclass
class Labels:
    """What a label number stands for: the statement's location and the comment block it belongs to."""

    texts: list[str] = field(default_factory=list)

    def add(self, text: str) -> int:
        self.texts.append(text)
        return len(self.texts) - 1


def _where_label(span, comment: str | None) -> str:
    place = f"{Path(span.path).name}:{span.line}" if span is not None and span.source is not None else None
    if comment and place:
        return f"{comment} ({place})"
    return comment or (f"the statement at {place}" if place else "an unlabelled statement")


class BoundCompiler:
    """Compiles one program's statements into bounded closures; labels name their statements."""

    def __init__(self, program: ir.Program, labels: Labels):
        self.labels = labels
        self.comment: str | None = None
        self.after_comment = False
        self.label = labels.add(_where_label(program.span, f"program '{program.name}'"))
        self.program = program

    # ---------------------------------------------------------- expressions

    def expr(self, e: ir.Expr) -> BExpr:
        handler = getattr(self, "_" + type(e).__name__.lower(), None)
        if handler is None:
            raise TypeError(f"bound evaluator: unknown expression node {type(e).__name__}")
        return handler(e)

    def _const(self, e: ir.Const) -> BExpr:
        value = np.array(e.value, dtype=dtype_of(e.type)).reshape((1, *e.type.shape))
        b = Bounded.exact(value)
        return lambda ctx: b

    def _ref(self, e: ir.Ref) -> BExpr:
        var = e.var
        return lambda ctx: ctx.vals[var]

    def _swizzle(self, e: ir.Swizzle) -> BExpr:
        base = self.expr(e.base)
        comps = list(e.comps)
        if rank_of(e.base.type) == 0:
            if rank_of(e.type) == 0:
                return base
            k = len(comps)
            return lambda ctx: base(ctx).map(lambda a: np.repeat(a[:, None], k, axis=1))
        if rank_of(e.type) == 0:
            c = comps[0]
            return lambda ctx: base(ctx).map(lambda a: a[:, c])
        return lambda ctx: base(ctx).map(lambda a: a[:, comps])

    def _index(self, e: ir.Index) -> BExpr:
        base = self.expr(e.base)
        i = e.index
        if rank_of(e.base.type) == 0:
            return base
        return lambda ctx: base(ctx).map(lambda a: a[:, i])

    def _arrayindex(self, e: ir.ArrayIndex) -> BExpr:
        array, length = e.array, e.array.type.length or 0
        index = self.expr(e.index)
        label = self.label

        def run(ctx: BoundContext) -> Bounded:
            values = ctx.vals[array]
            idx = index(ctx)
            i = cast(idx.v, "int")
            batch = max(values.v.shape[0], i.shape[0])
            rows = np.arange(batch) if values.v.shape[0] > 1 else np.zeros(batch, dtype=np.intp)
            cols = np.broadcast_to(clamp_index(i, length), (batch,))
            out = values.map(lambda a: a[rows, cols] if a.shape[0] > 1 else a[0][cols])
            spread = np.ceil(np.broadcast_to(idx.e, (batch,))).astype(np.int64)
            if not spread.any():
                return out
            worst = np.zeros(out.v.shape, dtype=F32)  # an uncertain index: cover the elements it may reach
            for step in range(1, int(spread.max()) + 1):
                for sign in (-1, 1):
                    other = values.map(lambda a, s=sign * step: (a[rows, clamp_index(cols + s, length)]
                                                                 if a.shape[0] > 1 else a[0][clamp_index(cols + s,
                                                                                                         length)]))
                    reach = _rank_align(spread >= step, spread, out.v)
                    worst = np.maximum(worst, np.where(reach, dev(other.v, out.v) + other.e, 0))
            err, src, amp, gain = combine(out.v.shape, label, [(out.e, out)], worst - np.minimum(worst, out.e))
            return Bounded(out.v, err, src, amp, gain)

        return run

    def _unary(self, e: ir.Unary) -> BExpr:
        operand = self.expr(e.operand)
        if e.op == "-":
            base = e.type.base
            return lambda ctx: _negate(operand(ctx), base)
        if e.op == "!":
            return lambda ctx: (lambda b: Bounded(~cast(b.v, "bool"), b.e, b.src, b.amp, b.gain))(operand(ctx))
        raise TypeError(f"bound evaluator: unknown unary operator {e.op!r}")

    def _binary(self, e: ir.Binary) -> BExpr:
        left, right = self.expr(e.left), self.expr(e.right)
        lr, rr = rank_of(e.left.type), rank_of(e.right.type)
        rank = max(lr, rr)
        base = _operand_base(e.op, e.left.type, e.right.type, e.type)
        fn = int_divide if (e.op == "/" and base == "int") else ARITH[e.op]
        out_base, label, name = e.type.base, self.label, e.op

        def value(vals: list[np.ndarray]) -> np.ndarray:
            return cast(fn(cast(vals[0], base), cast(vals[1], base)), out_base)

        def run(ctx: BoundContext) -> Bounded:
            a, b = left(ctx), right(ctx)
            a, b = _aligned(a, lr, rank), _aligned(b, rr, rank)
            return corner_bound(value, [a, b], label, name)

        return run

    def _derivative(self, e: ir.Call) -> BExpr:
        """ddx/ddy: the difference of two invocations of a quad, so the sum of their bounds."""
        arg = self.expr(e.args[0])
        later, earlier = _DDX_FROM if e.func == "ddx" else _DDY_FROM
        shape, label = e.type.shape, self.label

        def run(ctx: BoundContext) -> Bounded:
            x = arg(ctx).broadcast((ctx.n, *shape)).map(np.array)
            x = Bounded(cast(x.v, "float"), x.e, x.src, x.amp, x.gain)
            if not ctx.quads or ctx.n % 4:
                return Bounded.exact(np.zeros_like(x.v))
            q = x.map(lambda a: a.reshape(ctx.n // 4, 4, *shape))
            v = (q.v[:, later] - q.v[:, earlier]).reshape(x.v.shape)
            terms = [(q.e[:, k].reshape(x.v.shape), q.map(lambda a, k=k: a[:, k].reshape(x.v.shape)))
                     for k in (later, earlier)]
            err, src, amp, gain = combine(v.shape, label, terms, rounding("-", v, [q.v[:, later].reshape(v.shape),
                                                                                   q.v[:, earlier].reshape(v.shape)]))
            return Bounded(v, err, src, amp, gain)

        return run

    def _call(self, e: ir.Call) -> BExpr:
        if e.func in ir.DERIVATIVES:
            return self._derivative(e)
        impl = INTRINSIC_IMPLS.get(e.func)
        if impl is None:
            raise TypeError(f"bound evaluator: unknown intrinsic {e.func!r}")
        args = [self.expr(a) for a in e.args]
        types = [a.type for a in e.args]
        result, shape, label, func = e.type, e.type.shape, self.label, e.func

        def value(vals: list[np.ndarray]) -> np.ndarray:
            out = cast(impl(vals, types, result), result.base)
            if out.shape[1:] != shape:
                out = np.broadcast_to(out, (out.shape[0], *shape))
            return out

        special = VECTOR_BOUNDS.get(func)
        vector = special is not None and (func not in SCALAR_FORMS or max(rank_of(t) for t in types) > 0)

        def run(ctx: BoundContext) -> Bounded:
            vals = [a(ctx) for a in args]
            if vector:
                assert special is not None
                out = special(vals, types, value, label)
            elif func in NON_MONOTONE:
                out = NON_MONOTONE[func](vals, types, value, label)
            else:
                out = corner_bound(value, vals, label, func,
                                   [_aligned(v, rank_of(t), len(shape)) for v, t in zip(vals, types, strict=True)])
            if out.v.shape[1:] != shape:
                out = out.broadcast((out.v.shape[0], *shape))
            return out

        return run

    def _construct(self, e: ir.Construct) -> BExpr:
        args = [self.expr(a) for a in e.args]
        sizes = [a.type.size for a in e.args]
        shape, base, total = e.type.shape, e.type.base, e.type.size

        def run(ctx: BoundContext) -> Bounded:
            parts = [a(ctx) for a in args]
            batch = max(p.v.shape[0] for p in parts)

            def join(get: Callable[[Bounded], np.ndarray], dtype) -> np.ndarray:
                flat = [np.broadcast_to(get(p).reshape(get(p).shape[0], s).astype(dtype, copy=False), (batch, s))
                        for p, s in zip(parts, sizes, strict=True)]
                joined = np.concatenate(flat, axis=1) if len(flat) > 1 else flat[0]
                return joined[:, :total].reshape((batch, *shape))

            return Bounded(join(lambda p: cast(p.v, base), dtype_of(e.type)), join(lambda p: p.e, F32),
                           join(lambda p: p.src, np.int32), join(lambda p: p.amp, np.int32),
                           join(lambda p: p.gain, F32))

        return run

    def _convert(self, e: ir.Convert) -> BExpr:
        operand = self.expr(e.operand)
        src, dst, label = e.operand.type, e.type, self.label
        reshaped = dst.with_base(src.base)

        def run(ctx: BoundContext) -> Bounded:
            x = operand(ctx).map(lambda a: convert_value(a, src, reshaped) if a.dtype.kind != "i" or a is None
                                 else convert_value(a, src.with_base("int"), reshaped.with_base("int")))
            if src.base == dst.base:
                return x
            if dst.base == "bool" and src.base != "bool":  # ambiguous where 0 lies within the bound
                amb = (x.e > 0) & (np.abs(x.v.astype(F32)) <= x.e)
                return Bounded(cast(x.v, "bool"), amb.astype(F32), x.src, x.amp, x.gain)
            return corner_bound(lambda vals: cast(vals[0], dst.base), [x], label, "convert")

        return run

    def _select(self, e: ir.Select) -> BExpr:
        cond, a, b = self.expr(e.cond), self.expr(e.if_true), self.expr(e.if_false)
        rank = rank_of(e.type)
        cr, ar, br = rank_of(e.cond.type), rank_of(e.if_true.type), rank_of(e.if_false.type)
        base, label = e.type.base, self.label

        def run(ctx: BoundContext) -> Bounded:
            c = _aligned(cond(ctx), cr, rank)
            t, f = _aligned(a(ctx), ar, rank), _aligned(b(ctx), br, rank)
            cv = cast(c.v, "bool")
            v = np.where(cv, cast(t.v, base), cast(f.v, base))
            shape = v.shape
            return either(cv, c.e > 0, t.broadcast(shape), f.broadcast(shape), v, label)

        return run

    def _sample(self, e: ir.Sample) -> BExpr:
        coord = self.expr(e.coord)
        name, mode, shape, label = e.sampler.name, e.mode, e.coord.type.shape, self.label
        filter_label = self.labels.add(f"the filter of sampler '{name}' (in {self.labels.texts[label]})")
        choice_label = self.labels.add(f"sampler '{name}': a coordinate within its bound of a texel edge or a "
                                       f"level boundary, so more than one texel is admissible "
                                       f"(in {self.labels.texts[label]})")

        def run(ctx: BoundContext) -> Bounded:
            fn = ctx.samplers.get(name)
            if fn is None:
                raise UsageError(f"sampler '{name}' has no binding for the NumPy evaluator")
            c = coord(ctx)
            cv = materialise(cast(c.v, "float"), ctx.n, shape)
            ce = materialise(c.e, ctx.n, shape)
            value, from_coord, own, amb = fn(cv, ce, mode)
            value = np.asarray(value, dtype=F32).reshape(ctx.n, 4)
            if amb.any():
                ctx.ambiguous_samples = amb if ctx.ambiguous_samples is None else (ctx.ambiguous_samples | amb)
            # The part of the bound the coordinate's error causes is credited to the coordinate's worst
            # component (amplified by this read); the filter's own part to this statement; an ambiguous
            # choice to the choice itself.
            carrier = _worst(c.broadcast((ctx.n, *shape)).map(lambda a: a.reshape(ctx.n, -1)))
            carrier = carrier.map(lambda a: a.reshape(ctx.n, 1))
            shape4 = (ctx.n, 4)
            col = lambda a: np.broadcast_to(np.asarray(a, dtype=F32).reshape(ctx.n, 1), shape4)  # noqa: E731
            err, src, amp, gain = combine(shape4, filter_label, [(col(from_coord), carrier)], col(own))
            chosen = np.broadcast_to((amb & (from_coord > own))[:, None], shape4)
            return Bounded(value, err, np.where(chosen, choice_label, src), np.where(chosen, NO_LABEL, amp),
                           np.where(chosen, 1.0, gain).astype(F32))

        return run

    # ---------------------------------------------------------- statements

    def stmt(self, s: ir.Stmt) -> BStmt:
        if isinstance(s, ir.Comment):  # consecutive comments describe the code after them together
            self.comment = f"{self.comment}; {s.text}" if self.after_comment and self.comment else s.text
            self.after_comment = True
            return lambda ctx, mask: None
        self.after_comment = False
        previous = self.label
        self.label = self.labels.add(_where_label(s.span, self.comment))
        try:
            if isinstance(s, ir.Assign):
                return self._assign(s)
            if isinstance(s, ir.If):
                return self._if(s)
            if isinstance(s, ir.Discard):
                return self._discard(s)
        finally:
            self.label = previous
        raise TypeError(f"bound evaluator: unknown statement node {type(s).__name__}")

    def block(self, body: list[ir.Stmt]) -> BStmt:
        stmts = [self.stmt(s) for s in body]

        def run(ctx: BoundContext, mask: np.ndarray | None) -> None:
            for st in stmts:
                st(ctx, mask)

        return run

    def _assign(self, s: ir.Assign) -> BStmt:
        value = self.expr(s.value)
        target, t = s.target, s.target.type.element
        vrank, base = rank_of(s.value.type), t.base
        comps = list(s.mask) if s.mask is not None else None
        index = self.expr(s.index) if s.index is not None else None
        length = target.type.length or 0

        def store(ctx: BoundContext, mask: np.ndarray | None, old: Bounded) -> Bounded:
            v = value(ctx)
            v = Bounded(cast(v.v, base), v.e, v.src, v.amp, v.gain)
            if comps is None:
                if vrank < rank_of(t):
                    v = _aligned(v, vrank, rank_of(t))
                new = v.broadcast((v.v.shape[0], *t.shape))
                return new if mask is None else _merge(mask, new, old, ctx.n, t.shape)
            full = old.broadcast((ctx.n, *t.shape)).map(np.array)
            flat = full.map(lambda a: a.reshape(ctx.n, -1))
            if len(comps) == 1 and v.v.ndim == 2:
                v = v.map(lambda a: a[:, 0])
            part = v.map(lambda a: np.broadcast_to(a[:, None] if len(comps) == 1 else
                                                   a.reshape(a.shape[0], len(comps)), (ctx.n, len(comps))))
            for name in ("v", "e", "src", "amp", "gain"):
                dst, new = getattr(flat, name), getattr(part, name)
                if mask is None:
                    dst[:, comps] = new
                else:
                    dst[:, comps] = np.where(mask[:, None], new, dst[:, comps])
            return full

        def run(ctx: BoundContext, mask: np.ndarray | None) -> None:
            if index is None:
                ctx.vals[target] = store(ctx, mask, ctx.vals[target])
                return
            whole = ctx.vals[target].broadcast((ctx.n, *target.type.value_shape)).map(np.array)
            i = np.broadcast_to(clamp_index(cast(index(ctx).v, "int"), length), (ctx.n,))
            rows = np.arange(ctx.n)
            element = whole.map(lambda a: a[rows, i])
            new = store(ctx, mask, element)
            for name in ("v", "e", "src", "amp", "gain"):
                getattr(whole, name)[rows, i] = np.broadcast_to(getattr(new, name), getattr(element, name).shape)
            ctx.vals[target] = whole

        return run

    def _if(self, s: ir.If) -> BStmt:
        cond = self.expr(s.cond)
        then_body, else_body = self.block(s.then_body), self.block(s.else_body)
        label = self.label

        def run(ctx: BoundContext, mask: np.ndarray | None) -> None:
            c = cond(ctx)
            cv = np.broadcast_to(cast(c.v, "bool"), (ctx.n,))
            amb = np.broadcast_to(c.e > 0, (ctx.n,))
            if mask is not None:
                amb = amb & mask
            if not amb.any():
                if c.v.shape[0] == 1:
                    (then_body if bool(c.v[0]) else else_body)(ctx, mask)
                    return
                for body, sel in ((then_body, cv), (else_body, ~cv)):
                    m = sel if mask is None else (mask & sel)
                    if m.any():
                        body(ctx, None if m.all() else m)
                return
            # Both sides for the ambiguous invocations: each runs on its own copy of the state, and the
            # results merge, each variable covering both outcomes where the condition was uncertain.
            before = dict(ctx.vals)
            killed0, kamb0 = ctx.killed, ctx.kill_ambiguous
            outcomes = []
            for body, sel in ((then_body, cv), (else_body, ~cv)):
                ctx.vals, ctx.killed, ctx.kill_ambiguous = dict(before), killed0, kamb0
                m = (sel | amb) if mask is None else (mask & (sel | amb))
                if m.any():
                    body(ctx, None if m.all() else m)
                outcomes.append((ctx.vals, ctx.killed, ctx.kill_ambiguous))
            (tv, tk, ta), (fv, fk, fa) = outcomes
            merged = {}
            for var in set(tv) | set(fv):
                t_val, f_val = tv.get(var, before.get(var)), fv.get(var, before.get(var))
                if t_val is f_val:
                    merged[var] = t_val
                    continue
                shape = (ctx.n, *var.type.value_shape)
                rank_c = _rank_align(cv, cv, np.empty((1,) * len(shape)))
                v = np.where(rank_c, t_val.broadcast(shape).v, f_val.broadcast(shape).v)
                merged[var] = either(rank_c, _rank_align(amb, amb, v), t_val.broadcast(shape),
                                     f_val.broadcast(shape), v, label)
            ctx.vals = merged
            ctx.killed, ctx.kill_ambiguous = _merge_kills(ctx.n, cv, amb, tk, ta, fk, fa)

        return run

    def _discard(self, s: ir.Discard) -> BStmt:
        cond = self.expr(s.cond)

        def run(ctx: BoundContext, mask: np.ndarray | None) -> None:
            c = cond(ctx)
            cv = np.broadcast_to(cast(c.v, "bool").reshape(-1), (ctx.n,))
            amb = np.broadcast_to((c.e > 0).reshape(-1), (ctx.n,))
            kill = cv if mask is None else (cv & mask)
            amb = amb if mask is None else (amb & mask)
            ctx.killed = kill.copy() if ctx.killed is None else (ctx.killed | kill)
            if amb.any():
                ctx.kill_ambiguous = amb.copy() if ctx.kill_ambiguous is None else (ctx.kill_ambiguous | amb)

        return run


def either(cond: np.ndarray, ambiguous: np.ndarray, t: Bounded, f: Bounded, v: np.ndarray, label: int) -> Bounded:
    """The value `v` chosen by `cond` between `t` and `f`, with a bound that covers the other choice where
    the condition is `ambiguous`; the choosing statement is then the source of that part of the bound."""
    shape = v.shape
    cond = np.broadcast_to(cond, shape)
    ambiguous = np.broadcast_to(ambiguous, shape)
    pick = lambda x, y: np.where(cond, x, y)  # noqa: E731
    chosen = Bounded(v, pick(t.e, f.e), pick(t.src, f.src), pick(t.amp, f.amp), pick(t.gain, f.gain))
    if not ambiguous.any():
        return chosen
    other_v, other_e = pick(f.v, t.v), pick(f.e, t.e)
    cover = np.where(ambiguous, dev(other_v.astype(F32) if other_v.dtype.kind != "b" else other_v,
                                    v.astype(F32) if v.dtype.kind != "b" else v) + other_e, 0).astype(F32)
    wider = cover > chosen.e
    return Bounded(v, np.maximum(chosen.e, cover), np.where(wider, label, chosen.src),
                   np.where(wider, NO_LABEL, chosen.amp), np.where(wider, 1.0, chosen.gain).astype(F32))


def _merge_kills(n, cv, amb, tk, ta, fk, fa):
    def full(x):
        return np.zeros(n, dtype=bool) if x is None else np.broadcast_to(x, (n,))

    tk, ta, fk, fa = full(tk), full(ta), full(fk), full(fa)
    killed = np.where(cv, tk, fk)
    ambiguous = np.where(cv, ta, fa) | (amb & (tk != fk)) | (amb & (ta | fa))
    return killed, (ambiguous if ambiguous.any() else None)


def _negate(b: Bounded, base: str) -> Bounded:
    return Bounded(-cast(b.v, base), b.e, b.src, b.amp, b.gain)


def _aligned(b: Bounded, rank: int, target: int) -> Bounded:
    return b if rank >= target else b.map(lambda a: align(a, rank, target))


def _merge(mask: np.ndarray, new: Bounded, old: Bounded, n: int, shape: tuple[int, ...]) -> Bounded:
    m = mask.reshape(mask.shape + (1,) * len(shape))
    full = (n, *shape)
    return Bounded(*(np.where(m, np.broadcast_to(a, full), np.broadcast_to(b, full))
                     for a, b in zip((new.v, new.e, new.src, new.amp, new.gain),
                                     (old.v, old.e, old.src, old.amp, old.gain), strict=True)))


# ---------------------------------------------------------------- non-monotone and vector operations

ValueFn = Callable[[list[np.ndarray]], np.ndarray]


def _lipschitz(k: float, name: str, cap: float | None = None):
    """Bound of a function with slope at most k (sin, cos: 1; abs: 1), capped at its range when given."""

    def bound(vals: list[Bounded], types: list[Type], value: ValueFn, label: int) -> Bounded:
        x = vals[0]
        v = value([x.v])
        contrib = F32(k) * np.broadcast_to(x.e, v.shape)
        if cap is not None:
            contrib = np.minimum(contrib, F32(cap))
        e, src, amp, gain = combine(v.shape, label, [(contrib, x)], rounding(name, v, [x.v]))
        return Bounded(v, e, src, amp, gain)

    return bound


def _periodic(name: str):
    """frac and fmod: slope 1 between jumps; where the bound reaches a jump, the bound covers the whole
    period (both sides of the discontinuity)."""

    def bound(vals: list[Bounded], types: list[Type], value: ValueFn, label: int) -> Bounded:
        rank = max(rank_of(t) for t in types)
        vals = [_aligned(b, rank_of(t), rank) for b, t in zip(vals, types, strict=True)]
        x = vals[0]
        v = value([b.v for b in vals])
        if name == "frac":
            period = np.ones(v.shape, dtype=F32)
            jump = np.floor(x.v - x.e) != np.floor(x.v + x.e)
            terms = [(np.where(jump, 1.0, x.e), x)]
        else:
            y = vals[1]
            with np.errstate(all="ignore"):
                q = np.trunc(x.v / y.v)
                lo = np.trunc((np.abs(x.v) - x.e) / (np.abs(y.v) + y.e))
                hi = np.trunc((np.abs(x.v) + x.e) / np.maximum(np.abs(y.v) - y.e, 0))
            period = np.abs(y.v) + y.e
            jump = (lo != hi) | ~np.isfinite(hi)
            terms = [(np.where(jump, period, x.e), x), (np.where(jump, 0.0, np.abs(q) * y.e), y)]
        e, src, amp, gain = combine(v.shape, label, [(np.minimum(c, period), b) for c, b in terms],
                                    rounding(name, v, [b.v for b in vals]))
        return Bounded(v, e, src, amp, gain)

    return bound


def _tan(vals: list[Bounded], types: list[Type], value: ValueFn, label: int) -> Bounded:
    x = vals[0]
    v = value([x.v])
    with np.errstate(all="ignore"):
        c = np.abs(np.cos(x.v)) - x.e  # the smallest |cos| over the bound (first order)
        slope = np.where(c > 0, 1.0 / (c * c), np.inf)
    e, src, amp, gain = combine(v.shape, label, [(slope * x.e, x)], rounding("tan", v, [x.v]))
    return Bounded(v, e, src, amp, gain)


NON_MONOTONE = {
    "sin": _lipschitz(1.0, "sin", 2.0), "cos": _lipschitz(1.0, "cos", 2.0), "abs": _lipschitz(1.0, "abs"),
    "frac": _periodic("frac"), "fmod": _periodic("fmod"), "tan": _tan,
}


def _norm(e: np.ndarray) -> np.ndarray:
    return np.sqrt(np.sum(e.astype(np.float64) ** 2, axis=-1)).astype(F32)


def _reduce_terms(shape: tuple[int, ...], b: Bounded, contrib: np.ndarray) -> tuple[np.ndarray, Bounded]:
    """A vector operand's contribution to a reduced result: the total, credited to its largest part."""
    contrib = np.asarray(contrib, dtype=F32)
    if contrib.ndim <= len(shape):
        return contrib, b
    flat = contrib
    k = np.argmax(flat, axis=-1)
    bb = b.broadcast(contrib.shape)
    pick = lambda a: np.take_along_axis(a, k[..., None], axis=-1)[..., 0]  # noqa: E731
    return flat.sum(axis=-1), Bounded(pick(bb.v), pick(bb.e), pick(bb.src), pick(bb.amp), pick(bb.gain))


def _dot(vals: list[Bounded], types: list[Type], value: ValueFn, label: int) -> Bounded:
    a, b = vals
    v = value([a.v, b.v])
    ae, be = np.broadcast_arrays(a.e, b.e)
    av, bv = (np.abs(x.astype(F32)) for x in np.broadcast_arrays(a.v, b.v))
    terms = [_reduce_terms(v.shape, a, ae * (bv + be)), _reduce_terms(v.shape, b, be * av)]
    local = F32(2 * ULP * a.v.shape[-1]) * np.sum(av * bv, axis=-1)
    e, src, amp, gain = combine(v.shape, label, terms, local)
    return Bounded(v, e, src, amp, gain)


def _mul(vals: list[Bounded], types: list[Type], value: ValueFn, label: int) -> Bounded:
    a, b = vals
    v = value([a.v, b.v])
    impl = INTRINSIC_IMPLS["mul"]
    mag_a, mag_b = np.abs(a.v.astype(F32)), np.abs(b.v.astype(F32))

    def m(x, y):
        out = impl([x, y], types, Type("float", v.shape[1:]))
        return np.broadcast_to(out, v.shape)

    from_a = m(a.e, mag_b + b.e)
    from_b = m(mag_a, b.e)
    k = max(types[0].shape[-1] if types[0].shape else 1, 1)
    local = F32(2 * ULP * k) * m(mag_a, mag_b)
    e, src, amp, gain = combine(v.shape, label, [(from_a, _worst(a)), (from_b, _worst(b))], local)
    return Bounded(v, e, src, amp, gain)


def _worst(b: Bounded) -> Bounded:
    """A whole operand as one scalar per invocation: its largest error component and that one's provenance."""
    n = b.e.shape[0]
    flat = b.e.reshape(n, -1)
    k = np.argmax(flat, axis=1)
    pick = lambda a: np.take_along_axis(np.broadcast_to(a, b.e.shape).reshape(n, -1), k[:, None], axis=1)  # noqa: E731
    return Bounded(pick(b.v), pick(b.e), pick(b.src), pick(b.amp), pick(b.gain))


def _with_rank(b: Bounded, ndim: int) -> Bounded:
    """Provenance arrays shaped (N, 1...) to broadcast against a result of `ndim` axes."""
    return b.map(lambda a: a.reshape(a.shape[0], *([1] * (ndim - 1))) if ndim > 1 else a.reshape(-1))


def _whole(vals: list[Bounded], types: list[Type], value: ValueFn, label: int,
           slope: Callable[[list[Bounded], np.ndarray], list[np.ndarray]]) -> Bounded:
    v = value([b.v for b in vals])
    contribs = slope(vals, v)
    terms = [(c, _with_rank(_worst(b), v.ndim)) for c, b in zip(contribs, vals, strict=True)]
    e, src, amp, gain = combine(v.shape, label, terms, F32(4 * ULP) * np.abs(v.astype(F32)))
    return Bounded(v, e, src, amp, gain)


def _normalize_slope(vals, v):
    x = vals[0]
    length = _norm(x.v.astype(F32))
    err = _norm(x.e)
    with np.errstate(all="ignore"):
        rel = np.where(length - err > 0, 2.0 * err / (length - err), 2.0)
    return [np.minimum(rel, 2.0)[:, None] * np.ones_like(v, dtype=F32)]


def _length_slope(vals, v):
    return [_norm(np.broadcast_to(b.e, b.v.shape)) for b in vals]


def _cross_slope(vals, v):
    a, b = vals
    av, bv = np.abs(a.v.astype(F32)), np.abs(b.v.astype(F32))

    def sym(p, q):  # |p x q| with every product counted positively
        return np.stack([p[:, 1] * q[:, 2] + p[:, 2] * q[:, 1], p[:, 2] * q[:, 0] + p[:, 0] * q[:, 2],
                         p[:, 0] * q[:, 1] + p[:, 1] * q[:, 0]], axis=1)

    ae, be = np.broadcast_to(a.e, a.v.shape), np.broadcast_to(b.e, b.v.shape)
    return [sym(ae, bv + be), sym(av, be)]


def _reflect_slope(vals, v):
    i, n = vals
    iv, nv = np.abs(i.v.astype(F32)), np.abs(n.v.astype(F32))
    ie, ne = np.broadcast_to(i.e, i.v.shape), np.broadcast_to(n.e, n.v.shape)
    d = np.sum(iv * nv, axis=-1)[:, None]
    return [ie + 2 * nv * np.sum(nv * ie, axis=-1)[:, None],
            2 * (d * ne + nv * np.sum(iv * ne, axis=-1)[:, None] + ne * np.sum(ie * ne, axis=-1)[:, None])]


def _reduce_bool(vals: list[Bounded], types: list[Type], value: ValueFn, label: int) -> Bounded:
    x = vals[0]
    v = value([x.v])
    e = x.e.reshape(x.e.shape[0], -1).max(axis=1) if x.e.ndim > 1 else x.e
    w = _worst(x) if x.e.ndim > 1 else x
    return Bounded(v, (e > 0).astype(F32), w.src.reshape(v.shape), w.amp.reshape(v.shape), w.gain.reshape(v.shape))


def _transpose(vals: list[Bounded], types: list[Type], value: ValueFn, label: int) -> Bounded:
    return vals[0].map(lambda a: np.swapaxes(a, -1, -2))


VECTOR_BOUNDS = {
    "dot": _dot, "mul": _mul,
    "normalize": lambda vals, types, value, label: _whole(vals, types, value, label, _normalize_slope),
    "length": lambda vals, types, value, label: _whole(vals, types, value, label, _length_slope),
    "distance": lambda vals, types, value, label: _whole(
        vals, types, value, label, lambda vs, v: [_norm(np.broadcast_to(b.e, b.v.shape)) for b in vs]),
    "cross": lambda vals, types, value, label: _whole(vals, types, value, label, _cross_slope),
    "reflect": lambda vals, types, value, label: _whole(vals, types, value, label, _reflect_slope),
    "any": _reduce_bool, "all": _reduce_bool, "transpose": _transpose,
}
# Vector operations whose scalar form is a plain component-wise one (dot of scalars is a product, ...).
SCALAR_FORMS = ("dot", "mul", "normalize", "length", "distance", "reflect")


# ---------------------------------------------------------------- programs


@dataclass
class BoundedProgram:
    program: ir.Program
    body: BStmt
    labels: Labels


def compile_bounded(program: ir.Program, labels: Labels | None = None) -> BoundedProgram:
    """The bounded closure tree of `program`; label texts go into `labels` (shared across a pass's programs)."""
    labels = labels if labels is not None else Labels()
    compiler = BoundCompiler(program, labels)
    return BoundedProgram(program, compiler.block(program.body), labels)


@dataclass
class BoundedResult:
    """Outputs by semantic as Bounded values, kill flags, and which invocations were ambiguous."""

    outputs: dict[str, Bounded]
    killed: np.ndarray | None
    kill_ambiguous: np.ndarray | None
    ambiguous_samples: np.ndarray | None


def evaluate_bounded(compiled: BoundedProgram, inputs: Mapping[str, Bounded | np.ndarray],
                     uniforms: Mapping[str, np.ndarray], samplers: Mapping[str, BoundedSampleFn] | None = None,
                     count: int | None = None, quads: bool = False) -> BoundedResult:
    """Evaluate with bounds; inputs may carry their own (a plain array is exact). Uniforms are exact.
    `quads` as in `evaluate`: invocations come 4 by 4 in quad order, for ddx/ddy."""
    program = compiled.program
    vals: dict[ir.Var, Bounded] = {}
    for var in program.inputs:
        given = inputs.get(var.semantic) if var.semantic else None
        if given is None:
            vals[var] = Bounded.exact(zeros(var.type))
        elif isinstance(given, Bounded):
            vals[var] = Bounded(_fit_input(given.v, var.type), _fit_input(given.e, var.type.with_base("float")),
                                _fit_input(given.src, var.type.with_base("int")),
                                _fit_input(given.amp, var.type.with_base("int")),
                                _fit_input(given.gain, var.type.with_base("float")))
        else:
            vals[var] = Bounded.exact(_fit_input(given, var.type))
    n = _count([vals[v].v for v in program.inputs], count)
    for var in program.uniforms:
        if var.name not in uniforms:
            raise UsageError(f"uniform '{var.name}' of program '{program.name}' has no value")
        vals[var] = Bounded.exact(_fit_uniform(var.name, uniforms[var.name], var.type))
    for var in (*program.outputs, *program.locals):
        vals.setdefault(var, Bounded.exact(zeros(var.type)))
    ctx = BoundContext(n=n, vals=vals, samplers=dict(samplers or {}), quads=quads)
    with np.errstate(all="ignore"):
        compiled.body(ctx, None)
    outputs = {}
    for var in program.outputs:
        full = ctx.vals[var].broadcast((n, *var.type.shape))
        outputs[var.semantic or var.name] = full.map(np.array)
    return BoundedResult(outputs, ctx.killed, ctx.kill_ambiguous, ctx.ambiguous_samples)
