"""The rasterizer alone: the tie rule, shared edges covered exactly once, snapping, clipping, culling."""

from __future__ import annotations

import numpy as np
from raster_kit import counts, per_triangle_masks, quads_of, window_to_clip

from ffpipe.raster.clip import clip_triangles, to_gl_depth
from ffpipe.raster.setup import CULL_CCW, CULL_CW, CULL_NONE, setup_triangles, snap

SIZE = (32, 32)


def tri_counts(window_xy, size=SIZE, z=0.5, w=1.0):
    pos = window_to_clip(window_xy, size, z, w)
    return counts(pos, np.arange(pos.shape[0]).reshape(-1, 3), size)


# ----------------------------------------------------------------- the tie rule (GL window space, y up)


def test_pixel_centres_on_the_bottom_and_left_edges_are_covered_top_and_right_are_not():
    # A rectangle from pixel centre (2.5, 2.5) to (6.5, 5.5): its edges run exactly through pixel centres.
    x0, y0, x1, y1 = 2.5, 2.5, 6.5, 5.5
    c = tri_counts([(x0, y0), (x1, y0), (x1, y1), (x0, y0), (x1, y1), (x0, y1)])
    covered = np.argwhere(c > 0)
    # Owned: bottom row (y = 2) and left column (x = 2); not owned: top row (y = 5) and right column (x = 6).
    assert covered[:, 0].min() == 2 and covered[:, 0].max() == 4
    assert covered[:, 1].min() == 2 and covered[:, 1].max() == 5
    assert c.max() == 1 and c.sum() == 3 * 4  # and the diagonal is shared exactly once


def test_snapping_rounds_half_to_even():
    # (xw - 0.5) * 256 = 0.5, 1.5, 2.5, -0.5 -> 0, 2, 2, -0
    xw = np.array([0.5 + 0.5 / 256, 0.5 + 1.5 / 256, 0.5 + 2.5 / 256, 0.5 - 0.5 / 256], dtype=np.float32)
    assert snap(xw).tolist() == [0, 2, 2, 0]


def test_a_grid_of_quads_covers_every_pixel_exactly_once():
    # Grid lines at irregular positions, some through pixel centres, some through pixel corners.
    xs = [3.0, 5.5, 9.25, 12.5, 17.0, 22.75, 27.0]
    ys = [2.0, 6.5, 7.125, 13.5, 20.0, 29.0]
    pts, tris = [], []
    for j in range(len(ys) - 1):
        for i in range(len(xs) - 1):
            base = len(pts)
            pts += [(xs[i], ys[j]), (xs[i + 1], ys[j]), (xs[i + 1], ys[j + 1]), (xs[i], ys[j + 1])]
            flip = (i + j) % 2  # alternate the diagonal direction
            tris += [[base, base + 1, base + 2], [base, base + 2, base + 3]] if not flip else \
                [[base, base + 1, base + 3], [base + 1, base + 2, base + 3]]
    pos = window_to_clip(pts, SIZE)
    c = counts(pos, np.array(tris), SIZE)
    assert c.max() == 1
    # The union is the rectangle [3, 27) x [2, 29) in pixel units: centres i + 0.5 strictly inside it, plus the
    # pixels whose centre lies on the owned bottom edge (none here: y = 2 and y = 29 pass between centres).
    expected = np.zeros(SIZE[::-1], dtype=np.int64)
    expected[2:29, 3:27] = 1
    assert np.array_equal(c, expected)


