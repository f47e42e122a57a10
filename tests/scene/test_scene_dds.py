"""DDS files written byte by byte, decoded texel by texel: expected values worked by hand from the block and
mask layouts (DXT1/3/5, uncompressed, luminance, alpha), mip chains, cube faces and volume slices."""

from __future__ import annotations

import io

import numpy as np
import pytest
from PIL import Image

from ffpipe.dds import DdsError, read_dds, widen
from ffpipe.diagnostics import UsageError
from ffpipe.imageio import load_texture_file
from tests import dds_kit as K

# One DXT1 block, four-colour mode: c0 = 0xF800 (red 31,0,0) > c1 = 0x001F (blue 0,0,31).
# Endpoints widen to (255, 0, 0) and (0, 0, 255); c2 = (2*c0 + c1) // 3 = (510//3, 0, 255//3) = (170, 0, 85),
# c3 = (c0 + 2*c1) // 3 = (85, 0, 170). Row 0 uses indices 0, 1, 2, 3 (2 bits each, lowest first:
# 0b11_10_01_00 = 0xE4); rows 1..3 use index 1 everywhere (0b01010101 = 0x55).
DXT1_FOUR = bytes([0x00, 0xF8, 0x1F, 0x00, 0xE4, 0x55, 0x55, 0x55])
# Three-colour mode: c0 = 0x001F (blue) <= c1 = 0xF800 (red): c2 = (c0 + c1) // 2 = (127, 0, 127),
# c3 = transparent black. Same indices.
DXT1_THREE = bytes([0x1F, 0x00, 0x00, 0xF8, 0xE4, 0x55, 0x55, 0x55])


def _decode(blob: bytes):
    return read_dds(blob)


def test_dxt1_four_colour_block_by_hand():
    texture = _decode(K.dds(4, 4, DXT1_FOUR, fourcc=b"DXT1"))
    assert (texture.kind, texture.format, len(texture.levels)) == ("2d", "DDS DXT1", 1)
    level = texture.levels[0]
    assert level.shape == (4, 4, 4)
    assert level[0].tolist() == [[255, 0, 0, 255], [0, 0, 255, 255], [170, 0, 85, 255], [85, 0, 170, 255]]
    assert (level[1:] == [0, 0, 255, 255]).all()


def test_dxt1_three_colour_block_has_a_transparent_texel():
    level = _decode(K.dds(4, 4, DXT1_THREE, fourcc=b"DXT1")).levels[0]
    assert level[0].tolist() == [[0, 0, 255, 255], [255, 0, 0, 255], [127, 0, 127, 255], [0, 0, 0, 0]]


def test_dxt1_decoding_agrees_with_pillow_on_random_blocks():
    """Pillow's own BC1-3 decoder (C code, independent of ffpipe) as a second opinion on the top level."""
    rng = np.random.default_rng(7)
    for fourcc, size in ((b"DXT1", 8), (b"DXT3", 16), (b"DXT5", 16)):
        blob = K.dds(12, 8, rng.integers(0, 256, 3 * 2 * size, dtype=np.uint8).tobytes(), fourcc=fourcc)
        ours = _decode(blob).levels[0]
        with Image.open(io.BytesIO(blob)) as img:
            np.testing.assert_array_equal(ours, np.asarray(img.convert("RGBA")), err_msg=fourcc.decode())


def test_dxt3_explicit_alpha_and_always_four_colours():
    # Alpha: 4 bits per texel, lowest nibble first. Row 0: 0x0, 0x5, 0xA, 0xF -> bytes 0x50, 0xFA; each
    # nibble v widens to v * 17: 0, 85, 170, 255. Rows 1..3: 0xF (255).
    alpha = bytes([0x50, 0xFA]) + b"\xff" * 6
    # Colour with c0 = blue <= c1 = red and every index 3: DXT3 ignores the three-colour mode, so index 3 is
    # (c0 + 2*c1) // 3 = (170, 0, 85), not transparent.
    colour = bytes([0x1F, 0x00, 0x00, 0xF8, 0xFF, 0xFF, 0xFF, 0xFF])
    level = _decode(K.dds(4, 4, alpha + colour, fourcc=b"DXT3")).levels[0]
    assert level[0].tolist() == [[170, 0, 85, 0], [170, 0, 85, 85], [170, 0, 85, 170], [170, 0, 85, 255]]
    assert (level[1:] == [170, 0, 85, 255]).all()


