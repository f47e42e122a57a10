"""The .fx front end: preprocess, parse (fx.lark), lower to the IR Effect. No fixed-function lowering here."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from ..diagnostics import Diagnostics, Source
from ..ir.module import Effect
from .fx.lower import lower_effect
from .fx.parser import parse_source
from .preprocess import normalize_newlines, read_source

__all__ = ["parse_file", "parse_text"]


def parse_text(text: str, path: str = "<string>", diagnostics: Diagnostics | None = None, *,
               defines: Mapping[str, str] | None = None, include_dirs: Sequence[str | Path] = ()) -> Effect:
    """Parse effect source text; `path` names it in messages and anchors relative #include and image paths.

    `defines` are `-D` macros (name to body text), `include_dirs` the `-I` folders.
    """
    source = Source(path, normalize_newlines(text))
    tree = parse_source(source, defines, include_dirs=include_dirs, diagnostics=diagnostics)
    return lower_effect(tree, source, diagnostics)


def parse_file(path: str | Path, diagnostics: Diagnostics | None = None, *, defines: Mapping[str, str] | None = None,
               include_dirs: Sequence[str | Path] = ()) -> Effect:
    """Parse an effect file (.fx; .yaml/.yml goes through the YAML front end), decoded as `read_source` says."""
    source = read_source(path, diagnostics)
    if str(path).lower().endswith((".yaml", ".yml")):
        from .yaml_front import parse_yaml

        return parse_yaml(source.text, source.path, diagnostics, defines=defines, include_dirs=include_dirs)
    return parse_text(source.text, source.path, diagnostics, defines=defines, include_dirs=include_dirs)
