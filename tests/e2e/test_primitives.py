"""Points, lines and flat shading on both back ends, against pixels worked out by hand from the D3D9 rules,
and the two back ends against each other on random point and line frames (what `ffpipe verify` compares).

Positions are given in D3D9 window coordinates (pixel centres on integers, y down) and drawn with the
d3d9 pixel centres, so the expected pixels are D3D9's: a point of size s at (x, y) covers the pixels whose
centres lie in [x - s/2, x + s/2) x [y - s/2, y + s/2); a line covers the pixels its diamond-exit rule
gives (the first end's pixel when it starts on a pixel centre, not the last end's).
"""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe import api
from ffpipe.frame import DrawPass, Frame, Geometry
from ffpipe.ir import nodes as ir
from ffpipe.ir.module import Pass, RenderState
from ffpipe.ir.types import FLOAT, FLOAT2, FLOAT4, Type
from ffpipe.scene.primitives import primitive_list
from ffpipe.verify.compare import compare_images
from tests.environment import require_gl

W, H = 32, 24
CLEAR = (0, 0, 0, 255)
BACKENDS = pytest.mark.parametrize("backend", api.BACKENDS)


def renderer(name: str):
    if name == "gpu":
        require_gl()
    return api.backend(name)


def clip(xy_d3d, z: float = 0.5, size: tuple[int, int] = (W, H)) -> np.ndarray:
    """D3D9 window positions (x right, y down, pixel centres on integers) as clip positions with w = 1."""
    xy = np.asarray(xy_d3d, dtype=np.float64).reshape(-1, 2)
    width, height = size
    return np.column_stack([2 * xy[:, 0] / width - 1, 1 - 2 * xy[:, 1] / height, np.full(len(xy), z),
                            np.ones(len(xy))]).astype(np.float32)


def vertex_program(varyings: dict[str, Type]) -> ir.Program:
    sems = {"POSITION0": FLOAT4, **varyings}
    ins = [ir.Var("i_" + s, t, ir.INPUT, s) for s, t in sems.items()]
    outs = [ir.Var("o_" + s, t, ir.OUTPUT, s) for s, t in sems.items()]
    return ir.Program(ir.VERTEX, "vs", ins, outs, body=[ir.Assign(o, ir.Ref(i)) for i, o in zip(ins, outs,
                                                                                                    strict=True)])


def colour_fragment(semantic: str = "COLOR0", scale: float = 1.0) -> ir.Program:
    """COLOR0 out = scale * the float4 input `semantic` (alpha forced to 1)."""
    c = ir.Var("c", FLOAT4, ir.INPUT, semantic)
    o = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    value = ir.Binary("*", ir.Ref(c), ir.Const(FLOAT4, (scale,) * 4), FLOAT4)
    return ir.Program(ir.FRAGMENT, "fs", [c], [o], body=[ir.Assign(o, value),
                                                          ir.Assign(o, ir.Const(FLOAT, (1.0,)), mask=(3,))])


def draw(backend: str, primitive: str, positions: np.ndarray, attributes: dict[str, np.ndarray],
         render: RenderState, indices=None, fragment: ir.Program | None = None,
         size: tuple[int, int] = (W, H)) -> np.ndarray:
    attrs = {"POSITION0": positions, **{k: np.asarray(v, np.float32) for k, v in attributes.items()}}
    if indices is None:
        indices = np.arange(positions.shape[0]).reshape(-1, {"points": 1, "lines": 2, "triangles": 3}[primitive])
    varyings = {k: Type("float", v.shape[1:]) if v.shape[1] > 1 else FLOAT for k, v in attrs.items()
                if k != "POSITION0"}
    p = Pass("p", vertex=vertex_program(varyings), fragment=fragment or colour_fragment(), render=render)
    frame = Frame.single(size, Geometry(attrs, np.asarray(indices, np.int32), primitive), [DrawPass(p, {}, {})])
    return renderer(backend).render(frame)


def covered(image: np.ndarray) -> np.ndarray:
    return (image != CLEAR).any(axis=2)


def box(x0: int, x1: int, y0: int, y1: int) -> np.ndarray:
    """The expected coverage: columns x0..x1 and rows y0..y1, inclusive (image rows, row 0 at the top)."""
    m = np.zeros((H, W), dtype=bool)
    m[y0:y1 + 1, x0:x1 + 1] = True
    return m


