"""Line lists, one pixel wide: clipping, llvmpipe's "diamond exit" setup and interpolation along the line.

Measured against llvmpipe (docs/architecture.md): a line is clipped like Mesa's draw module clips it (every
plane at once: each end moves in by the largest `t` any plane asks of it, and the line goes when the two
`t`s add up to 1 or more), projected as triangle vertices are, and rasterized as a parallelogram:

- x-major lines (|dx| >= |dy|) become a parallelogram with vertical ends, half a pixel above and below the
  line; y-major lines one with horizontal ends, half a pixel left and right of it;
- each end is first placed where the plain parallelogram would put it, then moved by up to half a pixel
  along the line when that disagrees with the diamond-exit rule (an end pixel is drawn when the line leaves
  the diamond |x - xc| + |y - yc| < 1/2 around its centre, so the first pixel is drawn when the line starts
  inside its diamond and the last one is not drawn when the line ends inside its diamond);
- the corners snap to 1/256 with rounding half away from zero (`setup.snap_away`), and the parallelogram is
  covered with the triangle edge functions and ownership rules (`coverage.rasterize_polygons`).

The arithmetic of the end tests is float32 in the order llvmpipe's C code runs it, because ties (ends on a
pixel's diamond) are decided by it. Varyings interpolate linearly along the major axis from the first end,
perspective-corrected by 1/w; depth is linear in screen space.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .clip import PLANES, outcodes
from .interpolate import Planes, make_planes
from .setup import SUBPIXEL, PolygonSetup, snap_away, viewport

F32 = np.float32
_HALF = F32(0.5)
_HALF_WIDTH = SUBPIXEL // 2  # a line is one pixel wide


@dataclass
class ClippedLines:
    """Lines after clipping: a vertex pool (`positions` (P, 4), `varyings` (P, K); the original vertices first,
    then the ends clipping moved, from `first_new`), `lines` (L, 2) indexing it, `prims` (L,) ascending."""

    positions: np.ndarray
    varyings: np.ndarray
    lines: np.ndarray
    prims: np.ndarray
    first_new: int


def clip_lines(positions: np.ndarray, varyings: np.ndarray, lines: np.ndarray) -> ClippedLines:
    """Clip an indexed line list against the view volume (GL clip space, after `clip.to_gl_depth`).

    For each plane a line crosses, an end outside it at distance d (the other end at d') asks for
    `t = d / (d - d')`; an end moves to `p + t (q - p)` (every varying too) with the largest t asked of it.
    Lines with non-finite distances on a plane they cross are dropped, as Mesa does."""
    positions = np.ascontiguousarray(positions, dtype=F32)
    varyings = np.ascontiguousarray(varyings, dtype=F32)
    varyings = varyings.reshape(positions.shape[0], varyings.shape[-1] if varyings.ndim == 2 else -1)
    lines = np.asarray(lines, dtype=np.int64).reshape(-1, 2)
    codes = outcodes(positions)[lines]
    either, both = codes[:, 0] | codes[:, 1], codes[:, 0] & codes[:, 1]
    live = np.flatnonzero(both == 0)
    todo = live[either[live] != 0]
    p0, p1 = positions[lines[todo, 0]], positions[lines[todo, 1]]
    t0 = np.zeros(todo.size, dtype=F32)
    t1 = np.zeros(todo.size, dtype=F32)
    ok = np.ones(todo.size, dtype=bool)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for bit, dist in enumerate(PLANES):
            on = ((either[todo] >> bit) & 1).astype(bool)
            d0, d1 = dist(p0), dist(p1)
            ok &= ~on | (np.isfinite(d0) & np.isfinite(d1))
            t1 = np.where(on & (d1 < 0), np.maximum(t1, d1 / (d1 - d0)), t1)
            t0 = np.where(on & (d0 < 0), np.maximum(t0, d0 / (d0 - d1)), t0)
        ok &= (t0 + t1) < 1
    base = positions.shape[0]
    ends = []  # (line slot in `todo`, which end, t, from, towards) for each moved end
    for end, t, moved in ((0, t0, codes[todo, 0] != 0), (1, t1, codes[todo, 1] != 0)):
        slot = np.flatnonzero(moved & ok)
        ends.append((slot, end, t[slot]))
    new_pos, new_var, out = [], [], lines.copy()
    count = base
    for slot, end, t in ends:
        src, dst = lines[todo[slot], end], lines[todo[slot], 1 - end]
        with np.errstate(invalid="ignore", over="ignore"):
            new_pos.append(positions[src] + t[:, None] * (positions[dst] - positions[src]))
            new_var.append(varyings[src] + t[:, None] * (varyings[dst] - varyings[src]))
        out[todo[slot], end] = count + np.arange(slot.size)
        count += slot.size
    keep = np.setdiff1d(live, todo[~ok], assume_unique=True)
    pool_pos = np.concatenate([positions, *new_pos]).astype(F32)
    pool_var = np.concatenate([varyings, *new_var]).astype(F32)
    return ClippedLines(pool_pos, pool_var, out[keep], keep, base)


@dataclass
class LineSetup(PolygonSetup):
    """The lines that cover anything (k = 2 ends, the polygon a parallelogram), and `x_major` (L,)."""

    x_major: np.ndarray


def _offset(diff: np.ndarray, toward: float) -> np.ndarray:
    """`-diff + toward` computed in double and stored as float, as C evaluates `- x1diff + 0.5`."""
    return (-diff.astype(np.float64) + toward).astype(F32)


def setup_lines(positions: np.ndarray, lines: np.ndarray, prims: np.ndarray, width: int, height: int,
                first_new: int | None = None) -> LineSetup:
    """Project and build each line's parallelogram (vertices from `first_new` on were made by the clipper and
    project with two roundings, as triangle vertices do)."""
    fused = True if first_new is None else np.arange(positions.shape[0]) < first_new
    xw, yw, zw, inv_w = viewport(positions, width, height, fused)
    lines = np.asarray(lines, dtype=np.int64).reshape(-1, 2)
    x1, y1 = xw[lines[:, 0]], yw[lines[:, 0]]
    x2, y2 = xw[lines[:, 1]], yw[lines[:, 1]]
    with np.errstate(invalid="ignore", over="ignore"):
        dx, dy = x1 - x2, y1 - y2
        area = dx * dx + dy * dy
    live = np.flatnonzero(area != 0)  # NaN areas (non-finite positions) are dropped by the comparison below too
    live = live[np.isfinite(area[live])]
    lines, prims = lines[live], np.asarray(prims)[live]
    x1, y1, x2, y2, dx, dy = (a[live] for a in (x1, y1, x2, y2, dx, dy))
    x_major = np.abs(dx) >= np.abs(dy)
    ax, ay = _axis_quads(x1, y1, x2, y2, dx, dy, x_major)
    # Clockwise in GL window space as llvmpipe builds it; reversed here for the counter-clockwise edge test.
    fixed = np.stack([ax, ay], axis=2)[:, ::-1]
    window = np.stack([np.stack([x1, y1], axis=1), np.stack([x2, y2], axis=1)], axis=1)
    return LineSetup(lines, prims, np.ascontiguousarray(fixed), window, zw[lines], inv_w[lines], x_major)


def _axis_quads(x1: np.ndarray, y1: np.ndarray, x2: np.ndarray, y2: np.ndarray, dx: np.ndarray, dy: np.ndarray,
                x_major: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The four snapped corners (L, 4) x and y of every line, x-major and y-major lines each by their rule."""
    qx = np.zeros((x1.size, 4), dtype=np.int64)
    qy = np.zeros((x1.size, 4), dtype=np.int64)
    xm = np.flatnonzero(x_major)
    ym = np.flatnonzero(~x_major)
    # A y-major line is an x-major line with the axes swapped: the same tests run on (y, x).
    for sel, swap in ((xm, False), (ym, True)):
        if not sel.size:
            continue
        a1, b1, a2, b2, da, db = (v[sel] for v in ((y1, x1, y2, x2, dy, dx) if swap else (x1, y1, x2, y2, dx, dy)))
        ma, mb = _major_quad(a1, b1, a2, b2, da, db, swap)
        qx[sel], qy[sel] = (mb, ma) if swap else (ma, mb)
    return qx, qy


