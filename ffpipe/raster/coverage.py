"""Coverage: integer edge functions at pixel centres, many triangles at once, emitted as 2x2 quads.

Rule: in the snapped frame pixel (i, j) is the point (256 i, 256 j); for a counter-clockwise
triangle the edge a -> b has `e = xd*(Y - ya) - yd*(X - xa)`; a pixel is inside when every `e > 0`, or `e == 0`
on an edge that owns it (horizontal: `xd >= 0`; otherwise `yd <= 0`).

The same test covers any convex polygon given counter-clockwise: llvmpipe rasterizes points as squares and
lines as parallelograms with these very edge functions and ownership rules (`raster/points.py`,
`raster/lines.py` build those polygons; `rasterize_polygons` covers them).

Triangles are grouped by the size of their quad-aligned bounding box, and each group's edge functions are
evaluated on its bounding-box grids in one NumPy expression; there is no loop per triangle or per pixel.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .setup import SUBPIXEL, Setup

QUAD_DX = np.array([0, 1, 0, 1])  # quad corner c is pixel (x + QUAD_DX[c], y + QUAD_DY[c])
QUAD_DY = np.array([0, 0, 1, 1])

CHUNK_PIXELS = 1 << 20  # edge-function samples evaluated per NumPy call (bounds temporary memory)
_CLASSES = np.array([1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512, 768, 1024,
                     1536, 2048, 3072, 4096, 6144, 8192])


@dataclass
class Quads:
    """Every 2x2 quad that a primitive touches: `tri` (Q,) the primitive's index (into a Setup's triangles,
    or a point or line setup; ascending), quad origin `x`,
    `y` (Q,) (even GL window pixel coordinates, y up), `mask` (Q, 4) coverage of pixels (x, y), (x+1, y),
    (x, y+1), (x+1, y+1). Uncovered pixels of a quad are helper invocations."""

    tri: np.ndarray
    x: np.ndarray
    y: np.ndarray
    mask: np.ndarray

    @property
    def count(self) -> int:
        return int(self.tri.size)


def quad_pixels(quads: Quads) -> tuple[np.ndarray, np.ndarray]:
    """GL window pixel coordinates of every invocation, 4 per quad in quad order, (4Q,) each."""
    return ((quads.x[:, None] + QUAD_DX).reshape(-1), (quads.y[:, None] + QUAD_DY).reshape(-1))


def _edges(fixed: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per polygon and edge: start point, direction (xd, yd) and the tie bias (0 on owning edges, else -1)."""
    a = fixed
    b = np.roll(fixed, -1, axis=1)  # edges v0->v1, v1->v2, ..., v[n-1]->v0
    xd = b[:, :, 0] - a[:, :, 0]
    yd = b[:, :, 1] - a[:, :, 1]
    own = np.where(yd == 0, xd >= 0, yd <= 0)
    return a[:, :, 0], a[:, :, 1], xd, yd, own.astype(np.int64) - 1


def _size_class(n: np.ndarray) -> np.ndarray:
    return np.searchsorted(_CLASSES, n)


def rasterize(setup: Setup, width: int, height: int) -> Quads:
    """All quads with at least one covered pixel, for every triangle of `setup`, in primitive order."""
    return rasterize_polygons(setup.fixed, width, height)


