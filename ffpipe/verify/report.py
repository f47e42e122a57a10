"""A verification report a reader can judge alone: the two images, an error mask, a captioned composite,
report.json, and the few lines the CLI prints.

Files are written into a hidden temporary folder inside the target and moved into place only once all of
them exist, so a failure never leaves a half-written report (and other files in the folder are untouched).
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from pathlib import Path

import numpy as np

from .compare import AMBIGUOUS_GAP, CHANNELS, Comparison
from .page import report_page

# Error mask colours (RGB), in the order they are painted (later wins).
MASK_EQUAL = (0, 0, 0)
MASK_WITHIN = (128, 128, 128)
MASK_OVER = (255, 0, 0)
MASK_GPU_ONLY = (0, 0, 255)
MASK_INTERP_ONLY = (255, 255, 0)
MASK_AMBIGUOUS = (0, 200, 0)
MASK_LEGEND = ("mask: black equal, grey within bound, green ambiguous and accepted (another admissible texel "
               "or level), red over bound, blue covered by GPU only, yellow covered by interpreter only")
REPORT_FILES = ("gpu.png", "interp.png", "error_mask.png", "compare.png", "report.json", "index.html")

PANEL_MIN = 256  # small renders are enlarged (nearest) to at least this many pixels across
FONT_SIZE = 15
MARGIN = 10


def error_mask(comparison: Comparison) -> np.ndarray:
    """(H, W, 3) uint8 mask in the MASK_* colours; coverage mismatches take precedence over colour."""
    d = comparison.pixel_diff
    mask = np.zeros((*d.shape, 3), dtype=np.uint8)
    mask[(d > 0) & ~comparison.over] = MASK_WITHIN
    if comparison.ambiguous is not None:
        mask[comparison.ambiguous & ~comparison.over & (d > AMBIGUOUS_GAP)] = MASK_AMBIGUOUS
    mask[comparison.over] = MASK_OVER
    if comparison.coverage_gpu is not None and comparison.coverage_interp is not None:
        cg, ci = comparison.coverage_gpu, comparison.coverage_interp
        amb = comparison.ambiguous if comparison.ambiguous is not None else np.zeros_like(cg)
        mask[cg & ~ci] = MASK_GPU_ONLY
        mask[ci & ~cg] = MASK_INTERP_ONLY
        mask[(cg != ci) & amb] = MASK_AMBIGUOUS  # a discard on its threshold: either coverage is admissible
    return mask


def _font(size: int = FONT_SIZE):
    from PIL import ImageFont

    try:
        return ImageFont.load_default(size=size)
    except TypeError:  # Pillow without FreeType: the fixed bitmap font
        return ImageFont.load_default()


def wrap_lines(draw, text: str, font, width: int) -> list[str]:
    """`text` broken at spaces (and at its newlines) into lines no wider than `width` pixels in `font`."""
    lines: list[str] = []
    for paragraph in text.split("\n"):
        line = ""
        for word in paragraph.split(" "):
            trial = f"{line} {word}" if line else word
            if line and draw.textlength(trial, font=font) > width:
                lines.append(line)
                line = word
            else:
                line = trial
        lines.append(line)
    return lines


def caption_lines(comparison: Comparison, meta: dict) -> list[str]:
    """What the composite says under its panels: verdict, per-channel max diff, threshold, renderer."""
    c = comparison
    diffs = "  ".join(f"{ch} {c.max_abs_diff[ch]}" for ch in CHANNELS)
    renderer = meta.get("renderer") or c.renderer or "unknown renderer"
    limit = f"largest bound {c.threshold} LSB" if c.bound is not None else f"threshold {c.threshold} LSB"
    return [
        f"{c.verdict.upper().replace('_', ' ')}   max |diff| {diffs}   {limit}",
        f"over {'bound' if c.bound is not None else 'threshold'}: {c.over_interior} interior, {c.over_edge} edge;  "
        f"ambiguous accepted: {c.ambiguous_accepted};  coverage mismatch: "
        + (str(c.coverage_mismatch["pixels"]) if c.coverage_mismatch is not None else "unknown"),
        f"renderer: {renderer}",
        MASK_LEGEND + ". Panels show RGB; alpha is compared too.",
    ]


def composite(comparison: Comparison, gpu_img: np.ndarray, interp_img: np.ndarray, meta: dict):
    """The side-by-side PIL image: GPU | interpreter | error mask, labelled, with the caption below."""
    from PIL import Image, ImageDraw

    h, w = gpu_img.shape[:2]
    scale = max(1, math.ceil(PANEL_MIN / max(h, w)))
    pw, ph = w * scale, h * scale
    panels = [gpu_img[..., :3], interp_img[..., :3], error_mask(comparison)]
    given = meta.get("labels")  # e.g. the two file names of `ffpipe compare`
    labels = [*given[:2], "error mask"] if isinstance(given, list | tuple) and len(given) >= 2 else \
        ["GPU", "interpreter", "error mask"]
    font = _font()
    line_h = FONT_SIZE + 5
    width = 3 * pw + 4 * MARGIN
    probe = ImageDraw.Draw(Image.new("RGB", (1, 1)))
    text_width = width - 2 * MARGIN
    lines = [ln for text in caption_lines(comparison, meta) for ln in wrap_lines(probe, text, font, text_width)]
    height = MARGIN + line_h + ph + MARGIN + len(lines) * line_h + MARGIN
    canvas = Image.new("RGB", (width, height), (255, 255, 255))
    draw = ImageDraw.Draw(canvas)
    for k, (panel, label) in enumerate(zip(panels, labels, strict=True)):
        x = MARGIN + k * (pw + MARGIN)
        draw.text((x, MARGIN), label, fill=(0, 0, 0), font=font)
        img = Image.fromarray(np.ascontiguousarray(panel), "RGB").resize((pw, ph), Image.Resampling.NEAREST)
        canvas.paste(img, (x, MARGIN + line_h))
    y = MARGIN + line_h + ph + MARGIN
    for ln in lines:
        draw.text((MARGIN, y), ln, fill=(0, 0, 0), font=font)
        y += line_h
    return canvas


def _jsonable(x):
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, Path):
        return str(x)
    raise TypeError(f"cannot write {type(x).__name__} to report.json")


def report_dict(comparison: Comparison, meta: dict) -> dict:
    """Comparison fields plus meta at the top level; a comparison field keeps its value unless it is None."""
    out = comparison.to_dict()
    for key, value in meta.items():
        if out.get(key) is None:
            out[key] = value
    return out


def write_report(directory: str | Path, comparison: Comparison, gpu_img: np.ndarray, interp_img: np.ndarray,
                 meta: dict | None = None) -> Path:
    """Write REPORT_FILES into `directory` (created if needed); returns the folder."""
    from PIL import Image

    meta = dict(meta or {})
    target = Path(directory)
    target.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=".ffpipe-report-", dir=target))
    try:
        Image.fromarray(np.ascontiguousarray(gpu_img), "RGBA").save(tmp / "gpu.png")
        Image.fromarray(np.ascontiguousarray(interp_img), "RGBA").save(tmp / "interp.png")
        Image.fromarray(error_mask(comparison), "RGB").save(tmp / "error_mask.png")
        composite(comparison, gpu_img, interp_img, meta).save(tmp / "compare.png")
        data = report_dict(comparison, meta)
        data["error_mask_legend"] = MASK_LEGEND
        (tmp / "report.json").write_text(json.dumps(data, indent=2, default=_jsonable) + "\n")
        (tmp / "index.html").write_text(report_page(comparison, gpu_img, interp_img, data))
        for name in REPORT_FILES:
            os.replace(tmp / name, target / name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return target


def _top_bins(histogram: list[int], n: int = 5) -> str:
    bins = sorted((k for k, count in enumerate(histogram) if count), key=lambda k: -histogram[k])[:n]
    return "  ".join(f"{k}:{histogram[k]}" for k in sorted(bins))


def summary_text(comparison: Comparison, meta: dict | None = None) -> str:
    """A few lines for the terminal: verdict, renderer, size, errors against the threshold and why."""
    c = comparison
    meta = meta or {}
    renderer = meta.get("renderer") or c.renderer or "unknown renderer"
    model = meta.get("rasterizer_model") or c.rasterizer_model
    w, h = c.size
    pixels = w * h
    lines = [
        f"verdict: {c.verdict.upper().replace('_', ' ')} ({'; '.join(c.reasons)})",
        f"renderer: {renderer}" + (f"; rasterizer model: {model}" if model else "")
        + (" (exact coverage expected)" if c.exact_coverage else ""),
        f"size: {w}x{h} ({pixels} pixels)",
        "max |diff| per channel: " + "  ".join(f"{ch} {c.max_abs_diff[ch]}" for ch in CHANNELS)
        + (f"  (bounds derived per pixel; {c.threshold_reason})" if c.bound is not None
           else f"  (threshold {c.threshold} LSB: {c.threshold_reason})"),
        f"histogram of largest channel |diff| (LSB:pixels, top bins): {_top_bins(c.histogram)}",
        f"pixels over {'their bound' if c.bound is not None else 'threshold'}: {c.over_interior} interior, "
        f"{c.over_edge} edge",
    ]
    if c.ambiguous is not None:
        lines.append(f"ambiguous pixels (more than one admissible texel or level): {c.ambiguous_pixels}, "
                     f"of which {c.ambiguous_accepted} accepted where the GPU chose another")
    if c.coverage_mismatch is None:
        lines.append(f"coverage mismatch: {c.coverage_reason}")
    else:
        m = c.coverage_mismatch
        lines.append(f"coverage mismatch: {m['pixels']} pixels (GPU only {m['gpu_only']}, interpreter only "
                     f"{m['interp_only']}; {m['edge']} at edges)")
    psnr = "inf (identical)" if math.isinf(c.psnr) else f"{c.psnr:.1f} dB"
    lines.append(f"mean |diff| {c.mean_abs_diff:.4f} LSB, PSNR {psnr} (summaries, not the criterion)")
    return "\n".join(lines)
