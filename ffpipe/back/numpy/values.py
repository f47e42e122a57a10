"""Array layout of IR values: a leading invocation axis (N, or 1 for a shared value), then the HLSL shape.

A scalar is (B,), a float3 (B, 3), a float4x3 (B, 4, 3), an array float4[8] (B, 8, 4). Keeping shared values
at batch 1 lets uniforms and constants broadcast for free; `materialise` expands a value to the full N when it
must be stored.
"""

from __future__ import annotations

import numpy as np

from ...ir.types import Type

DTYPES: dict[str, type[np.generic]] = {"float": np.float32, "int": np.int32, "bool": np.bool_}


def dtype_of(t: Type) -> type[np.generic]:
    return DTYPES.get(t.base, np.float32)


def rank_of(t: Type) -> int:
    """HLSL rank: 0 scalar, 1 vector, 2 matrix (the number of axes after the invocation axis)."""
    return len(t.shape)


def cast(x: np.ndarray, base: str) -> np.ndarray:
    """Change the base type as HLSL does: float -> int truncates toward zero, to bool is `!= 0`."""
    want = DTYPES[base]
    if x.dtype == want:
        return x
    if base == "bool":
        return x != 0
    if base == "int" and x.dtype.kind == "f":
        return np.trunc(np.nan_to_num(x, nan=0.0, posinf=2**31 - 1, neginf=-(2**31))).astype(np.int32)
    return x.astype(want)


def align(x: np.ndarray, rank: int, target_rank: int) -> np.ndarray:
    """Give a value of HLSL rank `rank` (0 scalar, 1 vector, 2 matrix) trailing unit axes up to `target_rank`,
    so a scalar broadcasts against a vector as (B, 1) rather than against the batch axis."""
    if rank >= target_rank:
        return x
    return x.reshape(x.shape + (1,) * (target_rank - rank))


def materialise(x: np.ndarray, n: int, shape: tuple[int, ...]) -> np.ndarray:
    """Broadcast to (n, *shape) and make it a writable array of its own."""
    full = (n, *shape)
    if x.shape == full:
        return x
    return np.array(np.broadcast_to(x, full))


def zeros(t: Type) -> np.ndarray:
    """A shared (batch 1) zero value of type `t`: what an unwritten variable reads."""
    return np.zeros((1, *t.value_shape), dtype=dtype_of(t))


def clamp_index(index: np.ndarray, length: int) -> np.ndarray:
    """Array indices clamped into [0, length), as the IR defines an out-of-range element access."""
    return np.clip(index, 0, length - 1)
