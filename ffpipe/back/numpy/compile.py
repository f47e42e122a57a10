"""Turn an IR Program into a tree of closures once, so evaluating it is only NumPy work.

Expressions compile to `f(ctx) -> array` (layout in values.py); statements to `f(ctx, mask) -> None` where
`mask` is None (every invocation active) or a bool (N,) array. Both branches of a divergent `if` run under
their masks and masked assignments merge with `np.where`, the way a SIMD GPU executes them.
"""

from __future__ import annotations

import weakref
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ...diagnostics import UsageError
from ...ir import nodes as ir
from ...ir.types import Type
from .intrinsics import INTRINSIC_IMPLS
from .values import align, cast, clamp_index, dtype_of, materialise, rank_of

SampleFn = Callable[[np.ndarray, str], np.ndarray]


@dataclass
class Context:
    """The state of one evaluation: variable values, invocation count, samplers, kill flags."""

    n: int
    vals: dict[ir.Var, np.ndarray]
    samplers: dict[str, SampleFn]
    killed: np.ndarray | None = None
    quads: bool = False  # invocations come in 2x2 quads (4 consecutive), so derivatives can be taken


ExprFn = Callable[[Context], np.ndarray]
StmtFn = Callable[[Context, "np.ndarray | None"], None]


def compile_expr(e: ir.Expr) -> ExprFn:
    """The closure that evaluates `e`; dispatch on the node class."""
    handler = _EXPR_COMPILERS.get(type(e))
    if handler is None:
        raise TypeError(f"numpy back end: unknown expression node {type(e).__name__}")
    return handler(e)


def _const(e: ir.Const) -> ExprFn:
    value = np.array(e.value, dtype=dtype_of(e.type)).reshape((1, *e.type.shape))
    value.setflags(write=False)
    return lambda ctx: value


def _ref(e: ir.Ref) -> ExprFn:
    var = e.var
    return lambda ctx: ctx.vals[var]


def _swizzle(e: ir.Swizzle) -> ExprFn:
    base = compile_expr(e.base)
    comps = list(e.comps)
    scalar_base = rank_of(e.base.type) == 0
    scalar_result = rank_of(e.type) == 0
    if scalar_base:
        if scalar_result:
            return base
        k = len(comps)
        return lambda ctx: np.repeat(base(ctx)[:, None], k, axis=1)
    if scalar_result:
        c = comps[0]
        return lambda ctx: base(ctx)[:, c]
    return lambda ctx: base(ctx)[:, comps]


def _index(e: ir.Index) -> ExprFn:
    base = compile_expr(e.base)
    i = e.index
    if rank_of(e.base.type) == 0:
        return base
    return lambda ctx: base(ctx)[:, i]


def _elements(array: np.ndarray, index: np.ndarray, length: int) -> tuple[np.ndarray, np.ndarray]:
    """Each invocation's (batch row, clamped element index) for an (B, length, ...) array and (B',) indices."""
    batch = max(array.shape[0], index.shape[0])
    rows = np.arange(batch) if array.shape[0] > 1 else np.zeros(batch, dtype=np.intp)
    return rows, np.broadcast_to(clamp_index(index, length), (batch,))


def _array_index(e: ir.ArrayIndex) -> ExprFn:
    array = e.array
    length = array.type.length or 0
    index = compile_expr(e.index)
    if isinstance(e.index, ir.Const):  # one element for every invocation
        k = int(clamp_index(np.int64(e.index.value[0]), length))
        return lambda ctx: ctx.vals[array][:, k]

    def run(ctx: Context) -> np.ndarray:
        values = ctx.vals[array]
        rows, cols = _elements(values, cast(index(ctx), "int"), length)
        return values[rows, cols]

    return run


def _unary(e: ir.Unary) -> ExprFn:
    operand = compile_expr(e.operand)
    if e.op == "-":
        base = e.type.base
        return lambda ctx: -cast(operand(ctx), base)
    if e.op == "!":
        return lambda ctx: ~cast(operand(ctx), "bool")
    raise TypeError(f"numpy back end: unknown unary operator {e.op!r}")


