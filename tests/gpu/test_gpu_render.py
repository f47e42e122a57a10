"""The GPU back end draws hand-built passes: exact bytes for constants, textures and orientation."""

from __future__ import annotations

import numpy as np
import pytest
from gpu_kit import (
    NO_CULL,
    bound,
    const,
    fragment_input,
    fragment_program,
    frame,
    geometry,
    make_pass,
    quad,
    sample_uv,
    sampler_var,
    uniform,
)

from ffpipe.diagnostics import FfpipeError, UsageError
from ffpipe.frame import DrawPass, Geometry
from ffpipe.ir.module import RenderState
from ffpipe.ir.nodes import Construct, Ref, Select, Swizzle
from ffpipe.ir.types import BOOL, FLOAT, FLOAT2, FLOAT3, FLOAT4

# A 4x4 texture whose texels all differ: R = 10 + 60 * column, G = 10 + 60 * row, B = 7 * (row * 4 + col).
TEXELS = np.zeros((4, 4, 4), np.uint8)
for row in range(4):
    for col in range(4):
        TEXELS[row, col] = (10 + 60 * col, 10 + 60 * row, 7 * (row * 4 + col), 255 - 10 * row)


def test_renderer_names_the_gl_driver(gpu):
    assert isinstance(gpu.renderer, str) and gpu.renderer
    assert gpu.name == "gpu"


def test_a_constant_colour_fills_the_screen_exactly(gpu):
    colour = (51 / 255, 102 / 255, 153 / 255, 204 / 255)
    image = gpu.render(frame(make_pass(fragment_program(const(*colour))), (8, 6)))
    assert image.shape == (6, 8, 4) and image.dtype == np.uint8
    assert (image == (51, 102, 153, 204)).all()


def test_the_clear_colour_shows_where_nothing_is_drawn(gpu):
    small = quad(x=(-0.5, 0.5), y=(-0.5, 0.5))
    image = gpu.render(frame(make_pass(fragment_program(const(1, 1, 1, 1))), (8, 8), geometry(small),
                             clear=(0.0, 1.0, 0.0, 1.0)))
    assert tuple(image[0, 0]) == (0, 255, 0, 255)
    assert tuple(image[4, 4]) == (255, 255, 255, 255)


def test_row_zero_of_the_image_is_the_top_of_clip_space(gpu):
    # a triangle in the top-left quadrant of clip space (x < 0, y > 0) must land in the image's top-left
    from ffpipe.frame import Geometry

    positions = np.array([[-1, 1, 0.5, 1], [0, 1, 0.5, 1], [-1, 0, 0.5, 1]], np.float32)
    geom = Geometry({"POSITION0": positions}, np.array([[0, 1, 2]], np.int32))
    image = gpu.render(frame(make_pass(fragment_program(const(1, 0, 0, 1))), (8, 8), geom))
    red = image[..., 0] == 255
    assert red[0, 0] and red[1, 1]
    assert not red[7, 0] and not red[0, 7] and not red[7, 7]
    assert red[:4, :4].sum() == red.sum()


