"""The DDS files the shipped effects read, made from a few lines of NumPy each so that they can be reviewed
and remade: `python -m tests.effect_textures` writes them into effects/, and tests/e2e/test_dds_effects.py
checks that the committed files are these bytes.

The block encoder is deliberately simple (endpoints = the darkest and brightest texel of a block, each
texel the nearest palette entry); it only has to produce valid files with known texels.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from tests import dds_kit as K


def _to565(rgb: np.ndarray) -> int:
    r, g, b = (int(c) for c in rgb)
    return (r >> 3) << 11 | (g >> 2) << 5 | (b >> 3)


def _palette(c0: int, c1: int) -> np.ndarray:
    def widen(c: int) -> np.ndarray:
        r, g, b = c >> 11 & 31, c >> 5 & 63, c & 31
        return np.array([r << 3 | r >> 2, g << 2 | g >> 4, b << 3 | b >> 2], np.int64)

    p0, p1 = widen(c0), widen(c1)
    return np.stack([p0, p1, (2 * p0 + p1) // 3, (p0 + 2 * p1) // 3])


def _colour_block(block: np.ndarray) -> bytes:
    """16 RGB texels -> 8 bytes of four-colour DXT1 (c0 > c1, or one colour when the block is flat)."""
    luma = block @ np.array([3, 6, 1])
    c0, c1 = _to565(block[np.argmax(luma)]), _to565(block[np.argmin(luma)])
    if c0 < c1:
        c0, c1 = c1, c0
    if c0 == c1:
        return c0.to_bytes(2, "little") + c1.to_bytes(2, "little") + b"\0\0\0\0"
    palette = _palette(c0, c1)
    index = np.argmin(((block[:, None, :] - palette[None]) ** 2).sum(-1), axis=1)
    bits = sum(int(i) << (2 * k) for k, i in enumerate(index))
    return c0.to_bytes(2, "little") + c1.to_bytes(2, "little") + bits.to_bytes(4, "little")


def _alpha_block(alpha: np.ndarray) -> bytes:
    """16 alphas -> 8 bytes of DXT5 alpha in eight-value mode (a0 = max > a1 = min)."""
    a0, a1 = int(alpha.max()), int(alpha.min())
    if a0 == a1:
        a1 = a0 - 1 if a0 else 1
        a0, a1 = max(a0, a1), min(a0, a1)
    palette = np.array([a0, a1] + [((8 - i) * a0 + (i - 1) * a1) // 7 for i in range(2, 8)])
    index = np.argmin(np.abs(alpha[:, None].astype(int) - palette[None]), axis=1)
    bits = sum(int(i) << (3 * k) for k, i in enumerate(index))
    return bytes([a0, a1]) + bits.to_bytes(6, "little")


def _blocks(image: np.ndarray):
    h, w = image.shape[:2]
    for by in range(0, max(h, 4), 4):
        for bx in range(0, max(w, 4), 4):
            # Blocks of images smaller than 4x4 repeat their edge texels.
            ys = np.minimum(np.arange(by, by + 4), h - 1)
            xs = np.minimum(np.arange(bx, bx + 4), w - 1)
            yield image[np.ix_(ys, xs)].reshape(16, -1)


def _chain(level0: np.ndarray) -> list[np.ndarray]:
    levels = [level0.astype(np.int64)]
    while levels[-1].shape[0] > 1:
        a = levels[-1]
        levels.append((a[0::2, 0::2] + a[1::2, 0::2] + a[0::2, 1::2] + a[1::2, 1::2] + 2) // 4)
    return levels


def brick_dxt1() -> bytes:
    """32x32 bricks (8x4-texel bricks, every other row shifted by half a brick, 1-texel mortar), DXT1 with
    all six mip levels stored."""
    y, x = np.indices((32, 32))
    along = x + 4 * ((y // 4) % 2)  # texels along the row, rows of bricks shifted by half a brick
    mortar = (y % 4 == 3) | (along % 8 == 7)
    shade = 150 + 40 * ((along // 8 + y // 4) % 3)
    brick = np.stack([shade, shade * 0.45, shade * 0.3], -1)
    image = np.where(mortar[..., None], np.array([200, 195, 185]), brick).astype(np.int64)
    levels = _chain(image)
    data = b"".join(_colour_block(b) for lv in levels for b in _blocks(lv))
    return K.dds(32, 32, data, fourcc=b"DXT1", mips=len(levels))


def lightmap_l8() -> bytes:
    """16x16 luminance: a soft light at the top-left, 255 at its centre falling to 64."""
    y, x = np.indices((16, 16)) + 0.5
    d = np.hypot(x - 5.0, y - 5.0) / 14.0
    lum = np.rint(64 + 191 * np.clip(1.0 - d, 0.0, 1.0) ** 2).astype(np.uint8)
    return K.dds(16, 16, lum.tobytes(), fmt=K.L8)


def decal_dxt5() -> bytes:
    """32x32 orange emblem: alpha 255 inside a ring of radius 10 texels, fading to 0 at 13; DXT5."""
    y, x = np.indices((32, 32)) + 0.5
    r = np.hypot(x - 16.0, y - 16.0)
    alpha = np.rint(255 * np.clip((13.0 - r) / 3.0, 0.0, 1.0)).astype(np.int64)
    rgb = np.where((r < 6)[..., None], np.array([255, 240, 200]), np.array([230, 120, 20])).astype(np.int64)
    data = b"".join(_alpha_block(a[:, 0]) + _colour_block(c)
                    for a, c in zip(_blocks(alpha[..., None]), _blocks(rgb), strict=True))
    return K.dds(32, 32, data, fourcc=b"DXT5")


def env_cube() -> bytes:
    """8x8 A8R8G8B8 cube map, one flat colour per face (+X red, -X cyan, +Y white sky, -Y brown floor, +Z
    blue, -Z yellow) so that a reflection shows which face it reads."""
    colours = [0xFFE03020, 0xFF20C0C0, 0xFFF0F0FF, 0xFF604020, 0xFF2040E0, 0xFFE0D020]
    return K.dds(8, 8, b"".join(K.texels32(*[c] * 64) for c in colours), fmt=K.A8R8G8B8,
                 caps2=K.CUBE_ALL_FACES)


def env_sphere() -> bytes:
    """32x32 X8R8G8B8 sphere map (stored as B, G, R, X bytes): sky above the horizon, floor below, a bright
    horizon band, black outside the circle."""
    y, x = np.indices((32, 32)) + 0.5
    px, py = x / 16.0 - 1.0, y / 16.0 - 1.0
    up = -py
    sky = np.stack([120 + 60 * up, 150 + 50 * up, 220 + 30 * up], -1)
    floor = np.stack([110 + 40 * up, 85 + 30 * up, 60 + 20 * up], -1)
    c = np.where((up > 0)[..., None], sky, floor) + 80 * np.clip(1 - np.abs(up) * 6, 0, 1)[..., None] ** 2
    c = np.where((np.hypot(px, py) <= 1.0)[..., None], c, 0)
    rgb = np.clip(np.rint(c), 0, 255).astype(np.uint32)
    words = (0xFF << 24 | rgb[..., 0] << 16 | rgb[..., 1] << 8 | rgb[..., 2]).reshape(-1)
    return K.dds(32, 32, K.texels32(*(int(w) for w in words)), fmt=K.X8R8G8B8)


def marble_volume() -> bytes:
    """8x8x4 A8R8G8B8 volume (4 slices, one level) for solid texturing: warm veins whose phase turns with the
    depth slice, so that a read shows both its (u, v) and its w."""
    z, y, x = np.indices((4, 8, 8))
    vein = 0.5 + 0.5 * np.sin((x + 0.5 * y) * np.pi / 4 + z * np.pi / 2)
    rgb = np.stack([90 + 150 * vein, 70 + 110 * vein, 60 + 50 * vein + 30 * z], -1)
    rgb = np.clip(np.rint(rgb), 0, 255).astype(np.uint32)
    words = (0xFF << 24 | rgb[..., 0] << 16 | rgb[..., 1] << 8 | rgb[..., 2]).reshape(-1)
    return K.dds(8, 8, K.texels32(*(int(w) for w in words)), fmt=K.A8R8G8B8, caps2=K.VOLUME, depth=4)


FILES = {"brick_dxt1.dds": brick_dxt1, "lightmap_l8.dds": lightmap_l8, "decal_dxt5.dds": decal_dxt5,
         "env_cube.dds": env_cube, "env_sphere.dds": env_sphere, "marble_volume.dds": marble_volume}


if __name__ == "__main__":
    folder = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1] / "effects"
    for name, make in FILES.items():
        (folder / name).write_bytes(make())
        print(folder / name)
