"""Coverage of the reference rasterizer against llvmpipe itself, drawn with a trivial GL program written here
(not the project's GLSL back end): every triangle's pixel set must match exactly."""

from __future__ import annotations

import numpy as np
import pytest
from raster_kit import per_triangle_masks

W, H = 96, 80
VERTEX = "#version 330\nin vec4 pos;\nvoid main() { gl_Position = pos; }\n"
FRAGMENT = "#version 330\nout vec4 color;\nvoid main() { color = vec4(1.0); }\n"


def gl_masks(ctx, clip_gl: np.ndarray) -> np.ndarray:
    """(T, H, W) pixels llvmpipe covers for each triangle, drawn one at a time; GL rows (row 0 = bottom)."""
    import moderngl

    prog = ctx.program(vertex_shader=VERTEX, fragment_shader=FRAGMENT)
    vbo = ctx.buffer(clip_gl.astype("f4").tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "4f", "pos")])
    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((W, H), 4)])
    fbo.use()
    ctx.disable(moderngl.CULL_FACE | moderngl.DEPTH_TEST | moderngl.BLEND)
    ctx.viewport = (0, 0, W, H)
    out = []
    for t in range(clip_gl.shape[0] // 3):
        fbo.clear(0.0, 0.0, 0.0, 0.0)
        vao.render(moderngl.TRIANGLES, vertices=3, first=3 * t)
        img = np.frombuffer(fbo.read(components=4), np.uint8).reshape(H, W, 4)
        out.append(img[:, :, 0] > 0)
    for obj in (vao, vbo, fbo, prog):
        obj.release()
    return np.array(out)


def random_triangles(rng, count: int) -> np.ndarray:
    """D3D clip positions: mixed sizes, many crossing the screen edges, some the near or far plane. z and w
    are dyadic so that the GL depth 2z - w is exact and both sides clip the very same triangle."""
    w = np.round(rng.uniform(0.4, 2.5, 3 * count) * 64) / 64
    scale = rng.choice([0.05, 0.3, 1.0, 2.5], size=(count, 1, 1))
    centre = rng.uniform(-1.3, 1.3, (count, 1, 2))
    xy = ((centre + rng.uniform(-1, 1, (count, 3, 2)) * scale).reshape(-1, 2)) * w[:, None]
    z = np.round(rng.uniform(-0.4, 1.4, 3 * count) * 1024) / 1024 * w
    return np.column_stack([xy, z, w]).astype(np.float32)


def tie_triangles(rng, count: int) -> np.ndarray:
    """Vertices a hair from snapping ties, edges through pixel centres: where rounding choices show."""
    w = np.round(rng.uniform(0.5, 2.0, 3 * count) * 64) / 64
    kx = (rng.integers(0, 256 * W, 3 * count) // 128) * 128 + 128 * (rng.random(3 * count) < 0.5)
    ky = (rng.integers(0, 256 * H, 3 * count) // 128) * 128 + 128 * (rng.random(3 * count) < 0.5)
    xw, yw = 0.5 + (kx + 0.5) / 256, 0.5 + (ky + 0.5) / 256
    x = (xw - W / 2) / (W / 2) * w
    y = (yw - H / 2) / (H / 2) * w
    z = np.round(rng.uniform(0.05, 0.95, 3 * count) * 1024) / 1024 * w
    return np.column_stack([x, y, z, w]).astype(np.float32)


def to_gl(clip_d3d: np.ndarray) -> np.ndarray:
    out = clip_d3d.copy()
    out[:, 2] = 2 * clip_d3d[:, 2] - clip_d3d[:, 3]
    assert np.all(out[:, 2].astype(np.float64) == 2 * clip_d3d[:, 2].astype(np.float64) - clip_d3d[:, 3])
    return out


@pytest.mark.parametrize("kind", ["random", "ties"])
def test_coverage_matches_llvmpipe_pixel_for_pixel(gl, kind):
    rng = np.random.default_rng(2024 if kind == "random" else 7)
    pos = random_triangles(rng, 200) if kind == "random" else tie_triangles(rng, 200)
    theirs = gl_masks(gl, to_gl(pos))
    ours = per_triangle_masks(pos, np.arange(pos.shape[0]).reshape(-1, 3), (W, H))
    assert theirs.sum() > 2000  # the set really draws something
    bad = np.nonzero((theirs != ours).any(axis=(1, 2)))[0]
    assert bad.size == 0, f"{int((theirs != ours).sum())} pixels differ, in triangles {bad[:10].tolist()}"


def test_the_comparison_can_fail(gl):
    # The same triangles with snapping rounded half away from zero instead of to even must differ somewhere.
    import ffpipe.raster.setup as setup

    rng = np.random.default_rng(7)
    pos = tie_triangles(rng, 200)
    theirs = gl_masks(gl, to_gl(pos))
    original = setup.snap

    def away_from_zero(window):
        v = (window.astype(np.float32) - np.float32(0.5)) * np.float32(256)
        return np.nan_to_num(np.sign(v) * np.floor(np.abs(v) + 0.5)).astype(np.int64)

    setup.snap = away_from_zero
    try:
        ours = per_triangle_masks(pos, np.arange(pos.shape[0]).reshape(-1, 3), (W, H))
    finally:
        setup.snap = original
    assert (theirs != ours).any()