WHITE = {"COLOR0": np.ones((1, 4))}
NO_Z = RenderState(z_enable=False)


@BACKENDS
@pytest.mark.parametrize(("size", "centre", "expected"), [
    (4, (10, 10), (8, 11, 8, 11)),  # centres in [8, 12): pixels 8..11 both ways
    (3, (10, 10), (9, 11, 9, 11)),  # [8.5, 11.5): 9..11
    (1, (10, 10), (10, 10, 10, 10)),  # [9.5, 10.5): the pixel itself
    (2, (10.5, 10.25), (10, 11, 10, 11)),  # x in [9.5, 11.5), y in [9.25, 11.25)
    (5, (3.0, 17.75), (1, 5, 16, 20)),  # x in [0.5, 5.5), y in [15.25, 20.25)
    (6, (20.5, 5.5), (18, 23, 3, 8)),  # x in [17.5, 23.5): 18..23; y in [2.5, 8.5): 3..8
])
def test_a_point_covers_the_pixels_whose_centres_lie_in_its_square(backend, size, centre, expected):
    image = draw(backend, "points", clip([centre]), WHITE, RenderState(z_enable=False, point_size=size))
    assert np.array_equal(covered(image), box(*expected))


@BACKENDS
def test_a_point_whose_centre_is_off_the_screen_is_dropped_whole(backend):
    # llvmpipe drops a point whose centre is outside the view volume, even though D3D9 would draw the part of
    # its square on the screen; both back ends follow llvmpipe so that verify compares like with like.
    image = draw(backend, "points", clip([(-1.0, 5), (0.25, 12)]), {"COLOR0": np.ones((2, 4))},
                 RenderState(z_enable=False, point_size=8))
    assert np.array_equal(covered(image), box(0, 4, 8, 15))  # the second: x in [-3.75, 4.25), y in [8, 16)


@BACKENDS
def test_point_sizes_come_from_psize_and_are_clamped(backend):
    # PSIZE 10 with PointSize_Max 4 draws a 4-pixel square; PSIZE 0.25 with PointSize_Min 2 a 2-pixel one;
    # the render state's PointSize (30) is not used when the vertex program writes PSIZE.
    render = RenderState(z_enable=False, point_size=30, point_size_min=2, point_size_max=4)
    attrs = {"COLOR0": np.ones((2, 4)), "PSIZE0": np.array([[10.0], [0.25]])}
    image = draw(backend, "points", clip([(6, 6), (20, 14)]), attrs, render)
    assert np.array_equal(covered(image), box(4, 7, 4, 7) | box(19, 20, 13, 14))


@BACKENDS
def test_sizes_below_one_draw_one_pixel_and_llvmpipes_largest_point_is_255(backend):
    # Measured on llvmpipe: a size of 0.25, 0 or -3 still covers the point's own pixel; sizes past 255 draw
    # 255 pixels (x in [5 - 127.5, 5 + 127.5) covers 0..132 of a 140-pixel-wide screen).
    render = RenderState(z_enable=False, point_size_min=-10, point_size_max=1000)
    attrs = {"COLOR0": np.ones((3, 4)), "PSIZE0": np.array([[0.25], [0.0], [-3.0]])}
    image = draw(backend, "points", clip([(2, 2), (6, 2), (10, 2)]), attrs, render)
    assert np.array_equal(covered(image), box(2, 2, 2, 2) | box(6, 6, 2, 2) | box(10, 10, 2, 2))
    wide = draw(backend, "points", clip([(5, 5)], size=(140, 12)), {"COLOR0": np.ones((1, 4)),
                                                                      "PSIZE0": np.array([[300.0]])},
                render, size=(140, 12))
    assert covered(wide).all(axis=0).tolist() == [True] * 133 + [False] * 7


@BACKENDS
def test_without_sprites_every_pixel_of_a_point_takes_the_vertex_values(backend):
    attrs = {"COLOR0": np.array([[0.2, 0.4, 0.6, 1.0]])}
    image = draw(backend, "points", clip([(10, 10)]), attrs, RenderState(z_enable=False, point_size=4))
    # bytes round(255 c): 0.2 -> 51, 0.4 -> 102, 0.6 -> 153
    assert np.array_equal(image[8:12, 8:12].reshape(-1, 4), np.tile([51, 102, 153, 255], (16, 1)))


