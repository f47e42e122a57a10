"""Triangle setup: viewport transform, 8-bit subpixel snapping, culling and orientation.

Everything happens in GL window space (y up), where llvmpipe's rule was measured; the image is flipped once
at the end of the frame. Culling is judged by the winding the viewer sees on the screen (D3D's definition);
GL window space with y up shows the same picture, so counter-clockwise there is counter-clockwise on screen.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..ffp.states import ENUMS

F32 = np.float32
SUBPIXEL_BITS = 8
SUBPIXEL = 1 << SUBPIXEL_BITS
CULL_NONE, CULL_CW, CULL_CCW = ENUMS["CULL"]["NONE"], ENUMS["CULL"]["CW"], ENUMS["CULL"]["CCW"]


@dataclass
class Setup:
    """Triangles that survive culling, in primitive order, each counter-clockwise in GL window space.

    `vertices` (T, 3) index the vertex pool; `fixed` (T, 3, 2) int64 snapped window coordinates in the frame
    where pixel (i, j) is sampled at (256 i, 256 j); `window` (T, 3, 2) float32 window coordinates; `depth`
    (T, 3) window depth in [0, 1] (D3D z/w); `inv_w` (T, 3) 1/w; `prims` (T,) the source primitive;
    `ccw_on_screen` (T,) whether the viewer saw it counter-clockwise (back faces under the default cull mode).
    """

    vertices: np.ndarray
    fixed: np.ndarray
    window: np.ndarray
    depth: np.ndarray
    inv_w: np.ndarray
    prims: np.ndarray
    ccw_on_screen: np.ndarray


@dataclass
class PolygonSetup:
    """Points and lines after setup, in primitive order, as the convex polygons llvmpipe covers them with:
    `vertices` (n, k) pool indices of the primitive's vertices (first vertex first), `prims` (n,) the source
    primitive, `fixed` (n, 4, 2) int64 the polygon counter-clockwise in the snapped frame, `window` (n, k, 2)
    float32 window positions of the vertices, `depth` and `inv_w` (n, k)."""

    vertices: np.ndarray
    prims: np.ndarray
    fixed: np.ndarray
    window: np.ndarray
    depth: np.ndarray
    inv_w: np.ndarray


def viewport(positions: np.ndarray, width: int, height: int,
             fused: np.ndarray | bool = True) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """GL clip space -> window x, y, depth in [0, 1] and the 1/w they divide by, float32 rounded as llvmpipe
    rounds them.

    `xw = (x * (1/w)) * W/2 + W/2` (depth: `(z * (1/w)) * 0.5 + 0.5`). llvmpipe's vertex stage does the last
    multiply-add fused (one rounding, emulated here in float64); the clipper's C code computes the vertices it
    makes with two roundings. Pass `fused` per vertex. Measured on llvmpipe: the unfused or `x/w` forms miss
    pixels where a vertex snaps onto a tie.
    """
    p = positions.astype(F32, copy=False)
    out = []
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        oow = F32(1.0) / p[:, 3]
        for axis, h in ((0, F32(width / 2)), (1, F32(height / 2)), (2, F32(0.5))):
            v = p[:, axis] * oow
            single = (v.astype(np.float64) * float(h) + float(h)).astype(F32)
            out.append(np.where(fused, single, v * h + h))
    return out[0], out[1], out[2], oow


def snap(window: np.ndarray) -> np.ndarray:
    """`rint((xw - 0.5) * 256)` (round half to even), as int64."""
    with np.errstate(invalid="ignore"):
        v = np.rint((window.astype(F32) - F32(0.5)) * F32(SUBPIXEL))
    return np.nan_to_num(v, nan=0.0).astype(np.int64)


def snap_away(window: np.ndarray) -> np.ndarray:
    """`(xw - 0.5) * 256` rounded half away from zero, as int64: how llvmpipe's point and line setup snap
    (its C rounding `(int)(v + 0.5f)`, `(int)(v - 0.5f)` below zero). Triangle setup rounds half to even
    (`snap`); measured: each rule misses pixels at ties where the other one is used."""
    with np.errstate(invalid="ignore"):
        return fixed_away((window.astype(F32) - F32(0.5)) * F32(SUBPIXEL))


def fixed_away(v: np.ndarray) -> np.ndarray:
    """float32 values rounded to integers half away from zero, with the float32 addition of C's
    `(int)(v + 0.5f)` (non-finite values give 0)."""
    v = np.asarray(v, dtype=F32)
    with np.errstate(invalid="ignore", over="ignore"):
        r = np.where(v >= 0, np.trunc(v + F32(0.5)), np.trunc(v - F32(0.5)))
    return np.nan_to_num(r, nan=0.0, posinf=0.0, neginf=0.0).astype(np.int64)


def setup_triangles(positions: np.ndarray, triangles: np.ndarray, prims: np.ndarray, width: int, height: int,
                    cull_mode: int = CULL_CCW, first_new: int | None = None) -> Setup:
    """Project, snap, drop zero-area and culled triangles, and orient the rest counter-clockwise.

    Vertices from index `first_new` on were made by the clipper (projected with two roundings)."""
    fused = True if first_new is None else np.arange(positions.shape[0]) < first_new
    xw, yw, zn, inv_w = viewport(positions, width, height, fused)
    fx, fy = snap(xw), snap(yw)
    tri = np.asarray(triangles, dtype=np.int64)
    X, Y = fx[tri], fy[tri]  # (T, 3)
    area = (X[:, 1] - X[:, 0]) * (Y[:, 2] - Y[:, 0]) - (X[:, 2] - X[:, 0]) * (Y[:, 1] - Y[:, 0])
    # The image a viewer sees is the same in both windows (GL's is flipped on readback), so the winding the
    # viewer sees is the GL one: area > 0 (y up) is counter-clockwise on the screen. Only the sign of the
    # formula differs in D3D's y-down coordinates, where a counter-clockwise triangle has area < 0.
    screen_ccw = area > 0
    keep = area != 0
    if cull_mode == CULL_CCW:
        keep &= ~screen_ccw
    elif cull_mode == CULL_CW:
        keep &= screen_ccw
    idx = np.nonzero(keep)[0]
    tri = tri[idx]
    flip = area[idx] < 0
    tri[flip] = tri[flip][:, [0, 2, 1]]
    fixed = np.stack([fx[tri], fy[tri]], axis=2)
    window = np.stack([xw[tri], yw[tri]], axis=2)
    return Setup(tri, fixed, window, zn[tri], inv_w[tri], np.asarray(prims)[idx], screen_ccw[idx])
