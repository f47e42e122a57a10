"""Small GLSL functions for HLSL operations that GLSL spells differently or lacks per component.

The expression printer names a helper (`fmod`, `and`, `or`, `select_int`, ...) when it needs one; the
shader then declares only the helpers it uses, each overloaded for the sizes GLSL needs.
"""

from __future__ import annotations

from ...ir.types import vec
from .conventions import glsl_type
from .syntax import XYZW

PREFIX = "ffpipe_"


def _vec(n: int, base: str) -> str:
    return glsl_type(vec(n, base))


def _per_component(ret: str, n: int, expr: str) -> str:
    """`ret(f(x), f(y), ...)` with `expr` written for component `{c}`."""
    return f"{ret}({', '.join(expr.format(c=XYZW[i]) for i in range(n))})"


def _fmod() -> list[str]:
    # HLSL fmod keeps the sign of x (truncation), unlike GLSL mod (floor).
    return [f"{t} {PREFIX}fmod({t} x, {t} y) {{ return x - y * trunc(x / y); }}"
            for t in (_vec(n, "float") for n in (1, 2, 3, 4))]


def _logic(name: str, op: str) -> list[str]:
    out = []
    for n in (2, 3, 4):
        t = _vec(n, "bool")
        body = _per_component(t, n, "a.{c} " + op + " b.{c}")
        out.append(f"{t} {PREFIX}{name}({t} a, {t} b) {{ return {body}; }}")
    return out


def _select(base: str) -> list[str]:
    # GLSL before 4.50 has mix(x, y, bvec) for float vectors only.
    out = []
    for n in (2, 3, 4):
        b, t = _vec(n, "bool"), _vec(n, base)
        body = _per_component(t, n, "c.{c} ? a.{c} : b.{c}")
        out.append(f"{t} {PREFIX}select({b} c, {t} a, {t} b) {{ return {body}; }}")
    return out


HELPERS: dict[str, list[str]] = {
    "fmod": _fmod(),
    "and": _logic("and", "&&"),
    "or": _logic("or", "||"),
    "select_int": _select("int"),
    "select_bool": _select("bool"),
}


def helper_source(used: set[str]) -> list[str]:
    """The declarations of the helpers in `used`, in a fixed order."""
    return [line for name, lines in HELPERS.items() if name in used for line in lines]
