"""The fog formulas both halves use: which mode applies, and the factor of a distance (vertex fog in the
vertex program, table fog per pixel in the fragment program)."""

from __future__ import annotations

from collections.abc import Callable

from ..ir.nodes import Expr
from . import build as b
from .read import PassStates
from .states import ENUMS

FOG = ENUMS["FOG"]
# The varying that carries the table-fog depth (clip w, or clip z for an orthogonal projection) to the pixel.
FOG_DEPTH = "FOGDEPTH0"


def fog_mode(states: PassStates) -> tuple[str, int] | None:
    """('table', mode) or ('vertex', mode), or None when both modes are NONE."""
    table, vertex = states.integer("FogTableMode"), states.integer("FogVertexMode")
    if table != FOG["NONE"]:
        return "table", table
    if vertex != FOG["NONE"]:
        return "vertex", vertex
    return None


def fog_factor(uniform: Callable[[str, str], Expr], mode: int, d: Expr) -> Expr:
    """The LINEAR / EXP / EXP2 factor of distance `d`, clamped to [0, 1]; `uniform(name, state)` declares a
    scalar uniform for FogStart / FogEnd / FogDensity in the program being built."""
    if mode == FOG["LINEAR"]:
        start, end = uniform("ffp_fogstart", "FogStart"), uniform("ffp_fogend", "FogEnd")
        return b.sat(b.div(b.sub(end, d), b.sub(end, start)))
    x = b.mul(d, uniform("ffp_fogdensity", "FogDensity"))
    if mode == FOG["EXP2"]:
        x = b.mul(x, x)
    return b.sat(b.call("exp", b.neg(x)))