def rasterize_polygons(fixed: np.ndarray, width: int, height: int) -> Quads:
    """The touched quads of convex polygons `fixed` (T, n, 2) int64, counter-clockwise in the snapped frame
    (GL window, y up), in primitive order; `Quads.tri` indexes the polygons. A clockwise (inverted) polygon
    covers nothing."""
    if fixed.shape[0] == 0:
        return _empty()
    lo = fixed.min(axis=1)
    hi = fixed.max(axis=1)
    i0 = np.maximum(-((-lo[:, 0]) // SUBPIXEL), 0)
    j0 = np.maximum(-((-lo[:, 1]) // SUBPIXEL), 0)
    i1 = np.minimum(hi[:, 0] // SUBPIXEL, width - 1)
    j1 = np.minimum(hi[:, 1] // SUBPIXEL, height - 1)
    live = np.nonzero((i0 <= i1) & (j0 <= j1))[0]
    if live.size == 0:
        return _empty()
    qx0, qy0 = i0[live] & ~1, j0[live] & ~1
    nqx = (i1[live] - qx0) // 2 + 1
    nqy = (j1[live] - qy0) // 2 + 1
    cx, cy = _size_class(nqx), _size_class(nqy)
    key = cy * len(_CLASSES) + cx
    xa, ya, xd, yd, bias = _edges(fixed[live])
    # Edge value at each triangle's grid origin, tie bias folded in so that "inside" is e >= 0.
    e0 = xd * (SUBPIXEL * qy0[:, None] - ya) - yd * (SUBPIXEL * qx0[:, None] - xa) + bias
    step_x, step_y = -yd * SUBPIXEL, xd * SUBPIXEL

    parts: list[tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]] = []
    order = np.argsort(key, kind="stable")
    keys_sorted = key[order]
    starts = np.flatnonzero(np.r_[True, keys_sorted[1:] != keys_sorted[:-1]])
    ends = np.r_[starts[1:], keys_sorted.size]
    for s, e in zip(starts, ends, strict=True):
        members = order[s:e]
        gx = int(_CLASSES[cx[members[0]]])
        gy = int(_CLASSES[cy[members[0]]])
        per_tri = 4 * gx * gy
        step = max(1, CHUNK_PIXELS // per_tri)
        for c in range(0, members.size, step):
            parts.append(_rasterize_group(members[c:c + step], gx, gy, e0, step_x, step_y, qx0, qy0,
                                          width, height))
    tri = np.concatenate([p[0] for p in parts])
    srt = np.argsort(tri, kind="stable")
    masks = np.concatenate([p[3] for p in parts])
    return Quads(live[tri[srt]], np.concatenate([p[1] for p in parts])[srt],
                 np.concatenate([p[2] for p in parts])[srt], np.take(masks, srt, axis=0))


def _rasterize_group(members: np.ndarray, gx: int, gy: int, e0: np.ndarray, step_x: np.ndarray,
                     step_y: np.ndarray, qx0: np.ndarray, qy0: np.ndarray, width: int,
                     height: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The touched quads of polygons `members`, whose grids are gy x gx quads: (tri, x, y, mask), in
    (polygon, row, column) order within a polygon (the caller sorts by polygon, stably).

    The edge value at sample (i, j) of the grid is `e0 + step_y * j + step_x * i`, so `e >= 0` is the
    comparison of a per-row term with a per-column term: `e0 + step_y * j >= -(step_x * i)`. Comparing the two
    broadcast terms builds no integer grid at all, only the boolean result.
    """
    m = members.size
    di = np.arange(2 * gx, dtype=np.int64)
    dj = np.arange(2 * gy, dtype=np.int64)
    ox, oy = qx0[members], qy0[members]
    edges = range(e0.shape[1])
    rows = [e0[members, k][:, None] + step_y[members, k][:, None] * dj[None, :] for k in edges]  # (m, 2gy)
    cols = [-(step_x[members, k][:, None] * di[None, :]) for k in edges]  # (m, 2gx)
    on_screen: tuple[np.ndarray, np.ndarray] | None = ((oy[:, None] + dj) < height, (ox[:, None] + di) < width)
    if on_screen[0].all() and on_screen[1].all():
        on_screen = None
    # Many small triangles: put the triangle axis innermost, so every NumPy loop runs along it (a grid
    # axis of 2 or 4 samples would make the inner loops tiny); few large ones: keep the grid innermost.
    minor = m >= 2 * gx
    if minor:
        rows, cols = [r.T.copy() for r in rows], [c.T.copy() for c in cols]
        if on_screen is not None:
            on_screen = (on_screen[0].T.copy(), on_screen[1].T.copy())
    shape = (gy, gx, m) if minor else (m, gy, gx)
    corners = np.empty((4, *shape), dtype=bool)
    scratch = np.empty(shape, dtype=bool)
    for c, (dx, dy) in enumerate(zip(QUAD_DX.tolist(), QUAD_DY.tolist(), strict=True)):
        out = corners[c]
        for k in edges:
            np.greater_equal(_rows(rows[k], dy, minor), _cols(cols[k], dx, minor), out=out if k == 0 else scratch)
            if k:
                out &= scratch
        if on_screen is not None:
            out &= _rows(on_screen[0], dy, minor)
            out &= _cols(on_screen[1], dx, minor)
    touched = corners[0] | corners[1] | corners[2] | corners[3]
    flat = np.flatnonzero(touched)
    mask = np.take(corners.reshape(4, -1), flat, axis=1).T
    if minor:
        qy, rest = np.divmod(flat, gx * m)
        qx, t = np.divmod(rest, m)
    else:
        t, rest = np.divmod(flat, gy * gx)
        qy, qx = np.divmod(rest, gx)
    return members[t], ox[t] + 2 * qx, oy[t] + 2 * qy, mask


def _rows(a: np.ndarray, dy: int, minor: bool) -> np.ndarray:
    """Per-row values (m, 2gy) (transposed when `minor`) at quad rows of parity dy, broadcast over columns."""
    return a[dy::2, None, :] if minor else a[:, dy::2, None]


def _cols(a: np.ndarray, dx: int, minor: bool) -> np.ndarray:
    """Per-column values (m, 2gx) (transposed when `minor`) at quad columns of parity dx, broadcast over rows."""
    return a[None, dx::2, :] if minor else a[:, None, dx::2]


def rasterize_at(fixed: np.ndarray, prim: np.ndarray, px: np.ndarray, py: np.ndarray, width: int,
                 height: int) -> Quads:
    """The touched quads of convex polygons `fixed` (T, n, 2) (counter-clockwise, as for
    `rasterize_polygons`), testing only the candidate pixels (px, py) of polygon `prim` (each pixel once per
    polygon): for thin polygons, such as lines, whose bounding boxes are mostly empty."""
    on = (px >= 0) & (px < width) & (py >= 0) & (py < height)
    prim, px, py = prim[on], px[on], py[on]
    xa, ya, xd, yd, bias = _edges(fixed)
    # e = xd (Y - ya) - yd (X - xa) + bias, split into a per-polygon constant and the steps per pixel.
    e0, ex, ey = (np.take(a, prim, axis=0) for a in (yd * xa - xd * ya + bias, -yd * SUBPIXEL, xd * SUBPIXEL))
    e = e0 + ex * px[:, None] + ey * py[:, None]
    inside = np.flatnonzero((e >= 0).all(axis=1))
    if inside.size == 0:
        return _empty()
    prim, px, py = prim[inside], px[inside], py[inside]
    qw, qh = width // 2 + 1, height // 2 + 1
    key = (prim * qh + (py >> 1)) * qw + (px >> 1)
    keys, quad = np.unique(key, return_inverse=True)  # ascending: primitive order, then rows, then columns
    mask = np.zeros((keys.size, 4), dtype=bool)
    mask[quad, (px & 1) + 2 * (py & 1)] = True
    rest, qx = np.divmod(keys, qw)
    tri, qy = np.divmod(rest, qh)
    return Quads(tri, 2 * qx, 2 * qy, mask)


def _empty() -> Quads:
    z = np.zeros(0, dtype=np.int64)
    return Quads(z, z, z, np.zeros((0, 4), dtype=bool))


def coverage_counts(quads: Quads, width: int, height: int) -> np.ndarray:
    """How many triangles cover each pixel (H, W), GL window rows (row 0 = bottom); for tests and reports."""
    counts = np.zeros(height * width, dtype=np.int64)
    xs, ys = quad_pixels(quads)
    sel = quads.mask.reshape(-1)
    np.add.at(counts, ys[sel] * width + xs[sel], 1)
    return counts.reshape(height, width)
