"""Helpers shared by the front-end tests."""

from __future__ import annotations

from pathlib import Path

import pytest

from ffpipe.diagnostics import Diagnostics, EffectError
from ffpipe.front import parse_text

REPO = Path(__file__).resolve().parents[2]

# A vertex shader and technique skeleton that error tests wrap their snippet in.
VS_HEADER = "float4x4 WVP : WORLDVIEWPROJECTION;\n"


def parse(text: str, diagnostics: Diagnostics | None = None, path: str = "t.fx"):
    return parse_text(text, path, diagnostics)


def error(text: str, path: str = "t.fx") -> str:
    """The rendered message of the EffectError that parsing `text` raises."""
    with pytest.raises(EffectError) as info:
        parse_text(text, path, Diagnostics()).require_valid_techniques()
    return info.value.render()


def vertex_effect(
    body: str,
    ret: str = "float4",
    sig: str = "float4 p : POSITION",
    sem: str = " : POSITION",
    extra: str = "",
) -> str:
    """An effect whose only pass compiles `f` with the given body."""
    return (
        f"{VS_HEADER}{extra}{ret} f({sig}){sem}\n{{\n{body}\n}}\n"
        "technique T { pass P { VertexShader = compile vs_2_0 f(); } }\n"
    )