def _nonneg(v: np.ndarray) -> np.ndarray:
    """llvmpipe's sign(): true for +0 and -0 alike."""
    return v >= 0


def _major_quad(a1: np.ndarray, b1: np.ndarray, a2: np.ndarray, b2: np.ndarray, da: np.ndarray, db: np.ndarray,
                y_major: bool) -> tuple[np.ndarray, np.ndarray]:
    """Corners along the major axis a and the minor axis b, for lines from (a1, b1) to (a2, b2) with
    da = a1 - a2, db = b1 - b2.

    llvmpipe writes the two cases out separately; they agree after swapping x and y except in four places,
    which `y_major` selects: the y-major end test accepts an intersection at 0, and the "will draw" guesses
    and the way the line is turned differ in sign (after the turn an x-major line's first corner is at its
    right end, a y-major line's at its bottom end, in GL's y-up window)."""
    with np.errstate(invalid="ignore", over="ignore", divide="ignore"):
        slope = db / da
        a1d = (a1 - np.floor(a1)) - _HALF
        b1d = (b1 - np.floor(b1)) - _HALF
        a2d = (a2 - np.floor(a2)) - _HALF
        b2d = (b2 - np.floor(b2)) - _HALF
        b2d = np.where((b2d == -_HALF) & (db < 0), _HALF, b2d)
        cross1 = (b1 - np.floor(b1)) + a1d * slope
        cross2 = (b2 - np.floor(b2)) + a2d * slope
    pos = _nonneg
    inside1 = (np.abs(a1d) + np.abs(b1d)) < _HALF
    inside2 = (np.abs(a2d) + np.abs(b2d)) < _HALF
    if not y_major:
        draw_start = np.where(inside1, True, np.where(pos(a1d) == pos(-da), False, np.where(
            pos(-b1d) != pos(db), True, (cross1 < 1) & (cross1 > 0))))
        draw_end = np.where(inside2, False, np.where(pos(a2d) != pos(-da), False, np.where(
            pos(-b2d) == pos(db), True, (cross2 < 1) & (cross2 > 0))))
        will_start = pos(-a1d) != pos(da)
        will_end = (pos(a2d) == pos(-da)) | (a2d == 0)
        turned = da < 0  # turned so that the first end is the right one
        toward = 0.5
    else:
        draw_start = np.where(inside1, True, np.where(pos(-a1d) == pos(da), False, np.where(
            pos(b1d) != pos(-db), True, (cross1 < 1) & (cross1 > 0))))
        draw_end = np.where(inside2, False, np.where(pos(-a2d) != pos(da), False, np.where(
            pos(b2d) == pos(-db), True, (cross2 < 1) & (cross2 >= 0))))
        will_start = pos(a1d) == pos(da)
        will_end = (pos(-a2d) == pos(da)) | (a2d == 0)
        turned = da > 0  # turned so that the first end is the bottom one
        toward = -0.5
    fix_start, fix_end = will_start != draw_start, will_end != draw_end
    # The end offsets: the first end moves by `toward - a1d` along the major axis when it is first, by
    # `-toward - a1d` when the turn made it the second; likewise the second end.
    start_shift = np.where(fix_start, np.where(turned, _offset(a1d, -toward), _offset(a1d, toward)), F32(0))
    end_shift = np.where(fix_end, np.where(turned, _offset(a2d, -toward), _offset(a2d, toward)), F32(0))
    with np.errstate(invalid="ignore", over="ignore"):
        start_minor, end_minor = start_shift * slope, end_shift * slope
    sa1 = snap_away(a1 + start_shift)
    sb1 = snap_away(b1 + start_minor)
    sa2 = snap_away(a2 + end_shift)
    sb2 = snap_away(b2 + end_minor)
    # llvmpipe's corner order: the (turned) first end's low side, the second end's low and high sides, the
    # first end's high side.
    fa, fb, sa, sb = (np.where(turned, v2, v1) for v1, v2 in ((sa1, sa2), (sb1, sb2), (sa2, sa1), (sb2, sb1)))
    return (np.stack([fa, sa, sa, fa], axis=1),
            np.stack([fb - _HALF_WIDTH, sb - _HALF_WIDTH, sb + _HALF_WIDTH, fb + _HALF_WIDTH], axis=1))


