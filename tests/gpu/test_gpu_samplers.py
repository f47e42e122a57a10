"""Sampler states on the GPU: every address mode outside [0, 1], border colour, mip levels, LOD state."""

from __future__ import annotations

import numpy as np
import pytest
from gpu_kit import (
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
)
from gpu_kit import uniform as uniform_var

from ffpipe.ir.nodes import Construct, Ref, Sample
from ffpipe.ir.types import FLOAT, FLOAT2, FLOAT4

WRAP, MIRROR, CLAMP, BORDER, MIRRORONCE = 1, 2, 3, 4, 5  # D3DTADDRESS_*
POINT, LINEAR = 1, 2  # D3DTEXF_*

TEXELS = np.zeros((4, 4, 4), np.uint8)
for row in range(4):
    for col in range(4):
        TEXELS[row, col] = (10 + 60 * col, 10 + 60 * row, 100 + 10 * (row * 4 + col), 255)

# 12 pixels across u (or v) from -1 to 2: pixel i samples texel coordinate i - 4 + 0.5, a texel centre.
COORDS = np.arange(12) - 4


def expected_index(mode: int) -> np.ndarray | None:
    """Texel index per pixel, worked from the D3D9 address-mode definitions (None marks the border)."""
    x = COORDS
    if mode == WRAP:
        return x % 4
    if mode == MIRROR:  # reflect at every edge: 0 1 2 3 3 2 1 0 0 1 ...
        t = x % 8
        return np.where(t < 4, t, 7 - t)
    if mode == CLAMP:
        return np.clip(x, 0, 3)
    if mode == MIRRORONCE:  # mirror once about 0, then clamp
        return np.clip(np.where(x < 0, -x - 1, x), 0, 3)
    return None


@pytest.mark.parametrize("mode", [WRAP, MIRROR, CLAMP, BORDER, MIRRORONCE])
@pytest.mark.parametrize("axis", ["u", "v"])
def test_address_modes_outside_the_unit_square(gpu, mode, axis):
    border = (51 / 255, 102 / 255, 153 / 255, 204 / 255)
    fs, varyings = sample_uv(sampler_var())
    if axis == "u":  # v = 0.375 reads texel row 1 with CLAMP on the other axis
        geom, size = geometry(quad(uv=((-1.0, 0.375), (2.0, 0.375)))), (12, 1)
        state = {"address_u": mode, "address_v": CLAMP}
    else:
        geom, size = geometry(quad(uv=((0.375, -1.0), (0.375, 2.0)))), (1, 12)
        state = {"address_u": CLAMP, "address_v": mode}
    samplers = {"tex": bound([TEXELS], border_color=border, **state)}
    image = gpu.render(frame(make_pass(fs, varyings), size, geom, samplers=samplers))
    line = image[0] if axis == "u" else image[:, 0]
    index = expected_index(mode)
    along = np.clip(COORDS, 0, 3) if index is None else index
    expected = TEXELS[1, along] if axis == "u" else TEXELS[along, 1]
    if index is None:  # BORDER: the border colour wherever the coordinate leaves the texture
        outside = (COORDS < 0) | (COORDS > 3)
        expected = np.where(outside[:, None], np.array([51, 102, 153, 204]), expected)
    np.testing.assert_array_equal(line, expected)


def test_modes_differ_so_the_address_test_can_fail():
    outcomes = {tuple(expected_index(m)) for m in (WRAP, MIRROR, CLAMP, MIRRORONCE)}
    assert len(outcomes) == 4


def test_bilinear_filtering_averages_neighbouring_texels(gpu):
    # two texels (0 and 200 red); sampling at u = 0.5 (between the texel centres 0.25 and 0.75) gives 100
    texels = np.array([[[0, 0, 0, 255], [200, 0, 0, 255]]], np.uint8)
    fs, varyings = sample_uv(sampler_var())
    geom = geometry(quad(uv=((0.5, 0.5), (0.5, 0.5))))
    samplers = {"tex": bound([texels], min_filter=LINEAR, mag_filter=LINEAR, address_u=CLAMP)}
    image = gpu.render(frame(make_pass(fs, varyings), (2, 2), geom, samplers=samplers))
    assert abs(int(image[0, 0, 0]) - 100) <= 1


