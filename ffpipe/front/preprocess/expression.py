"""The constant expressions of `#if` and `#elif`, evaluated as C does in 64-bit signed integers.

`defined X` and `defined(X)` are read before macros are expanded; a name left after expansion is 0. `&&`,
`||` and `?:` do not evaluate the side they skip (so `0 && 1 / 0` is 0, not an error).
"""

from __future__ import annotations

import re

from ...diagnostics import EffectError, Span
from .lexer import Token
from .macros import Expander

_BINARY = {
    "||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6, "<": 7, ">": 7, "<=": 7, ">=": 7,
    "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10,
}
MAX_NESTING = 200  # parentheses, unary operators and ?: inside each other
_INTEGER = re.compile(r"(0[xX][0-9A-Fa-f]+|[0-9]+)([uU]?[lL]{0,2}|[lL]{0,2}[uU]?)")


def _wrap(value: int) -> int:
    """The value as a 64-bit two's-complement integer."""
    return (value + (1 << 63)) % (1 << 64) - (1 << 63)


def _integer(tok: Token) -> int:
    m = _INTEGER.fullmatch(tok.text)
    if m is None:
        raise EffectError(f"#if needs integer constants; '{tok.text}' is not one", tok.span())
    digits = m.group(1)
    if digits[:2].lower() == "0x":
        return _wrap(int(digits, 16))
    if digits.startswith("0") and len(digits) > 1:
        if not set(digits) <= set("01234567"):
            raise EffectError(f"invalid octal number '{tok.text}' in #if", tok.span())
        return _wrap(int(digits, 8))
    return _wrap(int(digits))


def replace_defined(tokens: list[Token], macros: dict) -> list[Token]:
    """`defined X` / `defined(X)` replaced by 1 or 0."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        if tok.kind == "id" and tok.text == "defined":
            paren = i + 1 < len(tokens) and tokens[i + 1].text == "("
            name_at = i + 2 if paren else i + 1
            if name_at >= len(tokens) or tokens[name_at].kind != "id":
                raise EffectError("'defined' needs a macro name", tok.span())
            end = name_at + 1
            if paren:
                if end >= len(tokens) or tokens[end].text != ")":
                    raise EffectError("missing ')' after 'defined(NAME'", tokens[name_at].span())
                end += 1
            out.append(tok.copy(kind="num", text="1" if tokens[name_at].text in macros else "0"))
            i = end
            continue
        out.append(tok)
        i += 1
    return out


class _Parser:
    """Precedence climbing over the expanded tokens; `live` is False in a branch that is not evaluated."""

    def __init__(self, tokens: list[Token], directive: Span):
        self.tokens = tokens
        self.i = 0
        self.directive = directive
        self.depth = 0

    def nested(self, what, live: bool) -> int:
        """`what(live)` one level deeper; deeper than MAX_NESTING is an error, not a RecursionError."""
        self.depth += 1
        try:
            if self.depth > MAX_NESTING:
                tok = self.peek()
                raise EffectError(f"#if expression nested more than {MAX_NESTING} deep",
                                  tok.span() if tok is not None else self.directive)
            return what(live)
        finally:
            self.depth -= 1

    def peek(self) -> Token | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self) -> Token:
        tok = self.peek()
        if tok is None:
            where = self.tokens[-1].span() if self.tokens else self.directive
            raise EffectError("#if expression ends too early; expected a value", where)
        self.i += 1
        return tok

    def expect(self, text: str, opened: Token) -> None:
        tok = self.peek()
        if tok is None or tok.text != text:
            got = f"'{tok.text}'" if tok is not None else "the end of the line"
            raise EffectError(f"expected '{text}' in #if expression, got {got}", (tok or opened).span())
        self.i += 1

    def expression(self, live: bool) -> int:
        cond = self.binary(1, live)
        tok = self.peek()
        if tok is None or tok.text != "?":
            return cond
        self.i += 1
        yes = self.nested(self.expression, live and cond != 0)
        self.expect(":", tok)
        no = self.nested(self.expression, live and cond == 0)
        return yes if cond != 0 else no

    def binary(self, min_prec: int, live: bool) -> int:
        left = self.unary(live)
        while True:
            op = self.peek()
            prec = _BINARY.get(op.text, 0) if op is not None and op.kind == "punct" else 0
            if prec < min_prec:
                return left
            self.i += 1
            assert op is not None
            if op.text == "&&":
                right = self.binary(prec + 1, live and left != 0)
                left = int(left != 0 and right != 0)
            elif op.text == "||":
                right = self.binary(prec + 1, live and left == 0)
                left = int(left != 0 or right != 0)
            else:
                right = self.binary(prec + 1, live)
                left = _apply(op, left, right, live)

    def unary(self, live: bool) -> int:
        tok = self.take()
        if tok.text in ("+", "-", "~", "!") and tok.kind == "punct":
            value = self.nested(self.unary, live)
            return {"+": value, "-": _wrap(-value), "~": ~value, "!": int(value == 0)}[tok.text]
        if tok.text == "(":
            value = self.nested(self.expression, live)
            self.expect(")", tok)
            return value
        if tok.kind == "num":
            return _integer(tok)
        if tok.kind == "id":
            return 0  # a name that is not a macro
        raise EffectError(f"expected a value in #if expression, got '{tok.text}'", tok.span())


def _apply(op: Token, a: int, b: int, live: bool) -> int:
    text = op.text
    if text in ("/", "%"):
        if b == 0:
            if live:
                raise EffectError(f"division by zero in #if ('{text}' by 0)", op.span())
            return 0
        quotient = abs(a) // abs(b) * (1 if (a < 0) == (b < 0) else -1)  # C truncates toward zero
        return _wrap(quotient if text == "/" else a - b * quotient)
    if text in ("<<", ">>"):
        if not 0 <= b < 64:
            if live:
                raise EffectError(f"shift count {b} is outside 0..63 in #if", op.span())
            return 0
        return _wrap(a << b) if text == "<<" else a >> b
    return {
        "+": lambda: _wrap(a + b), "-": lambda: _wrap(a - b), "*": lambda: _wrap(a * b),
        "<": lambda: int(a < b), ">": lambda: int(a > b), "<=": lambda: int(a <= b), ">=": lambda: int(a >= b),
        "==": lambda: int(a == b), "!=": lambda: int(a != b), "&": lambda: a & b, "^": lambda: a ^ b,
        "|": lambda: a | b,
    }[text]()


def evaluate(tokens: list[Token], expander: Expander, directive: Span) -> int:
    """The value of the expression of an `#if`/`#elif` whose tokens (after the keyword) are `tokens`."""
    if not tokens:
        raise EffectError("#if needs an expression", directive)
    expanded = expander.expand(replace_defined(tokens, expander.macros))
    if not expanded:
        raise EffectError("#if expression is empty after macro expansion", directive)
    parser = _Parser(expanded, directive)
    value = parser.expression(True)
    extra = parser.peek()
    if extra is not None:
        raise EffectError(f"unexpected '{extra.text}' after the #if expression", extra.span())
    return value
