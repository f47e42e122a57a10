"""The preprocessed text and its map back to the files: every output position to a file, line and column.

Output line k starts with text from one source line (its origin). Text up to the first macro use on a line
sits at the line and column it has in its file, so positions in it map by the origin alone. A macro's
expansion starts at the column of its use; it and the text after it on that line are recorded as pieces:
where each token is in the output, and the span it stands for (with "in expansion of macro" notes). Text on
the lines after a call that spans lines is back at its own columns.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass, field

from ...diagnostics import Source, Span
from .lexer import Token

# Pairs of characters that would lex as one token if printed together.
_JOINING = {"//", "/*", "*/", "++", "--", "+=", "-=", "->", "&&", "||", "<<", ">>", "==", "!=", "<=", ">=",
            "*=", "/=", "%=", "&=", "|=", "^=", "##", "::", ".."}
_WORDLIKE = set("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.")
# `ffpipe preprocess` writes blank lines for a gap up to this long, and a #line marker for a longer one.
MAX_BLANK_RUN = 8


@dataclass(frozen=True)
class Piece:
    col: int  # 1-based output column
    token: Token  # what the text stands for: its span, or for text from a macro body the macro's use

    @property
    def linear(self) -> bool:
        """Spelled in a file: columns inside the piece map one to one."""
        return not self.token.from_body


@dataclass
class Preprocessed:
    """The text the parser reads; `origins[k]` is the (source, line) output line k+1 starts from."""

    text: str
    origins: list[tuple[Source, int]] = field(default_factory=list)
    sources: list[Source] = field(default_factory=list)
    pieces: dict[int, list[Piece]] = field(default_factory=dict)  # by 0-based output line

    def span(self, line: int, col: int, length: int = 1) -> Span:
        """Map a 1-based position in `text` back to the file it came from."""
        if not self.origins:
            return Span(self.sources[0] if self.sources else None, line, col, length)
        index = min(max(line, 1), len(self.origins)) - 1
        source, src_line = self.origins[index]
        if line > len(self.origins):  # one past the end: the end of the last line
            return Span(source, src_line, len(source.line_text(src_line)) + 1, length)
        pieces = self.pieces.get(index)
        if pieces:
            k = bisect.bisect_right([p.col for p in pieces], col) - 1
            if k >= 0:
                piece = pieces[k]
                s = piece.token.span()
                if piece.linear:
                    return Span(s.source, s.line, s.col + col - piece.col, length, s.notes)
                return s
        return Span(source, src_line, col, length)

    def expanded_text(self) -> str:
        """The text with `#line` markers where the file changes or skips lines (`ffpipe preprocess`)."""
        out: list[str] = []
        last: tuple[Source | None, int] = (None, 0)
        for text, (source, line) in zip(self.text.split("\n"), self.origins, strict=False):
            text = text.rstrip()
            if not text:
                continue
            same_file, gap = source is last[0], line - last[1] - 1
            if not same_file or not 0 <= gap <= MAX_BLANK_RUN:
                path = source.path.replace("\\", "\\\\").replace('"', '\\"')
                out.append(f'#line {line} "{path}"')
            else:
                out.extend([""] * gap)
            out.append(text)
            last = (source, line)
        return "\n".join(out) + "\n"


class OutputBuilder:
    """Lays tokens out line by line as described in the module docstring."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self.origins: list[tuple[Source, int]] = []
        self.pieces: dict[int, list[Piece]] = {}
        self._aligned = True  # the current line so far is its origin line, columns unchanged

    def _new_line(self, source: Source, line: int) -> None:
        self.lines.append("")
        self.origins.append((source, line))
        self._aligned = True

    def advance(self, source: Source, line: int) -> None:
        """Make the current output line the one for `line` of `source` (new lines for skipped ones)."""
        if not self.origins or self.origins[-1][0] is not source or line < self.origins[-1][1]:
            self._new_line(source, line)
            return
        while self.origins[-1][1] < line:
            self._new_line(source, self.origins[-1][1] + 1)

    def place(self, tok: Token, blanked: str) -> None:
        """Append one output token; `blanked` is the comment-free text of the token's (or its use's) line."""
        if tok.site is None:
            self.advance(tok.source, tok.line)
            target = tok.col - 1
        else:
            site = tok.site
            current = self.origins[-1] if self.origins else None
            if current is None or current[0] is not site.source or current[1] < site.line:
                self.advance(site.source, site.line)
            target = site.col - 1 if self.origins[-1] == (site.source, site.line) else 0
        cur = self.lines[-1]
        if self._aligned and len(cur) <= target:
            gap = blanked[len(cur):target]  # keeps tabs; other text there was consumed by a macro call
            cur += "".join(c if c == "\t" else " " for c in gap) + " " * (target - len(cur) - len(gap))
        elif cur and (tok.space or cur[-1] + tok.text[0] in _JOINING
                      or (cur[-1] in _WORDLIKE and tok.text[0] in _WORDLIKE)):
            cur += " "
        col = len(cur) + 1
        if tok.site is not None or col != tok.col:
            self._aligned = False
        if not self._aligned:
            self.pieces.setdefault(len(self.lines) - 1, []).append(Piece(col, tok))
        self.lines[-1] = cur + tok.text

    def place_line(self, tokens: list[Token], blanked: str) -> None:
        """The tokens of one physical line that expands to itself: the line as is, when it starts an output
        line (as it does unless an expansion is already there); else token by token."""
        self.advance(tokens[0].source, tokens[0].line)
        if self.lines[-1] == "" and self._aligned:
            self.lines[-1] = blanked.rstrip()
            return
        for tok in tokens:
            self.place(tok, blanked)

    def result(self, sources: list[Source]) -> Preprocessed:
        if not self.lines:
            self._new_line(sources[0], 1)
        return Preprocessed("\n".join(self.lines) + "\n", self.origins, sources, self.pieces)
