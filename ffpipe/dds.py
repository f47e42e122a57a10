"""DirectDraw Surface (.dds) files as D3D9 tools wrote them: every surface (mip levels, cube faces, volume
slices) decoded to RGBA8.

Pillow's DDS plugin reads only the top level of a 2D texture, so ffpipe reads the whole file itself:

- block-compressed DXT1 (BC1, with its 1-bit alpha), DXT2/DXT3 (BC2, explicit 4-bit alpha) and DXT4/DXT5 (BC3,
  interpolated alpha); DXT2 and DXT4 hold premultiplied colour and are returned as stored;
- uncompressed formats given by bit masks, 8 to 32 bits per texel (A8R8G8B8, X8R8G8B8, A8B8G8R8, R8G8B8,
  R5G6B5, A1R5G5B5, A4R4G4B4, ...), luminance (L8, A8L8, A4L4) and alpha-only (A8);
- mip chains as stored, cube maps (the faces present, in the D3D9 order +X, -X, +Y, -Y, +Z, -Z) and volume
  textures (each level's depth slices).

Texel values become bytes as GPUs widen them: a field of n < 8 bits repeats its bits until it fills a byte
(the 5-bit 0b10011 becomes 0b10011100), a wider field keeps its top 8 bits. A luminance texel L reads
(L, L, L, 1), an alpha-only texel A reads (0, 0, 0, A), and a format without alpha reads alpha 1 (D3D9's
values for missing components). A compressed block widens its 5:6:5 endpoints the same way and
interpolates in bytes with truncating division: (2 c0 + c1) / 3 and (c0 + 2 c1) / 3, or for a DXT1 block
with c0 <= c1, (c0 + c1) / 2 and transparent black; DXT5 alpha likewise in sevenths or fifths.
"""

from __future__ import annotations

import struct

import numpy as np

from .imageio import TextureFile

MAGIC = b"DDS "
HEADER_SIZE = 124
# DDS_HEADER.dwFlags, DDS_PIXELFORMAT.dwFlags and dwCaps2 bits.
DDSD_MIPMAPCOUNT, DDSD_DEPTH = 0x20000, 0x800000
DDPF_ALPHAPIXELS, DDPF_ALPHA, DDPF_FOURCC, DDPF_RGB, DDPF_LUMINANCE = 0x1, 0x2, 0x4, 0x40, 0x20000
DDSCAPS2_CUBEMAP, DDSCAPS2_VOLUME = 0x200, 0x200000
CUBE_FACES = (("+X", 0x400), ("-X", 0x800), ("+Y", 0x1000), ("-Y", 0x2000), ("+Z", 0x4000), ("-Z", 0x8000))
# FourCC -> (block bytes, colour block always in four-colour mode, alpha coding).
BLOCK_FORMATS = {b"DXT1": (8, False, None), b"DXT2": (16, True, "explicit"), b"DXT3": (16, True, "explicit"),
                 b"DXT4": (16, True, "interpolated"), b"DXT5": (16, True, "interpolated")}


class DdsError(ValueError):
    """A DDS file ffpipe cannot read (the message says why)."""


def read_dds(data: bytes) -> TextureFile:
    """Decode the whole file (`format` is e.g. "DDS DXT1"); DdsError for a file that is not DDS, is
    truncated, or stores a format not read here."""
    if len(data) < 4 + HEADER_SIZE or data[:4] != MAGIC:
        raise DdsError("not a DDS file (no 'DDS ' header)")
    (size, flags, height, width, _pitch, depth, mip_count) = struct.unpack_from("<7I", data, 4)
    if size != HEADER_SIZE:
        raise DdsError(f"DDS header size {size}, expected {HEADER_SIZE}")
    pf_flags, fourcc, bits = struct.unpack_from("<I4sI", data, 4 + 76)
    masks = struct.unpack_from("<4I", data, 4 + 88)
    caps2 = struct.unpack_from("<I", data, 4 + 108)[0]
    if width == 0 or height == 0:
        raise DdsError(f"DDS surface of size {width}x{height}")
    levels = mip_count if flags & DDSD_MIPMAPCOUNT and mip_count > 0 else 1
    decode, name = _decoder(pf_flags, fourcc, bits, masks)
    faces: tuple[str, ...] = ()
    kind = "2d"
    if caps2 & DDSCAPS2_CUBEMAP:
        kind, faces = "cube", tuple(n for n, bit in CUBE_FACES if caps2 & bit)
        if not faces:
            raise DdsError("cube map with no faces")
    elif caps2 & DDSCAPS2_VOLUME and flags & DDSD_DEPTH and depth > 1:
        kind = "volume"
    reader = _Reader(data, 4 + HEADER_SIZE)
    if kind == "volume":
        out = []
        for i in range(levels):
            w, h, d = (max(1, n >> i) for n in (width, height, depth))
            out.append(np.stack([decode(reader, w, h) for _ in range(d)]))
        return TextureFile(kind, out, f"DDS {name}")
    per_face = [[decode(reader, max(1, width >> i), max(1, height >> i)) for i in range(levels)]
                for _ in faces or ("",)]
    if kind == "cube":
        return TextureFile(kind, [np.stack([f[i] for f in per_face]) for i in range(levels)], f"DDS {name}", faces)
    return TextureFile(kind, per_face[0], f"DDS {name}")


