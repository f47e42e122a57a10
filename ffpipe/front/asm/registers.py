"""Register files of the assembly: what each kind is called in messages, which ones an instruction may
write, and the semantics that tie inputs and outputs to the IR's canonical ones (`POSITION0`, `TEXCOORD1`).
"""

from __future__ import annotations

from ...ir.nodes import canonical_semantic

# How each register kind is named in messages.
NAMES = {
    "r": "temporary register", "v": "input register", "c": "constant register", "a": "address register",
    "t": "texture register", "s": "sampler register", "i": "integer constant", "b": "boolean constant",
    "p": "predicate register", "al": "loop counter aL", "o": "output register", "opos": "oPos",
    "od": "colour output oD", "ot": "texture coordinate output oT", "ofog": "oFog", "opts": "oPts",
    "oc": "colour output oC", "odepth": "oDepth", "vpos": "vPos", "vface": "vFace", "l": "label",
}
SPELLING = {"opos": "oPos", "od": "oD", "ot": "oT", "ofog": "oFog", "opts": "oPts", "oc": "oC",
            "odepth": "oDepth", "vpos": "vPos", "vface": "vFace", "al": "aL"}

# Kinds an arithmetic instruction may write.
WRITABLE = frozenset({"r", "t", "o", "opos", "od", "ot", "ofog", "opts", "oc", "odepth", "a", "p"})
# Kinds that are not numbered (`oPos`, `aL`, ...).
UNNUMBERED = frozenset({"opos", "ofog", "opts", "odepth", "vpos", "vface", "al"})
OUTPUTS = frozenset({"o", "opos", "od", "ot", "ofog", "opts", "oc", "odepth"})

# The fixed output registers of vs_1_1 .. vs_2_x and of pixel shaders -> (semantic stem, scalar).
FIXED_OUTPUTS = {"opos": ("POSITION", False), "od": ("COLOR", False), "ot": ("TEXCOORD", False),
                 "ofog": ("FOG", True), "opts": ("PSIZE", True), "oc": ("COLOR", False)}

# dcl_<usage> names -> semantic stem.
USAGES = {
    "position": "POSITION", "blendweight": "BLENDWEIGHT", "blendindices": "BLENDINDICES", "normal": "NORMAL",
    "psize": "PSIZE", "texcoord": "TEXCOORD", "tangent": "TANGENT", "binormal": "BINORMAL",
    "tessfactor": "TESSFACTOR", "positiont": "POSITIONT", "color": "COLOR", "fog": "FOG", "depth": "DEPTH",
    "sample": "SAMPLE",
}
# Sampler declarations (`dcl_2d s0`); ffpipe samples 2D textures only.
SAMPLER_TYPES = ("2d", "cube", "volume")

# The vertex input a DirectX 8 shader's v<n> reads when it has no dcl (the fixed D3DVSDE_* mapping).
DX8_INPUTS = {0: "POSITION0", 1: "BLENDWEIGHT0", 2: "BLENDINDICES0", 3: "NORMAL0", 4: "PSIZE0", 5: "COLOR0",
              6: "COLOR1", **{7 + n: f"TEXCOORD{n}" for n in range(8)}, 15: "POSITION1", 16: "NORMAL1"}


def spelled(kind: str, number: int | None = None) -> str:
    """A register as D3D9 spells it: `r0`, `oPos`, `oT3`, `aL`."""
    return SPELLING.get(kind, kind) + ("" if number is None else str(number))


def usage_semantic(usage: str) -> str | None:
    """`texcoord1` -> TEXCOORD1, `position` -> POSITION0; None for an unknown usage."""
    stem = usage.rstrip("0123456789")
    if stem not in USAGES:
        return None
    return canonical_semantic(USAGES[stem] + usage[len(stem):])


def fixed_output_semantic(kind: str, number: int | None) -> tuple[str, bool]:
    """The semantic a fixed output register writes, and whether it is a scalar."""
    stem, scalar = FIXED_OUTPUTS[kind]
    return f"{stem}{number or 0}", scalar
