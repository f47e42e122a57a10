"""FillMode = WIREFRAME and POINT: each triangle drawn as the lines of its edges or the points of its
vertices, as llvmpipe draws GL_LINE and GL_POINT polygons.

Mesa's draw module clips the triangle first, culls what is left, and only then turns every edge into a
line (its "unfilled" stage); the lines then go through line setup without further clipping. So:

- an unclipped triangle (v0, v1, v2) gives the lines v2 -> v0, v0 -> v1, v1 -> v2, in that order;
- a clipped one gives the edges k -> k+1 of its polygon, but not the edges that run along a clip plane
  (where the polygon leaves a plane, the new vertex's edge flag is cleared: `clip.clip_polygons` with
  `edge_flags`) nor the fan's inner diagonals; culling, by the sign of each fan triangle's area in window
  space, removes the edges of the fan triangles it drops;
- the order of the edges within one triangle follows the fan triangles they come from (`_edge_order`),
  which matters only where a triangle's own edges overlap under blending;
- FillMode POINT draws the first vertex of every edge that would be drawn as a point (sized as points are,
  not clipped again).
"""

from __future__ import annotations

import numpy as np

from .clip import MAX_POLY, clip_polygons, outcodes, polygon_pool
from .lines import ClippedLines
from .setup import CULL_CCW, CULL_CW, viewport

F32 = np.float32
_UNCLIPPED_EDGES = ((2, 0), (0, 1), (1, 2))  # lines; the points are v0, v1, v2


def _edge_order(n: int, first_vertex: bool, points: bool) -> list[int]:
    """The order in which the edges k -> k+1 of a clipped n-gon (for points: their first vertices) reach
    setup. The fan triangle (v[i-1], v[i], v[0]) (last-vertex convention) draws the lines of edges 0 and 1
    for i = 2 and edge i-1 after, its points v[1], v[0] (v[1], v[2], v[0] for n = 3), then v[i-1]; under the
    first-vertex convention (v[0], v[i-1], v[i]) the closing line n-1 comes just before line n-2, and the
    points come in order."""
    edges = list(range(n))
    if points:
        return edges if first_vertex else ([1, 2, 0] if n == 3 else [1, 0, *edges[2:]])
    if first_vertex:
        edges = [*edges[:n - 2], n - 1, n - 2] if n > 3 else [2, 0, 1]
    return edges


def _fan_of(k: int, n: int) -> int:
    """The fan triangle (i - 2) whose header carries edge k of an n-gon."""
    if k == 0:
        return 0
    if k == n - 1:
        return n - 3
    return k - 1


def _kept(area: np.ndarray, cull_mode: int) -> np.ndarray:
    """Fan triangles the cull mode keeps (area > 0: counter-clockwise on the screen); with culling on, a
    zero area is culled too, as Mesa's cull stage does."""
    if cull_mode == CULL_CCW:
        return area < 0
    if cull_mode == CULL_CW:
        return area > 0
    return np.ones(area.shape, dtype=bool)


def _area(xw: np.ndarray, yw: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    x, y = xw.astype(np.float64), yw.astype(np.float64)
    return (x[b] - x[a]) * (y[c] - y[a]) - (x[c] - x[a]) * (y[b] - y[a])


def triangle_edges(positions: np.ndarray, varyings: np.ndarray, triangles: np.ndarray, cull_mode: int,
                   size: tuple[int, int], first_vertex: bool = False, points: bool = False) -> ClippedLines:
    """The lines a wireframe draw of `triangles` gives (GL clip space, after `clip.to_gl_depth`); `prims`
    is the source triangle of each line, ascending. `first_vertex`: the draw uses the first-vertex
    convention (flat shading), which orders a clipped triangle's edges differently. With `points`
    (FillMode POINT) the first vertex of each line is a point, in the order points reach setup."""
    positions = np.ascontiguousarray(positions, dtype=F32)
    varyings = np.ascontiguousarray(varyings, dtype=F32)
    varyings = varyings.reshape(positions.shape[0], varyings.shape[-1] if varyings.ndim == 2 else -1)
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    codes = outcodes(positions)[triangles]
    any_out = codes[:, 0] | codes[:, 1] | codes[:, 2]
    all_out = codes[:, 0] & codes[:, 1] & codes[:, 2]
    keep = np.flatnonzero(any_out == 0)
    todo = np.flatnonzero((any_out != 0) & (all_out == 0))
    width, height = size

    xw, yw, _, _ = viewport(positions, width, height)
    kept = keep[_kept(_area(xw, yw, *triangles[keep].T), cull_mode)]
    lines = [triangles[kept][:, list(e)] for e in (_UNCLIPPED_EDGES[1:] + _UNCLIPPED_EDGES[:1] if points
                                                    else _UNCLIPPED_EDGES)]
    prims = [kept] * 3
    order = [np.full(kept.size, j) for j in range(3)]

    base = positions.shape[0]
    pool = np.concatenate([positions, varyings], axis=1)
    if todo.size:
        ones = np.ones((base, 2), dtype=F32)  # every vertex's outgoing edge drawn, its edge flag set
        data = np.concatenate([positions, varyings, ones, np.arange(base, dtype=F32)[:, None]], axis=1)
        poly, count = clip_polygons(data, triangles[todo], any_out[todo], edge_flags=True)
        pool, slot = polygon_pool(data, poly)
        pool = pool[:, :-2]
        fused = np.arange(pool.shape[0]) < base
        pxw, pyw, _, _ = viewport(pool[:, :4], width, height, fused)
        drawn = (poly[:, :, -3] != 0) & (poly[:, :, -2] != 0)
        for n in range(3, MAX_POLY + 1):
            sel = np.flatnonzero(count == n)
            if not sel.size:
                continue
            slots = slot.reshape(-1, MAX_POLY)[sel, :n]
            fan = np.arange(n - 2)  # fan triangle (v[0], v[i-1], v[i]) for i = fan + 2, in either rotation
            alive = _kept(_area(pxw, pyw, slots[:, np.zeros_like(fan)], slots[:, fan + 1], slots[:, fan + 2]),
                          cull_mode)  # (m, n - 2)
            for position, k in enumerate(_edge_order(n, first_vertex, points)):
                on = np.flatnonzero(drawn[sel, k] & alive[:, _fan_of(k, n)])
                lines.append(np.stack([slots[on, k], slots[on, (k + 1) % n]], axis=1))
                prims.append(todo[sel[on]])
                order.append(np.full(on.size, position))
    lines_all = np.concatenate(lines).reshape(-1, 2)
    prims_all = np.concatenate(prims)
    sequence = np.lexsort((np.concatenate(order), prims_all))
    return ClippedLines(np.ascontiguousarray(pool[:, :4]), np.ascontiguousarray(pool[:, 4:]),
                        lines_all[sequence], prims_all[sequence], base)
