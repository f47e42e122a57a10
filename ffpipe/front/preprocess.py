"""A small C-style preprocessor for effect files: `#include "file"`, object-like `#define`, conditionals.

It keeps one entry per output line saying which file and line it came from, so that a parse error in an
included file points at that file. Directive lines become empty lines; columns are kept as written except
where a macro was substituted.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable
from dataclasses import dataclass, field

from ..diagnostics import EffectError, Source, Span

_DIRECTIVE = re.compile(r"^\s*#\s*([A-Za-z_]*)\s*(.*?)\s*$")
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_MAX_INCLUDE_DEPTH = 32


@dataclass
class Preprocessed:
    """The text the parser reads, and for each of its lines (0-based) the source file and 1-based line."""

    text: str
    origins: list[tuple[Source, int]] = field(default_factory=list)
    sources: list[Source] = field(default_factory=list)

    def span(self, line: int, col: int, length: int = 1) -> Span:
        """Map a 1-based position in `text` back to its source file."""
        if not self.origins:
            return Span(self.sources[0] if self.sources else None, line, col, length)
        index = min(max(line, 1), len(self.origins)) - 1
        source, src_line = self.origins[index]
        if line > len(self.origins):  # one past the end: the end of the last line
            col = len(source.line_text(src_line)) + 1
        return Span(source, src_line, col, length)


def _strip_comment(text: str) -> str:
    """Directive arguments end at a // comment (block comments on directive lines are rare; not handled)."""
    cut = text.find("//")
    return (text[:cut] if cut >= 0 else text).strip()


class _Preprocessor:
    def __init__(self, defines: dict[str, str] | None = None):
        self.defines: dict[str, str] = dict(defines or {})
        self.lines: list[str] = []
        self.origins: list[tuple[Source, int]] = []
        self.sources: list[Source] = []

    def run(self, source: Source, depth: int = 0) -> None:
        self.sources.append(source)
        # Each frame: (taking lines now, some branch already taken, span of the #if).
        stack: list[tuple[bool, bool, Span]] = []
        active = True
        in_comment = False
        for number, line in enumerate(source.text.splitlines(), start=1):
            match = None if in_comment else _DIRECTIVE.match(line)
            if match is None:
                in_comment = _ends_in_comment(line, in_comment)
                self._emit(self._substitute(line) if active else "", source, number)
                continue
            name, arg = match.group(1), _strip_comment(match.group(2))
            span = Span(source, number, line.index("#") + 1, len(name) + 1)
            if name in ("ifdef", "ifndef", "if"):
                taking = self._condition(name, arg, span)
                stack.append((active, taking, span))
                active = active and taking
            elif name in ("else", "elif"):
                if not stack:
                    raise EffectError(f"#{name} without #if", span)
                outer, taken, start = stack[-1]
                taking = not taken and (name == "else" or self._condition("if", arg, span))
                stack[-1] = (outer, taken or taking, start)
                active = outer and taking
            elif name == "endif":
                if not stack:
                    raise EffectError("#endif without #if", span)
                active = stack.pop()[0]
            elif not active:
                pass
            elif name == "define":
                self._define(arg, span)
            elif name == "undef":
                self.defines.pop(arg, None)
            elif name == "include":
                self._include(arg, source, span, depth)
                continue
            elif name in ("pragma", "line", ""):
                pass
            elif name == "error":
                raise EffectError(f"#error {arg}", span)
            else:
                raise EffectError(f"unknown preprocessor directive '#{name}'", span)
            self._emit("", source, number)
        if stack:
            raise EffectError("#if without #endif", stack[-1][2])

    def _emit(self, text: str, source: Source, number: int) -> None:
        self.lines.append(text)
        self.origins.append((source, number))

    def _condition(self, kind: str, arg: str, span: Span) -> bool:
        if kind == "ifdef":
            return arg in self.defines
        if kind == "ifndef":
            return arg not in self.defines
        text = self._substitute(arg).strip()
        defined = re.fullmatch(r"defined\s*\(?\s*([A-Za-z_]\w*)\s*\)?", text)
        if defined:
            return defined.group(1) in self.defines
        if re.fullmatch(r"[0-9]+", text):
            return int(text) != 0
        raise EffectError(f"#if needs a number or defined(NAME), got '{arg}'", span)

    def _define(self, arg: str, span: Span) -> None:
        match = re.match(r"([A-Za-z_]\w*)(\(?)\s*(.*)$", arg)
        if not match:
            raise EffectError("#define needs a name", span)
        if match.group(2):
            raise EffectError(f"function-like macro '{match.group(1)}' is not supported", span)
        self.defines[match.group(1)] = match.group(3)

    def _include(self, arg: str, source: Source, span: Span, depth: int) -> None:
        match = re.fullmatch(r'"([^"]+)"|<([^>]+)>', arg)
        if not match:
            raise EffectError('#include needs "file"', span)
        name = match.group(1) or match.group(2)
        base = os.path.dirname(source.path) if not source.path.startswith("<") else ""
        path = os.path.normpath(os.path.join(base, name))
        if depth >= _MAX_INCLUDE_DEPTH:
            raise EffectError(f"#include nested too deeply at '{name}'", span)
        try:
            with open(path, encoding="utf-8") as handle:
                text = handle.read()
        except OSError as exc:
            raise EffectError(f"cannot read included file '{name}': {exc.strerror}", span) from None
        self.run(Source(path, text), depth + 1)

    def _substitute(self, line: str) -> str:
        if not self.defines:
            return line
        for _ in range(16):  # a macro may expand to another one
            changed = False

            def repl(m: re.Match[str]) -> str:
                nonlocal changed
                word = m.group(0)
                if word in self.defines:
                    changed = True
                    return self.defines[word]
                return word

            line = _replace_outside_strings(line, repl)
            if not changed:
                break
        return line


def _replace_outside_strings(line: str, repl: Callable[[re.Match[str]], str]) -> str:
    """`line` with `repl` applied to every identifier outside string literals and a trailing // comment."""
    parts = re.split(r'("(?:[^"\\]|\\.)*"|//.*$)', line)
    return "".join(p if i % 2 else _IDENT.sub(repl, p) for i, p in enumerate(parts))


def _ends_in_comment(line: str, in_comment: bool) -> bool:
    """Track /* ... */ across lines so that a '#' inside a block comment is not a directive."""
    i = 0
    while i < len(line):
        if in_comment:
            end = line.find("*/", i)
            if end < 0:
                return True
            in_comment, i = False, end + 2
        else:
            start = line.find("/*", i)
            line_comment = line.find("//", i)
            if start < 0 or (0 <= line_comment < start):
                return False
            in_comment, i = True, start + 2
    return in_comment


def preprocess(source: Source, defines: dict[str, str] | None = None) -> Preprocessed:
    """Expand directives of `source`; included files are read relative to the including file."""
    pre = _Preprocessor(defines)
    pre.run(source)
    return Preprocessed("\n".join(pre.lines) + "\n", pre.origins, pre.sources)
