"""Points and lines of the reference rasterizer against llvmpipe itself, drawn one at a time with a trivial
GL program written here (not the project's GLSL back end): each primitive's pixel set must match exactly,
its depth and its perspective-correct varyings within a 1/255 step."""

from __future__ import annotations

import numpy as np
import pytest
from raster_kit import per_primitive_images

W, H = 96, 80
VERTEX = """#version 330
in vec4 pos;
in vec2 attr;
in float size;
out vec2 v;
void main() { gl_Position = pos; gl_PointSize = size; v = attr; }
"""
FRAGMENT = """#version 330
in vec2 v;
out vec4 color;
void main() { color = vec4(1.0, gl_FragCoord.z, v); }
"""


def gl_images(ctx, clip_d3d: np.ndarray, attr: np.ndarray, sizes: np.ndarray, per: int) -> np.ndarray:
    """(N, H, W, 4) float32 images of each primitive (`per` vertices) drawn alone: (covered, depth, attr)."""
    import moderngl

    gl_pos = clip_d3d.copy()
    gl_pos[:, 2] = 2 * clip_d3d[:, 2] - clip_d3d[:, 3]  # dyadic z and w: exact, as the reference converts it
    prog = ctx.program(vertex_shader=VERTEX, fragment_shader=FRAGMENT)
    buffers = [ctx.buffer(np.ascontiguousarray(a, dtype="f4").tobytes()) for a in (gl_pos, attr, sizes)]
    vao = ctx.vertex_array(prog, [(buffers[0], "4f", "pos"), (buffers[1], "2f", "attr"),
                                  (buffers[2], "1f", "size")])
    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((W, H), 4, dtype="f4")])
    fbo.use()
    ctx.disable(moderngl.CULL_FACE | moderngl.DEPTH_TEST | moderngl.BLEND)
    ctx.enable(moderngl.PROGRAM_POINT_SIZE)
    ctx.viewport = (0, 0, W, H)
    mode = moderngl.POINTS if per == 1 else moderngl.LINES
    out = []
    for t in range(clip_d3d.shape[0] // per):
        fbo.clear(0.0, 0.0, 0.0, 0.0)
        vao.render(mode, vertices=per, first=per * t)
        out.append(np.frombuffer(fbo.read(components=4, dtype="f4"), np.float32).reshape(H, W, 4).copy())
    for obj in (vao, *buffers, fbo, prog):
        obj.release()
    return np.array(out)


def dyadic_w(rng, n: int) -> np.ndarray:
    return np.round(rng.uniform(0.4, 2.5, n) * 64) / 64


def clip_position(xy_window: np.ndarray, z: np.ndarray, w: np.ndarray) -> np.ndarray:
    """D3D clip positions of GL window points (pixel centres at i + 0.5), z and w as given."""
    x = (xy_window[:, 0] - W / 2) / (W / 2) * w
    y = (xy_window[:, 1] - H / 2) / (H / 2) * w
    return np.column_stack([x, y, z * w, w]).astype(np.float32)


def random_points(rng, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Sub-pixel positions, a quarter a hair (1/512 px) from a snapping tie, some centres off the screen or
    beyond the near and far planes; sizes 0.5 to 16, some halfway between two snapped widths."""
    xy = rng.uniform(-6, [W + 6, H + 6], (n, 2))
    ties = rng.random(n) < 0.25
    xy[ties] = (np.round(xy[ties] * 2) / 2) + rng.choice([-1, 1], (int(ties.sum()), 2)) / 512
    z = np.round(rng.uniform(-0.1, 1.1, n) * 1024) / 1024
    sizes = rng.choice([0.5, 1, 2, 3, 4, 5, 7, 8, 11, 16], n) + rng.choice([0, 0, 0, 0.3, 0.5, 1 / 512], n)
    return clip_position(xy, z, dyadic_w(rng, n)), sizes.astype(np.float32)


def random_lines(rng, n: int) -> np.ndarray:
    """Ends anywhere around the screen (many lines cross its edges, some the near or far plane), every
    slope; a third of the ends on pixel centres, half-pixel points or a hair from them (diamond ties)."""
    xy = rng.uniform(-24, [W + 24, H + 24], (2 * n, 2))
    ties = rng.random(2 * n) < 0.35
    xy[ties] = np.round(xy[ties] * 2) / 2 + rng.choice([0, 0, -1 / 512, 1 / 512], (int(ties.sum()), 2))
    short = rng.random(n) < 0.3  # short lines: the end rules decide most of their pixels
    xy[1::2][short] = xy[0::2][short] + rng.uniform(-3, 3, (int(short.sum()), 2))
    z = np.round(rng.uniform(-0.1, 1.1, 2 * n) * 1024) / 1024
    return clip_position(xy, z, dyadic_w(rng, 2 * n))


def compare(theirs: np.ndarray, ours: tuple[np.ndarray, np.ndarray, np.ndarray]) -> None:
    masks, depth, values = ours
    covered = theirs[..., 0] > 0
    assert covered.sum() > 3000  # the set really draws something
    bad = np.nonzero((covered != masks).any(axis=(1, 2)))[0]
    assert bad.size == 0, f"{int((covered != masks).sum())} pixels differ, in primitives {bad[:10].tolist()}"
    assert np.abs(theirs[..., 1][covered] - depth[covered]).max() < 1e-5  # measured: up to 4e-6 on lines
    assert np.abs(theirs[..., 2:][covered] - values[covered]).max() * 255 < 1.0


def test_points_match_llvmpipe_pixel_for_pixel(gl):
    rng = np.random.default_rng(11)
    pos, sizes = random_points(rng, 400)
    attr = rng.random((pos.shape[0], 2))
    theirs = gl_images(gl, pos, attr, sizes, 1)
    ours = per_primitive_images(pos, np.arange(pos.shape[0]), "points", (W, H), attr, sizes=sizes)
    assert (theirs[..., 0] > 0).any(axis=(1, 2)).sum() < 390  # some points are dropped whole
    compare(theirs, ours)


def test_lines_match_llvmpipe_pixel_for_pixel(gl):
    rng = np.random.default_rng(12)
    pos = random_lines(rng, 400)
    attr = rng.random((pos.shape[0], 2))
    theirs = gl_images(gl, pos, attr, np.ones(pos.shape[0]), 2)
    compare(theirs, per_primitive_images(pos, np.arange(pos.shape[0]), "lines", (W, H), attr))


@pytest.mark.parametrize("kind", ["points", "lines"])
def test_the_comparison_can_fail(gl, kind, monkeypatch):
    # Snapping points and lines the way triangles snap (half to even) must miss pixels at the ties.
    import ffpipe.raster.lines as lines
    import ffpipe.raster.points as points
    from ffpipe.raster.setup import snap

    rng = np.random.default_rng(11 if kind == "points" else 12)
    if kind == "points":
        pos, sizes = random_points(rng, 400)
    else:
        pos, sizes = random_lines(rng, 400), np.ones(800, np.float32)
    per = 1 if kind == "points" else 2
    attr = np.zeros((pos.shape[0], 2))
    theirs = gl_images(gl, pos, attr, sizes, per)[..., 0] > 0
    monkeypatch.setattr(points if kind == "points" else lines, "snap_away", snap)
    ours, _, _ = per_primitive_images(pos, np.arange(pos.shape[0]), kind, (W, H), attr, sizes=sizes)
    assert (theirs != ours).any()


SIZED = "#version 330\nin vec4 pos;\nvoid main() { gl_Position = pos; gl_PointSize = 3.0; }\n"


def gl_wireframe_masks(ctx, clip_d3d: np.ndarray, cull_mode: int, first_vertex: bool,
                       points: bool = False) -> np.ndarray:
    """(T, H, W) pixels llvmpipe covers for each triangle drawn alone with glPolygonMode(GL_LINE), or with
    `points` glPolygonMode(GL_POINT) and points of size 3."""
    import moderngl
    from test_raster_llvmpipe import FRAGMENT as WHITE
    from test_raster_llvmpipe import VERTEX as PLAIN
    from test_raster_llvmpipe import to_gl

    from ffpipe.gpu import gl as raw

    prog = ctx.program(vertex_shader=SIZED if points else PLAIN, fragment_shader=WHITE)
    vbo = ctx.buffer(to_gl(clip_d3d).astype("f4").tobytes())
    vao = ctx.vertex_array(prog, [(vbo, "4f", "pos")])
    fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer((W, H), 4)])
    fbo.use()
    ctx.disable(moderngl.DEPTH_TEST | moderngl.BLEND)
    ctx.viewport = (0, 0, W, H)
    if cull_mode == 1:
        ctx.disable(moderngl.CULL_FACE)
    else:  # D3D9 CCW culls what looks counter-clockwise: GL front = CW, cull back (and CW the other way)
        ctx.enable(moderngl.CULL_FACE)
        ctx.cull_face, ctx.front_face = "back", "cw" if cull_mode == 3 else "ccw"
    ctx.provoking_vertex = moderngl.FIRST_VERTEX_CONVENTION if first_vertex else moderngl.LAST_VERTEX_CONVENTION
    ctx.enable(moderngl.PROGRAM_POINT_SIZE)
    out = []
    ctx.__enter__()  # glPolygonMode goes to the current context: make it this one (and leave it current)
    raw.GL().glPolygonMode(raw.FRONT_AND_BACK, raw.POINT if points else raw.LINE)
    for t in range(clip_d3d.shape[0] // 3):
        fbo.clear(0.0, 0.0, 0.0, 0.0)
        vao.render(moderngl.TRIANGLES, vertices=3, first=3 * t)
        out.append(np.frombuffer(fbo.read(components=4), np.uint8).reshape(H, W, 4)[:, :, 0] > 0)
    raw.GL().glPolygonMode(raw.FRONT_AND_BACK, raw.FILL)
    ctx.disable(moderngl.CULL_FACE)
    ctx.provoking_vertex = moderngl.LAST_VERTEX_CONVENTION
    for obj in (vao, vbo, fbo, prog):
        obj.release()
    return np.array(out)


@pytest.mark.parametrize(("cull_mode", "first_vertex"), [(1, False), (2, True), (3, False)])
def test_wireframe_triangles_match_llvmpipe_pixel_for_pixel(gl, cull_mode, first_vertex):
    # Triangles of every size, many crossing the screen edges and the depth planes: the edges clipping makes
    # along a plane are not drawn, and culled triangles draw no edge.
    from test_raster_llvmpipe import random_triangles

    from ffpipe.ir.module import RenderState

    pos = random_triangles(np.random.default_rng(20 + cull_mode), 300)
    theirs = gl_wireframe_masks(gl, pos, cull_mode, first_vertex)
    render = RenderState(cull_mode=cull_mode, fill_mode=2, flat_shading=first_vertex)
    ours, _, _ = per_primitive_images(pos, np.arange(pos.shape[0]), "triangles", (W, H), render=render)
    assert theirs.sum() > 2000
    bad = np.nonzero((theirs != ours).any(axis=(1, 2)))[0]
    assert bad.size == 0, f"{int((theirs != ours).sum())} pixels differ, in triangles {bad[:10].tolist()}"


@pytest.mark.parametrize(("cull_mode", "first_vertex"), [(1, True), (3, False)])
def test_point_filled_triangles_match_llvmpipe_pixel_for_pixel(gl, cull_mode, first_vertex):
    # FillMode POINT: the vertices of the drawn edges as points of size 3, clipped triangles' new ones too.
    from test_raster_llvmpipe import random_triangles

    from ffpipe.ir.module import RenderState

    pos = random_triangles(np.random.default_rng(30 + cull_mode), 300)
    theirs = gl_wireframe_masks(gl, pos, cull_mode, first_vertex, points=True)
    render = RenderState(cull_mode=cull_mode, fill_mode=1, flat_shading=first_vertex)
    ours, _, _ = per_primitive_images(pos, np.arange(pos.shape[0]), "triangles", (W, H), render=render,
                                      sizes=np.full(pos.shape[0], 3, np.float32))
    assert theirs.sum() > 1000
    bad = np.nonzero((theirs != ours).any(axis=(1, 2)))[0]
    assert bad.size == 0, f"{int((theirs != ours).sum())} pixels differ, in triangles {bad[:10].tolist()}"


def test_the_wireframe_comparison_can_fail(gl, monkeypatch):
    # Drawing the edges that run along a clip plane too (no edge flags) must differ on clipped triangles.
    from test_raster_llvmpipe import random_triangles

    import ffpipe.raster.wireframe as wireframe
    from ffpipe.ir.module import RenderState

    pos = random_triangles(np.random.default_rng(21), 300)
    theirs = gl_wireframe_masks(gl, pos, 1, False)
    real = wireframe.clip_polygons
    monkeypatch.setattr(wireframe, "clip_polygons", lambda *args, edge_flags: real(*args, edge_flags=False))
    ours, _, _ = per_primitive_images(pos, np.arange(pos.shape[0]), "triangles", (W, H),
                                      render=RenderState(cull_mode=1, fill_mode=2))
    assert (theirs != ours).any()
