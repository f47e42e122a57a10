"""The vertex epilogue every pass gets: COLOR0/COLOR1 clamped to [0, 1], missing colours supplied.

D3D9 clamps the diffuse and specular colours that leave the vertex stage; a colour the vertex program does
not write reads as (1, 1, 1, 1) diffuse / (0, 0, 0, 1) specular (DXVK's choice).
The epilogue works on a copy, so a program shared by several passes is never changed under another pass.
"""

from __future__ import annotations

from dataclasses import replace

from ..ir.nodes import OUTPUT, Assign, Comment, Const, Program, Var
from . import build as b
from .states import MISSING_VERTEX_COLORS as MISSING

MARKER = "ffp vertex epilogue"


def vertex_epilogue(vertex: Program, fragment: Program | None) -> Program:
    """A copy of `vertex` with the clamps and the colour outputs `fragment` reads but `vertex` lacks."""
    done = any(isinstance(s, Comment) and s.text == MARKER for s in vertex.body)
    out = replace(vertex, outputs=list(vertex.outputs), body=list(vertex.body))
    if not done:
        out.body.append(Comment(MARKER))
        for var in vertex.outputs:
            if var.semantic in MISSING and var.type.base == "float":
                out.body.append(Assign(var, b.sat(b.ref(var)), span=var.span))
    if fragment is not None:
        for var in fragment.inputs:
            if var.semantic in MISSING and out.output(var.semantic) is None:
                value = MISSING[var.semantic][: var.type.size] if var.type.size <= 4 else None
                if value is None:
                    continue
                new = Var(f"ffp_{'diffuse' if var.semantic == 'COLOR0' else 'specular'}", var.type, OUTPUT,
                          var.semantic)
                out.outputs.append(new)
                out.body.append(Assign(new, Const(var.type, value)))
    return out