@BACKENDS
def test_point_sprite_coordinates_run_from_the_top_left_of_the_square(backend):
    # A 4-pixel sprite at (10, 10) covers pixels 8..11; at pixel centres u = (x - 8) / 4 = 0, .25, .5, .75 and
    # v = (y - 8) / 4 + 1/1024: d3d9 pixel centres move y by 127/256 of a pixel (not 1/2), so the square sits
    # 1/256 px higher than D3D9 puts it, and v grows by (1/256) / 4. The fragment writes 200/255 * (u, v):
    # bytes round(200 u) = 0, 50, 100, 150 across and round(200 v) = round(50 k + 0.195) = 50 k down.
    texcoords = {"TEXCOORD0": np.array([[0.9, 0.9, 0.0, 1.0]]), "COLOR0": np.ones((1, 4))}
    image = draw(backend, "points", clip([(10, 10)]), texcoords,
                 RenderState(z_enable=False, point_size=4, point_sprite=True),
                 fragment=colour_fragment("TEXCOORD0", 200 / 255))
    k = np.arange(4) * 50
    assert np.array_equal(image[8:12, 8:12, 0], np.tile(k, (4, 1)))
    assert np.array_equal(image[8:12, 8:12, 1], np.tile(k[:, None], (1, 4)))
    assert np.array_equal(image[8:12, 8:12, 2], np.zeros((4, 4)))
    assert not (covered(image) & ~box(8, 11, 8, 11)).any()  # pixel (8, 8) is (0, 0, 0): as the clear colour


@BACKENDS
@pytest.mark.parametrize(("ends", "expected"), [
    (((2, 5), (10, 5)), (2, 9, 5, 5)),  # starts on a pixel centre (drawn), ends on one (not drawn)
    (((10, 5), (2, 5)), (3, 10, 5, 5)),  # the same line drawn the other way
    (((3, 1), (3, 7)), (3, 3, 1, 6)),  # vertical, downwards
    (((3, 7), (3, 1)), (3, 3, 2, 7)),  # vertical, upwards
])
def test_axis_aligned_lines_cover_d3d9s_pixels(backend, ends, expected):
    image = draw(backend, "lines", clip(ends), {"COLOR0": np.ones((2, 4))}, NO_Z)
    assert np.array_equal(covered(image), box(*expected))


LINE_COLOURS = np.array([[0.0, 0.2, 1.0, 1.0], [0.5, 0.7, 0.5, 1.0]])


@BACKENDS
def test_gouraud_lines_interpolate_along_the_line(backend):
    # From (0, 2) to (8, 2): pixel i (centre i) is i/8 of the way, so r = 0.5 i/8, g = 0.2 + 0.5 i/8,
    # b = 1 - 0.5 i/8; bytes round(15.9375 i), round(51 + 15.9375 i), round(255 - 15.9375 i).
    image = draw(backend, "lines", clip([(0, 2), (8, 2)]), {"COLOR0": LINE_COLOURS}, NO_Z)
    i = np.arange(8)
    expected = np.stack([np.round(15.9375 * i), np.round(51 + 15.9375 * i), np.round(255 - 15.9375 * i),
                         np.full(8, 255)], axis=1)
    assert np.array_equal(image[2, :8], expected)
    assert covered(image).sum() == 8


@BACKENDS
def test_flat_lines_take_the_first_vertex_colour(backend):
    image = draw(backend, "lines", clip([(0, 2), (8, 2)]), {"COLOR0": LINE_COLOURS},
                 RenderState(z_enable=False, flat_shading=True))
    assert np.array_equal(image[2, :8], np.tile([0, 51, 255, 255], (8, 1)))  # round(255 * (0, 0.2, 1))


