"""Bounds of texture reads: POINT ambiguity on a texel edge, the linear filter's own bound, worked by hand."""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe.ffp.states import ENUMS
from ffpipe.frame import TextureImage
from ffpipe.ir.module import SamplerState
from ffpipe.raster.sampler import Sampler
from ffpipe.raster.sampler_bounds import LERP_LSB, WEIGHT_STEP, sample_bounded

TEXF, TADDRESS = ENUMS["TEXF"], ENUMS["TADDRESS"]
ULP = 2.0 ** -23
# A 4x1 texture, red = 10, 20, 30, 40 in texels 0..3.
ROW = np.array([[[10, 0, 0, 255], [20, 0, 0, 255], [30, 0, 0, 255], [40, 0, 0, 255]]], np.uint8)


def _sampler(filt):
    return Sampler(TextureImage([ROW]), SamplerState(min_filter=filt, mag_filter=filt, address_u=TADDRESS["CLAMP"],
                                                     address_v=TADDRESS["CLAMP"]))


def _read(filt, u, e):
    coord = np.array([[u, 0.5]], np.float32)
    err = np.array([[e, 0.0]], np.float32)
    return sample_bounded(_sampler(filt), coord, err, "plain", False)


def test_point_on_a_texel_edge_admits_both_texels():
    # u = 0.5 on a 4-texel row is 2.0 texels: floor gives texel 2 (30), but u - e gives texel 1 (20).
    value, from_coord, own, amb = _read(TEXF["POINT"], 0.5, 1e-6)
    assert round(float(value[0, 0]) * 255) == 30
    assert amb.tolist() == [True]
    assert from_coord[0] == pytest.approx(10 / 255, rel=1e-6)  # |20 - 30| / 255
    assert own[0] == 0.0


def test_point_at_a_texel_centre_is_exact():
    # u = 0.375 is 1.5 texels: texel 1 whatever the coordinate's 1e-6.
    value, from_coord, own, amb = _read(TEXF["POINT"], 0.375, 1e-6)
    assert round(float(value[0, 0]) * 255) == 20
    assert (amb[0], from_coord[0], own[0]) == (False, 0.0, 0.0)


def test_linear_filter_bound():
    # u = 0.3125 is 1.25 texels; minus the half texel, s = 0.75: taps 0 and 1 (10, 20), slope 10/255 per texel.
    # Its own bound: 2 * 2**-8 of the slope (coordinate and weight with 8 fractional bits) + 2 LSB of lerps.
    # The coordinate's 0.001 is 0.004 texels (plus 4 ULP of 1.25): times the slope. v = 0.5 is 0.5 texels,
    # exactly a texel centre: its 4 ULP of 0.5 reach past it, where the bound assumes the steepest slope, 1.
    value, from_coord, own, amb = _read(TEXF["LINEAR"], 0.3125, 0.001)
    assert float(value[0, 0]) * 255 == pytest.approx(0.25 * 10 + 0.75 * 20, abs=1e-4)
    assert own[0] == pytest.approx(2 * WEIGHT_STEP * 10 / 255 + LERP_LSB, rel=1e-6)
    assert from_coord[0] == pytest.approx((0.004 + 4 * ULP * 1.25) * 10 / 255 + 4 * ULP * 0.5, rel=1e-4)
    assert not amb[0]