def test_d3d9_pixel_centres_move_positions_by_the_half_pixel_offset(gpu):
    # TEXCOORD0 = window position / size across a full-screen quad. With GL centres pixel i reads
    # (i + 0.5) / 4. In d3d9 mode the quad moves by ffpipe.frame.half_pixel_offset (clip units per w):
    # right by ox * W / 2 pixels and, on the y-down screen, down by -oy * H / 2 pixels, so the
    # value read at pixel i falls by that many pixels / 4.
    from ffpipe.frame import half_pixel_offset

    uv = fragment_input("TEXCOORD0", FLOAT2)
    fs = fragment_program(Construct(FLOAT4, (Ref(uv), const(0.0, 1.0))), inputs=[uv])
    p = make_pass(fs, {"TEXCOORD0": FLOAT2})
    geom = geometry(quad(uv=((0.0, 0.0), (1.0, 1.0))))
    gl = gpu.render(frame(p, (4, 4), geom, pixel_center="gl"))
    d3d_frame = frame(p, (4, 4), geom, pixel_center="d3d9")
    d3d = gpu.render(d3d_frame)
    assert [int(v) for v in gl[1, :, 0]] == [32, 96, 159, 223]  # round((i + 0.5) / 4 * 255)
    assert [int(v) for v in gl[:, 1, 1]] == [32, 96, 159, 223]
    ox, oy = (float(o) for o in half_pixel_offset(d3d_frame))
    shift_x, shift_y = ox * 4 / 2, -oy * 4 / 2  # in pixels, right and down
    assert 0.4 < shift_x <= 0.5 and 0.4 < shift_y <= 0.5  # about half a pixel each
    i = np.arange(1, 4)
    assert np.abs(d3d[1, 1:, 0] - (i + 0.5 - shift_x) / 4 * 255).max() <= 1.0
    assert np.abs(d3d[1:, 1, 1] - (i + 0.5 - shift_y) / 4 * 255).max() <= 1.0


def test_point_sampling_reads_the_texels_unchanged(gpu):
    s = sampler_var()
    fs, varyings = sample_uv(s)
    geom = geometry(quad(uv=((0.0, 0.0), (1.0, 1.0))))
    image = gpu.render(frame(make_pass(fs, varyings), (4, 4), geom, samplers={"tex": bound([TEXELS])}))
    np.testing.assert_array_equal(image, TEXELS)  # (u, v) = (0, 0) is the top-left of the stored image


def test_point_sampling_magnifies_each_texel_to_a_block(gpu):
    s = sampler_var()
    fs, varyings = sample_uv(s)
    geom = geometry(quad(uv=((0.0, 0.0), (1.0, 1.0))))
    image = gpu.render(frame(make_pass(fs, varyings), (8, 8), geom, samplers={"tex": bound([TEXELS])}))
    np.testing.assert_array_equal(image, TEXELS.repeat(2, axis=0).repeat(2, axis=1))


def test_an_unbound_sampler_reads_opaque_black(gpu):
    s = sampler_var()
    fs, varyings = sample_uv(s)
    geom = geometry(quad(uv=((0.0, 0.0), (1.0, 1.0))))
    image = gpu.render(frame(make_pass(fs, varyings), (4, 4), geom, samplers={"tex": bound(None)},
                             clear=(1.0, 1.0, 1.0, 1.0)))
    assert (image == (0, 0, 0, 255)).all()


def test_vector_and_matrix_uniforms_reach_the_shader(gpu):
    tint, flag = uniform("Tint", FLOAT4), uniform("Flag", BOOL)
    fs = fragment_program(Select(Ref(flag), Ref(tint), const(0, 0, 0, 1)), uniforms=[tint, flag])
    p = make_pass(fs)
    colour = np.array([1, 0.2, 0.6, 1], np.float32)
    on = gpu.render(frame(p, (2, 2), uniforms={"Tint": colour, "Flag": True}))
    off = gpu.render(frame(p, (2, 2), uniforms={"Tint": colour, "Flag": False}))
    assert tuple(on[0, 0]) == (255, 51, 153, 255)
    assert tuple(off[0, 0]) == (0, 0, 0, 255)


def test_passes_draw_in_order(gpu):
    red = DrawPass(make_pass(fragment_program(const(1, 0, 0, 1))), {}, {})
    blend = RenderState(cull_mode=1, alpha_blend=True, src_blend=2, dest_blend=2)  # ONE, ONE: add
    green = DrawPass(make_pass(fragment_program(const(0, 0.2, 0, 0)), render=blend), {}, {})
    image = gpu.render(frame([red, green], (2, 2)))
    assert tuple(image[0, 0]) == (255, 51, 0, 255)


def test_a_repeated_pass_compiles_its_program_once(gpu):
    from ffpipe.gpu.backend import runtime

    p = make_pass(fragment_program(const(0.25, 0.5, 0.75, 1)))
    gpu.render(frame(p, (2, 2)))
    count = len(runtime().programs)
    gpu.render(frame(p, (2, 2)))
    assert len(runtime().programs) == count


