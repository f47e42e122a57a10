"""Clip triangles against the view volume |x| <= w, |y| <= w, |z| <= w (GL clip space: convert D3D positions
with `to_gl_depth` first, which is the D3D volume 0 <= z <= w), vectorised over triangles.

Sutherland-Hodgman in the order and float32 arithmetic of Mesa's draw module (what llvmpipe runs): planes
right, left, top, bottom, near, far, each applied only to polygons whose triangle had a vertex outside it
(Mesa tests the original outcodes, not the clipped polygon's); a new vertex is interpolated, with every
varying, from the end of the cut edge nearer the plane (ties: the inside end). That choice matters: always
starting from the inside vertex missed pixels on llvmpipe.
The clipped polygon is fan-triangulated. Output triangles keep primitive order, and reuse the original vertices
where a polygon keeps them (llvmpipe projects those differently from the vertices the clipper makes, see
setup.viewport).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

F32 = np.float32
MAX_POLY = 12  # 3 vertices + at most one per plane, with room to spare

# Distance of a vertex (x, y, z, w) to each plane; inside when >= 0. Same order as Mesa's fixed planes.
# The z planes are written for GL clip space (-w <= z <= w): `to_gl_depth` moves D3D z there first.
PLANES = (
    lambda p: p[..., 3] - p[..., 0],  # x <= w
    lambda p: p[..., 3] + p[..., 0],  # x >= -w
    lambda p: p[..., 3] - p[..., 1],  # y <= w
    lambda p: p[..., 3] + p[..., 1],  # y >= -w
    lambda p: p[..., 2] + p[..., 3],  # z >= -w (near)
    lambda p: p[..., 3] - p[..., 2],  # z <= w (far)
)


def to_gl_depth(positions: np.ndarray) -> np.ndarray:
    """D3D clip z in [0, w] -> GL's [-w, w] as `2z - w` in float32, the conversion the GPU back end's vertex
    shader ends with. Clipping the converted value reproduces llvmpipe's rounding on near/far-clipped
    triangles (clipping D3D z directly differs in the last bit and, rarely, by a pixel)."""
    p = np.array(positions, dtype=F32)
    p[:, 2] = F32(2.0) * p[:, 2] - p[:, 3]
    return p


@dataclass
class Clipped:
    """Triangles after clipping: `positions` (P, 4) and `varyings` (P, K) form a vertex pool (the original
    vertices first, then the ones clipping made, from index `first_new`), `triangles` (T', 3) index it,
    `prims` (T',) is the source triangle of each, ascending."""

    positions: np.ndarray
    varyings: np.ndarray
    triangles: np.ndarray
    prims: np.ndarray
    first_new: int


def outcodes(pos: np.ndarray) -> np.ndarray:
    """Bit p set where a vertex is outside plane p (NaN coordinates count as outside every plane)."""
    codes = np.zeros(pos.shape[0], dtype=np.int32)
    for bit, dist in enumerate(PLANES):
        d = dist(pos)
        codes |= (~(d >= 0)).astype(np.int32) << bit
    return codes


def _clip_plane(poly: np.ndarray, count: np.ndarray, plane: int,
                edge_flags: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """One Sutherland-Hodgman step for m polygons (m, MAX_POLY, D) with `count` vertices each.

    With `edge_flags`, columns -3 and -2 are flags of each vertex's outgoing edge (the edge's own flag, and
    the vertex's edge flag): a new vertex keeps the cut edge's flag, and where the polygon leaves the plane
    its vertex flag is cleared, so the edge it starts, along the plane, is not drawn (Mesa's rule)."""
    m, cap, dim = poly.shape
    d = PLANES[plane](poly)  # (m, cap)
    slots = np.arange(cap)
    valid = slots[None, :] < count[:, None]
    nxt = np.where(slots[None, :] + 1 < count[:, None], slots[None, :] + 1, 0)
    d_next = np.take_along_axis(d, nxt, axis=1)
    inside = d >= 0
    emit_self = valid & inside
    emit_cut = valid & (inside != (d_next >= 0))
    # The new vertex on edge (a = this vertex, b = next vertex).
    b = np.take_along_axis(poly, nxt[:, :, None], axis=1)
    denom = d_next - d
    from_a = np.where(inside, ~(-d_next < d), -d < d_next)  # start from a when a is nearer the plane
    near = np.where(from_a[:, :, None], poly, b)
    far = np.where(from_a[:, :, None], b, poly)
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (np.where(from_a, -d, d_next) / denom).astype(F32)
    cut = near + t[:, :, None] * (far - near)
    cut[:, :, -1] = -1.0  # last column: source vertex index, none for a new vertex
    if edge_flags:
        cut[:, :, -3] = poly[:, :, -3]
        cut[:, :, -2] = np.where(inside, F32(0), poly[:, :, -2])
    # Interleave (self, cut) per edge and compact the emitted ones to the front, in order.
    both = np.stack([poly, cut], axis=2).reshape(m, 2 * cap, dim)
    emit = np.stack([emit_self, emit_cut], axis=2).reshape(m, 2 * cap)
    new_count = emit.sum(axis=1)
    dest = np.cumsum(emit, axis=1) - 1
    out = np.zeros((m, cap, dim), dtype=F32)
    rows, cols = np.nonzero(emit & (dest < cap))
    out[rows, dest[rows, cols]] = both[rows, cols]
    return out, np.minimum(new_count, cap)


def clip_polygons(data: np.ndarray, triangles: np.ndarray, mask: np.ndarray,
                  edge_flags: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """Clip triangles `triangles` (T, 3) of the vertex table `data` (V, D: the position first, the source
    vertex index last) against the planes each one's `mask` names: polygons (T, MAX_POLY, D) and their
    vertex counts, 0 for polygons with non-finite distances (Mesa drops those)."""
    poly = np.zeros((triangles.shape[0], MAX_POLY, data.shape[1]), dtype=F32)
    poly[:, :3] = data[triangles]
    count = np.full(triangles.shape[0], 3, dtype=np.int64)
    with np.errstate(invalid="ignore", over="ignore"):
        for plane in range(len(PLANES)):
            sel = np.nonzero(((mask >> plane) & 1).astype(bool) & (count >= 3))[0]
            if sel.size:
                poly[sel], count[sel] = _clip_plane(poly[sel], count[sel], plane, edge_flags)
    finite = np.isfinite(poly[:, :, :4]).all(axis=2) | (np.arange(MAX_POLY)[None, :] >= count[:, None])
    return poly, np.where(finite.all(axis=1), count, 0)


def polygon_pool(data: np.ndarray, poly: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The vertex pool (the rows of `data`, then every polygon slot; the source column dropped) and the pool
    index of each polygon slot, flattened (T * MAX_POLY,): a slot that kept an original vertex points at it."""
    flat = poly.reshape(-1, poly.shape[2])
    src = flat[:, -1].astype(np.int64)
    pool = np.concatenate([data, flat], axis=0)[:, :-1]
    return pool, np.where(src >= 0, src, data.shape[0] + np.arange(flat.shape[0]))


def clip_triangles(positions: np.ndarray, varyings: np.ndarray, triangles: np.ndarray) -> Clipped:
    """Clip every triangle of an indexed list; trivially inside ones pass through untouched."""
    positions = np.ascontiguousarray(positions, dtype=F32)
    varyings = np.ascontiguousarray(varyings, dtype=F32)
    varyings = varyings.reshape(positions.shape[0], varyings.shape[-1] if varyings.ndim == 2 else -1)
    triangles = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    codes = outcodes(positions)[triangles]  # (T, 3)
    any_out = codes[:, 0] | codes[:, 1] | codes[:, 2]
    all_out = codes[:, 0] & codes[:, 1] & codes[:, 2]
    keep = np.nonzero(any_out == 0)[0]
    todo = np.nonzero((any_out != 0) & (all_out == 0))[0]
    if todo.size == 0:
        return Clipped(positions, varyings, triangles[keep], keep, positions.shape[0])

    source = np.arange(positions.shape[0], dtype=F32)[:, None]  # exact below 2**24 vertices
    data = np.concatenate([positions, varyings, source], axis=1)
    poly, count = clip_polygons(data, triangles[todo], any_out[todo])

    # Fan (v[i-1], v[i], v[0]) for i = 2..n-1, the order Mesa emits with the last vertex provoking.
    base = positions.shape[0]
    pool, slot = polygon_pool(data, poly)
    poly_of, fan = np.nonzero(np.arange(2, MAX_POLY)[None, :] < count[:, None])
    i = fan + 2
    first = poly_of * MAX_POLY
    new_tris = np.stack([slot[first + i - 1], slot[first + i], slot[first]], axis=1)

    prims = np.concatenate([keep, todo[poly_of]])
    sub = np.concatenate([np.zeros(keep.size, dtype=np.int64), fan])
    tris = np.concatenate([triangles[keep], new_tris], axis=0)
    order = np.lexsort((sub, prims))
    return Clipped(np.ascontiguousarray(pool[:, :4]), np.ascontiguousarray(pool[:, 4:]), tris[order],
                   prims[order], base)
