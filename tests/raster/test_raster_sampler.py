"""The sampler alone: address modes, POINT vs LINEAR, mip selection and the mip chain, against hand blends."""

from __future__ import annotations

import numpy as np
import pytest
from raster_kit import solid_mips

from ffpipe.ffp.states import ENUMS
from ffpipe.frame import BoundSampler, TextureImage
from ffpipe.ir.module import SamplerState
from ffpipe.raster.sampler import Sampler, build_mips, fast_log2, make_sample_fn

TADDRESS, TEXF = ENUMS["TADDRESS"], ENUMS["TEXF"]
WRAP, MIRROR, CLAMP, BORDER, MIRRORONCE = (TADDRESS[k] for k in ("WRAP", "MIRROR", "CLAMP", "BORDER", "MIRRORONCE"))
NONE, POINT, LINEAR = TEXF["NONE"], TEXF["POINT"], TEXF["LINEAR"]
BORDER_COLOR = (0.0, 0.0, 1.0, 0.5)

# A 4x1 texture: texel i has red = 10 * (i + 1) (10, 20, 30, 40); green marks row, alpha 255.
ROW = np.array([[[10, 0, 0, 255], [20, 0, 0, 255], [30, 0, 0, 255], [40, 0, 0, 255]]], np.uint8)


def sample(coords, address=WRAP, filt=POINT, image=ROW, mode="plain", **state):
    s = Sampler(TextureImage([image]), SamplerState(min_filter=filt, mag_filter=filt, address_u=address,
                                                    address_v=address, border_color=BORDER_COLOR, **state))
    return s.sample(np.asarray(coords, np.float32).reshape(-1, 2 if mode == "plain" else 4), mode)


def red(coords, **kw):
    return np.round(sample(coords, **kw)[:, 0] * 255, 3).tolist()


# u values outside [0, 1] and the texel index floor(4u) each lands on:
#   1.1 -> 4, -0.1 -> -1, -1.3 -> -6, 1.6 -> 6
U = [(1.1, 0.5), (-0.1, 0.5), (-1.3, 0.5), (1.6, 0.5)]


@pytest.mark.parametrize("mode,expected", [
    (WRAP, [10, 40, 30, 30]),        # index mod 4: 0, 3, 2, 2
    (MIRROR, [40, 10, 30, 20]),      # mod 8, folded: 4 -> 3, -1 -> 0, -6 -> 2, 6 -> 1
    (CLAMP, [40, 10, 10, 40]),
    (MIRRORONCE, [40, 10, 40, 40]),  # |.| about 0 then clamp: -1 -> 0, -6 -> 5 -> 3
])
def test_point_sampling_address_modes_outside_the_unit_square(mode, expected):
    assert red(U, address=mode) == expected


def test_border_taps_read_the_border_colour():
    got = sample(U + [(0.3, 0.5)], address=BORDER)
    assert np.allclose(got[:4], np.array(BORDER_COLOR, np.float32))
    assert np.round(got[4, 0] * 255) == 20  # inside: texel 1


def test_point_vs_linear_inside_the_texture():
    # u = 0.3: 4u - 0.5 = 0.7 -> taps 0 and 1 with weight 0.7: 0.3 * 10 + 0.7 * 20 = 17; POINT: floor(1.2) = 1
    assert red([(0.3, 0.5)], filt=POINT) == [20]
    assert red([(0.3, 0.5)], filt=LINEAR, address=CLAMP) == [pytest.approx(17.0, abs=1e-3)]


@pytest.mark.parametrize("mode,expected", [
    # u = 0: 4u - 0.5 = -0.5 -> taps -1 and 0, weight 0.5 each.
    (WRAP, 0.5 * 40 + 0.5 * 10),      # tap -1 wraps to texel 3
    (MIRROR, 10.0),                   # -1 mirrors to 0
    (CLAMP, 10.0),
    (MIRRORONCE, 10.0),
])
def test_linear_taps_are_addressed_separately_at_the_edge(mode, expected):
    assert red([(0.0, 0.5)], filt=LINEAR, address=mode) == [pytest.approx(expected, abs=1e-3)]


