"""Render states on the GPU: culling by D3D screen winding, depth, blending, colour write mask, clip z."""

from __future__ import annotations

import numpy as np
import pytest
from gpu_kit import const, fragment_input, fragment_program, frame, geometry, make_pass, quad

from ffpipe.frame import Geometry
from ffpipe.ir.module import RenderState
from ffpipe.ir.nodes import Ref
from ffpipe.ir.types import FLOAT4

CULL_NONE, CULL_CW, CULL_CCW = 1, 2, 3
LESS, LESSEQUAL, GREATER, ALWAYS = 2, 4, 5, 8
ZERO, ONE, SRCALPHA, INVSRCALPHA, BOTHSRCALPHA, BLENDFACTOR = 1, 2, 5, 6, 12, 14
ADD, REVSUBTRACT, MAX = 1, 3, 5

# On the screen (row 0 at the top): top-left -> top-right -> bottom-left turns right then down-left, which a
# viewer sees as clockwise -- D3D's default front face. The reverse order is counter-clockwise.
TL, TR, BL = (-1.0, 1.0), (1.0, 1.0), (-1.0, -1.0)


def triangle(*corners: tuple[float, float]) -> Geometry:
    pos = np.array([[x, y, 0.5, 1.0] for x, y in corners], np.float32)
    return Geometry({"POSITION0": pos}, np.array([[0, 1, 2]], np.int32))


@pytest.mark.parametrize(("cull", "clockwise_drawn", "counter_clockwise_drawn"), [
    (CULL_CCW, True, False),  # the D3D default culls counter-clockwise triangles
    (CULL_CW, False, True),
    (CULL_NONE, True, True),
])
def test_cull_mode_judges_the_winding_seen_on_the_screen(gpu, cull, clockwise_drawn, counter_clockwise_drawn):
    p = make_pass(fragment_program(const(1, 1, 1, 1)), render=RenderState(cull_mode=cull))
    for corners, drawn in (((TL, TR, BL), clockwise_drawn), ((TL, BL, TR), counter_clockwise_drawn)):
        image = gpu.render(frame(p, (4, 4), triangle(*corners)))
        assert (tuple(image[0, 0]) == (255, 255, 255, 255)) is drawn, (corners, cull)


def coloured(z: float, rgba: tuple[float, ...]) -> dict[str, np.ndarray]:
    q = quad(z=z)
    q["COLOR0"] = np.tile(np.array(rgba, np.float32), (4, 1))
    return q


def vertex_colour_pass(render: RenderState):
    c = fragment_input("COLOR0", FLOAT4)
    return make_pass(fragment_program(Ref(c), inputs=[c]), {"COLOR0": FLOAT4}, render=render)


RED, GREEN, CLEAR = (255, 0, 0, 255), (0, 255, 0, 255), (0, 0, 255, 255)


@pytest.mark.parametrize(("render", "expected"), [
    (RenderState(cull_mode=1), RED),  # LESSEQUAL: the later, farther quad fails
    (RenderState(cull_mode=1, z_func=GREATER), CLEAR),  # nothing is beyond the cleared depth 1.0
    (RenderState(cull_mode=1, z_func=ALWAYS), GREEN),
    (RenderState(cull_mode=1, z_write=False), GREEN),  # the near quad left depth at 1.0
    (RenderState(cull_mode=1, z_enable=False), GREEN),
])
def test_depth_test_and_write(gpu, render, expected):
    # near red first, then far green
    geom = geometry(coloured(0.2, (1, 0, 0, 1)), coloured(0.6, (0, 1, 0, 1)))
    image = gpu.render(frame(vertex_colour_pass(render), (4, 4), geom, clear=(0, 0, 1, 1)))
    assert (image == expected).all()


def test_depth_test_lets_a_nearer_later_quad_through(gpu):
    geom = geometry(coloured(0.6, (0, 1, 0, 1)), coloured(0.2, (1, 0, 0, 1)))
    image = gpu.render(frame(vertex_colour_pass(RenderState(cull_mode=1, z_func=LESS)), (4, 4), geom))
    assert (image == RED).all()


