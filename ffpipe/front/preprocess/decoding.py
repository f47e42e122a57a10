"""Input files' bytes to text: UTF-8 (with or without a BOM), UTF-16 with a BOM, or legacy 8-bit code pages.

Effect files of the D3DX era are often not UTF-8: comments in Windows-1252, GBK or Shift-JIS are common. Bytes
that are not valid UTF-8 are read as Windows-1252 (the five bytes it leaves undefined become U+FFFD), with one
warning per file located at the first such byte. Every line end (CRLF, lone CR, LF) becomes LF. A file with a
NUL character is not text: one located error. Nothing here raises UnicodeDecodeError.
"""

from __future__ import annotations

import codecs
from pathlib import Path

from ...diagnostics import Diagnostics, EffectError, Source, Span, UsageError

_BOMS = ((codecs.BOM_UTF8, "utf-8"), (codecs.BOM_UTF16_LE, "utf-16-le"), (codecs.BOM_UTF16_BE, "utf-16-be"))
LEGACY_CODEPAGE = "cp1252"


def _legacy_byte(error: UnicodeError) -> tuple[str, int]:
    """A decode error handler: each byte that is not UTF-8 is read as Windows-1252 (or U+FFFD)."""
    assert isinstance(error, UnicodeDecodeError)
    bad = error.object[error.start:error.end]
    return bad.decode(LEGACY_CODEPAGE, errors="replace"), error.end


codecs.register_error("ffpipe-legacy", _legacy_byte)


def _position(text: str, index: int) -> tuple[int, int]:
    """1-based line and column of character `index` of LF-only `text`."""
    line = text.count("\n", 0, index) + 1
    return line, index - (text.rfind("\n", 0, index) + 1) + 1


def normalize_newlines(text: str) -> str:
    return text.replace("\r\n", "\n").replace("\r", "\n")


def decode_bytes(data: bytes, path: str, diagnostics: Diagnostics | None = None) -> Source:
    """The text of an input file named `path`; warns (once) through `diagnostics` when it is not UTF-8."""
    encoding, body = "utf-8", data
    for bom, name in _BOMS:
        if data.startswith(bom):
            encoding, body = name, data[len(bom):]
            break
    warning = None
    try:
        text = body.decode(encoding)
    except UnicodeDecodeError as exc:
        if encoding == "utf-8":
            text = body.decode("utf-8", errors="ffpipe-legacy")
            head = body[:exc.start].decode("utf-8")  # valid by definition
            warning = (f"this file is not UTF-8 (byte 0x{body[exc.start]:02X}); bytes that are not UTF-8 are "
                       "read as Windows-1252", head)
        else:
            text = body.decode(encoding, errors="replace")
            head = body[:exc.start - exc.start % 2].decode(encoding, errors="replace")
            warning = (f"this file is not valid {encoding.upper()} (it starts with a byte-order mark); the bad "
                       "bytes are read as U+FFFD", head)
    text = normalize_newlines(text)
    source = Source(path, text)
    if "\x00" in text:
        line, col = _position(text, text.index("\x00"))
        shown = "".join("\N{SYMBOL FOR NULL}" if c == "\x00" else c for c in text)
        raise EffectError("this is not a text file: it contains a NUL character (is it binary, or UTF-16 "
                          "without a byte-order mark?)", Span(Source(path, shown), line, col))
    if warning is not None and diagnostics is not None:
        message, head = warning
        before = normalize_newlines(head)
        line, col = _position(before, len(before))
        diagnostics.warn(message, Span(source, line, col))
    return source


def read_source(path: str | Path, diagnostics: Diagnostics | None = None, what: str = "effect file") -> Source:
    """Read and decode one input file; a file that cannot be read is a UsageError naming `what`."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise UsageError(f"cannot read {what} '{path}': {exc.strerror}") from None
    return decode_bytes(data, str(path), diagnostics)
