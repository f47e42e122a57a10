"""The output merger's fast paths against plain sequential references, and the sampler's derivative need."""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe.frame import TextureImage
from ffpipe.ir.module import RenderState, SamplerState
from ffpipe.raster.merge import Target, fragment_order, merge, to_bytes
from ffpipe.raster.sampler import Sampler, build_mips

SRCALPHA, INVSRCALPHA, LESS = 5, 6, 2
NONE, POINT, LINEAR = 0, 1, 2


def test_fragment_order_is_the_lexicographic_pixel_then_primitive_order():
    rng = np.random.default_rng(3)
    pixel = rng.integers(0, 50, 2000)
    in_order = np.sort(rng.integers(0, 300, 2000))
    shuffled = rng.integers(0, 300, 2000)
    for prim in (in_order, shuffled):
        assert np.array_equal(fragment_order(pixel, prim), np.lexsort((prim, pixel)))


def _sequential(width, height, pixel, depth, color, state):
    """One fragment at a time in submission order, the order a GPU guarantees."""
    target = Target(width, height, (0.0, 0.0, 0.0, 1.0))
    for p, d, c in zip(pixel, depth, color, strict=True):
        if state.z_enable and not d < target.depth[p]:
            continue
        if state.z_enable and state.z_write:
            target.depth[p] = d
        src = np.clip(c, 0, 1).astype(np.float32)
        if state.alpha_blend:  # src * a + dst * (1 - a)
            dst = target.color[p].astype(np.float32) / np.float32(255)
            src = src * src[3] + dst * (np.float32(1) - src[3])
        target.color[p] = np.rint(np.clip(src, 0, 1) * 255).astype(np.uint8)
    return target.color


@pytest.mark.parametrize("overlap", [False, True])
@pytest.mark.parametrize("state", [RenderState(z_func=LESS),
                                   RenderState(z_enable=False, alpha_blend=True, src_blend=SRCALPHA,
                                               dest_blend=INVSRCALPHA)])
def test_merge_resolves_fragments_like_one_at_a_time(overlap, state):
    rng = np.random.default_rng(5)
    n, width, height = 300, 20, 20
    pixel = rng.integers(0, width * height, n) if overlap else rng.permutation(width * height)[:n]
    prim = np.sort(rng.integers(0, 40, n))
    depth = rng.choice(np.array([0.25, 0.5, 0.75], np.float32), n)  # ties: the earlier primitive keeps it
    color = rng.uniform(-0.1, 1.1, (n, 4)).astype(np.float32)
    target = Target(width, height, (0.0, 0.0, 0.0, 1.0))
    merge(target, pixel, prim, depth, color, state)
    assert np.array_equal(target.color, _sequential(width, height, pixel, depth, color, state))


def test_to_bytes_rounds_half_to_even_and_reads_nan_as_zero():
    values = np.array([np.nan, np.inf, -np.inf, -0.5, 0.5 / 255, 1.5 / 255, 2.0, 1.0], np.float32)
    assert to_bytes(values).tolist() == [0, 255, 0, 0, 0, 2, 255, 255]


IMAGE = np.zeros((4, 4, 4), np.uint8)


@pytest.mark.parametrize("levels,state,needed", [
    ([IMAGE], SamplerState(min_filter=LINEAR, mag_filter=LINEAR, mip_filter=NONE), False),
    (build_mips(IMAGE), SamplerState(min_filter=LINEAR, mag_filter=LINEAR, mip_filter=NONE), False),
    (build_mips(IMAGE), SamplerState(min_filter=LINEAR, mag_filter=LINEAR, mip_filter=POINT), True),
    ([IMAGE], SamplerState(min_filter=LINEAR, mag_filter=LINEAR, mip_filter=LINEAR), False),  # one level
    ([IMAGE], SamplerState(min_filter=POINT, mag_filter=LINEAR), True),  # lambda picks the filter
])
def test_only_mip_selection_or_a_min_mag_switch_needs_derivatives(levels, state, needed):
    assert Sampler(TextureImage(levels), state).needs_derivatives is needed
