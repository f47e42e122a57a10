"""Source locations and every user-facing message: `file:line:col: error: ...` with the line and a caret."""

from __future__ import annotations

import difflib
from collections.abc import Iterable
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Source:
    """The text of one input file, kept so that any message can quote its line."""

    path: str
    text: str = field(repr=False)

    def line_text(self, line: int) -> str:
        lines = self.text.split("\n")  # only LF ends a line, as for the parser (form feeds do not)
        return lines[line - 1] if 0 < line <= len(lines) else ""


@dataclass(frozen=True)
class Span:
    """A place in a source: 1-based line and column, and how many characters the caret covers.

    `notes` say how text at this place came to be there ("in expansion of macro X, ..."); every message
    located at the span prints them after its own notes.
    """

    source: Source | None
    line: int
    col: int
    length: int = 1
    notes: tuple[str, ...] = field(default=(), compare=False)

    @property
    def path(self) -> str:
        return self.source.path if self.source else "<input>"


NOWHERE = Span(None, 0, 0)


def format_message(span: Span | None, severity: str, message: str) -> str:
    """Render one message; with a known location, quote the line and put a caret under the column."""
    if span is None or span.line <= 0:
        where = span.path if span is not None and span.source else "ffpipe"
        return f"{where}: {severity}: {message}"
    head = f"{span.path}:{span.line}:{span.col}: {severity}: {message}"
    text = span.source.line_text(span.line) if span.source else ""
    if not text:
        return head
    expanded = text.expandtabs(1)
    caret = " " * (span.col - 1) + "^" + "~" * max(0, min(span.length, len(expanded) - span.col + 1) - 1)
    return f"{head}\n    {expanded}\n    {caret}"


class FfpipeError(Exception):
    """Any failure caused by the user's input or environment; the CLI prints it and exits with `exit_code`."""

    exit_code = 2

    def __init__(self, message: str, span: Span | None = None, notes: Iterable[str] = ()):
        super().__init__(message)
        self.message = message
        self.span = span
        self.notes = [*notes, *(span.notes if span is not None else ())]

    def render(self) -> str:
        text = format_message(self.span, "error", self.message)
        return "\n".join([text, *(f"note: {n}" for n in self.notes)])

    def __str__(self) -> str:
        return self.render()


class EffectError(FfpipeError):
    """A mistake in an effect file (syntax, types, states, bindings)."""


class UsageError(FfpipeError):
    """A mistake on the command line or in a value the user passed."""


class EnvironmentUnavailable(FfpipeError):
    """The machine cannot do what was asked (no GL context, missing tool): exit code 3."""

    exit_code = 3


@dataclass
class Diagnostics:
    """Collects warnings; with `strict`, a warning is raised as an error instead."""

    strict: bool = False
    warnings: list[str] = field(default_factory=list)

    def warn(self, message: str, span: Span | None = None) -> None:
        if self.strict:
            raise EffectError(message + " (an error under --strict)", span)
        text = format_message(span, "warning", message)
        text = "\n".join([text, *(f"note: {n}" for n in (span.notes if span is not None else ()))])
        if text not in self.warnings:
            self.warnings.append(text)


def suggest(word: str, choices: Iterable[str]) -> str:
    """' (did you mean X?)' for the nearest of `choices`, compared case-insensitively, or ''."""
    by_lower = {c.lower(): c for c in choices}
    match = difflib.get_close_matches(word.lower(), list(by_lower), n=1, cutoff=0.6)
    return f" (did you mean '{by_lower[match[0]]}'?)" if match else ""
