"""Hand-built IR programs, frames and a bare rasterization helper for the interpreter's tests."""

from __future__ import annotations

import numpy as np

from ffpipe.ffp.states import ENUMS
from ffpipe.frame import BoundSampler, DrawPass, Frame, Geometry, TextureImage
from ffpipe.ir import nodes as ir
from ffpipe.ir.module import Pass, RenderState
from ffpipe.ir.types import FLOAT2, FLOAT4, SAMPLER2D, Type
from ffpipe.raster.clip import clip_triangles, to_gl_depth
from ffpipe.raster.coverage import Quads, coverage_counts, quad_pixels, rasterize
from ffpipe.raster.setup import CULL_NONE, setup_triangles

NO_CULL = RenderState(cull_mode=ENUMS["CULL"]["NONE"])


def solid_mips(size: int) -> TextureImage:
    """A square mip chain of solid levels, size x size down to 1x1: level k has red = 10 * (k + 1)."""
    levels, n, k = [], size, 0
    while n >= 1:
        levels.append(np.tile(np.array([10 * (k + 1), 0, 0, 255], np.uint8), (n, n, 1)))
        n //= 2
        k += 1
    return TextureImage(levels)


def passthrough_vertex(varyings: dict[str, Type]) -> ir.Program:
    """POSITION0 and every named varying copied from the vertex attributes."""
    inputs, outputs, body = [], [], []
    for sem, t in {"POSITION0": FLOAT4, **varyings}.items():
        i = ir.Var(f"in_{sem}", t, ir.INPUT, sem)
        o = ir.Var(f"out_{sem}", t, ir.OUTPUT, sem)
        inputs.append(i)
        outputs.append(o)
        body.append(ir.Assign(o, ir.Ref(i)))
    return ir.Program(ir.VERTEX, "vs", inputs=inputs, outputs=outputs, body=body)


def color_fragment() -> ir.Program:
    """COLOR0 out = interpolated COLOR0 in."""
    i = ir.Var("c", FLOAT4, ir.INPUT, "COLOR0")
    o = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    return ir.Program(ir.FRAGMENT, "fs", inputs=[i], outputs=[o], body=[ir.Assign(o, ir.Ref(i))])


def texture_fragment(sampler: str = "tex", mode: str = "plain") -> ir.Program:
    """COLOR0 = tex2D(sampler, TEXCOORD0)."""
    t = FLOAT2 if mode == "plain" else FLOAT4
    uv = ir.Var("uv", t, ir.INPUT, "TEXCOORD0")
    s = ir.Var(sampler, SAMPLER2D, ir.SAMPLER)
    o = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    return ir.Program(ir.FRAGMENT, "fs", inputs=[uv], outputs=[o], samplers=[s],
                      body=[ir.Assign(o, ir.Sample(s, ir.Ref(uv), mode))])


def frame(positions, indices, *, size=(16, 16), attributes=None, render=NO_CULL, vertex=None,
          fragment=None, samplers: dict[str, BoundSampler] | None = None, clear=(0.0, 0.0, 0.0, 1.0),
          pixel_center="gl", passes: list[DrawPass] | None = None) -> Frame:
    """One pass (or `passes`) over a geometry; varyings come from `attributes` by semantic."""
    attrs = {"POSITION0": np.asarray(positions, dtype=np.float32)}
    for sem, value in (attributes or {}).items():
        attrs[sem] = np.asarray(value, dtype=np.float32)
    if passes is None:
        varyings = {sem: Type("float", a.shape[1:]) for sem, a in attrs.items() if sem != "POSITION0"}
        p = Pass("p0", vertex=vertex or passthrough_vertex(varyings), fragment=fragment or color_fragment(),
                 render=render)
        passes = [DrawPass(p, {}, samplers or {})]
    return Frame.single(size, Geometry(attrs, np.asarray(indices, dtype=np.int32).reshape(-1, 3)), passes,
                 clear_color=clear, pixel_center=pixel_center)