def _int_divide(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    safe = np.where(b == 0, 1, b)
    return np.trunc(a.astype(np.float64) / safe).astype(np.int32)


_ARITH: dict[str, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    "+": np.add, "-": np.subtract, "*": np.multiply, "/": np.divide,
    "<": np.less, "<=": np.less_equal, ">": np.greater, ">=": np.greater_equal,
    "==": np.equal, "!=": np.not_equal, "&&": np.logical_and, "||": np.logical_or,
}


def _operand_base(op: str, lt: Type, rt: Type, result: Type) -> str:
    if op in ("&&", "||"):
        return "bool"
    if op in ir.COMPARISONS:
        bases = {lt.base, rt.base}
        return "float" if "float" in bases else ("int" if "int" in bases else "bool")
    return result.base if result.base != "bool" else "int"


def _binary(e: ir.Binary) -> ExprFn:
    left, right = compile_expr(e.left), compile_expr(e.right)
    lt, rt = e.left.type, e.right.type
    lr, rr = rank_of(lt), rank_of(rt)
    rank = max(lr, rr)
    base = _operand_base(e.op, lt, rt, e.type)
    fn = _int_divide if (e.op == "/" and base == "int") else _ARITH[e.op]
    out_base = e.type.base

    def run(ctx: Context) -> np.ndarray:
        a = align(cast(left(ctx), base), lr, rank)
        b = align(cast(right(ctx), base), rr, rank)
        return cast(fn(a, b), out_base)

    return run


# Within a quad of 4 consecutive invocations, corner c is pixel (x + c % 2, y + c // 2) in GL window space
# (y up; raster.coverage.QUAD_DX/QUAD_DY): ddx is right minus left in each row, ddy (D3D9's y, down) is
# lower minus upper in each column, that is the GL row below minus the GL row above.
_DDX_FROM = (np.array([1, 1, 3, 3]), np.array([0, 0, 2, 2]))
_DDY_FROM = (np.array([0, 1, 0, 1]), np.array([2, 3, 2, 3]))


def _derivative(e: ir.Call) -> ExprFn:
    """ddx/ddy per 2x2 quad; zero where invocations do not come in quads (nothing to difference)."""
    arg = compile_expr(e.args[0])
    later, earlier = _DDX_FROM if e.func == "ddx" else _DDY_FROM
    shape = e.type.shape

    def run(ctx: Context) -> np.ndarray:
        x = materialise(cast(arg(ctx), "float"), ctx.n, shape)
        if not ctx.quads or ctx.n % 4:
            return np.zeros_like(x)
        q = x.reshape(ctx.n // 4, 4, *shape)
        return (q[:, later] - q[:, earlier]).reshape(x.shape)

    return run


def _call(e: ir.Call) -> ExprFn:
    if e.func in ir.DERIVATIVES:
        return _derivative(e)
    impl = INTRINSIC_IMPLS.get(e.func)
    if impl is None:
        raise TypeError(f"numpy back end: unknown intrinsic {e.func!r}")
    args = [compile_expr(a) for a in e.args]
    types = [a.type for a in e.args]
    result = e.type
    shape = e.type.shape
    out_base = e.type.base

    def run(ctx: Context) -> np.ndarray:
        value = impl([a(ctx) for a in args], types, result)
        value = cast(value, out_base)
        if value.shape[1:] != shape:  # e.g. a scalar argument broadcast into a vector result
            value = np.broadcast_to(value, (value.shape[0], *shape))
        return value

    return run


def _construct(e: ir.Construct) -> ExprFn:
    args = [compile_expr(a) for a in e.args]
    sizes = [a.type.size for a in e.args]
    shape = e.type.shape
    base = e.type.base
    total = e.type.size

    def run(ctx: Context) -> np.ndarray:
        parts = [cast(a(ctx), base) for a in args]
        batch = max(p.shape[0] for p in parts)
        flat = [np.broadcast_to(p.reshape(p.shape[0], s), (batch, s))
                for p, s in zip(parts, sizes, strict=True)]
        joined = np.concatenate(flat, axis=1) if len(flat) > 1 else flat[0]
        return joined[:, :total].reshape((batch, *shape))

    return run


def convert_value(x: np.ndarray, src: Type, dst: Type) -> np.ndarray:
    """HLSL conversion: scalar splat, vector prefix, matrix upper-left block, then the base change."""
    if src.shape != dst.shape:
        b = x.shape[0]
        if rank_of(src) == 0:
            x = np.broadcast_to(align(x, 0, rank_of(dst)), (b, *dst.shape))
        elif rank_of(dst) == 0:
            x = x.reshape(b, -1)[:, 0]
        elif rank_of(src) == 1 and rank_of(dst) == 1:
            x = x[:, : dst.shape[0]]
        elif rank_of(src) == 2 and rank_of(dst) == 2:
            x = x[:, : dst.shape[0], : dst.shape[1]]
        else:  # vector <-> matrix: row-major components, prefix
            x = x.reshape(b, -1)[:, : dst.size].reshape((b, *dst.shape))
    return cast(x, dst.base)


def _convert(e: ir.Convert) -> ExprFn:
    operand = compile_expr(e.operand)
    src, dst = e.operand.type, e.type
    return lambda ctx: convert_value(operand(ctx), src, dst)


def _select(e: ir.Select) -> ExprFn:
    cond, a, b = compile_expr(e.cond), compile_expr(e.if_true), compile_expr(e.if_false)
    rank = rank_of(e.type)
    cr, ar, br = rank_of(e.cond.type), rank_of(e.if_true.type), rank_of(e.if_false.type)
    base = e.type.base

    def run(ctx: Context) -> np.ndarray:
        c = align(cast(cond(ctx), "bool"), cr, rank)
        return np.where(c, align(cast(a(ctx), base), ar, rank), align(cast(b(ctx), base), br, rank))

    return run


def _sample(e: ir.Sample) -> ExprFn:
    coord = compile_expr(e.coord)
    name = e.sampler.name
    mode = e.mode
    shape = e.coord.type.shape

    def run(ctx: Context) -> np.ndarray:
        fn = ctx.samplers.get(name)
        if fn is None:
            raise UsageError(f"sampler '{name}' has no binding for the NumPy evaluator")
        c = materialise(cast(coord(ctx), "float"), ctx.n, shape)
        return np.asarray(fn(c, mode), dtype=np.float32).reshape(ctx.n, 4)

    return run


_EXPR_COMPILERS: dict[type, Callable[[ir.Expr], ExprFn]] = {
    ir.Const: _const, ir.Ref: _ref, ir.Swizzle: _swizzle, ir.Index: _index, ir.ArrayIndex: _array_index,
    ir.Unary: _unary,
    ir.Binary: _binary, ir.Call: _call, ir.Construct: _construct, ir.Convert: _convert,
    ir.Select: _select, ir.Sample: _sample,
}


# ---------------------------------------------------------------- statements


def _where(mask: np.ndarray, new: np.ndarray, old: np.ndarray) -> np.ndarray:
    return np.where(mask.reshape(mask.shape + (1,) * (new.ndim - 1)), new, old)


def _assign(s: ir.Assign) -> StmtFn:
    if s.index is not None:
        return _assign_element(s)
    store = _store(s)
    target = s.target

    def run(ctx: Context, mask: np.ndarray | None) -> None:
        ctx.vals[target] = store(ctx, mask, ctx.vals[target])

    return run


def _assign_element(s: ir.Assign) -> StmtFn:
    """`a[i] = value` (through a mask when given): the element's new value is stored back into a copy."""
    store = _store(s)
    index = compile_expr(s.index)  # type: ignore[arg-type]
    target = s.target
    length = target.type.length or 0

    def run(ctx: Context, mask: np.ndarray | None) -> None:
        whole = materialise(ctx.vals[target], ctx.n, target.type.value_shape)
        if whole is ctx.vals[target]:
            whole = whole.copy()  # the old value may be shared with a uniform or an earlier copy
        rows, cols = _elements(whole, cast(index(ctx), "int"), length)
        whole[rows, cols] = store(ctx, mask, whole[rows, cols])
        ctx.vals[target] = whole

    return run


def _store(s: ir.Assign) -> Callable[[Context, np.ndarray | None, np.ndarray], np.ndarray]:
    """The new value of the assigned variable (or array element) from its `old` value, under `mask`."""
    value = compile_expr(s.value)
    t = s.target.type.element
    vrank = rank_of(s.value.type)
    base = t.base
    comps = list(s.mask) if s.mask is not None else None

    def run(ctx: Context, mask: np.ndarray | None, old: np.ndarray) -> np.ndarray:
        v = cast(value(ctx), base)
        if comps is None:
            if vrank < rank_of(t):
                v = align(v, vrank, rank_of(t))
            new = np.broadcast_to(v, (v.shape[0], *t.shape))
            if mask is not None:
                new = _where(mask, new, old)
        else:
            full = np.array(np.broadcast_to(old, (ctx.n, *t.shape)))  # a copy: `old` may be shared
            flat = full.reshape(ctx.n, -1)
            if len(comps) == 1 and v.ndim == 2:
                v = v[:, 0]
            part = v if len(comps) == 1 else v.reshape(v.shape[0], len(comps))
            if mask is None:
                flat[:, comps] = part[:, None] if len(comps) == 1 else part
            else:
                sel = flat[:, comps]
                src = np.broadcast_to(part[:, None] if len(comps) == 1 else part, sel.shape)
                flat[:, comps] = _where(mask, src, sel)
            new = full
        return new

    return run


def _if(s: ir.If) -> StmtFn:
    cond = compile_expr(s.cond)
    then_body = compile_block(s.then_body)
    else_body = compile_block(s.else_body)

    def run(ctx: Context, mask: np.ndarray | None) -> None:
        c = cast(cond(ctx), "bool")
        if c.shape[0] == 1:  # uniform branch: only the taken side runs
            (then_body if bool(c[0]) else else_body)(ctx, mask)
            return
        c = np.broadcast_to(c, (ctx.n,))
        tm = c if mask is None else (mask & c)
        em = ~c if mask is None else (mask & ~c)
        if tm.any():
            then_body(ctx, None if tm.all() else tm)
        if em.any():
            else_body(ctx, None if em.all() else em)

    return run


def _discard(s: ir.Discard) -> StmtFn:
    cond = compile_expr(s.cond)

    def run(ctx: Context, mask: np.ndarray | None) -> None:
        c = np.broadcast_to(cast(cond(ctx), "bool").reshape(-1), (ctx.n,))
        kill = c if mask is None else (c & mask)
        ctx.killed = kill.copy() if ctx.killed is None else (ctx.killed | kill)

    return run


def _comment(s: ir.Comment) -> StmtFn:
    return lambda ctx, mask: None


_STMT_COMPILERS: dict[type, Callable[[ir.Stmt], StmtFn]] = {
    ir.Assign: _assign, ir.If: _if, ir.Discard: _discard, ir.Comment: _comment,
}


def compile_stmt(s: ir.Stmt) -> StmtFn:
    handler = _STMT_COMPILERS.get(type(s))
    if handler is None:
        raise TypeError(f"numpy back end: unknown statement node {type(s).__name__}")
    return handler(s)


def compile_block(body: list[ir.Stmt]) -> StmtFn:
    stmts = [compile_stmt(s) for s in body]

    def run(ctx: Context, mask: np.ndarray | None) -> None:
        for st in stmts:
            st(ctx, mask)

    return run


@dataclass
class CompiledProgram:
    """A program's closure tree, and the length of the body it was compiled from (to notice an edit)."""

    program: ir.Program
    body: StmtFn
    statements: int


_CACHE: weakref.WeakKeyDictionary[ir.Program, CompiledProgram] = weakref.WeakKeyDictionary()


def compile_program(program: ir.Program) -> CompiledProgram:
    """Compile once per Program object (cached by identity; after editing a program that was already
    evaluated, call `clear_cache`)."""
    cached = _CACHE.get(program)
    if cached is not None and cached.statements == len(program.body):
        return cached
    compiled = CompiledProgram(program, compile_block(program.body), len(program.body))
    _CACHE[program] = compiled
    return compiled


def clear_cache() -> None:
    _CACHE.clear()
