"""Print IR statements as indented GLSL lines, with `#line` directives back to the effect source.

A statement carrying a Span gets `#line N` before it when N differs from the last directive, so driver
messages and readers of the shader can find the effect line a statement came from.
"""

from __future__ import annotations

from ...diagnostics import FfpipeError
from ...ir.nodes import TRUE, Assign, Comment, Const, Discard, If, Stmt
from .expressions import ExprPrinter
from .syntax import XYZW, strip_parens

INDENT = "    "


class StatementWriter:
    """Collects the lines of one shader's `main` body."""

    def __init__(self, printer: ExprPrinter, line_directives: bool = True) -> None:
        self.expr = printer
        self.lines: list[str] = []
        self.line_directives = line_directives
        self._last_line: int | None = None

    def block(self, body: list[Stmt], depth: int = 1) -> None:
        for s in body:
            self.statement(s, depth)

    def statement(self, s: Stmt, depth: int) -> None:
        pad = INDENT * depth
        self._line_directive(s)
        if isinstance(s, Comment):
            for text in s.text.splitlines() or [""]:
                self.lines.append(f"{pad}// {text}".rstrip())
        elif isinstance(s, Assign):
            self.lines.append(f"{pad}{self._target(s)} = {strip_parens(self.expr(s.value))};")
        elif isinstance(s, If):
            self.lines.append(f"{pad}if ({strip_parens(self.expr(s.cond))}) {{")
            self.block(s.then_body, depth + 1)
            if s.else_body:
                self.lines.append(f"{pad}}} else {{")
                self.block(s.else_body, depth + 1)
            self.lines.append(f"{pad}}}")
        elif isinstance(s, Discard):
            if self.expr.stage != "fragment":
                raise FfpipeError("discard is only allowed in a fragment program", s.span)
            if _always(s.cond):
                self.lines.append(f"{pad}discard;")
            else:
                self.lines.append(f"{pad}if ({strip_parens(self.expr(s.cond))}) discard;")
        else:
            raise FfpipeError(f"the GLSL back end cannot print IR statement {type(s).__name__}",
                              getattr(s, "span", None))

    def _target(self, s: Assign) -> str:
        name = self.expr.names.get(s.target)
        if name is None:
            raise FfpipeError(f"assignment to undeclared variable '{s.target.name}'", s.span)
        element = s.target.type
        if s.index is not None:
            name += self.expr.subscript(s.index, element)
            element = element.element
        if s.mask is None or element.is_scalar:
            return name
        return f"{name}.{''.join(XYZW[c] for c in s.mask)}"

    def _line_directive(self, s: Stmt) -> None:
        span = getattr(s, "span", None)
        if not self.line_directives or span is None or span.line <= 0 or span.line == self._last_line:
            return
        self._last_line = span.line
        self.lines.append(f"#line {span.line}")


def _always(cond: object) -> bool:
    return cond is TRUE or (isinstance(cond, Const) and cond.type.base == "bool" and bool(cond.value[0]))