@BACKENDS
def test_flat_shading_holds_the_colours_but_not_the_texture_coordinates(backend):
    # One triangle over the whole left part of the screen, its first vertex red; TEXCOORD0 is the output,
    # so under flat shading it still varies across the triangle while COLOR0 would be constant.
    pos = clip([(0, 0), (24, 0), (0, 24)])
    colours = np.array([[1.0, 0, 0, 1], [0, 1.0, 0, 1], [0, 0, 1.0, 1]])
    flat = RenderState(z_enable=False, cull_mode=1, flat_shading=True)
    image = draw(backend, "triangles", pos, {"COLOR0": colours}, flat)
    inside = covered(image)
    assert inside.sum() > 200 and np.all(image[inside] == [255, 0, 0, 255])
    uv = draw(backend, "triangles", pos, {"TEXCOORD0": colours}, flat, fragment=colour_fragment("TEXCOORD0"))
    assert len({tuple(p) for p in uv[covered(uv)]}) > 100


@BACKENDS
def test_flat_shading_survives_clipping(backend):
    # The triangle reaches far off the screen on the left, so clipping makes new vertices; every pixel
    # still takes the first (source) vertex's colour.
    pos = clip([(-40, 2), (20, 4), (10, 20)])
    colours = np.array([[0.2, 0.4, 0.6, 1], [1.0, 1.0, 1.0, 1], [0.0, 0.0, 0.0, 1]])
    image = draw(backend, "triangles", pos, {"COLOR0": colours},
                 RenderState(z_enable=False, cull_mode=1, flat_shading=True))
    inside = covered(image)
    assert inside[:, 0].any() and np.all(image[inside] == [51, 102, 153, 255])


@BACKENDS
def test_a_flat_shaded_strip_colours_triangle_i_with_vertex_i(backend):
    # A strip along the top: vertices 0 2 4 at y = 0, 1 3 5 at y = 8; D3D9 takes triangle i's flat colour from
    # vertex i. Triangle i covers the columns 4i..4i+4 between its edges; probe one pixel well inside each.
    xy = [(0, 0), (0, 8), (8, 0), (8, 8), (16, 0), (16, 8)]
    colours = np.array([[1, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1], [1, 1, 0, 1], [1, 1, 1, 1], [0, 0, 0, 1]],
                       dtype=float)
    kind, idx = primitive_list("TriangleStrip", 6)
    image = draw(backend, kind, clip(xy), {"COLOR0": colours},
                 RenderState(z_enable=False, cull_mode=1, flat_shading=True), indices=idx)
    # triangle 0 (0, 1, 2) holds pixel (1, 2); 1 (1, 3, 2) pixel (6, 6); 2 (2, 3, 4) pixel (9, 2); 3 pixel (14, 6)
    for (x, y), colour in zip([(1, 2), (6, 6), (9, 2), (14, 6)], colours[:4], strict=True):
        assert tuple(image[y, x]) == tuple(np.round(colour * 255).astype(int)), (x, y)


@BACKENDS
def test_a_wireframe_triangle_draws_its_three_edges_as_lines(backend):
    # (2, 2), (12, 2), (2, 12), all on pixel centres: the edges run v2 -> v0 (column 2, rows 12 down to 3: the
    # last pixel is not drawn), v0 -> v1 (row 2, columns 2..11) and v1 -> v2 (the diagonal through the centres
    # (12, 2), (11, 3), ..., (3, 11)); each corner pixel is the first pixel of one edge.
    image = draw(backend, "triangles", clip([(2, 2), (12, 2), (2, 12)]), {"COLOR0": np.ones((3, 4))},
                 RenderState(z_enable=False, cull_mode=1, fill_mode=2))
    expected = box(2, 2, 3, 12) | box(2, 11, 2, 2)
    for x in range(3, 13):
        expected[14 - x, x] = True
    assert np.array_equal(covered(image), expected)


@BACKENDS
def test_wireframe_culls_before_it_draws_edges(backend):
    # The same triangle is clockwise on the screen (y down): CullMode CW drops it, CCW keeps it.
    pos = clip([(2, 2), (12, 2), (2, 12)])
    for cull, drawn in ((2, 0), (3, 30)):
        image = draw(backend, "triangles", pos, {"COLOR0": np.ones((3, 4))},
                     RenderState(z_enable=False, cull_mode=cull, fill_mode=2))
        assert covered(image).sum() == drawn


