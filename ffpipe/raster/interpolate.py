"""Attribute interpolation at pixel centres: screen-space barycentrics from the float window positions (as
llvmpipe sets up its plane equations), perspective-corrected for varyings, linear for depth.

Helper pixels of a quad get the same formulas outside the triangle (extrapolation), which is what makes their
texture coordinates usable for derivatives.
"""

from __future__ import annotations

import numpy as np

from .coverage import Quads
from .setup import Setup

QUAD_DX = np.array([0, 1, 0, 1])
QUAD_DY = np.array([0, 0, 1, 1])


def quad_pixels(quads: Quads) -> tuple[np.ndarray, np.ndarray]:
    """GL window pixel coordinates of every invocation, 4 per quad in quad order, (4Q,) each."""
    return ((quads.x[:, None] + QUAD_DX).reshape(-1), (quads.y[:, None] + QUAD_DY).reshape(-1))


def barycentrics(setup: Setup, tri: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """Screen-space weights (N, 3) of the triangle's vertices at pixel centres (px + 0.5, py + 0.5)."""
    win = setup.window[tri].astype(np.float64)  # (N, 3, 2)
    x0, y0 = win[:, 0, 0], win[:, 0, 1]
    dx1, dy1 = win[:, 1, 0] - x0, win[:, 1, 1] - y0
    dx2, dy2 = win[:, 2, 0] - x0, win[:, 2, 1] - y0
    area = dx1 * dy2 - dx2 * dy1
    area = np.where(area == 0.0, 1e-30, area)  # float area can vanish where the snapped one did not
    sx = px + 0.5 - x0
    sy = py + 0.5 - y0
    b1 = (sx * dy2 - sy * dx2) / area
    b2 = (sy * dx1 - sx * dy1) / area
    return np.stack([1.0 - b1 - b2, b1, b2], axis=1)


def interpolate(setup: Setup, tri: np.ndarray, px: np.ndarray, py: np.ndarray,
                varyings: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Depth (N,) float32 and perspective-correct varyings (N, K) float32 for invocations of triangles `tri`.

    `varyings` is the vertex pool's (P, K) attribute table indexed by `setup.vertices`.
    """
    b = barycentrics(setup, tri, px, py)
    depth = np.einsum("nk,nk->n", b, setup.depth[tri].astype(np.float64)).astype(np.float32)
    q = b * setup.inv_w[tri].astype(np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        weights = (q / q.sum(axis=1, keepdims=True)).astype(np.float32)
    if varyings.shape[1] == 0:
        return depth, np.zeros((tri.size, 0), dtype=np.float32)
    corners = varyings[setup.vertices[tri]]  # (N, 3, K)
    values = np.einsum("nk,nkc->nc", weights, corners)
    return depth, values.astype(np.float32, copy=False)
