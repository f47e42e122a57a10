"""`evaluate`: run an IR Program over N invocations at once, float32 like a GPU."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ...diagnostics import UsageError
from ...ir import nodes as ir
from ...ir.types import Type
from .compile import Context, SampleFn, compile_program
from .values import cast, dtype_of, zeros


@dataclass
class EvalResult:
    """Outputs by canonical semantic, each (N, *shape); `killed` marks discarded invocations (None: no discard
    statement ran)."""

    outputs: dict[str, np.ndarray]
    killed: np.ndarray | None


def _fit_input(arr: np.ndarray, t: Type) -> np.ndarray:
    """Shape a supplied attribute to the variable: missing vector components default to (0, 0, 0, 1) as in a
    D3D vertex fetch, extra ones are dropped, an (N, 1) array feeds a scalar."""
    a = cast(np.asarray(arr), t.base)
    if a.ndim == len(t.shape):  # no batch axis given: one value for everybody
        a = a[None]
    if a.shape[1:] == t.shape:
        return a
    if t.is_scalar:
        return a.reshape(a.shape[0], -1)[:, 0]
    if t.is_vector and a.ndim == 2:
        k, m = t.shape[0], a.shape[1]
        if m > k:
            return a[:, :k]
        pad = np.zeros((a.shape[0], k - m), dtype=a.dtype)
        if k == 4:
            pad[:, -1] = 1
        return np.concatenate([a, pad], axis=1)
    return a.reshape((a.shape[0], *t.shape))


def _fit_uniform(name: str, value: object, t: Type) -> np.ndarray:
    """A uniform's value as a shared (batch 1) array of its variable's shape; a wrong size is a UsageError."""
    a = np.asarray(value)
    if a.size != t.size:
        raise UsageError(f"uniform '{name}' expects {t} ({t.size} values), got {a.size}")
    return cast(a.reshape((1, *t.value_shape)), t.base)


def _count(inputs: list[np.ndarray], count: int | None) -> int:
    """The invocation count: `count`, checked against the inputs' leading sizes (1 broadcasts), else theirs."""
    sizes = {a.shape[0] for a in inputs if a.shape[0] != 1}
    if count is None:
        if len(sizes) > 1:
            raise UsageError(f"inputs disagree on the invocation count: {sorted(sizes)}")
        return sizes.pop() if sizes else 1
    bad = sizes - {count}
    if bad:
        raise UsageError(f"inputs have {sorted(bad)} invocations, expected {count}")
    return count


def evaluate(program: ir.Program, inputs: Mapping[str, np.ndarray], uniforms: Mapping[str, np.ndarray],
             samplers: Mapping[str, SampleFn] | None = None, count: int | None = None,
             quads: bool = False) -> EvalResult:
    """Evaluate `program` for N invocations (N = `count`, else the inputs' leading size).

    inputs: semantic -> (N, *shape) or (1, *shape); a missing input reads as zeros.
    uniforms: uniform variable name -> value of the variable's shape (broadcast to every invocation).
    samplers: sampler variable name -> SampleFn(coord (N, 2|4), mode) -> (N, 4).
    quads: the invocations come in 2x2 quads, 4 consecutive ones each, for ddx/ddy (else they read 0).
    Outputs a program never writes come back as zeros.
    """
    compiled = compile_program(program)
    vals: dict[ir.Var, np.ndarray] = {}
    for var in program.inputs:
        given = inputs.get(var.semantic) if var.semantic else None
        vals[var] = zeros(var.type) if given is None else _fit_input(given, var.type)
    n = _count([vals[v] for v in program.inputs], count)
    for var in program.uniforms:
        if var.name not in uniforms:
            raise UsageError(f"uniform '{var.name}' of program '{program.name}' has no value")
        vals[var] = _fit_uniform(var.name, uniforms[var.name], var.type)
    for var in (*program.outputs, *program.locals):
        vals.setdefault(var, zeros(var.type))
    ctx = Context(n=n, vals=vals, samplers=dict(samplers or {}), quads=quads)
    with np.errstate(all="ignore"):
        compiled.body(ctx, None)
    outputs: dict[str, np.ndarray] = {}
    for var in program.outputs:
        value = ctx.vals[var]  # every output was given a zero value above
        full = np.broadcast_to(value, (n, *var.type.shape)).astype(dtype_of(var.type), copy=True)
        outputs[var.semantic or var.name] = full
    return EvalResult(outputs, ctx.killed)
