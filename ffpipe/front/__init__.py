"""The .fx front end: preprocess, parse (fx.lark), lower to the IR Effect. No fixed-function lowering here."""

from __future__ import annotations

from ..diagnostics import Diagnostics, Source, UsageError
from ..ir.module import Effect
from .fx.lower import lower_effect
from .fx.parser import parse_source

__all__ = ["parse_file", "parse_text"]


def parse_text(text: str, path: str = "<string>", diagnostics: Diagnostics | None = None) -> Effect:
    """Parse effect source text; `path` names it in messages and anchors relative #include and image paths."""
    source = Source(path, text)
    return lower_effect(parse_source(source), source, diagnostics)


def parse_file(path: str, diagnostics: Diagnostics | None = None) -> Effect:
    """Parse an effect file (.fx; .yaml/.yml goes through the YAML front end)."""
    try:
        with open(path, encoding="utf-8") as handle:
            text = handle.read()
    except OSError as exc:
        raise UsageError(f"cannot read effect file '{path}': {exc.strerror}") from None
    if str(path).lower().endswith((".yaml", ".yml")):
        from .yaml_front import parse_yaml

        return parse_yaml(text, str(path), diagnostics)
    return parse_text(text, str(path), diagnostics)
