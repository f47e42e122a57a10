"""RGBA8 textures from TextureImage levels, uploaded top row first (so D3D (u, v) = GL (s, t))."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..diagnostics import FfpipeError
from ..frame import TextureImage
from . import gl as glenum
from .gl import GL

UNBOUND_TEXEL = (0, 0, 0, 255)  # what D3D9 reads from a stage with no texture


def _check_level(level: np.ndarray, index: int) -> np.ndarray:
    if level.dtype != np.uint8 or level.ndim != 3 or level.shape[2] != 4:
        raise FfpipeError(f"texture level {index} must be (H, W, 4) uint8, not {level.shape} {level.dtype}")
    return np.ascontiguousarray(level)


def upload(ctx: Any, gl: GL, image: TextureImage) -> Any:
    """A moderngl texture holding every level of `image` (levels 1.. only when present)."""
    if image.kind == "cube":
        return upload_cube(ctx, gl, image)
    if image.kind == "volume":
        return upload_volume(ctx, gl, image)
    levels = [_check_level(level, i) for i, level in enumerate(image.levels)]
    base = levels[0]
    texture = ctx.texture((base.shape[1], base.shape[0]), 4, base.tobytes(), alignment=1)
    if len(levels) > 1:
        texture.build_mipmaps(0, len(levels) - 1)  # allocates the levels; ours then replace their contents
        for i, level in enumerate(levels[1:], start=1):
            texture.write(level.tobytes(), level=i, alignment=1)
    texture.use(0)
    # Complete with exactly the levels given, so a mipmapped filter over a single level still samples it.
    gl.glTexParameteri(glenum.TEXTURE_2D, glenum.TEXTURE_BASE_LEVEL, 0)
    gl.glTexParameteri(glenum.TEXTURE_2D, glenum.TEXTURE_MAX_LEVEL, len(levels) - 1)
    return texture


def upload_cube(ctx: Any, gl: GL, image: TextureImage) -> Any:
    """A GL cube map of a "cube" image: face k of each (6, H, W, 4) level goes to GL's face target k, since GL
    orders its faces +X, -X, +Y, -Y, +Z, -Z as D3D9 does and picks faces and face (s, t) by the same rules."""
    levels = [np.ascontiguousarray(level) for level in image.levels]
    for i, level in enumerate(levels):
        if level.ndim != 4 or level.shape[0] != 6:
            raise FfpipeError(f"cube map level {i} must be (6, H, W, 4) uint8, not {level.shape}")
        for face in level:
            _check_level(face, i)
    base = levels[0]
    texture = ctx.texture_cube((base.shape[2], base.shape[1]), 4, base.tobytes(), alignment=1)
    texture.use(0)
    if len(levels) > 1:
        texture.build_mipmaps(0, len(levels) - 1)  # allocates the levels; their contents are replaced here
        for i, level in enumerate(levels[1:], start=1):
            for face in range(6):
                data = np.ascontiguousarray(level[face])
                gl.glTexSubImage2D(glenum.TEXTURE_CUBE_MAP_POSITIVE_X + face, i, 0, 0, data.shape[1], data.shape[0],
                                   glenum.RGBA, glenum.UNSIGNED_BYTE, data.ctypes.data)
    gl.glTexParameteri(glenum.TEXTURE_CUBE_MAP, glenum.TEXTURE_BASE_LEVEL, 0)
    gl.glTexParameteri(glenum.TEXTURE_CUBE_MAP, glenum.TEXTURE_MAX_LEVEL, len(levels) - 1)
    return texture


def upload_volume(ctx: Any, gl: GL, image: TextureImage) -> Any:
    """A GL 3D texture of a "volume" image: each (D, H, W, 4) level with slice 0 first, so D3D9 (u, v, w) are
    GL (s, t, r); every stored level is uploaded (each halves all three sizes)."""
    levels = [np.ascontiguousarray(level) for level in image.levels]
    for i, level in enumerate(levels):
        if level.ndim != 4:
            raise FfpipeError(f"volume level {i} must be (D, H, W, 4) uint8, not {level.shape}")
        for layer in level:
            _check_level(layer, i)
    d, h, w = levels[0].shape[:3]
    texture = ctx.texture3d((w, h, d), 4, levels[0].tobytes(), alignment=1)
    texture.use(0)
    if len(levels) > 1:
        texture.build_mipmaps(0, len(levels) - 1)  # allocates the levels; their contents are replaced here
        for i, level in enumerate(levels[1:], start=1):
            gl.glTexSubImage3D(glenum.TEXTURE_3D, i, 0, 0, 0, level.shape[2], level.shape[1], level.shape[0],
                               glenum.RGBA, glenum.UNSIGNED_BYTE, level.ctypes.data)
    gl.glTexParameteri(glenum.TEXTURE_3D, glenum.TEXTURE_BASE_LEVEL, 0)
    gl.glTexParameteri(glenum.TEXTURE_3D, glenum.TEXTURE_MAX_LEVEL, len(levels) - 1)
    return texture


def unbound_texture(ctx: Any, gl: GL) -> Any:
    texel = np.array(UNBOUND_TEXEL, dtype=np.uint8).reshape(1, 1, 4)
    return upload(ctx, gl, TextureImage([texel]))


def unbound_cube(ctx: Any, gl: GL) -> Any:
    texel = np.array(UNBOUND_TEXEL, dtype=np.uint8).reshape(1, 1, 1, 4)
    return upload_cube(ctx, gl, TextureImage([np.repeat(texel, 6, axis=0)], "cube"))


def unbound_volume(ctx: Any, gl: GL) -> Any:
    texel = np.array(UNBOUND_TEXEL, dtype=np.uint8).reshape(1, 1, 1, 4)
    return upload_volume(ctx, gl, TextureImage([texel], "volume"))