def test_linear_border_blends_with_the_border_colour():
    # u = 0, v = 0.5 on a 1-row image: the v taps are rows 0 and 1, weight 0 for row 1 (v*1 - 0.5 = 0).
    got = sample([(0.0, 0.5)], filt=LINEAR, address=BORDER)[0]
    texel0 = np.array([10, 0, 0, 255]) / 255
    np.testing.assert_allclose(got, 0.5 * texel0 + 0.5 * np.array(BORDER_COLOR), atol=1e-6)


def test_linear_wrap_far_outside_blends_the_wrapped_neighbours():
    # u = -1.3: 4u - 0.5 = -5.7: x0 = -6 (texel 2), x1 = -5 (texel 3), weight frac = 0.3: 0.7*30 + 0.3*40 = 33
    assert red([(-1.3, 0.5)], filt=LINEAR, address=WRAP) == [pytest.approx(33.0, abs=1e-3)]


def test_two_dimensional_bilinear_weights():
    img = np.array([[[0, 0, 0, 255], [100, 0, 0, 255]], [[200, 0, 0, 255], [40, 0, 0, 255]]], np.uint8)
    # (u, v) = (0.5, 0.5) on 2x2: x = 0.5, y = 0.5 -> equal weights: (0 + 100 + 200 + 40) / 4 = 85
    assert red([(0.5, 0.5)], filt=LINEAR, address=CLAMP, image=img) == [pytest.approx(85.0, abs=1e-3)]
    # (0.375, 0.625): x = 0.25, y = 0.75: top 0.75*0 + 0.25*100 = 25, bottom 0.75*200 + 0.25*40 = 160;
    # 0.25 * 25 + 0.75 * 160 = 126.25; (0, 0) is the top-left texel of the stored image.
    assert red([(0.375, 0.625)], filt=LINEAR, address=CLAMP, image=img) == [pytest.approx(126.25, abs=1e-3)]


def test_proj_mode_divides_by_w():
    assert red([(0.6, 1.0, 0.0, 2.0)], mode="proj") == [20]  # (0.3, 0.5)


def test_unbound_sampler_reads_opaque_black():
    fn = make_sample_fn(BoundSampler(None, SamplerState()), quads=True)
    assert fn(np.zeros((4, 2), np.float32), "plain").tolist() == [[0, 0, 0, 1]] * 4


# ----------------------------------------------------------------- mipmaps


def _quad_coords(step_texels, size=16):
    """One 2x2 quad whose uv steps `step_texels` texels per pixel in x and half that in y."""
    d = step_texels / size
    return np.array([[0.1, 0.1], [0.1 + d, 0.1], [0.1, 0.1 + d / 2], [0.1 + d, 0.1 + d / 2]], np.float32)


def mip_red(step, mip=POINT, mode="plain", w=0.0, **state):
    fn = make_sample_fn(BoundSampler(solid_mips(16), SamplerState(mip_filter=mip, **state)), quads=True)
    coords = _quad_coords(step)
    if mode != "plain":
        coords = np.column_stack([coords, np.zeros(4), np.full(4, w)]).astype(np.float32)
    return np.round(fn(coords, mode)[:, 0] * 255, 3).tolist()


def test_mip_level_from_the_longer_derivative():
    # rho = max(|d/dx| * 16, |d/dy| * 16) = step: lambda = log2(step)
    assert mip_red(1.0) == [10] * 4      # lambda 0 -> level 0
    assert mip_red(4.0) == [30] * 4      # lambda 2 -> level 2
    assert mip_red(64.0) == [50] * 4     # lambda 6 clamps to the last level, 4 (1x1)


def test_point_mip_rounds_and_linear_mip_blends():
    # lambda = log2(2.828) = 1.5: POINT picks level 1 (GL rounds .5 down), LINEAR halfway between 20 and 30.
    step = 2 ** 1.5
    assert mip_red(step, mip=POINT) == [20] * 4
    assert mip_red(step, mip=LINEAR) == [pytest.approx(25.0, abs=0.01)] * 4
    # lambda = log2(3.4) = 1.77: POINT -> level 2
    assert mip_red(3.4, mip=POINT) == [30] * 4


