"""Primitive assembly in the interpreter: the kinds it accepts, and the two coverage paths lines can take."""

from __future__ import annotations

import numpy as np
import pytest
from raster_kit import NO_CULL

from ffpipe.diagnostics import UsageError
from ffpipe.frame import Geometry
from ffpipe.raster.assemble import rasterize_draw
from ffpipe.raster.clip import to_gl_depth
from ffpipe.raster.coverage import coverage_counts, rasterize_at, rasterize_polygons
from ffpipe.raster.lines import clip_lines, line_candidates, setup_lines

POS = np.array([[0, 0, 0.5, 1], [0.5, 0.5, 0.5, 1], [0.5, 0, 0.5, 1], [0, 0.5, 0.5, 1]], np.float32)


def test_unknown_kinds_and_wrong_index_shapes_are_usage_errors():
    with pytest.raises(UsageError, match="unknown primitive kind 'quads'"):
        rasterize_draw(Geometry({"POSITION0": POS}, np.zeros((1, 4), np.int32), "quads"), NO_CULL, POS,
                       np.zeros((4, 0), np.float32), (8, 8))
    with pytest.raises(UsageError, match=r"geometry indices of lines must be \(N, 2\), not \(1, 3\)"):
        rasterize_draw(Geometry({"POSITION0": POS}, np.zeros((1, 3), np.int32), "lines"), NO_CULL, POS,
                       np.zeros((4, 0), np.float32), (8, 8))


def test_the_candidate_pixels_of_lines_hold_everything_the_full_box_covers():
    # Lines are covered by testing three pixels across the line per column (row); the same parallelograms
    # covered over their whole bounding boxes must give the very same quads.
    rng = np.random.default_rng(3)
    pos = np.column_stack([rng.uniform(-1.3, 1.3, (600, 2)), np.full(600, 0.5), np.ones(600)]).astype(np.float32)
    cut = clip_lines(to_gl_depth(pos), np.zeros((600, 0), np.float32), np.arange(600).reshape(-1, 2))
    setup = setup_lines(cut.positions, cut.lines, cut.prims, 64, 48, cut.first_new)
    thin = rasterize_at(setup.fixed, *line_candidates(setup, 64, 48), 64, 48)
    full = rasterize_polygons(setup.fixed, 64, 48)
    order = np.lexsort((full.x, full.y, full.tri))
    assert thin.count == full.count > 1000
    for a, b in ((thin.tri, full.tri), (thin.x, full.x), (thin.y, full.y), (thin.mask, full.mask)):
        assert np.array_equal(a, b[order])
    assert coverage_counts(thin, 64, 48).sum() > 1500
