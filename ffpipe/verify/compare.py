"""Compare a GPU image with the interpreter's: the numbers a verdict rests on.

Errors are measured per pixel and channel in 8-bit LSB. A pixel fails when a channel differs by more than
that pixel's bound (derived by the bounded interpreter, `raster.bounded`), or, with a flat threshold, by
more than the threshold. A failing pixel is an *edge* pixel when it lies within one pixel (8-neighbourhood)
of a coverage edge of either image, else *interior*. Interior errors are shading errors and always fail.
Edge errors and coverage mismatches are rasterization differences: they fail when the rasterizer model
claims exactness (llvmpipe), and only warn otherwise, as other drivers need not follow llvmpipe's rule.
Pixels marked ambiguous (a discard on its threshold) may differ in coverage.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

PASS, QUALITY_WARNING, FAIL = "pass", "quality_warning", "fail"
CHANNELS = ("r", "g", "b", "a")
DEFAULT_THRESHOLD = 4
DEFAULT_THRESHOLD_REASON = "a flat threshold: no per-pixel bounds were given"
# A pixel counts as "ambiguous, accepted" when it had several admissible choices and the GPU's value is
# further than this from the interpreter's (so the GPU evidently made another choice), yet within the bound.
AMBIGUOUS_GAP = 1


@dataclass
class Comparison:
    """The result of compare_images: summary numbers (to_dict) plus the per-pixel maps the report draws."""

    verdict: str
    size: tuple[int, int]  # (width, height)
    max_abs_diff: dict[str, int]
    mean_abs_diff: float
    histogram: list[int]  # histogram[k] = pixels whose largest channel |diff| is k LSB
    over_interior: int
    over_edge: int
    threshold: int
    threshold_reason: str
    psnr: float  # dB over RGBA; inf when the images are identical
    coverage_mismatch: dict[str, int] | None
    coverage_reason: str | None
    exact_coverage: bool
    reasons: list[str]
    pixel_diff: np.ndarray = field(repr=False)  # (H, W) uint8 largest channel |diff|
    over: np.ndarray = field(repr=False)  # (H, W) bool, pixel_diff > threshold
    edge: np.ndarray | None = field(repr=False)  # (H, W) bool edge zone, None when coverage is unknown
    coverage_gpu: np.ndarray | None = field(repr=False)
    coverage_interp: np.ndarray | None = field(repr=False)
    renderer: str | None = None
    rasterizer_model: str | None = None
    bound: np.ndarray | None = field(default=None, repr=False)  # (H, W, 4) LSB per pixel, None: flat threshold
    ambiguous: np.ndarray | None = field(default=None, repr=False)  # (H, W) bool: several admissible choices
    ambiguous_pixels: int = 0
    ambiguous_accepted: int = 0

    def to_dict(self) -> dict:
        """The JSON fields of a report (plain Python types; psnr is null for identical images). renderer and
        rasterizer_model appear only when the caller gave them, so they never mask a caller's meta."""
        out = {
            "verdict": self.verdict,
            "reasons": list(self.reasons),
            "size": list(self.size),
            "max_abs_diff": dict(self.max_abs_diff),
            "mean_abs_diff": self.mean_abs_diff,
            "histogram": list(self.histogram),
            "pixels_over_threshold": {"interior": self.over_interior, "edge": self.over_edge},
            "coverage_mismatch": None if self.coverage_mismatch is None else dict(self.coverage_mismatch),
            "coverage_reason": self.coverage_reason,
            "threshold": self.threshold,
            "threshold_reason": self.threshold_reason,
            "psnr": None if math.isinf(self.psnr) else self.psnr,
            "exact_coverage": self.exact_coverage,
            "bounds": "derived per pixel" if self.bound is not None else "flat threshold",
            "ambiguous_pixels": self.ambiguous_pixels,
            "ambiguous_accepted": self.ambiguous_accepted,
        }
        if self.renderer is not None:
            out["renderer"] = self.renderer
        if self.rasterizer_model is not None:
            out["rasterizer_model"] = self.rasterizer_model
        return out


def _neighbourhood_any(mask: np.ndarray) -> np.ndarray:
    """True where any pixel of the 3x3 neighbourhood (clipped at the image border) is True."""
    h, w = mask.shape
    padded = np.pad(mask, 1, mode="edge")
    out = np.zeros_like(mask)
    for dy in range(3):
        for dx in range(3):
            out |= padded[dy:dy + h, dx:dx + w]
    return out


def edge_zone(coverage: np.ndarray) -> np.ndarray:
    """Pixels whose 8-neighbourhood holds both covered and uncovered pixels: both sides of every edge."""
    return _neighbourhood_any(coverage) & _neighbourhood_any(~coverage)


