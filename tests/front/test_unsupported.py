"""HLSL constructs ffpipe does not lower are named as such, at the keyword, instead of a parse error."""

from __future__ import annotations

import re

import pytest

from .conftest import error, vertex_effect


@pytest.mark.parametrize(("body", "keyword", "why"), [
    ("    float i = 0;\n    while (i < 3) { i += 1; }\n    return p;", "while", "while loops are not supported"),
    ("    float i = 0;\n    do { i += 1; } while (i < 3);\n    return p;", "do", "do-while loops are not supported"),
    ("    for (int i = 0; i < 3; i++) { if (i > 1) break; }\n    return p;", "break", "break is not supported"),
    ("    switch (1) { default: return p; }", "switch", "switch statements are not supported"),
])
def test_unsupported_statement_is_named_at_its_keyword(body, keyword, why):
    text = vertex_effect(body)
    message = error(text)
    lines = text.splitlines()
    line, match = next((n, m) for n, t in enumerate(lines, 1) if (m := re.search(rf"\b{keyword}\b", t)))
    col = match.start() + 1
    head, source, caret = message.splitlines()[:3]
    assert head.startswith(f"t.fx:{line}:{col}: error: '{keyword}': {why}")
    assert source.strip() == lines[line - 1].strip()
    assert caret.strip() == "^" + "~" * (len(keyword) - 1)