def test_a_triangle_fan_covers_its_polygon_once_with_spokes_through_pixel_centres():
    centre = (16.5, 15.5)  # a pixel centre: every spoke starts on a tie
    angles = np.sort(np.random.default_rng(3).uniform(0, 2 * np.pi, 11))
    # Outer vertices at pixel centres too, so spokes and rim edges pass through centres.
    rim = [(np.round(centre[0] + 13 * np.cos(a)) + 0.5, np.round(centre[1] + 13 * np.sin(a)) + 0.5)
           for a in angles]
    pts = [centre, *rim]
    tris = [[0, 1 + k, 1 + (k + 1) % len(rim)] for k in range(len(rim))]
    c = counts(window_to_clip(pts, SIZE), np.array(tris), SIZE)
    assert c.max() == 1
    # Every pixel strictly inside the polygon (a margin away from its rim) is covered.
    yy, xx = np.mgrid[0:SIZE[1], 0:SIZE[0]] + 0.5
    inside = np.ones(SIZE[::-1], dtype=bool)
    for k in range(len(rim)):
        (ax, ay), (bx, by) = rim[k], rim[(k + 1) % len(rim)]
        cross = (bx - ax) * (yy - ay) - (by - ay) * (xx - ax)
        inside &= cross / np.hypot(bx - ax, by - ay) > 0.01
    assert np.all(c[inside] == 1)
    assert np.all(c[~inside] <= 1)


def test_zero_area_triangles_are_dropped():
    c = tri_counts([(2.5, 2.5), (10.5, 10.5), (6.5, 6.5)])  # collinear through pixel centres
    assert c.sum() == 0


# ----------------------------------------------------------------- clipping


def test_near_plane_clip_interpolates_position_and_varyings_at_z_zero():
    # Vertex 0 in front (z = -0.5 w): the cut along each edge lies where D3D z = 0.
    pos = np.array([[0.0, 0.0, -0.5, 1.0], [1.0, 0.0, 0.5, 1.0], [0.0, 1.0, 0.5, 1.0]], np.float32)
    var = np.array([[0.0], [1.0], [1.0]], np.float32)
    c = clip_triangles(to_gl_depth(pos), var, np.array([[0, 1, 2]]))
    new = np.arange(c.positions.shape[0]) >= c.first_new
    used = np.unique(c.triangles)
    made = used[new[used]]
    assert made.size == 2
    # Edge 0 -> 1 goes from z = -0.5 to 0.5: halfway, x = 0.5, varying 0.5 (likewise on edge 0 -> 2 for y).
    got = sorted(map(tuple, np.round(np.column_stack([c.positions[made], c.varyings[made]]), 6)))
    assert got == [(0.0, 0.5, -1.0, 1.0, 0.5), (0.5, 0.0, -1.0, 1.0, 0.5)]  # GL z = 2*0 - w
    assert c.prims.tolist() == [0, 0]  # a quad: two fan triangles of primitive 0


def test_near_clipped_triangle_covers_only_the_part_beyond_the_near_plane():
    size = (16, 16)
    # A screen-filling pair (w = 1) whose left half is in front of the near plane (z < 0).
    x = np.array([-1.0, 1.0, 1.0, -1.0])
    y = np.array([-1.0, -1.0, 1.0, 1.0])
    z = 0.5 * x  # z < 0 where x < 0
    pos = np.column_stack([x, y, z, np.ones(4)]).astype(np.float32)
    c = counts(pos, np.array([[0, 1, 2], [0, 2, 3]]), size)
    # The cut is at x_ndc = 0, i.e. window x = 8: pixels 8..15 are covered, each once.
    expected = np.zeros((16, 16), dtype=np.int64)
    expected[:, 8:] = 1
    assert np.array_equal(c, expected)


def test_triangles_beyond_the_screen_edges_are_clipped_to_it():
    size = (16, 12)
    # A huge triangle around the screen, and one half off the right edge.
    big = np.array([[-5.0, -5.0, 0.5, 1.0], [9.0, -5.0, 0.5, 1.0], [-5.0, 9.0, 0.5, 1.0]], np.float32)
    c = counts(big, np.array([[0, 1, 2]]), size)
    assert np.all(c == 1)
    half = window_to_clip([(10.0, 2.0), (30.0, 2.0), (10.0, 9.0)], size)
    masks = per_triangle_masks(half, np.array([[0, 1, 2]]), size)[0]
    assert masks[2:9, 10:16].any() and not masks[:, :10].any()
    # Row 2 (y centre 2.5) is inside from x = 10 to the screen edge: the right part was clipped away, not lost.
    assert masks[2, 10:16].all()


