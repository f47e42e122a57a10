"""The output merger (its fast paths against plain sequential references, every depth function and blend factor
against hand values) and the sampler's derivative need."""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe.ffp.states import ENUMS
from ffpipe.frame import TextureImage
from ffpipe.ir.module import RenderState, SamplerState
from ffpipe.raster.merge import Target, blend, fragment_order, merge, to_bytes
from ffpipe.raster.sampler import Sampler, build_mips

CMP, BLEND, BLENDOP = ENUMS["CMP"], ENUMS["BLEND"], ENUMS["BLENDOP"]
SRCALPHA, INVSRCALPHA, LESS = BLEND["SRCALPHA"], BLEND["INVSRCALPHA"], CMP["LESS"]
NONE, POINT, LINEAR = ENUMS["TEXF"]["NONE"], ENUMS["TEXF"]["POINT"], ENUMS["TEXF"]["LINEAR"]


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


# Stored depth 0.5 everywhere; fragments at depth 0.25, 0.5, 0.75: which of the three pass, by hand.
@pytest.mark.parametrize("func,passes", [
    ("NEVER", [False, False, False]), ("LESS", [True, False, False]), ("EQUAL", [False, True, False]),
    ("LESSEQUAL", [True, True, False]), ("GREATER", [False, False, True]), ("NOTEQUAL", [True, False, True]),
    ("GREATEREQUAL", [False, True, True]), ("ALWAYS", [True, True, True]),
])
def test_each_depth_function_passes_the_fragments_it_names(func, passes):
    target = Target(3, 1, (0.0, 0.0, 0.0, 1.0))
    target.depth[:] = 0.5
    depth = np.array([0.25, 0.5, 0.75], np.float32)
    merge(target, np.arange(3), np.arange(3), depth, np.ones((3, 4), np.float32), RenderState(z_func=CMP[func]))
    assert (target.color[:, 0] == 255).tolist() == passes
    assert target.depth.tolist() == np.where(passes, depth, 0.5).tolist()  # written only where passed


SRC = (0.8, 0.4, 0.2, 0.25)
DST = (0.5, 0.6, 0.1, 0.4)
CONSTANT = (0.3, 0.6, 0.9, 0.5)


# Each factor worked by hand from SRC, DST and CONSTANT.
@pytest.mark.parametrize("factor,expected", [
    ("ZERO", (0, 0, 0, 0)), ("ONE", (1, 1, 1, 1)),
    ("SRCCOLOR", SRC), ("INVSRCCOLOR", (0.2, 0.6, 0.8, 0.75)),
    ("SRCALPHA", (0.25,) * 4), ("INVSRCALPHA", (0.75,) * 4),
    ("DESTALPHA", (0.4,) * 4), ("INVDESTALPHA", (0.6,) * 4),
    ("DESTCOLOR", DST), ("INVDESTCOLOR", (0.5, 0.4, 0.9, 0.6)),
    ("SRCALPHASAT", (0.25, 0.25, 0.25, 1)),  # min(src a, 1 - dst a) = min(0.25, 0.6), alpha 1
    ("BLENDFACTOR", CONSTANT), ("INVBLENDFACTOR", (0.7, 0.4, 0.1, 0.5)),
])
def test_each_blend_factor_against_hand_values(factor, expected):
    src, dst = np.array([SRC], np.float32), np.array([DST], np.float32)
    as_source = RenderState(alpha_blend=True, src_blend=BLEND[factor], dest_blend=BLEND["ZERO"],
                            blend_factor=CONSTANT)
    as_dest = RenderState(alpha_blend=True, src_blend=BLEND["ZERO"], dest_blend=BLEND[factor],
                          blend_factor=CONSTANT)
    np.testing.assert_allclose(blend(src, dst, as_source)[0], np.multiply(SRC, expected), atol=1e-6)
    np.testing.assert_allclose(blend(src, dst, as_dest)[0], np.multiply(DST, expected), atol=1e-6)


@pytest.mark.parametrize("factor,src_weight", [("BOTHSRCALPHA", 0.25), ("BOTHINVSRCALPHA", 0.75)])
def test_both_alpha_factors_override_the_destination_factor(factor, src_weight):
    # src * w + dst * (1 - w) whatever DestBlend says (ONE here).
    state = RenderState(alpha_blend=True, src_blend=BLEND[factor], dest_blend=BLEND["ONE"])
    got = blend(np.array([SRC], np.float32), np.array([DST], np.float32), state)[0]
    np.testing.assert_allclose(got, np.multiply(SRC, src_weight) + np.multiply(DST, 1 - src_weight), atol=1e-6)


@pytest.mark.parametrize("op,expected", [
    ("ADD", (1.3, 1.0, 0.3, 0.65)), ("SUBTRACT", (0.3, -0.2, 0.1, -0.15)),
    ("REVSUBTRACT", (-0.3, 0.2, -0.1, 0.15)), ("MIN", (0.5, 0.4, 0.1, 0.25)), ("MAX", (0.8, 0.6, 0.2, 0.4)),
])
def test_blend_ops_combine_source_and_destination(op, expected):
    state = RenderState(alpha_blend=True, src_blend=BLEND["ONE"], dest_blend=BLEND["ONE"], blend_op=BLENDOP[op])
    got = blend(np.array([SRC], np.float32), np.array([DST], np.float32), state)[0]
    np.testing.assert_allclose(got, expected, atol=1e-6)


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