class _Reader:
    def __init__(self, data: bytes, offset: int):
        self.data, self.offset = data, offset

    def take(self, n: int) -> np.ndarray:
        if self.offset + n > len(self.data):
            raise DdsError(f"DDS file is truncated: a surface needs {n} bytes at offset {self.offset}, the file "
                           f"has {len(self.data)}")
        out = np.frombuffer(self.data, np.uint8, n, self.offset)
        self.offset += n
        return out



def _decoder(pf_flags: int, fourcc: bytes, bits: int, masks: tuple[int, int, int, int]):
    """The surface decoder for a pixel format, and the format's name."""
    if pf_flags & DDPF_FOURCC:
        if fourcc not in BLOCK_FORMATS:
            code = fourcc.decode("latin-1") if fourcc.isascii() and fourcc.isalnum() else str(
                struct.unpack("<I", fourcc)[0])
            raise DdsError(f"DDS format '{code}' is not supported (ffpipe reads DXT1..DXT5 and uncompressed "
                           "RGB, luminance and alpha formats)")
        block, four_colour, alpha = BLOCK_FORMATS[fourcc]
        return (lambda r, w, h: _decode_blocks(r, w, h, block, four_colour, alpha)), fourcc.decode()
    if bits not in (8, 16, 24, 32):
        raise DdsError(f"uncompressed DDS with {bits} bits per texel is not supported")
    r, g, b, a = masks
    if not pf_flags & DDPF_ALPHAPIXELS and not pf_flags & DDPF_ALPHA:
        a = 0
    if pf_flags & DDPF_RGB:
        channels, name = (r, g, b, a), _mask_name(masks if a else (r, g, b, 0), bits)
    elif pf_flags & DDPF_LUMINANCE:
        channels, name = (r, r, r, a), f"L{_width(r)}" + (f"A{_width(a)}" if a else "")
    elif pf_flags & DDPF_ALPHA:
        channels, name = (0, 0, 0, a), f"A{_width(a)}"
    else:
        raise DdsError(f"DDS pixel format flags {pf_flags:#x} are not supported")
    return (lambda rd, w, h: _decode_masked(rd, w, h, bits, channels)), name


def _width(mask: int) -> int:
    return bin(mask).count("1")


def _mask_name(masks: tuple[int, int, int, int], bits: int) -> str:
    """A8R8G8B8-style name, highest bits first (X for unused bits)."""
    fields = sorted(((m, c) for m, c in zip(masks, "RGBA", strict=True) if m), reverse=True)
    used = sum(_width(m) for m, _ in fields)
    return ("X" + str(bits - used) if used < bits else "") + "".join(f"{c}{_width(m)}" for m, c in fields)


def _decode_masked(reader: _Reader, w: int, h: int, bits: int, channels: tuple[int, ...]) -> np.ndarray:
    step = bits // 8
    raw = reader.take(w * h * step).reshape(h * w, step).astype(np.uint32)
    texel = np.zeros(h * w, np.uint32)
    for k in range(step):
        texel |= raw[:, k] << np.uint32(8 * k)
    out = np.empty((h * w, 4), np.uint8)
    for c, mask in enumerate(channels):
        if mask == 0:
            out[:, c] = 255 if c == 3 else 0
            continue
        shift = (mask & -mask).bit_length() - 1
        value = (texel & np.uint32(mask)) >> np.uint32(shift)
        out[:, c] = widen(value.astype(np.int64), _width(mask))
    return out.reshape(h, w, 4)