def draw_pass(render: RenderState, vertex=None, fragment=None, varyings=None, samplers=None) -> DrawPass:
    p = Pass("p", vertex=vertex or passthrough_vertex(varyings or {"COLOR0": FLOAT4}),
             fragment=fragment or color_fragment(), render=render)
    return DrawPass(p, {}, samplers or {})


def window_to_clip(xy_window, size, z=0.5, w=1.0) -> np.ndarray:
    """GL window coordinates (y up, pixel centres at i + 0.5) to clip positions with the given z and w."""
    xy = np.asarray(xy_window, dtype=np.float64).reshape(-1, 2)
    width, height = size
    ndc = np.stack([xy[:, 0] / width * 2 - 1, xy[:, 1] / height * 2 - 1], axis=1)
    n = xy.shape[0]
    wv = np.broadcast_to(np.asarray(w, dtype=np.float64), (n,))
    zv = np.broadcast_to(np.asarray(z, dtype=np.float64), (n,))
    return np.column_stack([ndc * wv[:, None], zv * wv, wv]).astype(np.float32)


def quads_of(positions, triangles, size, cull_mode=CULL_NONE) -> tuple[Quads, np.ndarray]:
    """Clip, set up and rasterize D3D clip-space triangles; return quads and the primitive of each Setup tri."""
    pos = np.asarray(positions, dtype=np.float32)
    c = clip_triangles(to_gl_depth(pos), np.zeros((pos.shape[0], 0), np.float32), triangles)
    s = setup_triangles(c.positions, c.triangles, c.prims, size[0], size[1], cull_mode, c.first_new)
    return rasterize(s, size[0], size[1]), s.prims


def counts(positions, triangles, size, cull_mode=CULL_NONE) -> np.ndarray:
    """Coverage count per pixel (H, W), GL rows (row 0 = bottom)."""
    q, _ = quads_of(positions, triangles, size, cull_mode)
    return coverage_counts(q, size[0], size[1])


def per_triangle_masks(positions, triangles, size) -> np.ndarray:
    """(T, H, W) coverage of each source triangle, GL rows."""
    q, prims = quads_of(positions, triangles, size)
    t = np.asarray(triangles).reshape(-1, 3).shape[0]
    masks = np.zeros((t, size[1], size[0]), dtype=bool)
    xs, ys = quad_pixels(q)
    owner = np.repeat(prims[q.tri], 4)
    covered = q.mask.reshape(-1)
    masks[owner[covered], ys[covered], xs[covered]] = True
    return masks


def per_primitive_images(positions, indices, primitive: str, size, varyings=None, sizes=None,
                         render: RenderState = NO_CULL) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each source primitive drawn alone by the reference pipeline (D3D clip positions, no half-pixel offset):
    coverage (N, H, W), window depth (N, H, W) and the interpolated varyings (N, H, W, K), GL rows."""
    from ffpipe.raster.assemble import rasterize_draw
    from ffpipe.raster.interpolate import interpolate_at

    pos = np.asarray(positions, dtype=np.float32)
    var = np.zeros((pos.shape[0], 0), np.float32) if varyings is None else np.asarray(varyings, np.float32)
    idx = np.asarray(indices, dtype=np.int32).reshape(-1, {"triangles": 3, "lines": 2, "points": 1}[primitive])
    r = rasterize_draw(Geometry({"POSITION0": pos}, idx, primitive), render, pos, var, size, sizes=sizes)
    n, (w, h) = idx.shape[0], size
    masks = np.zeros((n, h, w), dtype=bool)
    depth = np.zeros((n, h, w), dtype=np.float32)
    values = np.zeros((n, h, w, var.shape[1]), dtype=np.float32)
    xs, ys = quad_pixels(r.quads)
    covered = r.quads.mask.reshape(-1)
    prim = np.repeat(r.quads.tri, 4)[covered]
    xs, ys = xs[covered], ys[covered]
    z, v = interpolate_at(r.planes, prim, xs, ys)
    owner = r.prims[prim]
    masks[owner, ys, xs] = True
    depth[owner, ys, xs] = z
    values[owner, ys, xs] = v
    return masks, depth, values
