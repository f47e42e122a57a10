"""Uniform values the binder computes when it binds a frame, because their inputs are known only then.

The fixed-function vertex stage needs products of World, View and Projection, the normal matrix and the
lights' eye-space vectors. Each matrix may be a literal of a state, an effect parameter (which `--set` or a
semantic may give) or one of the scene's camera matrices, so the lowering records how to compute the value
and the binder (scene/bind.py) evaluates it once per frame in float64 and uploads float32: both back ends
read the same numbers, and the vertex program does none of this arithmetic per vertex.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..ir.module import ParamRef

# A matrix factor: 16 numbers (D3DXMATRIX rows), an effect parameter, or a scene semantic (WORLD, VIEW,
# PROJECTION) that the binder fills from the frame's camera.
MatrixFactor = tuple[float, ...] | ParamRef | str
# How the binder looks a factor (or a vector that names a parameter) up: its value as numbers.
Lookup = Callable[[ParamRef | str], np.ndarray]


@dataclass(frozen=True)
class MatrixProduct:
    """factors[0] * factors[1] * ... (row-vector order); `normal_matrix`: the inverse-transpose of the upper
    3x3 of the product instead, `inverse_transpose`: of the whole 4x4 (the pseudo-inverse when the matrix is
    singular, so the value stays finite)."""

    factors: tuple[MatrixFactor, ...]
    normal_matrix: bool = False
    inverse_transpose: bool = False


@dataclass(frozen=True)
class TransformedVector:
    """(vector.xyz, w) * matrix, as float3; with `w` None, the four components as given, as float4 (a
    plane). `normalize`: scaled to length 1 (a zero vector stays zero)."""

    vector: tuple[float, ...] | ParamRef
    w: float | None
    matrix: MatrixProduct
    normalize: bool = False


HostValue = MatrixProduct | TransformedVector


def _matrix(factor: MatrixFactor, lookup: Lookup) -> np.ndarray:
    value = np.asarray(factor if isinstance(factor, tuple) else lookup(factor), dtype=np.float64)
    return value.reshape(4, 4)


def evaluate_host_value(value: HostValue, lookup: Lookup) -> np.ndarray:
    """The value as float32: a 4x4 (or 3x3 normal matrix), a float3 or a float4."""
    if isinstance(value, MatrixProduct):
        product = np.eye(4)
        for factor in value.factors:
            product = product @ _matrix(factor, lookup)
        if value.normal_matrix:
            return np.linalg.pinv(product[:3, :3]).T.astype(np.float32)
        if value.inverse_transpose:
            return np.linalg.pinv(product).T.astype(np.float32)
        return product.astype(np.float32)
    raw = value.vector if isinstance(value.vector, tuple) else lookup(value.vector)
    width = 4 if value.w is None else 3
    vector = np.zeros(4)
    flat = np.asarray(raw, dtype=np.float64).reshape(-1)[:width]
    vector[: flat.size] = flat
    if value.w is not None:
        vector[3] = value.w
    out = (vector @ evaluate_host_value(value.matrix, lookup).astype(np.float64))[:width]
    if value.normalize:
        length = float(np.linalg.norm(out))
        out = out / length if length > 0.0 else np.zeros(3)
    return out.astype(np.float32)
