"""`--set NAME=VALUE` values: text to a float32 array of the parameter's HLSL shape.

Accepted: a comma list with exactly one number per component (`0.7071,0,-0.7071`; a matrix takes its
numbers as D3DXMATRIX rows, 16 for a float4x4; an array its elements in order, 16 for a float4[4]),
optionally in braces or brackets; `true`/`false` for bool; and for a float3/float4 a D3DCOLOR `0xAARRGGBB`,
meaning RGBA = (RR, GG, BB, AA) / 255.
"""

from __future__ import annotations

import math
import re

import numpy as np

from ..diagnostics import UsageError
from ..ir.types import Type

_HEX = re.compile(r"0[xX][0-9a-fA-F]{1,8}")
_BOOL_WORDS = {"true": 1.0, "false": 0.0}


def split_assignment(text: str, option: str = "--set") -> tuple[str, str]:
    """`NAME=VALUE` -> (NAME, VALUE); UsageError when there is no name or no `=`."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise UsageError(f"{option} expects NAME=VALUE, got '{text}'")
    return name.strip(), value.strip()


def _example(type_: Type) -> str:
    return ",".join(["0"] * type_.size) if type_.size <= 4 else f"{type_.size} comma-separated numbers"


def _d3dcolor(text: str, type_: Type, name: str, label: str | None = None) -> np.ndarray:
    if not type_.is_vector or type_.shape not in ((3,), (4,)):
        raise UsageError(f"{label or '--set ' + name}: a D3DCOLOR hex value fits a float3 or float4, but {name} "
                         f"is {type_}")
    word = int(text, 16)
    a, r, g, b = ((word >> s) & 0xFF for s in (24, 16, 8, 0))
    rgba = np.array([r, g, b, a], dtype=np.float32) / np.float32(255.0)
    return rgba[: type_.shape[0]]


def parse_d3dcolor(text: str, what: str = "colour") -> tuple[float, float, float, float]:
    """A colour option: D3DCOLOR `0xAARRGGBB`, or four comma-separated numbers in [0, 1] (RGBA)."""
    body = text.strip()
    if _HEX.fullmatch(body):
        return tuple(float(x) for x in _d3dcolor(body, Type("float", (4,)), what))  # type: ignore[return-value]
    values = parse_value(body, Type("float", (4,)), what)
    if np.any(values < 0) or np.any(values > 1):
        raise UsageError(f"{what}: RGBA components must lie in [0, 1], got '{text}'")
    return tuple(float(x) for x in values)  # type: ignore[return-value]


def _number(token: str, label: str) -> float:
    word = token.strip().lower()
    if word in _BOOL_WORDS:
        return _BOOL_WORDS[word]
    if _HEX.fullmatch(word):
        return float(int(word, 16))
    try:
        x = float(word)
    except ValueError:
        raise UsageError(f"{label}: '{token.strip()}' is not a number") from None
    if not math.isfinite(x):
        raise UsageError(f"{label}: '{token.strip()}' is not a finite number")
    return x


def parse_value(text: str, type_: Type, name: str, label: str | None = None) -> np.ndarray:
    """Parse the value of parameter `name` (of `type_`); UsageError naming it (as `label`, `--set NAME` by
    default) and the count it expects."""
    where = label or f"--set {name}"
    if type_.is_sampler:
        raise UsageError(f"{where}: {name} is a sampler; bind its texture with --texture NAME=FILE")
    body = text.strip()
    if len(body) >= 2 and body[0] + body[-1] in ("{}", "[]", "()"):
        body = body[1:-1].strip()
    if _HEX.fullmatch(body) and type_.is_vector and type_.shape in ((3,), (4,)):
        return _d3dcolor(body, type_, name, where)
    tokens = body.split(",") if body else []
    if not tokens or any(not t.strip() for t in tokens):
        example = f" (e.g. --set {name}={_example(type_)})" if label is None else ""
        raise UsageError(f"{where}: expected {type_.size} comma-separated number(s) for a {type_}, "
                         f"got '{text}'{example}")
    if len(tokens) != type_.size:
        what = "element after element, " if type_.is_array else ""
        what += "matrix rows as in D3DXMATRIX, " if len(type_.shape) == 2 else ""
        raise UsageError(f"{where}: a {type_} takes {type_.size} number(s) ({what}comma-separated), "
                         f"got {len(tokens)}")
    values = np.array([_number(t, where) for t in tokens], dtype=np.float32)
    return values.reshape(type_.value_shape)
