"""HLSL constructs ffpipe does not lower are named as such, at their location, and `ffpipe compile` exits
with code 2 and no traceback."""

from __future__ import annotations

import re

import pytest

from ffpipe.cli import main

from .conftest import vertex_effect

CASES = [
    # (body of a vertex shader f(p), the text the caret is under, the message)
    ("    float i = 0;\n    while (i < p.x) { i += 1; }\n    return p;", "< p.x",
     "the condition of a while loop must be known when the shader is compiled"),
    ("    float4 q = p;\n    for (int i = 0; i < 300; i++) q += 1;\n    return q;", "for",
     "the loop runs more than 256 times (loops are unrolled)"),
    ("    continue;\n    return p;", "continue", "'continue' outside a loop"),
    ("    return asfloat(p);", "asfloat", "unknown function 'asfloat'"),
    ("    return tex1Dgrad(S, p.x, 0, 0);", "tex1Dgrad", "'tex1Dgrad': sampling with explicit gradients"),
    ("    float4 m[2][3];\n    return p;", "3]", "arrays of arrays are not supported"),
    ("    return asm;", "asm", "'asm': an asm block is a shader"),
]


@pytest.mark.parametrize(("body", "at", "message"), CASES)
def test_refused_construct_is_named_at_its_location_with_exit_code_2(body, at, message, tmp_path, capsys):
    text = "sampler S;\n" + vertex_effect(body)
    path = tmp_path / "t.fx"
    path.write_text(text)
    code = main(["compile", str(path), "-o", str(tmp_path)])
    err = capsys.readouterr().err
    lines = text.splitlines()
    line, match = next((n, m) for n, t in enumerate(lines, 1) if n > 3 and (m := re.search(re.escape(at), t)))
    assert code == 2 and "Traceback" not in err
    # The located message (a technique it makes invalid is reported with it), then the line and a caret.
    out = err.splitlines()
    at_line = next(i for i, t in enumerate(out) if f"{path}:{line}:{match.start() + 1}: error: " in t)
    assert message in out[at_line], err
    assert out[at_line + 1].strip() == lines[line - 1].strip()
    assert out[at_line + 2].strip().startswith("^")
