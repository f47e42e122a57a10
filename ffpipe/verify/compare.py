"""Compare a GPU image with the interpreter's: the numbers a verdict rests on (spec.md section 6).

Errors are measured per pixel as the largest |difference| over R, G, B, A in 8-bit LSB. A pixel over the
threshold is an *edge* pixel when it lies within one pixel (8-neighbourhood) of a coverage edge of either
image, else *interior*. Interior errors are shading errors and always fail. Edge errors and coverage
mismatches are rasterization differences: they fail when the rasterizer model claims exactness (llvmpipe),
and only warn otherwise, as other drivers need not follow llvmpipe's rule.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

PASS, QUALITY_WARNING, FAIL = "pass", "quality_warning", "fail"
CHANNELS = ("r", "g", "b", "a")
DEFAULT_THRESHOLD = 4
DEFAULT_THRESHOLD_REASON = ("bilinear RGBA8 filtering and perspective-correct varyings differ by up "
                            "to 1 LSB on llvmpipe, and MODULATE4X multiplies a texel error by 4 "
                            "(spec.md section 6)")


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
                   rasterizer_model: str | None = None) -> Comparison:
    """Compare two RGBA8 images (row 0 = top) and give a verdict.

    Coverage masks (H, W) bool come from the caller (e.g. coverage_from_two_clears) or, failing that, are
    inferred from `background`; without either, coverage is unknown and every failing pixel counts as
    interior. `exact_coverage` (True for llvmpipe) makes edge errors and coverage mismatches fail.
    Verdict: pass = no pixel over the threshold and no coverage mismatch; quality_warning = only edge
    pixels over it and/or mismatches inside the edge zone, without exact_coverage; fail otherwise.
    """
    gpu, interp = _check_image(gpu, "gpu image"), _check_image(interp, "interpreter image")
    if gpu.shape != interp.shape:
        raise ValueError(f"image sizes differ: gpu {gpu.shape[1]}x{gpu.shape[0]}, "
                         f"interpreter {interp.shape[1]}x{interp.shape[0]}")
    h, w = gpu.shape[:2]
    diff = np.abs(gpu.astype(np.int16) - interp.astype(np.int16)).astype(np.uint8)
    pixel_diff = diff.max(axis=2)
    over = pixel_diff > threshold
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
        mismatch = {
            "pixels": int(differs.sum()),
            "gpu_only": int((cg & ~ci).sum()),
            "interp_only": int((ci & ~cg).sum()),
            "edge": int((differs & edge).sum()),
            "interior": int((differs & ~edge).sum()),
        }
    over_edge = int((over & edge).sum()) if edge is not None else 0
    over_interior = int(over.sum()) - over_edge

    verdict, reasons = _verdict(over_interior, over_edge, mismatch, exact_coverage, threshold,
                                coverage_reason)
    return Comparison(
        verdict=verdict, size=(w, h),
        max_abs_diff={c: int(diff[..., k].max()) for k, c in enumerate(CHANNELS)},
        mean_abs_diff=float(diff.mean()), histogram=histogram,
        over_interior=over_interior, over_edge=over_edge, threshold=int(threshold),
        threshold_reason=threshold_reason or (DEFAULT_THRESHOLD_REASON if threshold == DEFAULT_THRESHOLD
                                              else f"{threshold} LSB, set by the caller"),
        psnr=psnr, coverage_mismatch=mismatch, coverage_reason=coverage_reason,
        exact_coverage=exact_coverage, reasons=reasons, pixel_diff=pixel_diff, over=over, edge=edge,
        coverage_gpu=coverage_gpu, coverage_interp=coverage_interp, renderer=renderer,
        rasterizer_model=rasterizer_model,
    )


def _verdict(interior: int, edge: int, mismatch: dict[str, int] | None, exact: bool, threshold: int,
             coverage_reason: str) -> tuple[str, list[str]]:
    """The verdict and the sentences that justify it, so the report explains itself."""
    reasons: list[str] = []
    if interior:
        reasons.append(f"{interior} interior pixel(s) differ by more than {threshold} LSB")
    if edge:
        reasons.append(f"{edge} edge pixel(s) differ by more than {threshold} LSB")
    if mismatch is not None and mismatch["pixels"]:
        reasons.append(f"{mismatch['pixels']} pixel(s) covered by one image only "
                       f"({mismatch['edge']} at edges, {mismatch['interior']} elsewhere)")
    coverage_bad = mismatch is not None and mismatch["pixels"] > 0
    if not interior and not edge and not coverage_bad:
        reasons.append(f"every pixel within {threshold} LSB")
        reasons.append("coverage identical" if mismatch is not None else f"coverage {coverage_reason}")
        return PASS, reasons
    if mismatch is None:
        reasons.append(f"coverage {coverage_reason}, so every failing pixel counts as interior")
    if exact:
        reasons.append("the rasterizer model claims exact coverage, so edge differences fail")
        return FAIL, reasons
    if interior or (mismatch is not None and mismatch["interior"]):
        return FAIL, reasons
    reasons.append("differences confined to coverage edges: tolerated for a driver other than llvmpipe")
    return QUALITY_WARNING, reasons
