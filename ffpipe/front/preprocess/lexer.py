"""Preprocessing tokens: one file's text as logical lines (`\\` continuations joined) of positioned tokens.

Comments are whitespace; `blanked` gives each physical line with its comments replaced by spaces, so that text
copied around tokens keeps its columns. An unterminated `/*` is a located error.
"""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass

from ...diagnostics import EffectError, Source, Span

_MASTER = re.compile(
    r"""(?P<ws>[ \t\f\v]+)
    |(?P<lc>//)
    |(?P<bc>/\*)
    |(?P<id>[A-Za-z_][A-Za-z0-9_]*)
    |(?P<num>\.?[0-9](?:[eEpP][+-]|[0-9A-Za-z_.])*)
    |(?P<str>"(?:[^"\\]|\\.)*")
    |(?P<punct>\.\.\.|<<=|>>=|\#\#|&&|\|\||==|!=|<=|>=|<<|>>|\+\+|--|->|::|[-+*/%&|^]=
        |[-+*/%&|^~!<>=?:;,.(){}\[\]\#])
    |(?P<other>.)""",
    re.VERBOSE,
)
_SPLICE = re.compile(r"\\[ \t]*$")


class Token:
    """One preprocessing token where it was spelled, and how it got into the output.

    `site` is None for text read from a file as is; for a token produced by a macro expansion it is the
    outermost use of a macro in the file, `notes` name the expansions (innermost first), and `from_body` says
    the token was spelled in a macro's body (or made by `#`/`##`) rather than in the file or an argument.
    `hide` is the set of macro names not expanded again in this token (C's "hide set").
    """

    __slots__ = ("kind", "text", "source", "line", "col", "space", "hide", "notes", "site", "from_body")

    def __init__(self, kind: str, text: str, source: Source, line: int, col: int, space: bool,
                 hide: frozenset[str] = frozenset(), notes: tuple[str, ...] = (), site: Span | None = None,
                 from_body: bool = False):
        self.kind, self.text, self.source, self.line, self.col, self.space = kind, text, source, line, col, space
        self.hide, self.notes, self.site, self.from_body = hide, notes, site, from_body

    def copy(self, **changes) -> Token:
        tok = Token(self.kind, self.text, self.source, self.line, self.col, self.space, self.hide, self.notes,
                    self.site, self.from_body)
        for name, value in changes.items():
            setattr(tok, name, value)
        return tok

    def span(self) -> Span:
        """Where a message about this token points: its spelling, or for body text the macro's use."""
        if self.from_body and self.site is not None:
            return Span(self.site.source, self.site.line, self.site.col, self.site.length, self.notes)
        return Span(self.source, self.line, self.col, max(1, len(self.text)), self.notes)

    def __repr__(self) -> str:
        return f"Token({self.text!r} {self.line}:{self.col})"


@dataclass
class LogicalLine:
    """The tokens of one logical line; `directive` when its first token is `#`."""

    tokens: list[Token]
    first_line: int
    directive: bool


def spell(tokens: list[Token], escape: bool = False) -> str:
    """The tokens as text, one space where they had whitespace between them; `escape` for a string literal."""
    parts = []
    for k, tok in enumerate(tokens):
        text = tok.text.replace("\\", "\\\\").replace('"', '\\"') if escape and tok.kind == "str" else tok.text
        parts.append((" " if tok.space and k > 0 else "") + text)
    return "".join(parts)


def single_token_kind(text: str) -> str | None:
    """The kind of `text` if it lexes as exactly one token (for `##`), else None."""
    m = _MASTER.fullmatch(text)
    return m.lastgroup if m is not None and m.lastgroup not in ("ws", "lc", "bc", "other") else None


def _where(starts: list[int], first: int, offset: int) -> tuple[int, int]:
    """The 1-based physical line and column of `offset` in a logical line made of lines from index `first`."""
    k = bisect.bisect_right(starts, offset) - 1
    return first + k + 1, offset - starts[k] + 1


def _blank(blanked: list[str], starts: list[int], first: int, length: int, a: int, b: int) -> None:
    """Replace logical offsets a..b (a comment) with spaces in the physical lines they lie on."""
    k = bisect.bisect_right(starts, a) - 1
    while a < b:
        end = min(b, starts[k + 1] if k + 1 < len(starts) else length)
        row, c0, c1 = first + k, a - starts[k], end - starts[k]
        blanked[row] = blanked[row][:c0] + " " * (c1 - c0) + blanked[row][c1:]
        a, k = end, k + 1


def lex_file(source: Source, text: str | None = None) -> tuple[list[LogicalLine], list[str]]:
    """The logical lines of `text` (default `source.text`), tokens located in `source`, and the blanked lines."""
    physical = (source.text if text is None else text).split("\n")
    blanked = list(physical)
    lines: list[LogicalLine] = []
    open_comment: Span | None = None  # the '/*' of a comment still open at the end of a line
    index = 0
    while index < len(physical):
        first = index
        parts = [physical[index]]
        starts = [0]  # where each physical line starts in the logical one
        while _SPLICE.search(parts[-1]) and index + 1 < len(physical):
            parts[-1] = _SPLICE.sub("", parts[-1])
            index += 1
            starts.append(starts[-1] + len(parts[-1]))
            parts.append(physical[index])
        index += 1
        logical = "".join(parts)

        tokens: list[Token] = []
        pos, space = 0, True
        started_in_comment = open_comment is not None
        if open_comment is not None:
            end = logical.find("*/")
            if end < 0:
                _blank(blanked, starts, first, len(logical), 0, len(logical))
                continue
            _blank(blanked, starts, first, len(logical), 0, end + 2)
            pos, open_comment = end + 2, None
        while pos < len(logical):
            m = _MASTER.match(logical, pos)
            assert m is not None
            kind = m.lastgroup
            if kind == "ws":
                space = True
            elif kind == "lc":
                _blank(blanked, starts, first, len(logical), pos, len(logical))
                break
            elif kind == "bc":
                end = logical.find("*/", pos + 2)
                if end < 0:
                    line, col = _where(starts, first, pos)
                    open_comment = Span(source, line, col, 2)
                    _blank(blanked, starts, first, len(logical), pos, len(logical))
                    break
                _blank(blanked, starts, first, len(logical), pos, end + 2)
                pos, space = end + 2, True
                continue
            else:
                line, col = (first + 1, pos + 1) if len(starts) == 1 else _where(starts, first, pos)
                tokens.append(Token(kind, m.group(), source, line, col, space))
                space = False
            pos = m.end()
        directive = not started_in_comment and bool(tokens) and tokens[0].text == "#"
        lines.append(LogicalLine(tokens, first + 1, directive))
    if open_comment is not None:
        raise EffectError("unterminated comment: '/*' has no matching '*/'", open_comment)
    return lines, blanked