@pytest.mark.parametrize(("z", "drawn"), [(-0.1, False), (0.01, True), (0.99, True), (1.05, False)])
def test_clip_space_depth_runs_from_zero_to_w(gpu, z, drawn):
    # D3D clips z < 0 and z > w; without the z = 2z - w conversion, z = -0.1 would be inside GL's range
    geom = geometry(coloured(z, (1, 0, 0, 1)))
    image = gpu.render(frame(vertex_colour_pass(RenderState(cull_mode=1, z_func=ALWAYS)), (2, 2), geom,
                             clear=(0, 0, 1, 1)))
    assert (tuple(image[0, 0]) == RED) is drawn


DST = (0.2, 0.4, 0.6, 1.0)  # the cleared target: bytes (51, 102, 153, 255)
SRC = (1.0, 0.0, 0.5, 0.25)


def blended(gpu, **state) -> np.ndarray:
    p = make_pass(fragment_program(const(*SRC)), render=RenderState(cull_mode=1, alpha_blend=True, **state))
    return gpu.render(frame(p, (2, 2), clear=DST))[0, 0].astype(int)


def near(image: np.ndarray, expected: tuple[float, ...]) -> bool:
    """Within 1 LSB of the exact blend of the float colours."""
    return bool(np.abs(image - np.array(expected) * 255.0).max() <= 1.0)


def test_alpha_blending_srcalpha_invsrcalpha(gpu):
    # src * a + dst * (1 - a), a = 0.25, worked per channel
    expected = (1.0 * 0.25 + 0.2 * 0.75, 0.0 * 0.25 + 0.4 * 0.75, 0.5 * 0.25 + 0.6 * 0.75, 0.25 * 0.25 + 0.75)
    image = blended(gpu, src_blend=SRCALPHA, dest_blend=INVSRCALPHA)
    assert near(image, expected), image
    assert not near(image, SRC) and not near(image, DST)


def test_bothsrcalpha_sets_both_factors(gpu):
    expected = (1.0 * 0.25 + 0.2 * 0.75, 0.4 * 0.75, 0.5 * 0.25 + 0.6 * 0.75, 0.25 * 0.25 + 0.75)
    assert near(blended(gpu, src_blend=BOTHSRCALPHA, dest_blend=ZERO), expected)


def test_reverse_subtract_is_destination_minus_source(gpu):
    expected = (0.0, 0.4, 0.6 - 0.5, 1.0 - 0.25)  # clamped at 0
    assert near(blended(gpu, src_blend=ONE, dest_blend=ONE, blend_op=REVSUBTRACT), expected)


def test_blend_factor_uses_the_constant_colour(gpu):
    factor = (0.5, 0.25, 1.0, 0.0)
    expected = tuple(s * f + d for s, f, d in zip(SRC, factor, DST, strict=True))
    image = blended(gpu, src_blend=BLENDFACTOR, dest_blend=ONE, blend_factor=factor)
    assert near(image, tuple(min(e, 1.0) for e in expected)), image


def test_max_ignores_the_factors(gpu):
    assert near(blended(gpu, src_blend=ZERO, dest_blend=ZERO, blend_op=MAX), (1.0, 0.4, 0.6, 1.0))


def test_without_blending_the_source_replaces_the_target(gpu):
    p = make_pass(fragment_program(const(*SRC)))
    assert near(gpu.render(frame(p, (2, 2), clear=DST))[0, 0].astype(int), SRC)


@pytest.mark.parametrize(("mask", "expected"), [
    (0x9, (255, 102, 153, 0)),  # RED | ALPHA
    (0x6, (51, 255, 255, 255)),  # GREEN | BLUE
    (0x0, (51, 102, 153, 255)),
])
def test_colour_write_enable_masks_channels(gpu, mask, expected):
    p = make_pass(fragment_program(const(1, 1, 1, 0)), render=RenderState(cull_mode=1, color_write=mask))
    image = gpu.render(frame(p, (2, 2), clear=DST))
    assert tuple(image[0, 0]) == expected


def test_a_masked_pass_does_not_stop_the_next_frame_clearing(gpu):
    masked = make_pass(fragment_program(const(1, 1, 1, 1)), render=RenderState(cull_mode=1, color_write=0,
                                                                                  z_write=False))
    gpu.render(frame(masked, (2, 2)))
    strict = make_pass(fragment_program(const(1, 1, 1, 1)), render=RenderState(cull_mode=1, z_func=LESS))
    image = gpu.render(frame(strict, (2, 2), clear=(0, 0, 0, 0)))
    assert (image == 255).all()
