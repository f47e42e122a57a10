"""Point lists: the square each point covers, as llvmpipe draws it (measured, see docs/architecture.md).

A point of size s (pixels, after the clamps of `point_sizes`) at window position (xw, yw) (GL, y up) is the
square of width `fw = max(256, round(256 s))` in the snapped frame, its corner at
`snap(xw) - fw // 2`, with both snaps rounding half away from zero (`setup.snap_away`). It covers the pixels
whose sample points (256 i, 256 j) lie in `[x0, x0 + fw) x [y0, y0 + fw)`: the left and bottom edges own
their pixels, as triangle edges do. A point whose centre lies outside the view volume (any of the six
planes, GL clip space) is dropped whole, even where part of its square would be on the screen.

Every pixel of a point reads the point's vertex values and depth (the frame of its `Planes` is degenerate),
except the texture coordinates of point sprites (`sprite_coords`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..ir.module import RenderState
from .clip import outcodes
from .interpolate import Planes, make_planes
from .setup import SUBPIXEL, PolygonSetup, fixed_away, snap_away, viewport

F32 = np.float32
MAX_POINT_SIZE = 255.0  # llvmpipe's largest point, in pixels


def point_sizes(psize: np.ndarray | None, render: RenderState, count: int) -> np.ndarray:
    """Per-vertex size in pixels: the vertex program's PSIZE (its first component) or the render state's
    PointSize, clamped to [PointSize_Min, PointSize_Max] (then to llvmpipe's largest point), float32 (V,)."""
    if psize is None:
        size = np.full(count, render.point_size, dtype=F32)
    else:
        size = np.asarray(psize, dtype=F32).reshape(count, -1)[:, 0]
    size = np.minimum(np.maximum(size, F32(render.point_size_min)), F32(render.point_size_max))
    return np.minimum(size, F32(MAX_POINT_SIZE))


@dataclass
class PointSetup(PolygonSetup):
    """The points that survive clipping (k = 1, the polygon the point's square), and `width` (P,) the
    square's side in pixels (fw / 256)."""

    width: np.ndarray


def setup_points(positions: np.ndarray, points: np.ndarray, sizes: np.ndarray, width: int, height: int,
                 first_new: int | None = None) -> PointSetup:
    """Project and square every point of an indexed list; `positions` are GL clip space (after
    `clip.to_gl_depth`), `sizes` (V,) per vertex in pixels. Without `first_new` points outside the view
    volume are dropped; with it the points are the vertices of clipped triangles (FillMode POINT), kept
    as they are, and those from index `first_new` on were made by the clipper (two roundings)."""
    vertex = np.asarray(points, dtype=np.int64).reshape(-1)
    keep = np.arange(vertex.size)
    if first_new is None:
        keep = np.flatnonzero(outcodes(np.asarray(positions, dtype=F32)[vertex]) == 0)
    vertex = vertex[keep]
    fused = True if first_new is None else vertex < first_new
    xw, yw, zw, inv_w = viewport(positions[vertex], width, height, fused)
    fw = np.maximum(SUBPIXEL, fixed_away(F32(SUBPIXEL) * np.asarray(sizes, dtype=F32)[vertex]))
    x0 = snap_away(xw) - fw // 2
    y0 = snap_away(yw) - fw // 2
    x1, y1 = x0 + fw, y0 + fw
    fixed = np.stack([np.stack([x0, y0], axis=1), np.stack([x1, y0], axis=1), np.stack([x1, y1], axis=1),
                      np.stack([x0, y1], axis=1)], axis=1)
    window = np.stack([xw, yw], axis=1)[:, None]
    return PointSetup(vertex[:, None], keep, fixed, window, zw[:, None], inv_w[:, None], fw / SUBPIXEL)


def point_planes(setup: PointSetup, varyings: np.ndarray, provoking: np.ndarray | None = None,
                 flat: np.ndarray | None = None) -> Planes:
    """Constant interpolation: every weight but the point's own is zero (`flat` channels take the
    `provoking` vertex's value: the triangle's first vertex under FillMode POINT)."""
    n = setup.vertices.shape[0]
    zero = np.zeros(n)
    three = [0, 0, 0]
    return make_planes((setup.window[:, 0, 0], setup.window[:, 0, 1], zero, zero, zero, zero, np.ones(n)),
                       setup.depth[:, three], setup.inv_w[:, three], setup.vertices[:, three], varyings,
                       provoking, flat)


def sprite_coords(setup: PointSetup, point: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """Point-sprite texture coordinates (N, 4) float32 at GL pixels (px, py) of points `point`: u runs from 0
    at the square's left edge to 1 at its right, v from 0 at its top to 1 at its bottom (D3D9's
    orientation; GL's window is y up), z = 0, w = 1. Evaluated at pixel centres, so u = 0.5 + (px + 0.5 -
    xw) / width; helper pixels outside the square extrapolate."""
    width = np.take(setup.width, point)
    u = 0.5 + ((px + 0.5) - np.take(setup.window[:, 0, 0], point).astype(np.float64)) / width
    v = 0.5 - ((py + 0.5) - np.take(setup.window[:, 0, 1], point).astype(np.float64)) / width
    out = np.zeros((point.size, 4), dtype=F32)
    out[:, 0], out[:, 1], out[:, 3] = u, v, 1.0
    return out
