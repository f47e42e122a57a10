"""The preprocessor proper: reads files line by line, runs the directives, expands the text lines.

Directives: `#include`, `#define`, `#undef`, `#if/#ifdef/#ifndef/#elif/#else/#endif`, `#line` (and the `# N
"file"` markers that `ffpipe preprocess` and C preprocessors write), `#error`, `#warning`, `#pragma` (`once`
is honoured, the others are ignored, as fxc does with the ones it does not know).
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from ...diagnostics import Diagnostics, EffectError, Source, Span, UsageError
from .decoding import decode_bytes
from .expression import evaluate
from .includes import find_include
from .lexer import LogicalLine, Token, lex_file, spell
from .macros import Expander, parse_define
from .sourcemap import OutputBuilder, Preprocessed

MAX_INCLUDE_DEPTH = 32
_DEFINE_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\([A-Za-z0-9_,.\s]*\))?")


@dataclass
class _Group:
    """One #if ... #endif: whether the text around it is taken, whether a branch was taken, the #if."""

    outer: bool
    taken: bool
    span: Span
    seen_else: bool = False


class _File:
    """One file being read: its logical lines, where we are, and the `#line` renumbering in force."""

    def __init__(self, source: Source, shown: Source):
        self.source, self.shown = source, shown
        self.lines, self.blanked = lex_file(shown, source.text)
        self.index = 0
        self.view, self.delta = shown, 0

    def take(self) -> LogicalLine:
        line = self.lines[self.index]
        self.index += 1
        if self.view is not self.shown:  # after a #line
            for tok in line.tokens:
                tok.source, tok.line = self.view, tok.line + self.delta
        return line

    def more_text(self) -> list[Token] | None:
        """The tokens of the next text line with any, for a macro call whose arguments go on; None at a
        directive or the end of the file."""
        while self.index < len(self.lines) and not self.lines[self.index].directive:
            line = self.take()
            if line.tokens:
                return line.tokens
        return None

    def blanked_line(self, tok: Token) -> str:
        line = tok.site.line if tok.site is not None else tok.line
        row = line - self.delta - 1
        return self.blanked[row] if 0 <= row < len(self.blanked) else ""

    def renumber(self, line: int, name: str | None) -> None:
        """`#line line "name"`: the next physical line is `line` of `name`."""
        following = self.lines[self.index].first_line if self.index < len(self.lines) else len(self.blanked) + 1
        self.delta = line - following
        rows = self.source.text.split("\n")
        text = "\n" * self.delta + self.source.text if self.delta >= 0 else "\n".join(rows[-self.delta:])
        self.view = Source(name if name is not None else self.view.path, text)


