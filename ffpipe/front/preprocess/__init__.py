"""The C preprocessor effect files rely on, with a map from every output position back to its file.

Modules: `decoding` (input bytes to text), `lexer` (preprocessing tokens), `macros` (definitions and
expansion), `expression` (`#if` values), `includes` (where `#include` looks), `directives` (the preprocessor
itself), `sourcemap` (the output text and its map).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from ...diagnostics import Diagnostics, Source
from .decoding import decode_bytes, normalize_newlines, read_source
from .directives import Preprocessor
from .sourcemap import Preprocessed

__all__ = ["Preprocessed", "decode_bytes", "normalize_newlines", "preprocess", "read_source"]


def preprocess(source: Source, defines: Mapping[str, str] | None = None, include_dirs: Sequence[str | Path] = (),
               diagnostics: Diagnostics | None = None, display: Source | None = None) -> Preprocessed:
    """Run the preprocessor over `source`.

    `defines` are `-D` macros (NAME, or NAME(params), to the body text), `include_dirs` the `-I` folders searched
    after the including files' folders. Warnings (a file that is not UTF-8, a redefined macro, `#warning`) go to
    `diagnostics`. With `display`, positions in `source` itself are reported against `display`, which has the
    same lines and columns (the YAML front end's code block).
    """
    if "\r" in source.text:
        source = Source(source.path, normalize_newlines(source.text))
    pre = Preprocessor(defines, include_dirs, diagnostics)
    pre.run(source, display if display is not None else source)
    return pre.result()
