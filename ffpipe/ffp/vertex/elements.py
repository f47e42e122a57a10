"""Which elements the host's vertices carry: from the pass's `FVF` state when it sets one, else from the
device state's vertex format, else unknown (then every element the fixed-function stage reads is taken to
be present, and the frame builder supplies D3D9's defaults for missing vertex colours)."""

from __future__ import annotations

from ..read import PassStates
from ..states import ENUMS, FVF_POSITION_MASK, FVF_TEXCOUNT_MASK, FVF_TEXCOUNT_SHIFT

FVF = ENUMS["FVF"]
_BLEND_POSITIONS = {FVF[f"XYZB{n}"]: n for n in range(1, 6)}


def fvf_semantics(fvf: int) -> frozenset[str]:
    """The canonical semantics a D3DFVF code declares."""
    position = fvf & FVF_POSITION_MASK
    out = {"POSITIONT0" if position == FVF["XYZRHW"] else "POSITION0"}
    if position in _BLEND_POSITIONS:
        out.add("BLENDWEIGHT0")
        if fvf & (FVF["LASTBETA_UBYTE4"] | FVF["LASTBETA_D3DCOLOR"]):
            out.add("BLENDINDICES0")
    for flag, semantic in (("NORMAL", "NORMAL0"), ("PSIZE", "PSIZE0"), ("DIFFUSE", "COLOR0"),
                           ("SPECULAR", "COLOR1")):
        if fvf & FVF[flag]:
            out.add(semantic)
    out.update(f"TEXCOORD{n}" for n in range((fvf & FVF_TEXCOUNT_MASK) >> FVF_TEXCOUNT_SHIFT))
    return frozenset(out)


class VertexElements:
    """`has(semantic)`: whether the vertices carry it (True when not known)."""

    def __init__(self, states: PassStates):
        fvf = states.integer("FVF")
        if fvf:
            self.known: frozenset[str] | None = fvf_semantics(fvf)
        else:
            self.known = getattr(states.device, "vertex_format", None)

    def has(self, semantic: str) -> bool:
        return self.known is None or semantic in self.known

    def declared(self, semantic: str) -> bool:
        """Whether the vertices are known to carry it (False when not known)."""
        return self.known is not None and semantic in self.known