@BACKENDS
def test_point_fill_draws_the_vertices_as_points(backend):
    # FillMode POINT with PointSize 3: 3x3 squares around (2, 2), (12, 2) and (2, 12), pixel centres
    # in [x - 1.5, x + 1.5): columns and rows x-1..x+1.
    image = draw(backend, "triangles", clip([(2, 2), (12, 2), (2, 12)]), {"COLOR0": np.ones((3, 4))},
                 RenderState(z_enable=False, cull_mode=1, fill_mode=1, point_size=3))
    assert np.array_equal(covered(image), box(1, 3, 1, 3) | box(11, 13, 1, 3) | box(1, 3, 11, 13))


def random_frame(primitive: str, seed: int, render: RenderState, count: int) -> Frame:
    """Random points, lines or (wireframe) triangles over and around a 96x80 screen, perspective w, colours,
    texture coordinates and (for points) PSIZE; drawn in order with the depth test on."""
    rng = np.random.default_rng(seed)
    per = {"points": 1, "lines": 2, "triangles": 3}[primitive]
    n = count * per
    w = np.round(rng.uniform(0.5, 2.0, n) * 64) / 64
    xy = rng.uniform(-1.15, 1.15, (n, 2)) * w[:, None]
    z = np.round(rng.uniform(0.0, 1.0, n) * 1024) / 1024 * w
    attrs = {"POSITION0": np.column_stack([xy, z, w]).astype(np.float32),
             "COLOR0": rng.random((n, 4)).astype(np.float32), "TEXCOORD0": rng.random((n, 2)).astype(np.float32)}
    varyings = {"COLOR0": FLOAT4, "TEXCOORD0": FLOAT2}
    if primitive == "points":
        attrs["PSIZE0"] = rng.uniform(0.5, 12.0, (n, 1)).astype(np.float32)
        varyings["PSIZE0"] = FLOAT
    c = ir.Var("c", FLOAT4, ir.INPUT, "COLOR0")
    uv = ir.Var("uv", FLOAT2, ir.INPUT, "TEXCOORD0")
    o = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    fragment = ir.Program(ir.FRAGMENT, "fs", [c, uv], [o], body=[ir.Assign(o, ir.Ref(c)),
                                                                  ir.Assign(o, ir.Ref(uv), mask=(1, 2))])
    p = Pass("p", vertex=vertex_program(varyings), fragment=fragment, render=render)
    geometry = Geometry(attrs, np.arange(n, dtype=np.int32).reshape(-1, per), primitive)
    return Frame.single((96, 80), geometry, [DrawPass(p, {}, {})], pixel_center=["d3d9", "gl"][seed % 2])


@pytest.mark.parametrize(("primitive", "render"), [
    ("points", RenderState()),
    ("points", RenderState(point_sprite=True, flat_shading=True, point_size_max=9)),
    ("lines", RenderState()),
    ("lines", RenderState(flat_shading=True)),
    ("triangles", RenderState(fill_mode=2, cull_mode=1)),
    ("triangles", RenderState(fill_mode=2, flat_shading=True)),
    ("triangles", RenderState(fill_mode=1, flat_shading=True, point_size=3)),
])
@pytest.mark.parametrize("seed", [1, 2])
def test_gpu_and_interpreter_agree_on_points_lines_and_wireframes(primitive, render, seed):
    require_gl()
    frame = random_frame(primitive, seed, render, 300)
    gpu, interp = api.backend("gpu").render(frame), api.backend("interp").render(frame)
    result = compare_images(gpu, interp, threshold=1, background=(0, 0, 0, 1), exact_coverage=True)
    assert result.verdict == "pass", result.reasons
    assert covered(gpu).sum() > 1500


def test_the_comparison_sees_a_wrong_point_rule():
    # The same frame with points drawn one pixel wider by the interpreter must not pass.
    require_gl()
    frame = random_frame("points", 1, RenderState(), 300)
    gpu = api.backend("gpu").render(frame)
    wider = frame.draws[0].geometry.attributes
    wider["PSIZE0"] = wider["PSIZE0"] + 1
    result = compare_images(gpu, api.backend("interp").render(frame), threshold=1, background=(0, 0, 0, 1),
                            exact_coverage=True)
    assert result.verdict == "fail" and result.coverage_mismatch["interp_only"] > 0