def _as_rgba8(color: Sequence[float] | np.ndarray) -> np.ndarray:
    """A clear/background colour: uint8 arrays as given, floats in [0, 1] as round(c * 255)."""
    c = np.asarray(color)
    if c.dtype == np.uint8:
        return c.reshape(4)
    return np.rint(np.clip(c.astype(np.float64), 0.0, 1.0) * 255.0).astype(np.uint8).reshape(4)


def coverage_from_background(img: np.ndarray, background: Sequence[float] | np.ndarray) -> np.ndarray:
    """Covered = differs from the background colour in some channel (a guess: a drawn pixel may match)."""
    return np.any(img != _as_rgba8(background), axis=2)


def coverage_from_two_clears(img_a: np.ndarray, img_b: np.ndarray, clear_a: Sequence[float] | np.ndarray,
                             clear_b: Sequence[float] | np.ndarray) -> np.ndarray:
    """(H, W) bool covered mask from two renders of one frame cleared to two colours.

    A pixel is uncovered iff it shows clear colour A in the render cleared to A and clear colour B in the
    render cleared to B; a drawn pixel would have to match both clears by chance to be missed.
    """
    a, b = _as_rgba8(clear_a), _as_rgba8(clear_b)
    uncovered = np.all(img_a == a, axis=2) & np.all(img_b == b, axis=2)
    return ~uncovered


def _check_image(img: np.ndarray, what: str) -> np.ndarray:
    img = np.asarray(img)
    if img.ndim != 3 or img.shape[2] != 4 or img.dtype != np.uint8:
        raise ValueError(f"{what} must be an (H, W, 4) uint8 image, got {img.shape} {img.dtype}")
    return img


def compare_images(gpu: np.ndarray, interp: np.ndarray, threshold: int = DEFAULT_THRESHOLD,
                   coverage_gpu: np.ndarray | None = None, coverage_interp: np.ndarray | None = None,
                   background: Sequence[float] | np.ndarray | None = None, exact_coverage: bool = False,
                   threshold_reason: str | None = None, renderer: str | None = None,
                   rasterizer_model: str | None = None, bound: np.ndarray | None = None,
                   ambiguous: np.ndarray | None = None, drawn_interp: np.ndarray | None = None) -> Comparison:
    """Compare two RGBA8 images (row 0 = top) and give a verdict.

    Coverage masks (H, W) bool come from the caller (e.g. coverage_from_two_clears) or, failing that, are
    inferred from `background`; without either, coverage is unknown and every failing pixel counts as
    interior. `exact_coverage` (True for llvmpipe) makes edge errors and coverage mismatches fail.
    `bound` (H, W, 4) LSB replaces the flat threshold by a bound per pixel and channel (`threshold` then
    reports the largest bound); `ambiguous` (H, W) marks pixels with several admissible choices.
    `drawn_interp` (H, W) marks the pixels the interpreter wrote a fragment to: where blending or a colour
    write mask leaves such a pixel at the clear colour in both renders (in either image, within rounding),
    coverage read from two clears misses it; there a coverage difference is none when the value is within
    its bound.
    Verdict: pass = no pixel over its bound and no coverage mismatch; quality_warning = only edge
    pixels over it and/or mismatches inside the edge zone, without exact_coverage; fail otherwise.
    """
    gpu, interp = _check_image(gpu, "gpu image"), _check_image(interp, "interpreter image")
    if gpu.shape != interp.shape:
        raise ValueError(f"image sizes differ: gpu {gpu.shape[1]}x{gpu.shape[0]}, "
                         f"interpreter {interp.shape[1]}x{interp.shape[0]}")
    h, w = gpu.shape[:2]
    diff = np.abs(gpu.astype(np.int16) - interp.astype(np.int16)).astype(np.uint8)
    pixel_diff = diff.max(axis=2)
    if bound is not None:
        bound = np.asarray(bound, dtype=np.int32)
        if bound.shape != gpu.shape:
            raise ValueError(f"bound must be {gpu.shape}, got {bound.shape}")
        over = np.any(diff > bound, axis=2)
        threshold = int(bound.max())
    else:
        over = pixel_diff > threshold
    amb_pixels = amb_accepted = 0
    if ambiguous is not None:
        ambiguous = np.asarray(ambiguous, dtype=bool)
        amb_pixels = int(ambiguous.sum())
        amb_accepted = int((ambiguous & ~over & (pixel_diff > AMBIGUOUS_GAP)).sum())
    histogram = np.bincount(pixel_diff.ravel(), minlength=int(pixel_diff.max()) + 1).tolist()
    mse = float(np.mean(diff.astype(np.float64) ** 2))
    psnr = math.inf if mse == 0.0 else 10.0 * math.log10(255.0 ** 2 / mse)

    coverage_reason = None
    if coverage_gpu is None and coverage_interp is None and background is not None:
        coverage_gpu = coverage_from_background(gpu, background)
        coverage_interp = coverage_from_background(interp, background)
        coverage_reason = "inferred: pixels not equal to the background colour"
    elif coverage_gpu is None or coverage_interp is None:
        coverage_gpu = coverage_interp = None
        coverage_reason = "unknown: no coverage masks or background colour given"
    else:
        coverage_reason = "measured: masks given by the caller"

    edge = mismatch = None
    if coverage_gpu is not None:
        cg, ci = np.asarray(coverage_gpu, dtype=bool), np.asarray(coverage_interp, dtype=bool)
        if cg.shape != (h, w) or ci.shape != (h, w):
            raise ValueError(f"coverage masks must be ({h}, {w})")
        coverage_gpu, coverage_interp = cg, ci
        edge = edge_zone(cg) | edge_zone(ci)
        differs = cg != ci
        if ambiguous is not None:  # a fragment that may or may not be discarded: either coverage is admissible
            excused = differs & ambiguous
            amb_accepted += int((excused & ~(ambiguous & ~over & (pixel_diff > AMBIGUOUS_GAP))).sum())
            differs = differs & ~ambiguous
        if drawn_interp is not None:
            differs = differs & ~(np.asarray(drawn_interp, dtype=bool) & ~over)
        mismatch = {
            "pixels": int(differs.sum()),
            "gpu_only": int((differs & cg).sum()),
            "interp_only": int((differs & ci).sum()),
            "edge": int((differs & edge).sum()),
            "interior": int((differs & ~edge).sum()),
        }
    over_edge = int((over & edge).sum()) if edge is not None else 0
    over_interior = int(over.sum()) - over_edge

    verdict, reasons = _verdict(over_interior, over_edge, mismatch, exact_coverage, threshold,
                                coverage_reason, bound is not None, amb_accepted)
    return Comparison(
        verdict=verdict, size=(w, h),
        max_abs_diff={c: int(diff[..., k].max()) for k, c in enumerate(CHANNELS)},
        mean_abs_diff=float(diff.mean()), histogram=histogram,
        over_interior=over_interior, over_edge=over_edge, threshold=int(threshold),
        threshold_reason=threshold_reason or (
            "the largest per-pixel bound" if bound is not None else
            DEFAULT_THRESHOLD_REASON if threshold == DEFAULT_THRESHOLD else f"{threshold} LSB, set by the caller"),
        psnr=psnr, coverage_mismatch=mismatch, coverage_reason=coverage_reason,
        exact_coverage=exact_coverage, reasons=reasons, pixel_diff=pixel_diff, over=over, edge=edge,
        coverage_gpu=coverage_gpu, coverage_interp=coverage_interp, renderer=renderer,
        rasterizer_model=rasterizer_model, bound=bound, ambiguous=ambiguous, ambiguous_pixels=amb_pixels,
        ambiguous_accepted=amb_accepted,
    )