@pytest.mark.parametrize(("a0", "a1", "palette"), [
    # a0 > a1: six interpolated values ((8-i)*a0 + (i-1)*a1) // 7 for i = 2..7:
    # 1530//7 = 218, 1275//7 = 182, 1020//7 = 145, 765//7 = 109, 510//7 = 72, 255//7 = 36.
    (255, 0, [255, 0, 218, 182, 145, 109, 72, 36]),
    # a0 <= a1: four interpolated ((6-i)*a0 + (i-1)*a1) // 5 for i = 2..5 (51, 102, 153, 204), then 0 and 255.
    (0, 255, [0, 255, 51, 102, 153, 204, 0, 255]),
])
def test_dxt5_interpolated_alpha(a0, a1, palette):
    # 3-bit indices, lowest first: texels 0..7 take indices 0..7, texels 8..15 index 0.
    packed = sum(i << (3 * i) for i in range(8))
    alpha = bytes([a0, a1]) + packed.to_bytes(6, "little")
    white = bytes([0xFF, 0xFF, 0xFF, 0xFF, 0, 0, 0, 0])  # c0 = c1 = white, index 0
    level = _decode(K.dds(4, 4, alpha + white, fourcc=b"DXT5")).levels[0]
    assert level[..., 3].reshape(-1).tolist() == palette + [a0] * 8
    assert (level[..., :3] == 255).all()


def test_a_mip_chain_is_read_as_stored():
    # 8x8 DXT1: level 0 is 2x2 blocks, level 1 (4x4) one block, level 2 (2x2) and 3 (1x1) one block each.
    blobs = [DXT1_FOUR * 4, DXT1_THREE, DXT1_FOUR, DXT1_THREE]
    texture = _decode(K.dds(8, 8, b"".join(blobs), fourcc=b"DXT1", mips=4))
    assert [lv.shape for lv in texture.levels] == [(8, 8, 4), (4, 4, 4), (2, 2, 4), (1, 1, 4)]
    assert texture.levels[1][0, 3].tolist() == [0, 0, 0, 0]  # three-colour block, index 3
    assert texture.levels[2].tolist() == [[[255, 0, 0, 255], [0, 0, 255, 255]], [[0, 0, 255, 255]] * 2]
    assert texture.levels[3].tolist() == [[[0, 0, 255, 255]]]  # the 1x1 corner of a block: index 0 = c0


@pytest.mark.parametrize(("fmt", "texel", "expected"), [
    (K.A8R8G8B8, (0x80102030).to_bytes(4, "little"), [0x10, 0x20, 0x30, 0x80]),
    (K.X8R8G8B8, (0x80102030).to_bytes(4, "little"), [0x10, 0x20, 0x30, 255]),  # X: alpha reads 1
    (K.A8B8G8R8, (0x80102030).to_bytes(4, "little"), [0x30, 0x20, 0x10, 0x80]),
    (K.R8G8B8, bytes([0x30, 0x20, 0x10]), [0x10, 0x20, 0x30, 255]),  # stored B, G, R
    # R5G6B5 0x9DA7 = r 0b10011 (19), g 0b101101 (45), b 0b00111 (7); bits repeated to fill a byte:
    # 19 -> 0b10011_100 = 156, 45 -> 0b101101_10 = 182, 7 -> 0b00111_001 = 57.
    (K.R5G6B5, (0x9DA7).to_bytes(2, "little"), [156, 182, 57, 255]),
    (K.A4R4G4B4, (0x4C81).to_bytes(2, "little"), [0xCC, 0x88, 0x11, 0x44]),  # nibble v -> v * 17
    (K.L8, bytes([0x5A]), [0x5A, 0x5A, 0x5A, 255]),
    (K.A8L8, (0x805A).to_bytes(2, "little"), [0x5A, 0x5A, 0x5A, 0x80]),
    (K.A8, bytes([0x5A]), [0, 0, 0, 0x5A]),  # D3D9 reads an alpha-only texel as (0, 0, 0, A)
])
def test_uncompressed_formats_by_mask(fmt, texel, expected):
    texture = _decode(K.dds(1, 1, texel, fmt=fmt))
    assert texture.levels[0].tolist() == [[expected]]


def test_widening_repeats_the_bits():
    assert widen(np.array([0, 1, 19, 31]), 5).tolist() == [0, 8, 156, 255]  # 1 -> 0b00001_000
    assert widen(np.array([1, 2, 3]), 3).tolist() == [0b00100100, 0b01001001, 0b01101101]
    assert widen(np.array([0x3FF]), 10).tolist() == [255]


