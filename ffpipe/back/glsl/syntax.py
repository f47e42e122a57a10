"""Parenthesis handling for printed GLSL: compound expressions are printed fully parenthesised, and the
outer pair is dropped where nothing binds looser (a statement's right-hand side, a call argument)."""

from __future__ import annotations

XYZW = "xyzw"  # component names, by index


def strip_parens(text: str) -> str:
    """`(a + b)` -> `a + b` when the outer parentheses enclose the whole text."""
    if not (text.startswith("(") and text.endswith(")")):
        return text
    depth = 0
    for i, ch in enumerate(text):
        depth += ch == "("
        depth -= ch == ")"
        if depth == 0 and i < len(text) - 1:
            return text
    return text[1:-1]


def arguments(printed: list[str]) -> str:
    """A call's argument list; commas bind loosest, so an argument needs no parentheses of its own."""
    return ", ".join(strip_parens(p) for p in printed)