class Preprocessor:
    """One run: the macros (the `-D` ones first), the files open, and the output being laid out."""

    def __init__(self, defines: Mapping[str, str] | None = None, include_dirs: Sequence[str | Path] = (),
                 diagnostics: Diagnostics | None = None):
        self.macros: dict = {}
        self.expander = Expander(self.macros)
        self.include_dirs = [str(d) for d in include_dirs]
        self.diagnostics = diagnostics if diagnostics is not None else Diagnostics()
        self.out = OutputBuilder()
        self.sources: list[Source] = []
        self.once: set[str] = set()
        self.includers: list[str] = []
        for name, value in (defines or {}).items():
            self.define_from_command_line(name, value)

    def define_from_command_line(self, name: str, value: str) -> None:
        """`-D NAME=VALUE` (or `NAME(a,b)=...`); `value` is lexed as a macro body."""
        if not _DEFINE_NAME.fullmatch(name.strip()):
            raise UsageError(f"-D expects NAME or NAME=VALUE with NAME a C identifier, got '{name}'")
        source = Source("<command line>", f"{name.strip()} {value}")
        lines, _ = lex_file(source)
        macro = parse_define(lines[0].tokens, Span(source, 0, 0))
        self.macros[macro.name] = replace(macro, where=Span(source, 0, 0))

    def run(self, source: Source, shown: Source, depth: int = 0) -> None:
        self.sources.append(shown)
        file = _File(source, shown)
        self.includers.append(source.path)
        self.out.advance(shown, 1)
        try:
            self._lines(file, depth)
        finally:
            self.includers.pop()

    def result(self) -> Preprocessed:
        return self.out.result(self.sources)

    def _lines(self, file: _File, depth: int) -> None:
        groups: list[_Group] = []
        active = True
        while file.index < len(file.lines):
            line = file.take()
            if line.directive:
                active = self._directive(line.tokens, file, groups, active, depth)
            elif active and line.tokens:
                first, last = line.tokens[0], line.tokens[-1]
                if first.line == last.line and not any(t.kind == "id" and (t.text in self.macros or t.text ==
                                                                           "__LINE__") for t in line.tokens):
                    self.out.place_line(line.tokens, file.blanked_line(first))  # nothing to expand
                    continue
                for tok in self.expander.expand(line.tokens, file.more_text):
                    self.out.place(tok, file.blanked_line(tok))
        if groups:
            raise EffectError("#if without #endif", groups[-1].span)

    def _directive(self, toks: list[Token], file: _File, groups: list[_Group], active: bool, depth: int) -> bool:
        """Run one directive line; returns whether the text after it is taken."""
        hash_tok = toks[0]
        word = toks[1] if len(toks) > 1 else None
        name = word.text if word is not None and word.kind == "id" else ""
        length = word.col + len(word.text) - hash_tok.col if word is not None and word.line == hash_tok.line else 1
        span = Span(file.view, hash_tok.line, hash_tok.col, length)
        args = toks[2:]
        if name in ("if", "ifdef", "ifndef"):
            taking = active and self._condition(name, args, span)
            groups.append(_Group(active, taking, span))
            return taking
        if name in ("elif", "else"):
            if not groups:
                raise EffectError(f"#{name} without #if", span)
            group = groups[-1]
            if group.seen_else:
                raise EffectError(f"#{name} after #else", span, [f"the #if is at {_at(group.span)}"])
            if name == "else":
                group.seen_else = True
                taking = group.outer and not group.taken
            else:
                taking = group.outer and not group.taken and self._condition("if", args, span)
            group.taken = group.taken or taking
            return taking
        if name == "endif":
            if not groups:
                raise EffectError("#endif without #if", span)
            return groups.pop().outer
        if not active or word is None:
            return active  # a skipped line, or the null directive '#'
        if word.kind == "num":
            self._renumber(toks[1:], span, file)
        elif name == "define":
            self._define(args, span)
        elif name == "undef":
            if not args or args[0].kind != "id":
                raise EffectError("#undef needs a macro name", span)
            self.macros.pop(args[0].text, None)
        elif name == "include":
            self._include(args, span, depth)
        elif name == "line":
            self._renumber(self.expander.expand(args), span, file)
        elif name == "error":
            raise EffectError(f"#error {spell(args)}".rstrip(), span)
        elif name == "warning":
            self.diagnostics.warn(f"#warning {spell(args)}".rstrip(), span)
        elif name == "pragma":
            if args and args[0].text == "once" and not file.source.path.startswith("<"):
                self.once.add(os.path.realpath(file.source.path))
        else:
            raise EffectError(f"unknown preprocessor directive '#{word.text}'", span)
        return active

    def _condition(self, kind: str, args: list[Token], span: Span) -> bool:
        if kind == "if":
            return evaluate(args, self.expander, span) != 0
        if not args or args[0].kind != "id":
            raise EffectError(f"#{kind} needs a macro name", args[0].span() if args else span)
        return (args[0].text in self.macros) == (kind == "ifdef")

    def _define(self, args: list[Token], span: Span) -> None:
        macro = parse_define(args, span)
        old = self.macros.get(macro.name)
        if old is not None and not old.same_as(macro):
            self.diagnostics.warn(f"macro '{macro.name}' redefined",
                                  replace(macro.where, notes=(f"the previous definition is at {old.defined_at}",)))
        self.macros[macro.name] = macro

    def _renumber(self, args: list[Token], span: Span, file: _File) -> None:
        if not args or args[0].kind != "num" or not args[0].text.isdigit():
            raise EffectError("#line needs a line number", args[0].span() if args else span)
        name = None
        if len(args) > 1:
            if args[1].kind != "str":
                raise EffectError('#line takes a line number and an optional "file name"', args[1].span())
            name = args[1].text[1:-1].replace('\\"', '"').replace("\\\\", "\\")
        file.renumber(int(args[0].text), name)

    def _include(self, args: list[Token], span: Span, depth: int) -> None:
        if args and args[0].kind != "str" and args[0].text != "<":
            args = self.expander.expand(args)  # #include MACRO
        if len(args) == 1 and args[0].kind == "str":
            name = args[0].text[1:-1]
        elif len(args) >= 3 and args[0].text == "<" and args[-1].text == ">":
            name = spell(args[1:-1])
        else:
            raise EffectError('#include needs "FILE" or <FILE>', args[0].span() if args else span)
        if depth + 1 > MAX_INCLUDE_DEPTH:
            raise EffectError(f"#include nested more than {MAX_INCLUDE_DEPTH} deep (does '{name}' include "
                              "itself without an include guard?)", span)
        found = find_include(name, self.includers, self.include_dirs)
        searched = ", ".join(f"'{folder or '.'}'" for folder in found.searched)
        if found.path is None:
            raise EffectError(f"cannot read included file '{name}': No such file or directory", span,
                              [f"searched {searched}"] if searched else [])
        if found.case_mismatch:
            self.diagnostics.warn(f"included file '{name}' found as '{found.path}', whose letter case differs",
                                  span)
        if os.path.realpath(found.path) in self.once:
            return
        try:
            data = Path(found.path).read_bytes()
        except OSError as exc:
            raise EffectError(f"cannot read included file '{name}': {exc.strerror}", span) from None
        source = decode_bytes(data, found.path, self.diagnostics)
        self.run(source, source, depth + 1)


def _at(span: Span) -> str:
    return f"{span.path}:{span.line}"