def test_trilinear_weight_uses_llvmpipes_piecewise_linear_log2():
    # rho^2 = 12 = 1.5 * 2^3: fast_log2 = 3 + 0.5 = 3.5, lambda = 1.75 (the exact log2 would give 1.792):
    # levels 1 and 2 blended 0.25 / 0.75: 0.25 * 20 + 0.75 * 30 = 27.5
    assert mip_red(np.sqrt(12.0), mip=LINEAR) == [pytest.approx(27.5, abs=0.01)] * 4
    assert fast_log2(np.array([1.0, 8.0, 12.0, 0.75], np.float32)).tolist() == [0.0, 3.0, 3.5, -0.5]


def test_lod_bias_state_bias_mode_and_explicit_lod():
    assert mip_red(4.0, mip_lod_bias=-1.0) == [20] * 4
    assert mip_red(4.0, mode="bias", w=1.0) == [40] * 4
    assert mip_red(4.0, mode="lod", w=3.0) == [40] * 4  # explicit level 3, derivatives ignored


def test_max_mip_level_and_no_mip_filter():
    assert mip_red(1.0, max_mip_level=2) == [30] * 4   # the largest level allowed is 2
    assert mip_red(16.0, mip=NONE) == [10] * 4              # MipFilter NONE: level 0 whatever the footprint


def test_min_and_mag_filters_switch_on_lambda():
    # A 2x1 texture 0 / 200; at u = 0.5 bilinear gives 100, point gives texel 1 (200).
    img = np.array([[[0, 0, 0, 255], [200, 0, 0, 255]]], np.uint8)
    state = SamplerState(min_filter=POINT, mag_filter=LINEAR, address_u=CLAMP, address_v=CLAMP)
    fn = make_sample_fn(BoundSampler(TextureImage([img]), state), quads=True)
    base = np.array([[0.5, 0.5]] * 4, np.float32)
    magnified = base + np.array([[0, 0], [0.1, 0], [0, 0.1], [0.1, 0.1]], np.float32)  # 0.2 texel/px
    minified = base + np.array([[0, 0], [2, 0], [0, 2], [2, 2]], np.float32)  # 4 texels/px
    assert np.round(fn(magnified, "plain")[0, 0] * 255) == 100
    assert np.round(fn(minified, "plain")[0, 0] * 255) == 200


def test_build_mips_box_filters_and_rounds():
    level0 = np.zeros((4, 4, 4), np.uint8)
    level0[..., 0] = [[0, 1, 2, 3], [4, 5, 6, 7], [8, 9, 10, 11], [12, 13, 14, 15]]
    level0[..., 3] = 255
    levels = build_mips(level0)
    assert [lv.shape for lv in levels] == [(4, 4, 4), (2, 2, 4), (1, 1, 4)]
    # (0+1+4+5+2)//4 = 3, (2+3+6+7+2)//4 = 5, (8+9+12+13+2)//4 = 11, (10+11+14+15+2)//4 = 13
    assert levels[1][..., 0].tolist() == [[3, 5], [11, 13]]
    assert levels[2][..., 0].tolist() == [[8]]  # (3+5+11+13+2)//4
    assert levels[1][..., 3].tolist() == [[255, 255], [255, 255]]


def test_build_mips_of_a_non_square_image_runs_down_to_one_texel():
    level0 = np.zeros((1, 4, 4), np.uint8)
    level0[0, :, 0] = [10, 20, 31, 40]
    levels = build_mips(level0)
    assert [lv.shape[:2] for lv in levels] == [(1, 4), (1, 2), (1, 1)]
    assert levels[1][0, :, 0].tolist() == [15, 36]  # (10+20+1)//2 = 15 (half up), (31+40+1)//2 = 36 (35.5)
    assert levels[2][0, :, 0].tolist() == [26]  # (15+36+1)//2 = 26 (25.5)
