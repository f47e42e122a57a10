"""PNG in and out through Pillow; RGBA8 arrays with row 0 the top of the image. Writes are atomic."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image, UnidentifiedImageError

from .diagnostics import UsageError


def save_png(image: np.ndarray, path: str | Path, *, opaque: bool = False) -> Path:
    """Write (H, W, 4) or (H, W, 3) uint8 to `path` through a temporary file, so no half-written PNG is left.

    `opaque` drops alpha and writes RGB: what a display shows of a render target (D3D9 presents an
    X8R8G8B8 back buffer), rather than the render target's alpha, which viewers composite over white.
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    if opaque:
        image = image[..., :3]
    mode = "RGBA" if image.shape[2] == 4 else "RGB"
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=target.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            Image.fromarray(np.ascontiguousarray(image, dtype=np.uint8), mode).save(f, format="PNG")
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the file the usual permissions
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def load_png(path: str | Path) -> np.ndarray:
    """Any image Pillow reads, as (H, W, 4) uint8 RGBA; a missing or unreadable file is a UsageError."""
    file = Path(path)
    try:
        with Image.open(file) as img:
            return np.asarray(img.convert("RGBA"), dtype=np.uint8).copy()
    except FileNotFoundError:
        raise UsageError(f"no such image: {file}") from None
    except (UnidentifiedImageError, OSError) as err:
        raise UsageError(f"cannot read image {file}: {err}") from None
