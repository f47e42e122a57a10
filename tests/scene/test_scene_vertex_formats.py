"""Vertex formats: each element's usual type, each D3DDECLTYPE's expansion with values worked by hand."""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe.diagnostics import EffectError
from ffpipe.scene.vertex_formats import parse_format, vertex_attributes
from ffpipe.scene.yaml_nodes import from_python


def _attributes(fmt, rows):
    elements = parse_format(from_python(fmt))
    return vertex_attributes(elements, from_python(rows))


def test_usual_types_without_a_decl_type():
    fmt = ["POSITION", "NORMAL", "COLOR0", "COLOR1", "TEXCOORD0", "PSIZE", "BLENDINDICES", "TANGENT"]
    row = [1, 2, 3, 0, 0, -1, 0xFF0000FF, 0x00FF0000, 0.25, 0.75, 4, 1, 2, 3, 4, 1, 0, 0]
    out = _attributes(fmt, [row])
    widths = {k: v.shape[1] for k, v in out.items()}
    assert widths == {"POSITION0": 3, "NORMAL0": 3, "COLOR0": 4, "COLOR1": 4, "TEXCOORD0": 2, "PSIZE0": 1,
                      "BLENDINDICES0": 4, "TANGENT0": 3}
    np.testing.assert_array_equal(out["NORMAL0"], [[0, 0, -1]])
    np.testing.assert_array_equal(out["COLOR0"], [[0, 0, 1, 1]])  # 0xFF0000FF: A = FF, R = 00, G = 00, B = FF
    np.testing.assert_array_equal(out["COLOR1"], [[1, 0, 0, 0]])  # 0x00FF0000: A = 00, R = FF
    np.testing.assert_array_equal(out["BLENDINDICES0"], [[1, 2, 3, 4]])  # UBYTE4 reads unchanged
    assert all(a.dtype == np.float32 for a in out.values())


def test_positiont_takes_four_floats():
    out = _attributes(["positiont", "color"], [[320, 240, 0.5, 1, 0xFFFFFFFF]])
    np.testing.assert_array_equal(out["POSITIONT0"], [[320, 240, 0.5, 1]])
    np.testing.assert_array_equal(out["COLOR0"], [[1, 1, 1, 1]])


def test_d3dcolor_reads_as_rgba():
    # 0x80FF4020: A = 0x80 = 128, R = 0xFF, G = 0x40 = 64, B = 0x20 = 32 -> (255, 64, 32, 128) / 255
    out = _attributes(["POSITION", "COLOR0"], [[0, 0, 0, 0x80FF4020]])
    np.testing.assert_array_equal(out["COLOR0"], np.float32([[1.0, 64 / 255, 32 / 255, 128 / 255]]))


@pytest.mark.parametrize("decl, numbers, expected", [
    ("FLOAT1", [2.5], [2.5]),
    ("FLOAT4", [1, 2, 3, 4], [1, 2, 3, 4]),
    ("COLOR0:FLOAT4", [0.5, 0.25, 0, 1], [0.5, 0.25, 0, 1]),  # a float colour, as written
    ("UBYTE4", [0, 1, 254, 255], [0, 1, 254, 255]),
    ("UBYTE4N", [255, 0, 51, 102], [1, 0, 0.2, 0.4]),  # / 255: 51 / 255 = 0.2, 102 / 255 = 0.4
    ("SHORT2", [-5, 7], [-5, 7]),
    ("SHORT4", [-32768, 32767, 0, 1], [-32768, 32767, 0, 1]),
    ("SHORT2N", [32767, -16384], [1, -16384 / 32767]),  # / 32767
    ("USHORT4N", [65535, 0, 13107, 0], [1, 0, 0.2, 0]),  # 13107 / 65535 = 0.2
    ("FLOAT16_2", [0.1, 65504], [0.0999755859375, 65504]),  # half precision: 0.1 -> 1638 / 16384
])
def test_each_decl_type_expands_as_the_vertex_fetch_does(decl, numbers, expected):
    element = decl if ":" in decl else f"TEXCOORD1:{decl}"
    out = _attributes(["POSITION", element], [[0, 0, 0, *numbers]])
    semantic = "COLOR0" if decl.startswith("COLOR0") else "TEXCOORD1"
    np.testing.assert_allclose(out[semantic], np.float32([expected]), rtol=0, atol=1e-7)


def test_an_untyped_blendweight_takes_what_the_row_leaves():
    out = _attributes(["POSITION", "BLENDWEIGHT", "BLENDINDICES"], [[0, 0, 0, 0.25, 0.5, 0, 1, 2, 3]])
    np.testing.assert_array_equal(out["BLENDWEIGHT0"], [[0.25, 0.5]])  # 9 - 3 - 4 = 2 weights
    with pytest.raises(EffectError, match="leaves 4 for BLENDWEIGHT"):
        _attributes(["POSITION", "BLENDWEIGHT"], [[0, 0, 0, 1, 1, 1, 1]])
    with pytest.raises(EffectError, match="only one BLENDWEIGHT"):
        _attributes(["POSITION", "BLENDWEIGHT0", "BLENDWEIGHT1"], [[0, 0, 0, 1, 1]])


@pytest.mark.parametrize("decl, bad, message", [
    ("UBYTE4", [0, 0, 0, 256], "TEXCOORD1 is UBYTE4: it takes whole numbers in 0..255"),
    ("UBYTE4", [0, 0.5, 0, 0], "TEXCOORD1 is UBYTE4: it takes whole numbers in 0..255"),
    ("SHORT2", [-32769, 0], "TEXCOORD1 is SHORT2: it takes whole numbers in -32768..32767"),
    ("D3DCOLOR", [-1], r"TEXCOORD1 is D3DCOLOR: it takes whole numbers in 0x00000000..0xFFFFFFFF \(0xAARRGGBB\)"),
])
def test_integer_types_check_their_range(decl, bad, message):
    with pytest.raises(EffectError, match=message):
        _attributes(["POSITION", f"TEXCOORD1:{decl}"], [[0, 0, 0, *bad]])


def test_degenerate_values_pass_through():
    # rhw = 0, w = 0 and a zero normal are the fixed-function stage's to define, not errors.
    out = _attributes(["POSITIONT", "NORMAL"], [[1, 2, 0.5, 0, 0, 0, 0]])
    np.testing.assert_array_equal(out["POSITIONT0"], [[1, 2, 0.5, 0]])
    np.testing.assert_array_equal(out["NORMAL0"], [[0, 0, 0]])


def test_format_mistakes():
    with pytest.raises(EffectError, match="vertex element COLOR0 is given twice"):
        parse_format(from_python(["POSITION", "COLOR0", "color"]))
    with pytest.raises(EffectError, match="exactly one of POSITION"):
        parse_format(from_python(["POSITION", "POSITIONT"]))
    with pytest.raises(EffectError, match="the usage index must lie in 0..15"):
        parse_format(from_python(["POSITION", "TEXCOORD16"]))
    with pytest.raises(EffectError, match="vertex data has no rows"):
        _attributes(["POSITION"], [])