def line_candidates(setup: LineSetup, width: int, height: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(line, px, py) of every pixel a line could cover: along the major axis every pixel column (row) its
    parallelogram spans on the screen, across it the three pixels around the centre line. The
    parallelogram reaches 1/2 pixel either side of the centre line, so these hold every covered pixel."""
    f = setup.fixed.astype(np.float64)  # corners 0 and 3 lie at one end, 1 and 2 at the other
    c1 = (f[:, 0] + f[:, 3]) / 2  # the snapped centre of each end (the two corners are 256 apart)
    c2 = (f[:, 1] + f[:, 2]) / 2
    major = np.where(setup.x_major, 0, 1)
    rows = np.arange(c1.shape[0])
    a1, a2 = c1[rows, major], c2[rows, major]
    b1, b2 = c1[rows, 1 - major], c2[rows, 1 - major]
    limit = np.where(setup.x_major, width, height) - 1
    lo = np.maximum(np.ceil(np.minimum(a1, a2) / SUBPIXEL), 0).astype(np.int64)
    hi = np.minimum(np.floor(np.maximum(a1, a2) / SUBPIXEL), limit).astype(np.int64)
    count = np.maximum(hi - lo + 1, 0)
    line = np.repeat(rows, count)
    step = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
    a = lo[line] + step
    span = np.where(a2 == a1, 1.0, a2 - a1)
    with np.errstate(invalid="ignore"):
        centre = b1[line] + (b2 - b1)[line] * ((SUBPIXEL * a - a1[line]) / span[line])
    base = np.floor(centre / SUBPIXEL).astype(np.int64)
    line = np.repeat(line, 3)
    a = np.repeat(a, 3)
    b = (base[:, None] + np.arange(-1, 2)).reshape(-1)
    xm = setup.x_major[line]
    return line, np.where(xm, a, b), np.where(xm, b, a)


def line_planes(setup: LineSetup, varyings: np.ndarray, provoking: np.ndarray | None = None,
                flat: np.ndarray | None = None) -> Planes:
    """Interpolation along the major axis from the first end: the second end's weight is
    (x - x1) / (x2 - x1) for x-major lines and (y - y1) / (y2 - y1) for y-major ones, the third corner's
    zero (its frame vector is 0)."""
    win = setup.window.astype(np.float64)
    x0, y0 = win[:, 0, 0], win[:, 0, 1]
    n = x0.size
    zero = np.zeros(n)
    # b1 = (sx * dy2 - sy * dx2) / area with dx1 = dy1 = 0 (so b2 = 0): x-major dy2 = 1, dx2 = 0, area = x2 - x1;
    # y-major dy2 = 0, dx2 = -1, area = y2 - y1.
    dy2 = np.where(setup.x_major, 1.0, 0.0)
    dx2 = np.where(setup.x_major, 0.0, -1.0)
    area = np.where(setup.x_major, win[:, 1, 0] - x0, win[:, 1, 1] - y0)
    corner = setup.vertices[:, [0, 1, 1]]
    return make_planes((x0, y0, zero, zero, dx2, dy2, area), setup.depth[:, [0, 1, 1]], setup.inv_w[:, [0, 1, 1]],
                       corner, varyings, provoking, flat)
