"""Images in and out: PNG written through Pillow (atomically), texture files read as RGBA8 with row 0 the top
of the image (DDS by ffpipe's own reader, TGA, BMP, JPG, PNG and the rest through Pillow)."""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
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


@dataclass
class TextureFile:
    """A texture file's texels as stored. `kind` is "2d", "cube" or "volume"; `levels[i]` is mip level i as
    RGBA8 uint8: (H, W, 4) for 2d, (F, H, W, 4) for a cube map's faces (named in `faces`, D3D9 order +X, -X,
    +Y, -Y, +Z, -Z), (D, H, W, 4) for a volume's depth slices. `format` names what the file stores."""

    kind: str
    levels: list[np.ndarray]
    format: str
    faces: tuple[str, ...] = ()


def load_texture_file(path: str | Path) -> TextureFile:
    """A texture file with every surface it stores (DDS: mips, faces, slices; other formats: one 2D level);
    a missing, unreadable or unsupported file is a UsageError naming it."""
    from .dds import MAGIC, DdsError, read_dds

    file = Path(path)
    try:
        data = file.read_bytes()
    except FileNotFoundError:
        raise UsageError(f"texture image '{file}' does not exist") from None
    except OSError as err:
        raise UsageError(f"cannot read texture image '{file}': {err.strerror}") from None
    if data[:4] == MAGIC:
        try:
            return read_dds(data)
        except DdsError as err:
            raise UsageError(f"cannot read texture image '{file}': {err}") from None
    try:
        with Image.open(file) as img:
            fmt = img.format or "image"
            texels = np.asarray(img.convert("RGBA"), dtype=np.uint8).copy()
    except (UnidentifiedImageError, OSError, ValueError) as err:
        raise UsageError(f"cannot read texture image '{file}': {err}") from None
    return TextureFile("2d", [texels], fmt)