# Mip chain with one colour per level: red, green, blue.
LEVELS = [np.tile(np.array(c, np.uint8), (n, n, 1)) for c, n in
          (((200, 0, 0, 255), 4), ((0, 200, 0, 255), 2), ((0, 0, 200, 255), 1))]


def lod_pass():
    s, uv, lod = sampler_var(), fragment_input("TEXCOORD0", FLOAT2), uniform_var("Lod", FLOAT)
    coord = Construct(FLOAT4, (Ref(uv), const(0.0), Ref(lod)))  # lod mode: the level in w
    return make_pass(fragment_program(Sample(s, coord, "lod"), inputs=[uv], uniforms=[lod], samplers=[s]),
                     {"TEXCOORD0": FLOAT2})


@pytest.mark.parametrize(("lod", "colour"), [(0.0, (200, 0, 0, 255)), (1.0, (0, 200, 0, 255)),
                                             (2.0, (0, 0, 200, 255))])
def test_every_mip_level_is_uploaded(gpu, lod, colour):
    samplers = {"tex": bound(LEVELS, mip_filter=POINT)}
    image = gpu.render(frame(lod_pass(), (2, 2), geometry(quad(uv=((0, 0), (1, 1)))),
                             uniforms={"Lod": np.float32(lod)}, samplers=samplers))
    assert tuple(image[0, 0]) == colour


def test_linear_mip_filtering_blends_two_levels(gpu):
    samplers = {"tex": bound(LEVELS, mip_filter=LINEAR)}
    image = gpu.render(frame(lod_pass(), (2, 2), geometry(quad(uv=((0, 0), (1, 1)))),
                             uniforms={"Lod": np.float32(0.5)}, samplers=samplers))
    assert np.abs(image[0, 0].astype(int) - (100, 100, 0, 255)).max() <= 1


def test_no_mip_filter_reads_level_zero_whatever_the_lod(gpu):
    samplers = {"tex": bound(LEVELS, mip_filter=0)}
    image = gpu.render(frame(lod_pass(), (2, 2), geometry(quad(uv=((0, 0), (1, 1)))),
                             uniforms={"Lod": np.float32(2.0)}, samplers=samplers))
    assert tuple(image[0, 0]) == (200, 0, 0, 255)


def test_a_mip_filter_over_a_single_level_still_samples_it(gpu):
    samplers = {"tex": bound(LEVELS[:1], mip_filter=POINT)}
    image = gpu.render(frame(lod_pass(), (2, 2), geometry(quad(uv=((0, 0), (1, 1)))),
                             uniforms={"Lod": np.float32(1.0)}, samplers=samplers))
    assert tuple(image[0, 0]) == (200, 0, 0, 255)


def plain_mip_frame(**state):
    # a 4x4 texture on 4x4 pixels: the implicit LOD is 0
    fs, varyings = sample_uv(sampler_var())
    return frame(make_pass(fs, varyings), (4, 4), geometry(quad(uv=((0, 0), (1, 1)))),
                 samplers={"tex": bound(LEVELS, **state)})


def test_implicit_lod_at_one_texel_per_pixel_is_level_zero(gpu):
    assert tuple(gpu.render(plain_mip_frame(mip_filter=POINT))[1, 1]) == (200, 0, 0, 255)


def test_max_mip_level_is_the_most_detailed_level_used(gpu):
    assert tuple(gpu.render(plain_mip_frame(mip_filter=POINT, max_mip_level=1))[1, 1]) == (0, 200, 0, 255)


def test_mip_lod_bias_shifts_the_level(gpu):
    assert tuple(gpu.render(plain_mip_frame(mip_filter=POINT, mip_lod_bias=2.0))[1, 1]) == (0, 0, 200, 255)
