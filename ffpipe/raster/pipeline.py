"""The interpreter back end: a Frame drawn by the NumPy evaluator and the reference rasterizer.

Per pass: vertex program over all vertices -> half-pixel offset -> clip -> setup/cull -> coverage in 2x2 quads
-> interpolation -> fragment program over every quad (helpers included, for derivatives) -> discard -> depth
test and blending in primitive order. Shares nothing with the GLSL path but the IR.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from ..back.numpy import evaluate
from ..diagnostics import UsageError
from ..frame import DrawPass, Frame, half_pixel_offset
from ..ir import nodes as ir
from .clip import clip_triangles, to_gl_depth
from .coverage import Quads, rasterize
from .interpolate import quad_pixels, interpolate
from .merge import Target, merge
from .sampler import make_sample_fn
from .setup import setup_triangles

F32 = np.float32
FRAGMENT_CHUNK_QUADS = 1 << 16  # quads shaded per evaluator call (bounds memory on large frames)


@dataclass
class _Layout:
    """Where each interpolated semantic lives in the varying table."""

    fields: list[tuple[str, int, tuple[int, ...]]]  # semantic, first column, shape

    @property
    def width(self) -> int:
        return sum(int(np.prod(shape)) if shape else 1 for _, _, shape in self.fields)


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
    return table, _Layout(fields)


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
    """Renders a Frame on the CPU; `timings` holds the seconds of the last frame per stage."""

    name = "interp"

    def __init__(self) -> None:
        self.timings: dict[str, float] = {}

    def render(self, frame: Frame) -> np.ndarray:
        """(H, W, 4) uint8, row 0 the top of the screen."""
        self.timings = {"vertex": 0.0, "raster": 0.0, "fragment": 0.0, "merge": 0.0}
        target = Target(frame.width, frame.height, frame.clear_color)
        for draw in frame.passes:
            self._draw(frame, draw, target)
        return target.image()

    def _tick(self, part: str, since: float) -> float:
        now = time.perf_counter()
        self.timings[part] += now - since
        return now

    def _draw(self, frame: Frame, draw: DrawPass, target: Target) -> None:
        pass_ = draw.pass_
        if pass_.vertex is None or pass_.fragment is None:
            raise UsageError(f"pass '{pass_.name}' has no {'vertex' if pass_.vertex is None else 'fragment'} "
                             "program (run ffp.lower_pass first)")
        width, height = frame.width, frame.height
        t = time.perf_counter()

        geometry = frame.geometry
        vsamplers = {s.name: make_sample_fn(draw.samplers.get(s.name), quads=False) for s in pass_.vertex.samplers}
        n_vertices = next(iter(geometry.attributes.values())).shape[0] if geometry.attributes else 0
        vres = evaluate(pass_.vertex, geometry.attributes, draw.uniforms, vsamplers, count=n_vertices)
        if "POSITION0" not in vres.outputs:
            raise UsageError(f"vertex program of pass '{pass_.name}' writes no POSITION")
        pos = vres.outputs["POSITION0"].astype(F32).copy()
        ox, oy = half_pixel_offset(frame)
        pos[:, 0] = pos[:, 0] + ox * pos[:, 3]
        pos[:, 1] = pos[:, 1] + oy * pos[:, 3]
        varyings, layout = _varying_table(vres.outputs, pass_.fragment.inputs)
        t = self._tick("vertex", t)

        clipped = clip_triangles(to_gl_depth(pos), varyings, geometry.indices)
        setup = setup_triangles(clipped.positions, clipped.triangles, clipped.prims, width, height,
                                pass_.render.cull_mode, clipped.first_new)
        quads = rasterize(setup, width, height)
        t = self._tick("raster", t)

        fsamplers = {s.name: make_sample_fn(draw.samplers.get(s.name), quads=True) for s in pass_.fragment.samplers}
        pixels, prims, depths, colors = [], [], [], []
        for start in range(0, quads.count, FRAGMENT_CHUNK_QUADS):
            part = Quads(*(a[start:start + FRAGMENT_CHUNK_QUADS] for a in (quads.tri, quads.x, quads.y, quads.mask)))
            t = self._tick("fragment", t)
            tri = np.repeat(part.tri, 4)
            px, py = quad_pixels(part)
            depth, values = interpolate(setup, tri, px, py, clipped.varyings)
            inputs = {sem: values[:, col:col + (int(np.prod(shape)) if shape else 1)].reshape((-1, *shape))
                      for sem, col, shape in layout.fields}
            inputs["VPOS0"] = np.stack([px, height - 1 - py], axis=1).astype(F32)
            t = self._tick("raster", t)
            fres = evaluate(pass_.fragment, inputs, draw.uniforms, fsamplers, count=tri.size)
            color = _rgba(fres.outputs.get("COLOR0"), tri.size)
            live = part.mask.reshape(-1)
            if fres.killed is not None:
                live = live & ~fres.killed
            pixels.append((py * width + px)[live])
            prims.append(tri[live])
            depths.append(depth[live])
            colors.append(color[live])
        t = self._tick("fragment", t)
        if pixels:
            merge(target, np.concatenate(pixels), np.concatenate(prims), np.concatenate(depths),
                  np.concatenate(colors), pass_.render)
        self._tick("merge", t)
