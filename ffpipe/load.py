"""Load an effect file all the way to validated IR: parse, lower the fixed-function stages, validate."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

from . import ffp, front
from .diagnostics import Diagnostics, EffectError, Span, UsageError
from .ir import validate
from .ir.module import Effect


def load(path: str | Path, *, diagnostics: Diagnostics | None = None, strict: bool = False,
         defines: Mapping[str, str] | None = None, include_dirs: Sequence[str | Path] = ()) -> Effect:
    """The effect at `path` (.fx, or .yaml/.yml) with every pass lowered and validated.

    Warnings go to `diagnostics` (a fresh one when None); with `strict` they are errors. `defines` (macro name
    to body text, as `-D NAME=VALUE`) and `include_dirs` (`-I DIR`) go to the preprocessor.
    """
    diag = diagnostics if diagnostics is not None else Diagnostics(strict=strict)
    file = Path(path)
    if not file.is_file():
        raise UsageError(f"no such effect file: {file}")
    # .yaml/.yml go to the YAML front end
    effect = front.parse_file(file, diag, defines=defines, include_dirs=include_dirs)
    effect.include_dirs = [str(d) for d in include_dirs]  # texture files are searched there too
    return lower_effect(effect, diag)


def load_text(text: str, path: str = "<string>", *, diagnostics: Diagnostics | None = None,
              strict: bool = False, defines: Mapping[str, str] | None = None,
              include_dirs: Sequence[str | Path] = ()) -> Effect:
    """Like `load`, for .fx text held in memory (`path` names it in messages and anchors #include)."""
    diag = diagnostics if diagnostics is not None else Diagnostics(strict=strict)
    effect = front.parse_text(text, path, diag, defines=defines, include_dirs=include_dirs)
    effect.include_dirs = [str(d) for d in include_dirs]
    return lower_effect(effect, diag)


def lower_effect(effect: Effect, diag: Diagnostics) -> Effect:
    """Lower every pass's fixed-function state into IR and validate every program: texture shaders, and each
    pass (its programs and their link)."""
    for texture in effect.textures.values():
        if texture.function is not None:
            validate.validate_program(texture.function)
    for technique in effect.techniques:
        if technique.error is not None:  # the front end found it invalid
            continue
        try:
            ffp.lower_passes(effect, technique.passes, ffp.DEFAULT_DEVICE, diag)
        except EffectError as err:  # one invalid technique does not sink the file (D3DX ValidateTechnique)
            technique.error = err
    return effect.require_valid_techniques() if diag.strict else effect


def report_invalid_techniques(effect: Effect, diag: Diagnostics, named: str | None = None) -> None:
    """Warn once per invalid technique, quoting its located error, except the one the user `named` (selecting
    it raises that error). (Under --strict, `lower_effect` has already raised the first one.)"""
    for technique in effect.techniques:
        if technique.error is None or technique.name == named:
            continue
        diag.warn(f"technique '{technique.name}' is invalid: {technique.error.render()}",
                  Span(effect.source, 0, 0))
