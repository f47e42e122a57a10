"""The interpreter back end: a Frame drawn by the NumPy evaluator and the reference rasterizer.

Per pass: vertex program over all vertices -> half-pixel offset -> clip -> setup/cull -> coverage in 2x2 quads
(triangles, lines or points: `raster.assemble`) -> interpolation -> fragment program over the covered pixels
(over whole quads, helpers included, when a sampler needs derivatives) -> discard -> depth test and blending
in primitive order. Shares nothing with the GLSL path but the IR.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any, TypeVar

import numpy as np

from ..back.numpy import evaluate
from ..diagnostics import UsageError
from ..ffp.states import ENUMS
from ..frame import POINTS, DrawPass, Frame, Geometry, half_pixel_offset
from ..ir import nodes as ir
from ..ir.module import RenderState
from ..ir.rewrite import takes_derivatives
from .assemble import Rasterized, rasterize_draw
from .coverage import QUAD_DX, QUAD_DY, Quads, quad_pixels
from .cube import texture_sample_fn, texture_sampler
from .interpolate import interpolate_at
from .merge import Target, merge
from .points import point_sizes, sprite_coords
from .sampler import sample_fn

F32 = np.float32
T = TypeVar("T")
# Quads shaded per evaluator call: small enough that a chunk's arrays stay in the CPU caches through the
# long chains of element-wise NumPy operations (measured: 4096 beat 65536 by a third on a 512x512 frame).
FRAGMENT_CHUNK_QUADS = 4096


# Where each interpolated semantic lives in the varying table: (semantic, first column, shape) per field.
_Layout = list[tuple[str, int, tuple[int, ...]]]


def _varying_table(outputs: dict[str, np.ndarray], wanted: list[ir.Var]) -> tuple[np.ndarray, _Layout]:
    """Pack the vertex outputs the fragment program reads into one (V, K) float32 table."""
    columns, fields, col = [], [], 0
    n = outputs["POSITION0"].shape[0]
    for var in wanted:
        sem = var.semantic
        if sem is None or sem == "POSITION0" or sem not in outputs:
            continue
        value = outputs[sem].astype(F32).reshape(n, -1)
        shape = outputs[sem].shape[1:]
        columns.append(value)
        fields.append((sem, col, shape))
        col += value.shape[1]
    table = np.concatenate(columns, axis=1) if columns else np.zeros((n, 0), dtype=F32)
    return table, fields


def _rgba(color: np.ndarray | None, n: int) -> np.ndarray:
    """The fragment colour as (n, 4): missing is black, a scalar is grey, missing alpha is 1."""
    if color is None:
        return np.zeros((n, 4), dtype=F32)
    c = color.astype(F32).reshape(n, -1)
    if c.shape[1] == 1:
        c = np.repeat(c, 3, axis=1)
    if c.shape[1] < 4:
        c = np.concatenate([c, np.ones((n, 4 - c.shape[1]), dtype=F32)], axis=1)
    return c[:, :4]


class InterpBackend:
    """Renders a Frame on the CPU; `timings` holds the seconds of the last frame per stage (vertex; raster:
    clipping, setup, coverage and interpolation; fragment: shading and sampling; merge: depth and blending)."""

    name = "interp"

    def __init__(self) -> None:
        self.timings: dict[str, float] = {}

    def render(self, frame: Frame) -> np.ndarray:
        """(H, W, 4) uint8, row 0 the top of the screen."""
        self.timings = {"vertex": 0.0, "raster": 0.0, "fragment": 0.0, "merge": 0.0}
        target = Target(frame.width, frame.height, frame.clear_color)
        for call in frame.draws:
            for draw in call.passes:
                self._draw(frame, call.geometry, draw, target)
        return target.image()

    def _timed(self, part: str, fn: Callable[..., T], *args: Any) -> T:
        start = time.perf_counter()
        result = fn(*args)
        self.timings[part] += time.perf_counter() - start
        return result

    def _draw(self, frame: Frame, geometry: Geometry, draw: DrawPass, target: Target) -> None:
        pass_ = draw.pass_
        if pass_.vertex is None or pass_.fragment is None:
            missing = "vertex" if pass_.vertex is None else "fragment"
            raise UsageError(f"pass '{pass_.name}' has no {missing} program (run ffp.lower_pass first)")
        pos, varyings, layout, sizes = self._timed("vertex", _vertex_stage, frame, geometry, draw)
        flat = flat_columns(layout, varyings.shape[1], pass_.render)
        raster = self._timed("raster", rasterize_draw, geometry, pass_.render, pos, varyings, frame.size, flat,
                             sizes)
        quads = raster.quads
        samplers = {s.name: texture_sampler(draw.samplers.get(s.name)) for s in pass_.fragment.samplers}
        # Helper invocations (the uncovered pixels of a quad) only feed derivatives, read by the samplers'
        # levels of detail and by ddx/ddy: without those, shade covered pixels alone.
        helpers = any(s.needs_derivatives for s in samplers.values()) or takes_derivatives(pass_.fragment)
        fsamplers = {name: sample_fn(s, quads=helpers) for name, s in samplers.items()}
        reads_vpos = any(v.semantic == "VPOS0" for v in pass_.fragment.inputs)
        sprite_inputs = sprite_semantics(pass_.fragment, raster)
        fragments = []
        for start in range(0, quads.count, FRAGMENT_CHUNK_QUADS):
            part = Quads(*(a[start:start + FRAGMENT_CHUNK_QUADS] for a in (quads.tri, quads.x, quads.y, quads.mask)))
            tri, px, py, depth, inputs, covered = self._timed("raster", _fragment_inputs, frame, raster, layout,
                                                              part, helpers, reads_vpos, sprite_inputs)
            fres = self._timed("fragment", evaluate, pass_.fragment, inputs, draw.uniforms, fsamplers, tri.size,
                               helpers)
            live = covered
            if fres.killed is not None:
                live = ~fres.killed if live is None else (live & ~fres.killed)
            color = _rgba(fres.outputs.get("COLOR0"), tri.size)
            columns = (py * frame.width + px, tri, depth, color)
            if live is not None and not live.all():
                keep = np.flatnonzero(live)
                columns = tuple(np.take(c, keep, axis=0) for c in columns)
            fragments.append(columns)
        if fragments:
            pixel, prim, depth, color = (np.concatenate(column) for column in zip(*fragments, strict=True))
            self._timed("merge", merge, target, pixel, prim, depth, color, pass_.render)


def flat_columns(layout: _Layout, columns: int, render: RenderState) -> np.ndarray:
    """Which varying-table columns hold the provoking vertex's value: D3D9 flat shading holds the colours
    (diffuse, specular) only."""
    flat = np.zeros(columns, dtype=bool)
    if render.flat_shading:
        for sem, col, shape in layout:
            if sem.startswith("COLOR"):
                flat[col:col + _width(shape)] = True
    return flat


def sprite_semantics(fragment: ir.Program, raster: Rasterized) -> list[str]:
    """The TEXCOORDn inputs that read point-sprite coordinates instead (none unless sprites are drawn)."""
    if raster.sprites is None:
        return []
    return [v.semantic for v in fragment.inputs if v.semantic and v.semantic.startswith("TEXCOORD")]


def _width(shape: tuple[int, ...]) -> int:
    """Columns a varying of this shape takes in the varying table."""
    return int(np.prod(shape)) if shape else 1


def _vertex_stage(frame: Frame, geometry: Geometry,
                  draw: DrawPass) -> tuple[np.ndarray, np.ndarray, _Layout, np.ndarray | None]:
    """Clip positions with the half-pixel offset applied, the varying table the fragment program reads, and
    for point lists (and FillMode POINT) each vertex's point size."""
    pass_ = draw.pass_
    assert pass_.vertex is not None and pass_.fragment is not None
    samplers = {s.name: texture_sample_fn(draw.samplers.get(s.name), quads=False) for s in pass_.vertex.samplers}
    res = evaluate(pass_.vertex, geometry.attributes, draw.uniforms, samplers, count=geometry.vertex_count)
    if "POSITION0" not in res.outputs:
        raise UsageError(f"vertex program of pass '{pass_.name}' writes no POSITION")
    pos = res.outputs["POSITION0"].astype(F32)  # a copy: the offset is added in place
    ox, oy = half_pixel_offset(frame)
    pos[:, 0] = pos[:, 0] + ox * pos[:, 3]
    pos[:, 1] = pos[:, 1] + oy * pos[:, 3]
    varyings, layout = _varying_table(res.outputs, pass_.fragment.inputs)
    sizes = None
    if geometry.primitive == POINTS or pass_.render.fill_mode == ENUMS["FILL"]["POINT"]:
        sizes = point_sizes(res.outputs.get("PSIZE0"), pass_.render, geometry.vertex_count)
    return pos, varyings, layout, sizes