def _verdict(interior: int, edge: int, mismatch: dict[str, int] | None, exact: bool, threshold: int,
             coverage_reason: str, derived: bool = False, ambiguous_accepted: int = 0) -> tuple[str, list[str]]:
    """The verdict and the sentences that justify it, so the report explains itself."""
    reasons: list[str] = []
    limit = "their derived bound" if derived else f"{threshold} LSB"
    if interior:
        reasons.append(f"{interior} interior pixel(s) differ by more than {limit}")
    if edge:
        reasons.append(f"{edge} edge pixel(s) differ by more than {limit}")
    if ambiguous_accepted:
        reasons.append(f"{ambiguous_accepted} ambiguous pixel(s) accepted (the GPU made another admissible "
                       f"texel or level choice)")
    if mismatch is not None and mismatch["pixels"]:
        reasons.append(f"{mismatch['pixels']} pixel(s) covered by one image only "
                       f"({mismatch['edge']} at edges, {mismatch['interior']} elsewhere)")
    coverage_bad = mismatch is not None and mismatch["pixels"] > 0
    if not interior and not edge and not coverage_bad:
        reasons.append(f"every pixel within its derived bound (largest {threshold} LSB)" if derived
                       else f"every pixel within {threshold} LSB")
        reasons.append("coverage identical" if mismatch is not None else f"coverage {coverage_reason}")
        return PASS, reasons
    if mismatch is None:
        reasons.append(f"coverage {coverage_reason}, so every failing pixel counts as interior")
    if exact:
        if edge or (mismatch is not None and mismatch["edge"]):
            reasons.append("the rasterizer model claims exact coverage, so edge differences fail")
        return FAIL, reasons
    if interior or (mismatch is not None and mismatch["interior"]):
        return FAIL, reasons
    reasons.append("differences confined to coverage edges: tolerated for a driver other than llvmpipe")
    return QUALITY_WARNING, reasons
