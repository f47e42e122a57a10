"""One draw's primitives from clip space to interpolation tables and covered quads, per primitive kind.

Triangles go through `clip` -> `setup` -> `coverage` (under FillMode WIREFRAME and POINT, `wireframe` turns
them into lines or points); lines through `lines`; points through `points`. All three
end in the same two tables, so shading, derivatives and merging downstream do not know the kind: `Planes`
(what every pixel of a primitive interpolates) and `Quads` (the 2x2 quads it touches, in primitive order).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..diagnostics import UsageError
from ..ffp.states import ENUMS
from ..frame import LINES, PRIMITIVE_VERTICES, TRIANGLES, Geometry
from ..ir.module import RenderState
from .clip import clip_triangles, to_gl_depth
from .coverage import Quads, rasterize, rasterize_at, rasterize_polygons
from .interpolate import Planes, planes
from .lines import ClippedLines, clip_lines, line_candidates, line_planes, setup_lines
from .points import PointSetup, point_planes, point_sizes, setup_points
from .setup import setup_triangles
from .wireframe import triangle_edges

WIREFRAME, POINT_FILL = ENUMS["FILL"]["WIREFRAME"], ENUMS["FILL"]["POINT"]


@dataclass
class Rasterized:
    """`planes` and `quads` index the same primitives, `prims` holds the source primitive of each (clipping
    can split a triangle); `sprites` is the point setup when the draw's points are point sprites (their
    texture coordinates come from it), else None."""

    planes: Planes
    quads: Quads
    prims: np.ndarray
    sprites: PointSetup | None = None


def rasterize_draw(geometry: Geometry, render: RenderState, positions: np.ndarray, varyings: np.ndarray,
                   size: tuple[int, int], flat: np.ndarray | None = None,
                   sizes: np.ndarray | None = None) -> Rasterized:
    """`positions` (V, 4) D3D clip space with the half-pixel offset applied, `varyings` (V, K); `flat` (K,) marks
    the channels that take the provoking vertex's value (the first of the source primitive, also after
    clipping made new vertices); `sizes` (V,) point sizes in pixels (`points.point_sizes`; None: the render
    state's PointSize for every point)."""
    width, height = size
    per = PRIMITIVE_VERTICES.get(geometry.primitive)
    indices = np.asarray(geometry.indices, dtype=np.int64)
    if per is None:
        raise UsageError(f"unknown primitive kind '{geometry.primitive}' (one of {', '.join(PRIMITIVE_VERTICES)})")
    if indices.ndim != 2 or indices.shape[1] != per:
        raise UsageError(f"geometry indices of {geometry.primitive} must be (N, {per}), not {indices.shape}")
    gl = to_gl_depth(positions)
    if geometry.primitive == TRIANGLES and render.fill_mode == WIREFRAME:
        cut = triangle_edges(gl, varyings, indices, render.cull_mode, size, render.flat_shading)
        return _lines(cut, indices, flat, size)
    if geometry.primitive == TRIANGLES and render.fill_mode == POINT_FILL:
        # The sizes ride along as one more varying, so that the clipper's new vertices get theirs.
        sizes = point_sizes(None, render, positions.shape[0]) if sizes is None else sizes
        table = np.concatenate([varyings, np.asarray(sizes, np.float32).reshape(-1, 1)], axis=1)
        cut = triangle_edges(gl, table, indices, render.cull_mode, size, render.flat_shading, points=True)
        points = setup_points(cut.positions, cut.lines[:, 0], cut.varyings[:, -1], width, height, cut.first_new)
        tables = point_planes(points, cut.varyings[:, :-1], indices[cut.prims, 0], flat)
        return Rasterized(tables, rasterize_polygons(points.fixed, width, height), cut.prims)
    if geometry.primitive == TRIANGLES:
        clipped = clip_triangles(gl, varyings, indices)
        setup = setup_triangles(clipped.positions, clipped.triangles, clipped.prims, width, height,
                                render.cull_mode, clipped.first_new)
        tables = planes(setup, clipped.varyings, indices[setup.prims, 0], flat)
        return Rasterized(tables, rasterize(setup, width, height), setup.prims)
    if geometry.primitive == LINES:
        return _lines(clip_lines(gl, varyings, indices), indices, flat, size)
    if sizes is None:
        sizes = point_sizes(None, render, positions.shape[0])
    points = setup_points(gl, indices, sizes, width, height)
    return Rasterized(point_planes(points, varyings), rasterize_polygons(points.fixed, width, height),
                      points.prims, points if render.point_sprite else None)


def _lines(cut: ClippedLines, indices: np.ndarray, flat: np.ndarray | None, size: tuple[int, int]) -> Rasterized:
    """Clipped lines (of a line list, or a wireframe triangle's edges) set up, covered and interpolated."""
    width, height = size
    lines = setup_lines(cut.positions, cut.lines, cut.prims, width, height, cut.first_new)
    tables = line_planes(lines, cut.varyings, indices[lines.prims, 0], flat)
    quads = rasterize_at(lines.fixed, *line_candidates(lines, width, height), width, height)
    return Rasterized(tables, quads, lines.prims)