def test_rows_of_an_uncompressed_image_are_top_first():
    # 2x2 A8R8G8B8: red, green / blue, white, stored row 0 first (the top of the image).
    blob = K.dds(2, 2, K.texels32(0xFFFF0000, 0xFF00FF00, 0xFF0000FF, 0xFFFFFFFF), fmt=K.A8R8G8B8)
    assert _decode(blob).levels[0].tolist() == [[[255, 0, 0, 255], [0, 255, 0, 255]],
                                                [[0, 0, 255, 255], [255, 255, 255, 255]]]


def test_cube_map_faces_in_d3d9_order_with_their_mips():
    # Six 2x2 faces with 2 levels each, stored face by face; face f level l is one colour 0xFF0000(10f + l).
    surfaces = b"".join(K.texels32(*[0xFF000000 | (10 * f + lvl)] * (4 if lvl == 0 else 1))
                        for f in range(6) for lvl in range(2))
    texture = _decode(K.dds(2, 2, surfaces, fmt=K.A8R8G8B8, mips=2, caps2=K.CUBE_ALL_FACES))
    assert (texture.kind, texture.faces) == ("cube", ("+X", "-X", "+Y", "-Y", "+Z", "-Z"))
    assert [lv.shape for lv in texture.levels] == [(6, 2, 2, 4), (6, 1, 1, 4)]
    assert texture.levels[0][:, 0, 0, 2].tolist() == [0, 10, 20, 30, 40, 50]  # blue byte = 10 f
    assert texture.levels[1][:, 0, 0, 2].tolist() == [1, 11, 21, 31, 41, 51]


def test_volume_texture_slices_halve_with_each_level():
    # 2x2x4 volume, 2 levels: level 0 has 4 slices of 2x2, level 1 two slices of 1x1. Slice s of level l is
    # one colour with blue byte 10 l + s.
    level0 = b"".join(K.texels32(*[0xFF000000 | s] * 4) for s in range(4))
    level1 = b"".join(K.texels32(0xFF000000 | (10 + s)) for s in range(2))
    texture = _decode(K.dds(2, 2, level0 + level1, fmt=K.A8R8G8B8, mips=2, caps2=K.VOLUME, depth=4))
    assert texture.kind == "volume"
    assert [lv.shape for lv in texture.levels] == [(4, 2, 2, 4), (2, 1, 1, 4)]
    assert texture.levels[0][:, 1, 1, 2].tolist() == [0, 1, 2, 3]
    assert texture.levels[1][:, 0, 0, 2].tolist() == [10, 11]


def test_bad_files_say_why():
    with pytest.raises(DdsError, match="truncated: a surface needs 8 bytes at offset 128, the file has 132"):
        _decode(K.dds(4, 4, DXT1_FOUR[:4], fourcc=b"DXT1"))
    with pytest.raises(DdsError, match="DDS format 'ATI2' is not supported"):
        _decode(K.dds(4, 4, b"\0" * 16, fourcc=b"ATI2"))
    with pytest.raises(DdsError, match="not a DDS file"):
        _decode(b"PNG" + b"\0" * 200)


def test_load_texture_file_reads_dds_and_pillow_formats(tmp_path):
    (tmp_path / "a.dds").write_bytes(K.dds(4, 4, DXT1_FOUR, fourcc=b"DXT1"))
    assert load_texture_file(tmp_path / "a.dds").levels[0][0, 2].tolist() == [170, 0, 85, 255]
    # TGA and BMP written by Pillow and read back: same texels, row 0 at the top.
    texels = np.array([[[255, 0, 0, 255], [0, 255, 0, 128]], [[0, 0, 255, 255], [9, 8, 7, 6]]], np.uint8)
    for name in ("t.tga", "t.png"):
        Image.fromarray(texels, "RGBA").save(tmp_path / name)
        assert load_texture_file(tmp_path / name).levels[0].tolist() == texels.tolist()
    Image.fromarray(texels[..., :3], "RGB").save(tmp_path / "t.bmp")
    got = load_texture_file(tmp_path / "t.bmp")
    assert got.format == "BMP" and got.levels[0][..., :3].tolist() == texels[..., :3].tolist()
    assert (got.levels[0][..., 3] == 255).all()
    Image.fromarray(np.full((8, 8, 3), 200, np.uint8), "RGB").save(tmp_path / "t.jpg", quality=95)
    assert np.abs(load_texture_file(tmp_path / "t.jpg").levels[0][..., :3].astype(int) - 200).max() <= 2
    (tmp_path / "bad.dds").write_bytes(b"DDS " + b"\0" * 10)
    with pytest.raises(UsageError, match="cannot read texture image .*bad.dds'"):
        load_texture_file(tmp_path / "bad.dds")
    with pytest.raises(UsageError, match="does not exist"):
        load_texture_file(tmp_path / "none.dds")
