"""Input bytes: UTF-8 with or without BOM, UTF-16 with BOM, legacy code pages, CRLF and CR, binary files."""

from __future__ import annotations

import subprocess
import sys

import pytest

from ffpipe.diagnostics import Diagnostics, EffectError
from ffpipe.front import parse_file
from ffpipe.front.preprocess import decode_bytes

BODY = "float a = 1;\nfloat b = 2;\n"
NOT_UTF8 = "this file is not UTF-8 (byte 0x{:02X}); bytes that are not UTF-8 are read as Windows-1252"


def load_bytes(tmp_path, data: bytes, name: str = "e.fx"):
    path = tmp_path / name
    path.write_bytes(data)
    diag = Diagnostics()
    return parse_file(str(path), diag), diag, path


def test_a_windows_1252_comment_warns_once_at_the_first_bad_byte(tmp_path):
    data = b"// caf\xe9 cr\xe8me\nfloat a = 1; // na\xefve\n"
    effect, diag, path = load_bytes(tmp_path, data)
    assert list(effect.parameters) == ["a"]
    # 'caf' ends at column 6, so the byte 0xE9 is column 7 of line 1; the later bad bytes add nothing.
    assert diag.warnings == [f"{path}:1:7: warning: {NOT_UTF8.format(0xE9)}\n    // café crème\n          ^"]


def test_a_gbk_comment(tmp_path):
    comment = "// 纹理混合\n".encode("gbk")  # first byte 0xCE, not a valid UTF-8 sequence start here
    effect, diag, path = load_bytes(tmp_path, b"float x = 1;\n" + comment + b"float y = 2;\n")
    assert list(effect.parameters) == ["x", "y"]
    assert len(diag.warnings) == 1
    assert diag.warnings[0].startswith(f"{path}:2:4: warning: {NOT_UTF8.format(comment[3])}")


def test_a_shift_jis_comment(tmp_path):
    comment = "/* テクスチャ */".encode("shift_jis")
    effect, diag, _ = load_bytes(tmp_path, comment + b"\nfloat z = 3;\n")
    assert list(effect.parameters) == ["z"]
    assert len(diag.warnings) == 1


def test_a_windows_1252_string_literal_is_read_as_windows_1252(tmp_path):
    effect, diag, _ = load_bytes(tmp_path, b'float a < string UIName = "Caf\xe9"; > = 1;\n')
    assert effect.parameters["a"].annotations["UIName"] == "Café"
    assert len(diag.warnings) == 1


def test_bytes_windows_1252_leaves_undefined_become_replacement_characters():
    source = decode_bytes(b"// \x81\x8d\n", "x.fx", Diagnostics())
    assert source.text == "// \ufffd\ufffd\n"


@pytest.mark.parametrize("bom, codec", [(b"\xff\xfe", "utf-16-le"), (b"\xfe\xff", "utf-16-be")])
def test_utf16_with_a_bom(tmp_path, bom, codec):
    effect, diag, _ = load_bytes(tmp_path, bom + ("// 注释\n" + BODY).encode(codec))
    assert list(effect.parameters) == ["a", "b"]
    assert diag.warnings == []


def test_utf8_with_a_bom_keeps_columns(tmp_path):
    path = tmp_path / "bom.fx"
    path.write_bytes(b"\xef\xbb\xbffloat a = 1.2.3;\n")
    with pytest.raises(EffectError) as info:
        parse_file(str(path), Diagnostics())
    assert info.value.render().splitlines()[0] == f"{path}:1:11: error: invalid number '1.2.3'"


@pytest.mark.parametrize("newline", [b"\r\n", b"\r"])
def test_crlf_and_lone_cr_line_ends(tmp_path, newline):
    path = tmp_path / "crlf.fx"
    path.write_bytes(newline.join([b"float a = 1;", b"#define B 2", b"float b = B;", b"float c = 1.2.3;", b""]))
    with pytest.raises(EffectError) as info:
        parse_file(str(path), Diagnostics())
    assert info.value.render() == (f"{path}:4:11: error: invalid number '1.2.3'\n"
                                   "    float c = 1.2.3;\n"
                                   "              ^~~~~")


def test_an_included_file_that_is_not_utf8_warns_in_its_own_name(tmp_path):
    main = tmp_path / "main.fx"
    main.write_text('#include "old.fxh"\n#include "old.fxh"\n', encoding="utf-8")
    diag = Diagnostics()
    (tmp_path / "old.fxh").write_bytes(b"#pragma once\n// \xa9 2004 Studio\nfloat fromOld;\n")
    effect = parse_file(str(main), diag)
    assert list(effect.parameters) == ["fromOld"]
    assert diag.warnings == [f"{tmp_path / 'old.fxh'}:2:4: warning: {NOT_UTF8.format(0xA9)}\n"
                             "    // © 2004 Studio\n       ^"]


def test_a_yaml_effect_in_windows_1252_with_crlf(tmp_path):
    data = (b"# r\xe9glages\r\ncode: |\r\n  float k = 2;\r\ntechniques:\r\n  T:\r\n    - name: P\r\n"
            b"      states:\r\n        CullMode: None\r\n")
    effect, diag, _ = load_bytes(tmp_path, data, "e.yaml")
    assert list(effect.parameters) == ["k"]
    assert len(diag.warnings) == 1 and ":1:4: warning: this file is not UTF-8" in diag.warnings[0]


def test_a_nul_byte_is_one_located_error(tmp_path):
    path = tmp_path / "bin.fx"
    path.write_bytes(b"float a;\nfl\x00oat\n")
    with pytest.raises(EffectError) as info:
        parse_file(str(path), Diagnostics())
    assert info.value.render() == (
        f"{path}:2:3: error: this is not a text file: it contains a NUL character (is it binary, or UTF-16 "
        "without a byte-order mark?)\n    fl\u2400oat\n      ^")


def test_a_binary_file_through_the_cli_exits_2_without_a_traceback(tmp_path):
    path = tmp_path / "image.fx"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00")
    run = subprocess.run([sys.executable, "-m", "ffpipe.cli", "compile", str(path), "-o", str(tmp_path)],
                         capture_output=True, text=True)
    assert run.returncode == 2
    assert "Traceback" not in run.stderr
    # Line 1 is '\x89PNG' (read as Windows-1252: '‰PNG'), CRLF, line 2 is '\x1a', LF: the NUL starts line 3.
    assert run.stderr.splitlines()[0] == f"{path}:3:1: error: this is not a text file: it contains a NUL " \
                                         "character (is it binary, or UTF-16 without a byte-order mark?)"
