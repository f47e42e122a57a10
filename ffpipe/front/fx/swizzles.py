"""Component selection: `.xyzw`/`.rgba` swizzles on vectors and `._m01`/`._12` members of matrices, shared by
reads (expressions) and writes (assignment masks)."""

from __future__ import annotations

import re

from ...diagnostics import EffectError, Span
from ...ir.nodes import Const, Expr, Swizzle
from ...ir.types import Type, vec

_SWIZZLE_SETS = ("xyzw", "rgba")
_MATRIX_MEMBER = re.compile(r"_m([0-3])([0-3])|_([1-4])([1-4])")


def swizzle_components(name: str, size: int, t: Type, span: Span) -> tuple[int, ...]:
    """The component indices `.name` selects from a value of `size` components (`t` names it in errors)."""
    for letters in _SWIZZLE_SETS:
        if all(ch in letters for ch in name):
            comps = tuple(letters.index(ch) for ch in name)
            break
    else:
        raise EffectError(f"invalid swizzle '.{name}' on {t}", span)
    if len(comps) > 4:
        raise EffectError(f"swizzle '.{name}' has more than 4 components", span)
    if max(comps) >= size:
        raise EffectError(f"swizzle '.{name}' reads past the end of {t}", span)
    return comps


def swizzle(expr: Expr, comps: tuple[int, ...]) -> Expr:
    """`expr` with components `comps` selected; identity, constant and swizzle-of-swizzle cases fold."""
    t = expr.type
    result = vec(len(comps), t.base)
    size = t.size
    if comps == tuple(range(size)) and result.shape == t.shape:
        return expr
    if isinstance(expr, Const):
        return Const(result, tuple(expr.value[c] for c in comps))
    if isinstance(expr, Swizzle):
        return swizzle(expr.base, tuple(expr.comps[c] for c in comps))
    return Swizzle(expr, comps, result)


def matrix_elements(name: str, t: Type, span: Span) -> list[tuple[int, int]]:
    """`._m01_m10` (0-based) or `._12` (1-based) on a matrix."""
    parts = _MATRIX_MEMBER.findall(name)
    if not parts or "".join(f"_m{a}{b}" if a else f"_{c}{d}" for a, b, c, d in parts) != name:
        raise EffectError(f"invalid matrix member '.{name}' on {t}", span)
    out = []
    for a, b, c, d in parts:
        r, col = (int(a), int(b)) if a else (int(c) - 1, int(d) - 1)
        if r >= t.rows or col >= t.cols:
            raise EffectError(f"'.{name}' reads past the end of {t}", span)
        out.append((r, col))
    return out
