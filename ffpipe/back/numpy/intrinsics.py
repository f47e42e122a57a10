"""HLSL intrinsics on batched float32 arrays (layout in values.py).

Each entry takes the evaluated arguments, their IR types and the result type. Element-wise functions align
scalar arguments to the result's rank first, so `max(float3, float)` broadcasts per component as in HLSL.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ...ir.types import Type
from .values import align, cast, rank_of

F32 = np.float32
ONE = F32(1.0)
ZERO = F32(0.0)
TWO = F32(2.0)
THREE = F32(3.0)

Impl = Callable[[list[np.ndarray], list[Type], Type], np.ndarray]


def _aligned(args: list[np.ndarray], types: list[Type], base: str = "float") -> tuple[int, list[np.ndarray]]:
    """The arguments' highest rank, and the arguments cast to `base` and aligned to it (scalars as (B, 1))."""
    rank = max(rank_of(t) for t in types)
    return rank, [align(cast(a, base), rank_of(t), rank) for a, t in zip(args, types, strict=True)]


def _elementwise(fn: Callable[..., np.ndarray], keep_int: bool = False) -> Impl:
    """Lift a NumPy function of float arrays to an intrinsic that broadcasts scalar arguments; with
    `keep_int`, an int result keeps int arguments int (min, max, abs, clamp, sign on ints)."""

    def impl(args: list[np.ndarray], types: list[Type], result: Type) -> np.ndarray:
        base = "int" if keep_int and result.base == "int" else "float"
        return fn(*_aligned(args, types, base)[1])

    return impl


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.sum(a * b, axis=-1)


def _mul(args: list[np.ndarray], types: list[Type], result: Type) -> np.ndarray:
    """HLSL mul: row vector times matrix is sum_i v[i] * M[i][j]; a matrix times a column vector is M @ v."""
    a, b = (cast(x, "float") for x in args)
    ra, rb = rank_of(types[0]), rank_of(types[1])
    if ra == 0 or rb == 0:
        rank = max(ra, rb)
        return align(a, ra, rank) * align(b, rb, rank)
    if ra == 1 and rb == 1:
        k = min(a.shape[-1], b.shape[-1])
        return _dot(a[:, :k], b[:, :k])
    if ra == 1 and rb == 2:
        k = min(a.shape[-1], b.shape[1])
        a, b = a[:, :k], b[:, :k, :]
        if b.shape[0] == 1:
            return a @ b[0]
        return np.matmul(a[:, None, :], b)[:, 0, :]
    if ra == 2 and rb == 1:
        k = min(a.shape[2], b.shape[-1])
        a, b = a[:, :, :k], b[:, :k]
        if a.shape[0] == 1:
            return b @ a[0].T
        return np.matmul(a, b[:, :, None])[:, :, 0]
    return np.matmul(a, b)


def _vector_op(fn: Callable[..., np.ndarray], scalar_fn: Callable[..., np.ndarray]) -> Impl:
    """Geometric functions (dot, length, ...) with their scalar-argument meaning for rank 0."""

    def impl(args: list[np.ndarray], types: list[Type], result: Type) -> np.ndarray:
        rank, floats = _aligned(args, types)
        return scalar_fn(*floats) if rank == 0 else fn(*floats)

    return impl


def _length(v: np.ndarray) -> np.ndarray:
    return np.sqrt(_dot(v, v))


def _normalize(v: np.ndarray) -> np.ndarray:
    return v * (ONE / np.sqrt(_dot(v, v)))[:, None]


def _reflect(i: np.ndarray, n: np.ndarray) -> np.ndarray:
    return i - (TWO * _dot(n, i))[:, None] * n


def _pow(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    # GPUs compute exp2(y * log2(x)): a negative base gives NaN even for integral exponents.
    return np.where(x < ZERO, F32(np.nan), np.power(x, y)).astype(F32)


def _smoothstep(a: np.ndarray, b: np.ndarray, x: np.ndarray) -> np.ndarray:
    t = np.clip((x - a) / (b - a), ZERO, ONE)
    return t * t * (THREE - TWO * t)


def _fmod(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    return x - y * np.trunc(x / y)


def _reduce(fn: Callable[..., np.ndarray]) -> Impl:
    def impl(args: list[np.ndarray], types: list[Type], result: Type) -> np.ndarray:
        x = cast(args[0], "bool")
        axes = tuple(range(1, x.ndim))
        return fn(x, axis=axes) if axes else x

    return impl


def _transpose(args: list[np.ndarray], types: list[Type], result: Type) -> np.ndarray:
    return np.swapaxes(args[0], -1, -2)


INTRINSIC_IMPLS: dict[str, Impl] = {
    "mul": _mul,
    "dot": _vector_op(_dot, lambda a, b: a * b),
    "cross": _elementwise(lambda a, b: np.cross(a, b).astype(F32)),
    "normalize": _vector_op(_normalize, lambda x: x / np.abs(x)),
    "length": _vector_op(_length, np.abs),
    "distance": _vector_op(lambda a, b: _length(a - b), lambda a, b: np.abs(a - b)),
    "max": _elementwise(np.maximum, keep_int=True),
    "min": _elementwise(np.minimum, keep_int=True),
    "clamp": _elementwise(lambda x, lo, hi: np.minimum(np.maximum(x, lo), hi), keep_int=True),
    "saturate": _elementwise(lambda x: np.clip(x, ZERO, ONE)),
    "lerp": _elementwise(lambda a, b, t: a + t * (b - a)),
    "pow": _elementwise(_pow),
    "exp": _elementwise(np.exp),
    "exp2": _elementwise(np.exp2),
    "log": _elementwise(np.log),
    "log2": _elementwise(np.log2),
    "sqrt": _elementwise(np.sqrt),
    "rsqrt": _elementwise(lambda x: ONE / np.sqrt(x)),
    "abs": _elementwise(np.abs, keep_int=True),
    "reflect": _vector_op(_reflect, lambda i, n: i - TWO * n * i * n),
    "sin": _elementwise(np.sin),
    "cos": _elementwise(np.cos),
    "tan": _elementwise(np.tan),
    "frac": _elementwise(lambda x: x - np.floor(x)),
    "floor": _elementwise(np.floor),
    "ceil": _elementwise(np.ceil),
    "step": _elementwise(lambda a, x: (x >= a).astype(F32)),
    "smoothstep": _elementwise(_smoothstep),
    "sign": _elementwise(np.sign, keep_int=True),
    "fmod": _elementwise(_fmod),
    "transpose": _transpose,
    "any": _reduce(np.any),
    "all": _reduce(np.all),
    "acos": _elementwise(np.arccos),
    "asin": _elementwise(np.arcsin),
    "atan": _elementwise(np.arctan),
    "atan2": _elementwise(np.arctan2),
    "sinh": _elementwise(np.sinh),
    "cosh": _elementwise(np.cosh),
    "tanh": _elementwise(np.tanh),
    "trunc": _elementwise(np.trunc),
}