def _invocations(part: Quads, helpers: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray | None]:
    """Triangle and GL pixel (x, y) of each invocation: every pixel of every quad in quad order (4 per quad,
    with coverage (4Q,) as the last result), or with `helpers=False` the covered pixels only (None)."""
    if helpers:
        px, py = quad_pixels(part)
        return np.repeat(part.tri, 4), px, py, part.mask.reshape(-1)
    inv = np.flatnonzero(part.mask.reshape(-1))
    quad, corner = inv >> 2, inv & 3
    return (np.take(part.tri, quad), np.take(part.x, quad) + QUAD_DX[corner],
            np.take(part.y, quad) + QUAD_DY[corner], None)


def _fragment_inputs(frame: Frame, raster: Rasterized, layout: _Layout, part: Quads, helpers: bool,
                     reads_vpos: bool, sprite_inputs: list[str]) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                                     np.ndarray, dict[str, np.ndarray],
                                                                     np.ndarray | None]:
    """Per invocation: primitive, pixel, depth, the fragment program's inputs by semantic and the coverage
    (None: every invocation is a covered pixel). `sprite_inputs` read point-sprite coordinates instead."""
    tri, px, py, covered = _invocations(part, helpers)
    depth, values = interpolate_at(raster.planes, tri, px, py)
    inputs = {sem: values[:, col:col + _width(shape)].reshape((-1, *shape)) for sem, col, shape in layout}
    if sprite_inputs and raster.sprites is not None:
        coords = sprite_coords(raster.sprites, tri, px, py)
        inputs.update({sem: coords for sem in sprite_inputs})
    if reads_vpos:
        inputs["VPOS0"] = np.stack([px, frame.height - 1 - py], axis=1).astype(F32)  # D3D pixel (x, y down)
    return tri, px, py, depth, inputs, covered