def test_triangle_entirely_outside_one_plane_is_rejected_and_inside_one_is_untouched():
    pos = np.array([[2.0, 0, 0.5, 1], [3.0, 0, 0.5, 1], [2.5, 1, 0.5, 1],
                    [0.0, 0, 0.5, 1], [0.5, 0, 0.5, 1], [0.0, 0.5, 0.5, 1]], np.float32)
    c = clip_triangles(to_gl_depth(pos), np.zeros((6, 0), np.float32), np.array([[0, 1, 2], [3, 4, 5]]))
    assert c.triangles.tolist() == [[3, 4, 5]] and c.prims.tolist() == [1]


# ----------------------------------------------------------------- culling (D3D screen winding, y down)


def _screen_to_clip(points_d3d_screen, size):
    """D3D screen coordinates (y down, pixel centres at integers) to clip space (w = 1)."""
    width, height = size
    p = np.asarray(points_d3d_screen, dtype=np.float64)
    return np.column_stack([(p[:, 0] + 0.5) / width * 2 - 1, 1 - (p[:, 1] + 0.5) / height * 2,
                            np.full(len(p), 0.5), np.ones(len(p))]).astype(np.float32)


# Top-left -> top-right -> bottom: clockwise as seen on the screen (y down); reversed: counter-clockwise.
SCREEN_CW = [(2, 2), (12, 2), (7, 12)]
SCREEN_CCW = [(2, 2), (7, 12), (12, 2)]


def _visible(points, cull_mode):
    pos = _screen_to_clip(points, (16, 16))
    return counts(pos, np.array([[0, 1, 2]]), (16, 16), cull_mode).sum() > 0


def test_default_cull_mode_ccw_keeps_clockwise_screen_triangles():
    assert _visible(SCREEN_CW, CULL_CCW)
    assert not _visible(SCREEN_CCW, CULL_CCW)


def test_cull_mode_cw_culls_clockwise_screen_triangles():
    assert not _visible(SCREEN_CW, CULL_CW)
    assert _visible(SCREEN_CCW, CULL_CW)


def test_cull_mode_none_keeps_both_windings():
    assert _visible(SCREEN_CW, CULL_NONE) and _visible(SCREEN_CCW, CULL_NONE)


def test_culling_applies_to_clipped_pieces_consistently():
    # A clockwise screen triangle much larger than the screen: clipped into a polygon, still front-facing.
    pos = _screen_to_clip([(-40, -40), (60, -40), (10, 60)], (16, 16))
    assert counts(pos, np.array([[0, 1, 2]]), (16, 16), CULL_CCW).sum() > 0
    assert counts(pos, np.array([[0, 1, 2]]), (16, 16), CULL_CW).sum() == 0


def test_setup_orients_every_surviving_triangle_counter_clockwise():
    pos = _screen_to_clip(SCREEN_CW + SCREEN_CCW, (16, 16))
    c = clip_triangles(to_gl_depth(pos), np.zeros((6, 0), np.float32), np.array([[0, 1, 2], [3, 4, 5]]))
    s = setup_triangles(c.positions, c.triangles, c.prims, 16, 16, CULL_NONE)
    X, Y = s.fixed[:, :, 0], s.fixed[:, :, 1]
    area = (X[:, 1] - X[:, 0]) * (Y[:, 2] - Y[:, 0]) - (X[:, 2] - X[:, 0]) * (Y[:, 1] - Y[:, 0])
    assert np.all(area > 0)
    assert s.ccw_on_screen.tolist() == [False, True]


def test_quads_come_in_primitive_order_and_are_quad_aligned():
    pos = window_to_clip([(1, 1), (30, 1), (1, 30), (2, 2), (31, 2), (31, 31)], SIZE)
    q, prims = quads_of(pos, np.array([[0, 1, 2], [3, 4, 5]]), SIZE)
    assert np.all(np.diff(q.tri) >= 0) and np.all(q.x % 2 == 0) and np.all(q.y % 2 == 0)
    assert q.mask.any(axis=1).all()