def widen(value: np.ndarray, bits: int) -> np.ndarray:
    """n-bit fields -> bytes: bits repeated until they fill 8 (n < 8), or the top 8 bits kept (n >= 8)."""
    value = np.asarray(value, np.int64)
    if bits >= 8:
        return (value >> (bits - 8)).astype(np.uint8)
    out, filled = value.copy(), bits
    while filled < 8:
        out, filled = (out << bits) | value, filled + bits
    return (out >> (filled - 8)).astype(np.uint8)


def _expand565(c: np.ndarray) -> np.ndarray:
    """(N,) uint16 5:6:5 colours -> (N, 3) int32 bytes (each field widened)."""
    c = c.astype(np.int64)
    return np.stack([widen((c >> 11) & 31, 5), widen((c >> 5) & 63, 6), widen(c & 31, 5)],
                    axis=1).astype(np.int32)


def _colour_block(blocks: np.ndarray, four_colour: bool) -> np.ndarray:
    """(N, 8) colour blocks -> (N, 16, 4) int32 RGBA, texel k = 4 * row + column."""
    c0 = blocks[:, 0].astype(np.uint16) | blocks[:, 1].astype(np.uint16) << 8
    c1 = blocks[:, 2].astype(np.uint16) | blocks[:, 3].astype(np.uint16) << 8
    p0, p1 = _expand565(c0), _expand565(c1)
    opaque = np.full((len(blocks), 1), 255, np.int32)
    four = (c0 > c1)[:, None] | four_colour
    p2 = np.where(four, (2 * p0 + p1) // 3, (p0 + p1) // 2)
    p3 = np.where(four, (p0 + 2 * p1) // 3, 0)
    a3 = np.where(four, 255, 0)
    palette = np.stack([np.concatenate([p0, opaque], 1), np.concatenate([p1, opaque], 1),
                        np.concatenate([p2, opaque], 1), np.concatenate([p3, a3], 1)], axis=1)
    index = _bits(blocks[:, 4:8], 2, 16)
    return np.take_along_axis(palette, index[:, :, None], axis=1)


def _alpha_block(blocks: np.ndarray, coding: str) -> np.ndarray:
    """(N, 8) alpha blocks -> (N, 16) int32 alpha."""
    if coding == "explicit":
        return _bits(blocks, 4, 16) * 17
    a0, a1 = blocks[:, 0].astype(np.int32), blocks[:, 1].astype(np.int32)
    eight = (a0 > a1)[:, None]
    i = np.arange(2, 8)[None, :]
    six = ((8 - i) * a0[:, None] + (i - 1) * a1[:, None]) // 7
    j = np.arange(2, 6)[None, :]
    four = np.concatenate([((6 - j) * a0[:, None] + (j - 1) * a1[:, None]) // 5,
                           np.tile([[0, 255]], (len(blocks), 1))], axis=1)
    palette = np.concatenate([a0[:, None], a1[:, None], np.where(eight, six, four)], axis=1)
    return np.take_along_axis(palette, _bits(blocks[:, 2:8], 3, 16), axis=1)


def _bits(raw: np.ndarray, width: int, count: int) -> np.ndarray:
    """(N, B) little-endian bytes -> (N, count) int64 fields of `width` bits, lowest first."""
    value = np.zeros(len(raw), np.uint64)
    for k in range(raw.shape[1]):
        value |= raw[:, k].astype(np.uint64) << np.uint64(8 * k)
    shifts = np.arange(count, dtype=np.uint64) * np.uint64(width)
    return ((value[:, None] >> shifts[None, :]) & np.uint64((1 << width) - 1)).astype(np.int64)


def _decode_blocks(reader: _Reader, w: int, h: int, block: int, four_colour: bool,
                   alpha: str | None) -> np.ndarray:
    bw, bh = (w + 3) // 4, (h + 3) // 4
    blocks = reader.take(bw * bh * block).reshape(bw * bh, block)
    if alpha is None:
        texels = _colour_block(blocks, four_colour)
    else:
        texels = _colour_block(blocks[:, 8:], four_colour)
        texels[:, :, 3] = _alpha_block(blocks[:, :8], alpha)
    image = texels.reshape(bh, bw, 4, 4, 4).transpose(0, 2, 1, 3, 4).reshape(bh * 4, bw * 4, 4)
    return np.ascontiguousarray(image[:h, :w]).astype(np.uint8)
