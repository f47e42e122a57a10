"""Write DDS files byte by byte for the tests (the header as the DirectX SDK documents it), independent of
ffpipe's reader."""

from __future__ import annotations

import struct

DDPF_ALPHAPIXELS, DDPF_ALPHA, DDPF_FOURCC, DDPF_RGB, DDPF_LUMINANCE = 0x1, 0x2, 0x4, 0x40, 0x20000
CUBE_ALL_FACES = 0x200 | 0xFC00  # DDSCAPS2_CUBEMAP and the six face bits
VOLUME = 0x200000

# Uncompressed formats as (pixel-format flags, bits per texel, R, G, B, A masks).
A8R8G8B8 = (DDPF_RGB | DDPF_ALPHAPIXELS, 32, 0x00FF0000, 0x0000FF00, 0x000000FF, 0xFF000000)
X8R8G8B8 = (DDPF_RGB, 32, 0x00FF0000, 0x0000FF00, 0x000000FF, 0)
A8B8G8R8 = (DDPF_RGB | DDPF_ALPHAPIXELS, 32, 0x000000FF, 0x0000FF00, 0x00FF0000, 0xFF000000)
R8G8B8 = (DDPF_RGB, 24, 0xFF0000, 0x00FF00, 0x0000FF, 0)
R5G6B5 = (DDPF_RGB, 16, 0xF800, 0x07E0, 0x001F, 0)
A4R4G4B4 = (DDPF_RGB | DDPF_ALPHAPIXELS, 16, 0x0F00, 0x00F0, 0x000F, 0xF000)
L8 = (DDPF_LUMINANCE, 8, 0xFF, 0, 0, 0)
A8L8 = (DDPF_LUMINANCE | DDPF_ALPHAPIXELS, 16, 0x00FF, 0, 0, 0xFF00)
A8 = (DDPF_ALPHA, 8, 0, 0, 0, 0xFF)


def dds(width: int, height: int, surfaces: bytes, *, fourcc: bytes = b"", fmt: tuple | None = None,
        mips: int = 1, caps2: int = 0, depth: int = 0) -> bytes:
    """A DDS file: the 4-byte magic, the 124-byte DDS_HEADER (with its 32-byte DDS_PIXELFORMAT), then the
    surfaces as given (faces or slices, each with its mip levels, in file order)."""
    flags = 0x1 | 0x2 | 0x4 | 0x1000  # CAPS, HEIGHT, WIDTH, PIXELFORMAT
    if mips > 1:
        flags |= 0x20000  # MIPMAPCOUNT
    if depth:
        flags |= 0x800000  # DEPTH
    if fourcc:
        pf = struct.pack("<2I4s5I", 32, DDPF_FOURCC, fourcc, 0, 0, 0, 0, 0)
    else:
        pf_flags, bits, r, g, b, a = fmt
        pf = struct.pack("<2I4s5I", 32, pf_flags, b"\0\0\0\0", bits, r, g, b, a)
    header = struct.pack("<7I", 124, flags, height, width, 0, depth, mips) + b"\0" * 44 + pf
    header += struct.pack("<5I", 0x1000, caps2, 0, 0, 0)
    assert len(header) == 124
    return b"DDS " + header + surfaces


def texels32(*argb: int) -> bytes:
    """32-bit texels written as little-endian words (0xAARRGGBB for A8R8G8B8)."""
    return b"".join(struct.pack("<I", v) for v in argb)
