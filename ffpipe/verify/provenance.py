"""Say in words what sets a render's error bounds: the statement where the largest bound's error entered, and
the one that amplified it the most (labels from the bounded interpreter, `raster.bounded`)."""

from __future__ import annotations

import numpy as np

from ..raster.bounded import BoundedImage
from .compare import CHANNELS

ROUNDING_ONLY = "every pixel's bound is the 1 LSB of the final 8-bit rounding"


def _label(bimg: BoundedImage, k: int) -> str:
    return bimg.labels.texts[k] if 0 <= k < len(bimg.labels.texts) else "an unlabelled source"


def largest_bound(bimg: BoundedImage) -> dict:
    """The pixel and channel with the largest bound, and what set it, as plain data (report.json)."""
    b = bimg.bound
    y, x, c = (int(i) for i in np.unravel_index(int(np.argmax(b)), b.shape))
    src, amp = int(bimg.src[y, x, c]), int(bimg.amp[y, x, c])
    return {"lsb": int(b[y, x, c]), "pixel": [x, y], "channel": CHANNELS[c],
            "source": _label(bimg, src) if src >= 0 else None,
            "amplifier": _label(bimg, amp) if amp >= 0 else None,
            "gain": float(bimg.gain[y, x, c]) if amp >= 0 else None,
            "ambiguous": bool(bimg.ambiguous[y, x])}


def explain(bimg: BoundedImage) -> str:
    """One sentence: the largest bound, where its error entered and what multiplied it."""
    top = largest_bound(bimg)
    if top["lsb"] <= 1:
        return ROUNDING_ONLY
    x, y = top["pixel"]
    text = f"largest bound {top['lsb']} LSB (pixel {x},{y}, channel {top['channel']}): "
    if top["source"] is None:
        text += "the 8-bit rounding"
    else:
        text += f"error from {top['source']}"
    if top["amplifier"] is not None:
        text += f", multiplied by {top['gain']:.3g} at {top['amplifier']}"
    return text
