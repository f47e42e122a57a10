"""Attribute interpolation at pixel centres: screen-space barycentrics from the float window positions (as
llvmpipe sets up its plane equations), perspective-corrected for varyings, linear for depth.

Helper pixels of a quad get the same formulas outside the triangle (extrapolation), which is what makes their
texture coordinates usable for derivatives.

Everything that depends only on the triangle (its float64 window frame, depth, 1/w and corner varyings) is
set up once per draw in `Planes`; per invocation only the pixel-dependent arithmetic runs, on 1-D arrays.
Points and lines use the same tables with degenerate frames (`make_planes`; see `raster/points.py` and
`raster/lines.py`). Flat columns (ShadeMode FLAT colours) take their provoking vertex's value unchanged.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .setup import Setup

F64 = np.float64


@dataclass
class Planes:
    """Per triangle of a Setup (T,): vertex 0's window position `x0`, `y0`, the edge vectors to vertices 1
    and 2, the doubled area (never 0), all float64; window depth `z` and `inv_w` (3, T) float64; the corner
    varyings `corners` (3, K, T) float32, so that each channel interpolates as a 1-D array (long NumPy loops;
    rows of K = 2 or 4 values would make every loop tiny); `flat` (K,) bool marks the channels that every
    pixel reads from corner 0 unchanged (which then holds the provoking vertex's value)."""

    x0: np.ndarray
    y0: np.ndarray
    dx1: np.ndarray
    dy1: np.ndarray
    dx2: np.ndarray
    dy2: np.ndarray
    area: np.ndarray
    z: np.ndarray
    inv_w: np.ndarray
    corners: np.ndarray
    flat: np.ndarray


def planes(setup: Setup, varyings: np.ndarray | None = None, provoking: np.ndarray | None = None,
           flat: np.ndarray | None = None) -> Planes:
    """Set up every triangle's interpolation once; `varyings` is the vertex pool's (P, K) table (None: no
    varyings, K = 0); `provoking` (T,) the pool vertex whose values the `flat` (K,) channels take."""
    win = setup.window.astype(F64)  # (T, 3, 2)
    x0, y0 = win[:, 0, 0], win[:, 0, 1]
    dx1, dy1 = win[:, 1, 0] - x0, win[:, 1, 1] - y0
    dx2, dy2 = win[:, 2, 0] - x0, win[:, 2, 1] - y0
    area = dx1 * dy2 - dx2 * dy1
    area = np.where(area == 0.0, 1e-30, area)  # float area can vanish where the snapped one did not
    return make_planes((x0, y0, dx1, dy1, dx2, dy2, area), setup.depth, setup.inv_w, setup.vertices, varyings,
                       provoking, flat)


def make_planes(frame: tuple[np.ndarray, ...], depth: np.ndarray, inv_w: np.ndarray, vertices: np.ndarray,
                varyings: np.ndarray | None, provoking: np.ndarray | None = None,
                flat: np.ndarray | None = None) -> Planes:
    """Planes from a window frame (x0, y0, dx1, dy1, dx2, dy2, area) of (T,) float64 arrays, per-corner
    depth and 1/w (T, 3) and the pool vertices (T, 3) whose varyings the corners take."""
    count = vertices.shape[0]
    k = 0 if varyings is None else varyings.shape[1]
    if varyings is None:
        corners = np.zeros((3, 0, count), dtype=np.float32)
    else:
        table = np.ascontiguousarray(varyings.T, dtype=np.float32)  # (K, P)
        corners = np.stack([np.take(table, vertices[:, c], axis=1) for c in range(3)])
    flat_columns = np.zeros(k, dtype=bool) if flat is None else np.asarray(flat, dtype=bool)
    if provoking is not None and flat_columns.any():
        corners[0][flat_columns] = np.take(table[flat_columns], provoking, axis=1)
    frame64 = tuple(np.asarray(a, dtype=F64) for a in frame)
    return Planes(*frame64, np.ascontiguousarray(np.asarray(depth).T, dtype=F64),
                  np.ascontiguousarray(np.asarray(inv_w).T, dtype=F64), corners, flat_columns)


def _weights(p: Planes, tri: np.ndarray, px: np.ndarray, py: np.ndarray) -> tuple[np.ndarray, np.ndarray,
                                                                                   np.ndarray]:
    """Screen-space weights (b0, b1, b2), each (N,) float64, at pixel centres (px + 0.5, py + 0.5)."""
    sx = (px + 0.5) - np.take(p.x0, tri)
    sy = (py + 0.5) - np.take(p.y0, tri)
    dx1, dy1, dx2, dy2 = (np.take(a, tri) for a in (p.dx1, p.dy1, p.dx2, p.dy2))
    area = np.take(p.area, tri)
    b1 = (sx * dy2 - sy * dx2) / area
    b2 = (sy * dx1 - sx * dy1) / area
    return (1.0 - b1) - b2, b1, b2


def interpolate_at(p: Planes, tri: np.ndarray, px: np.ndarray,
                   py: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Depth (N,) float32 and perspective-correct varyings (N, K) float32 for invocations of triangles `tri`.

    The sums run in a fixed order, the one np.einsum / np.sum used when this was written in that form, so
    that the bytes of every image stayed the same: depth (b0 z0 + b2 z2) + b1 z1 in float64, the
    perspective weights' denominator (q0 + q1) + q2, varyings (w0 c0 + w1 c1) + w2 c2 in float32.
    """
    b0, b1, b2 = _weights(p, tri, px, py)
    z0, z1, z2 = (np.take(p.z[k], tri) for k in range(3))
    depth = ((b0 * z0 + b2 * z2) + b1 * z1).astype(np.float32)
    q0, q1, q2 = (b * np.take(p.inv_w[k], tri) for k, b in enumerate((b0, b1, b2)))
    with np.errstate(divide="ignore", invalid="ignore"):
        total = (q0 + q1) + q2
        w = [(q / total).astype(np.float32) for q in (q0, q1, q2)]
    values = np.empty((tri.size, p.corners.shape[1]), dtype=np.float32)
    for k in range(p.corners.shape[1]):
        if p.flat[k]:
            values[:, k] = np.take(p.corners[0, k], tri)
            continue
        c0, c1, c2 = (np.take(p.corners[v, k], tri) for v in range(3))
        channel = w[0] * c0
        channel += w[1] * c1
        channel += w[2] * c2
        values[:, k] = channel
    return depth, values