def test_a_missing_mesh_attribute_is_an_error_that_names_it(gpu):
    n = fragment_input("NORMAL0", FLOAT3)
    fs = fragment_program(Construct(FLOAT4, (Ref(n), const(1.0))), inputs=[n])
    p = make_pass(fs, {"NORMAL0": FLOAT3})
    with pytest.raises(UsageError, match="NORMAL0"):
        gpu.render(frame(p, (2, 2)))


def test_a_missing_uniform_value_is_an_error_that_names_it(gpu):
    tint = uniform("Tint", FLOAT4)
    with pytest.raises(FfpipeError, match="'Tint'"):
        gpu.render(frame(make_pass(fragment_program(Ref(tint), uniforms=[tint])), (2, 2)))


def test_a_uniform_of_the_wrong_size_is_an_error(gpu):
    tint = uniform("Tint", FLOAT4)
    p = make_pass(fragment_program(Ref(tint), uniforms=[tint]))
    with pytest.raises(FfpipeError, match="needs 4 values"):
        gpu.render(frame(p, (2, 2), uniforms={"Tint": np.zeros(3, np.float32)}))


def test_a_sampler_without_a_binding_is_an_error(gpu):
    fs, varyings = sample_uv(sampler_var("stage0"))
    with pytest.raises(FfpipeError, match="stage0"):
        gpu.render(frame(make_pass(fs, varyings), (2, 2), geometry(quad(uv=((0, 0), (1, 1))))))


def test_an_empty_geometry_renders_the_clear_colour(gpu):
    geom = Geometry({"POSITION0": np.zeros((0, 4), np.float32)}, np.zeros((0, 3), np.int32))
    image = gpu.render(frame(make_pass(fragment_program(const(1, 1, 1, 1))), (3, 2), geom,
                             clear=(0.0, 0.0, 1.0, 1.0)))
    assert (image == (0, 0, 255, 255)).all()


def test_swizzled_fragment_inputs_are_interpolated_perspective_correctly(gpu):
    # one quad with w = 2 at the right edge: perspective-correct u at the centre of the screen
    # (x_ndc = 0) is not the screen-space midpoint. Hand computation: along the bottom edge from
    # (x=-1, w=1, u=0) to (x=2, w=2, u=1), ndc x = (-1 + 3t) / (1 + t) = 0 -> t = 1/3 -> u = 1/3.
    uv = fragment_input("TEXCOORD0", FLOAT2)
    u = Swizzle(Ref(uv), (0,), FLOAT)
    fs = fragment_program(Construct(FLOAT4, (u, const(0.0, 0.0, 1.0))), inputs=[uv])
    pos = np.array([[-1, 1, 0.5, 1], [2, 2, 1.0, 2], [2, -2, 1.0, 2], [-1, -1, 0.5, 1]], np.float32)
    tc = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], np.float32)
    geom = Geometry({"POSITION0": pos, "TEXCOORD0": tc}, np.array([[0, 1, 2], [0, 2, 3]], np.int32))
    image = gpu.render(frame(make_pass(fs, {"TEXCOORD0": FLOAT2}, render=NO_CULL), (64, 2), geom))
    # pixels 31 and 32 straddle x_ndc = 0: their u brackets 1/3 (85), not the screen-space 0.5 (128)
    centre = (int(image[0, 31, 0]) + int(image[0, 32, 0])) / 2
    assert abs(centre - 255 / 3) < 2


def test_float_uniform_scalar(gpu):
    k = uniform("K", FLOAT)
    fs = fragment_program(Construct(FLOAT4, (Ref(k), Ref(k), Ref(k), const(1.0))), uniforms=[k])
    image = gpu.render(frame(make_pass(fs), (2, 2), uniforms={"K": np.float32(0.6)}))
    assert tuple(image[0, 0]) == (153, 153, 153, 255)
