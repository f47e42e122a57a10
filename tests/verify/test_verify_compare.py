"""compare_images on synthetic images whose every number is worked out by hand."""

import math

import numpy as np
import pytest

from ffpipe.verify.compare import compare_images, coverage_from_two_clears, edge_zone

BG = (0, 0, 0, 255)
FG = (100, 150, 200, 255)


def _square(size=12, lo=3, hi=9):
    """An opaque square [lo, hi) x [lo, hi) of FG on an opaque black background."""
    img = np.zeros((size, size, 4), dtype=np.uint8)
    img[...] = BG
    img[lo:hi, lo:hi] = FG
    cov = np.zeros((size, size), dtype=bool)
    cov[lo:hi, lo:hi] = True
    return img, cov


def test_identical_images_pass_with_infinite_psnr():
    img, cov = _square()
    c = compare_images(img, img.copy(), coverage_gpu=cov, coverage_interp=cov)
    assert c.verdict == "pass"
    assert c.histogram == [144]
    assert c.max_abs_diff == {"r": 0, "g": 0, "b": 0, "a": 0}
    assert math.isinf(c.psnr) and c.to_dict()["psnr"] is None
    assert c.coverage_mismatch["pixels"] == 0


def test_interior_pixel_off_by_ten_fails_and_is_counted_interior():
    img, cov = _square()
    other = img.copy()
    other[5, 6, 0] += 10  # row 5, column 6: all 8 neighbours are inside the square
    c = compare_images(other, img, coverage_gpu=cov, coverage_interp=cov)
    assert c.verdict == "fail"
    assert (c.over_interior, c.over_edge) == (1, 0)
    assert c.over[5, 6] and c.over.sum() == 1
    assert c.max_abs_diff == {"r": 10, "g": 0, "b": 0, "a": 0}
    assert c.histogram[0] == 143 and c.histogram[10] == 1 and sum(c.histogram) == 144
    # mean over 12*12*4 channel values; PSNR from MSE = 100 / 576
    assert c.mean_abs_diff == pytest.approx(10 / 576)
    assert c.psnr == pytest.approx(10 * math.log10(255 ** 2 / (100 / 576)))


def test_edge_only_difference_warns_unless_coverage_must_be_exact():
    img, cov = _square()
    other = img.copy()
    other[3, 5, 1] -= 20  # top row of the square: next to uncovered pixels
    loose = compare_images(other, img, coverage_gpu=cov, coverage_interp=cov, exact_coverage=False)
    assert (loose.over_interior, loose.over_edge) == (0, 1)
    assert loose.verdict == "quality_warning"
    exact = compare_images(other, img, coverage_gpu=cov, coverage_interp=cov, exact_coverage=True)
    assert exact.verdict == "fail"


def test_difference_within_threshold_passes():
    img, cov = _square()
    other = img.copy()
    other[5, 5, :3] += 4  # exactly the threshold: not over it
    c = compare_images(other, img, threshold=4, coverage_gpu=cov, coverage_interp=cov)
    assert c.verdict == "pass" and c.histogram == [143, 0, 0, 0, 1]


def test_coverage_mismatch_at_an_edge_is_counted_and_classified():
    gpu, cov_g = _square()
    interp, cov_i = _square()
    interp[2, 5] = FG  # interpreter covers one more pixel, just above the top edge
    cov_i[2, 5] = True
    c = compare_images(gpu, interp, coverage_gpu=cov_g, coverage_interp=cov_i)
    assert c.coverage_mismatch == {"pixels": 1, "gpu_only": 0, "interp_only": 1, "edge": 1, "interior": 0}
    assert c.verdict == "quality_warning"
    assert compare_images(gpu, interp, coverage_gpu=cov_g, coverage_interp=cov_i,
                          exact_coverage=True).verdict == "fail"


def test_coverage_hole_away_from_edges_fails_even_for_other_drivers():
    gpu, cov_g = _square(size=20, lo=2, hi=18)
    interp, cov_i = gpu.copy(), cov_g.copy()
    interp[9:12, 9:12] = BG  # a 3x3 hole: its centre is more than one pixel from either image's edges
    cov_i[9:12, 9:12] = False
    c = compare_images(gpu, interp, coverage_gpu=cov_g, coverage_interp=cov_i)
    assert c.coverage_mismatch["pixels"] == 9 and c.coverage_mismatch["gpu_only"] == 9
    assert c.coverage_mismatch["interior"] == 1
    assert c.verdict == "fail"


def test_histogram_counts_the_largest_channel_difference_per_pixel():
    a = np.zeros((2, 4, 4), dtype=np.uint8)
    b = a.copy()
    b[0, 0] = (1, 0, 0, 0)
    b[0, 1] = (0, 1, 1, 0)
    b[0, 2] = (0, 0, 0, 1)
    b[0, 3] = (2, 1, 0, 0)
    b[1, 0] = (0, 7, 3, 0)
    c = compare_images(a, b, threshold=255)
    assert c.histogram == [3, 3, 1, 0, 0, 0, 0, 1]
    assert c.max_abs_diff == {"r": 2, "g": 7, "b": 3, "a": 1}
    assert c.verdict == "pass"


def test_unknown_coverage_counts_every_failure_as_interior():
    img, _ = _square()
    other = img.copy()
    other[3, 5, 1] -= 20
    c = compare_images(other, img)
    assert c.coverage_mismatch is None and "unknown" in c.coverage_reason
    assert (c.over_interior, c.over_edge) == (1, 0) and c.verdict == "fail"


def test_background_infers_coverage():
    gpu, _ = _square()
    interp, _ = _square()
    interp[2, 5] = FG
    c = compare_images(gpu, interp, background=(0.0, 0.0, 0.0, 1.0))
    assert c.coverage_mismatch["interp_only"] == 1 and "background" in c.coverage_reason


def test_two_clears_tell_a_pixel_drawn_in_the_clear_colour_from_an_uncovered_one():
    red, blue = (255, 0, 0, 255), (0, 0, 255, 255)
    a = np.zeros((1, 3, 4), dtype=np.uint8)
    b = a.copy()
    a[0, :] = red
    b[0, :] = blue
    b[0, 1] = red  # pixel 1 is drawn red: equals clear A in render A, but not clear B in render B
    a[0, 2] = (9, 9, 9, 255)
    b[0, 2] = (9, 9, 9, 255)
    cov = coverage_from_two_clears(a, b, (1.0, 0.0, 0.0, 1.0), np.array(blue, dtype=np.uint8))
    assert cov.tolist() == [[False, True, True]]


def test_edge_zone_is_both_sides_of_a_coverage_edge():
    cov = np.zeros((1, 6), dtype=bool)
    cov[0, 3:] = True
    assert edge_zone(cov).tolist() == [[False, False, True, True, False, False]]


def test_to_dict_has_the_report_fields():
    img, cov = _square()
    d = compare_images(img, img, coverage_gpu=cov, coverage_interp=cov, renderer="llvmpipe",
                       rasterizer_model="llvmpipe rule").to_dict()
    for key in ("verdict", "size", "max_abs_diff", "mean_abs_diff", "histogram", "pixels_over_threshold",
                "coverage_mismatch", "threshold", "threshold_reason", "psnr", "renderer", "rasterizer_model"):
        assert key in d
    assert d["size"] == [12, 12] and d["pixels_over_threshold"] == {"interior": 0, "edge": 0}
