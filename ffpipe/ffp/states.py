"""Direct3D 9 state tables: every state name ffpipe knows, its value type, enum values and default.

Numbers are the D3D9 enum values (d3d9types.h), so `ColorOp[0] = 6` and `ColorOp[0] = Modulate4X` agree.
Everything that needs a state name, value or default reads it from here.
"""

from __future__ import annotations

from dataclasses import dataclass

ENUMS: dict[str, dict[str, int]] = {
    "TOP": {
        "DISABLE": 1, "SELECTARG1": 2, "SELECTARG2": 3, "MODULATE": 4, "MODULATE2X": 5, "MODULATE4X": 6,
        "ADD": 7, "ADDSIGNED": 8, "ADDSIGNED2X": 9, "SUBTRACT": 10, "ADDSMOOTH": 11,
        "BLENDDIFFUSEALPHA": 12, "BLENDTEXTUREALPHA": 13, "BLENDFACTORALPHA": 14, "BLENDTEXTUREALPHAPM": 15,
        "BLENDCURRENTALPHA": 16, "PREMODULATE": 17, "MODULATEALPHA_ADDCOLOR": 18,
        "MODULATECOLOR_ADDALPHA": 19, "MODULATEINVALPHA_ADDCOLOR": 20, "MODULATEINVCOLOR_ADDALPHA": 21,
        "BUMPENVMAP": 22, "BUMPENVMAPLUMINANCE": 23, "DOTPRODUCT3": 24, "MULTIPLYADD": 25, "LERP": 26,
    },
    # Texture arguments: a source in the low bits, modifiers as flags.
    "TA": {
        "DIFFUSE": 0, "CURRENT": 1, "TEXTURE": 2, "TFACTOR": 3, "SPECULAR": 4, "TEMP": 5, "CONSTANT": 6,
        "COMPLEMENT": 0x10, "ALPHAREPLICATE": 0x20,
    },
    "CULL": {"NONE": 1, "CW": 2, "CCW": 3},
    "CMP": {"NEVER": 1, "LESS": 2, "EQUAL": 3, "LESSEQUAL": 4, "GREATER": 5, "NOTEQUAL": 6,
            "GREATEREQUAL": 7, "ALWAYS": 8},
    "BLEND": {
        "ZERO": 1, "ONE": 2, "SRCCOLOR": 3, "INVSRCCOLOR": 4, "SRCALPHA": 5, "INVSRCALPHA": 6,
        "DESTALPHA": 7, "INVDESTALPHA": 8, "DESTCOLOR": 9, "INVDESTCOLOR": 10, "SRCALPHASAT": 11,
        "BOTHSRCALPHA": 12, "BOTHINVSRCALPHA": 13, "BLENDFACTOR": 14, "INVBLENDFACTOR": 15,
    },
    "BLENDOP": {"ADD": 1, "SUBTRACT": 2, "REVSUBTRACT": 3, "MIN": 4, "MAX": 5},
    "TEXF": {"NONE": 0, "POINT": 1, "LINEAR": 2, "ANISOTROPIC": 3, "PYRAMIDALQUAD": 6, "GAUSSIANQUAD": 7},
    "TADDRESS": {"WRAP": 1, "MIRROR": 2, "CLAMP": 3, "BORDER": 4, "MIRRORONCE": 5},
    "ZB": {"FALSE": 0, "TRUE": 1, "USEW": 2},
    "TTFF": {"DISABLE": 0, "COUNT1": 1, "COUNT2": 2, "COUNT3": 3, "COUNT4": 4, "PROJECTED": 256},
    "TSS_TCI": {"PASSTHRU": 0, "CAMERASPACENORMAL": 0x10000, "CAMERASPACEPOSITION": 0x20000,
                "CAMERASPACEREFLECTIONVECTOR": 0x30000, "SPHEREMAP": 0x40000},
    "FOG": {"NONE": 0, "EXP": 1, "EXP2": 2, "LINEAR": 3},
    "COLORWRITE": {"RED": 1, "GREEN": 2, "BLUE": 4, "ALPHA": 8},
    "FILL": {"POINT": 1, "WIREFRAME": 2, "SOLID": 3},
    "SHADE": {"FLAT": 1, "GOURAUD": 2, "PHONG": 3},
    "BOOL": {"FALSE": 0, "TRUE": 1},
}

TA_SOURCE_MASK = 0x0F
TA_COMPLEMENT = ENUMS["TA"]["COMPLEMENT"]
TA_ALPHAREPLICATE = ENUMS["TA"]["ALPHAREPLICATE"]
TCI_INDEX_MASK = 0xFFFF
TTFF_PROJECTED = ENUMS["TTFF"]["PROJECTED"]

# Value kinds a state can take.
ENUM, FLAGS, BOOL, INT, FLOAT, COLOR, MATRIX, TEXTURE, SAMPLER, SHADER = (
    "enum", "flags", "bool", "int", "float", "color", "matrix", "texture", "sampler", "shader")
# Where a state lives.
RENDER, STAGE, SAMPLER_STATE, PASS_OBJECT = "render", "stage", "sampler", "object"

MAX_STAGES = 8
MAX_SAMPLERS = 16


@dataclass(frozen=True)
class StateDef:
    """One state: canonical `name`, value `kind`, `enum` table for enum/flags kinds, `scope`, `default`.

    `default` may be a pair (stage 0, stages 1..7) for stage states whose default differs on stage 0.
    `indexed` states take `[n]` (texture stage or sampler index) and `max_index` bounds it.
    """

    name: str
    kind: str
    scope: str
    default: object = None
    enum: str | None = None
    indexed: bool = False
    max_index: int = 0

    def default_for(self, index: int | None) -> object:
        if isinstance(self.default, tuple) and self.kind in (ENUM, FLAGS):
            return self.default[0] if not index else self.default[1]
        if self.name == "TexCoordIndex":
            return index or 0
        return self.default


def _render(name: str, kind: str, default: object, enum: str | None = None) -> StateDef:
    return StateDef(name, kind, RENDER, default, enum)


def _stage(name: str, kind: str, default: object, enum: str | None = None) -> StateDef:
    return StateDef(name, kind, STAGE, default, enum, indexed=True, max_index=MAX_STAGES - 1)


def _sampler(name: str, kind: str, default: object, enum: str | None = None) -> StateDef:
    return StateDef(name, kind, SAMPLER_STATE, default, enum, indexed=True, max_index=MAX_SAMPLERS - 1)


WHITE = (1.0, 1.0, 1.0, 1.0)
TRANSPARENT_BLACK = (0.0, 0.0, 0.0, 0.0)

_DEFS = [
    # Render states.
    _render("ZEnable", ENUM, 1, "ZB"),
    _render("ZWriteEnable", BOOL, True),
    _render("ZFunc", ENUM, 4, "CMP"),
    _render("CullMode", ENUM, 3, "CULL"),
    _render("AlphaBlendEnable", BOOL, False),
    _render("SrcBlend", ENUM, 2, "BLEND"),
    _render("DestBlend", ENUM, 1, "BLEND"),
    _render("BlendOp", ENUM, 1, "BLENDOP"),
    _render("SeparateAlphaBlendEnable", BOOL, False),
    _render("SrcBlendAlpha", ENUM, 2, "BLEND"),
    _render("DestBlendAlpha", ENUM, 1, "BLEND"),
    _render("BlendOpAlpha", ENUM, 1, "BLENDOP"),
    _render("BlendFactor", COLOR, WHITE),
    _render("AlphaTestEnable", BOOL, False),
    _render("AlphaFunc", ENUM, 8, "CMP"),
    _render("AlphaRef", INT, 0),
    _render("ColorWriteEnable", FLAGS, 0xF, "COLORWRITE"),
    _render("FogEnable", BOOL, False),
    _render("FogColor", COLOR, TRANSPARENT_BLACK),
    _render("FogTableMode", ENUM, 0, "FOG"),
    _render("FogVertexMode", ENUM, 0, "FOG"),
    _render("FogStart", FLOAT, 0.0),
    _render("FogEnd", FLOAT, 1.0),
    _render("FogDensity", FLOAT, 1.0),
    _render("RangeFogEnable", BOOL, False),
    _render("SpecularEnable", BOOL, False),
    _render("TextureFactor", COLOR, WHITE),
    _render("Lighting", BOOL, True),
    _render("FillMode", ENUM, 3, "FILL"),
    _render("ShadeMode", ENUM, 2, "SHADE"),
    _render("DitherEnable", BOOL, False),
    _render("StencilEnable", BOOL, False),
    _render("NormalizeNormals", BOOL, False),
    _render("ColorVertex", BOOL, True),
    _render("MultiSampleAntialias", BOOL, True),
    # Texture stage states.
    _stage("ColorOp", ENUM, (4, 1), "TOP"),
    _stage("ColorArg0", FLAGS, 1, "TA"),
    _stage("ColorArg1", FLAGS, 2, "TA"),
    _stage("ColorArg2", FLAGS, 1, "TA"),
    _stage("AlphaOp", ENUM, (2, 1), "TOP"),
    _stage("AlphaArg0", FLAGS, 1, "TA"),
    _stage("AlphaArg1", FLAGS, 2, "TA"),
    _stage("AlphaArg2", FLAGS, 1, "TA"),
    _stage("ResultArg", FLAGS, 1, "TA"),
    _stage("TexCoordIndex", FLAGS, 0, "TSS_TCI"),
    _stage("TextureTransformFlags", FLAGS, 0, "TTFF"),
    _stage("BumpEnvMat00", FLOAT, 0.0),
    _stage("BumpEnvMat01", FLOAT, 0.0),
    _stage("BumpEnvMat10", FLOAT, 0.0),
    _stage("BumpEnvMat11", FLOAT, 0.0),
    _stage("BumpEnvLScale", FLOAT, 0.0),
    _stage("BumpEnvLOffset", FLOAT, 0.0),
    _stage("Constant", COLOR, TRANSPARENT_BLACK),
    _stage("TextureTransform", MATRIX, None),
    # Sampler states (also written inside `sampler_state { ... }` without an index).
    _sampler("MinFilter", ENUM, 1, "TEXF"),
    _sampler("MagFilter", ENUM, 1, "TEXF"),
    _sampler("MipFilter", ENUM, 0, "TEXF"),
    _sampler("AddressU", ENUM, 1, "TADDRESS"),
    _sampler("AddressV", ENUM, 1, "TADDRESS"),
    _sampler("AddressW", ENUM, 1, "TADDRESS"),
    _sampler("BorderColor", COLOR, TRANSPARENT_BLACK),
    _sampler("MipMapLodBias", FLOAT, 0.0),
    _sampler("MaxMipLevel", INT, 0),
    _sampler("MaxAnisotropy", INT, 1),
    _sampler("SRGBTexture", BOOL, False),
    # Objects bound by a pass.
    StateDef("Texture", TEXTURE, PASS_OBJECT, None, indexed=True, max_index=MAX_SAMPLERS - 1),
    StateDef("Sampler", SAMPLER, PASS_OBJECT, None, indexed=True, max_index=MAX_SAMPLERS - 1),
    StateDef("VertexShader", SHADER, PASS_OBJECT, None),
    StateDef("PixelShader", SHADER, PASS_OBJECT, None),
]

STATES: dict[str, StateDef] = {d.name.lower(): d for d in _DEFS}

# Colours a vertex stage hands on when nothing supplies them (a mesh without the attribute, a vertex program
# that does not write the output): white diffuse, and specular (0, 0, 0, 1) (spec.md section 1, DXVK's
# choice; the documentation's white would saturate every pixel when SpecularEnable is on).
MISSING_VERTEX_COLORS: dict[str, tuple[float, float, float, float]] = {
    "COLOR0": (1.0, 1.0, 1.0, 1.0),
    "COLOR1": (0.0, 0.0, 0.0, 1.0),
}

# MinFilter / MagFilter values ffpipe does not filter with, and the filter it uses instead, with a note for
# the warning (None: silent). NONE is not a valid min/mag filter in D3D9; GPUs filter it nearest.
TEXF = ENUMS["TEXF"]
FILTER_FALLBACK: dict[int, tuple[int, str | None]] = {
    TEXF["NONE"]: (TEXF["POINT"], None),
    TEXF["ANISOTROPIC"]: (TEXF["LINEAR"], "ffpipe falls back to bilinear (LINEAR)"),
    TEXF["PYRAMIDALQUAD"]: (TEXF["LINEAR"], "ffpipe falls back to bilinear (LINEAR)"),
    TEXF["GAUSSIANQUAD"]: (TEXF["LINEAR"], "ffpipe falls back to bilinear (LINEAR)"),
}


@dataclass(frozen=True)
class IgnoredState:
    """A state ffpipe accepts but does not emulate. Setting it to a value outside `harmless` (values with
    which ignoring it renders what D3D9 renders) warns; `fixed_vertex_only`: D3D9 itself reads it only in
    the fixed-function vertex stage, so under a vertex shader it is ignored there too; `enabled_by`: D3D9
    reads it only while that boolean state is TRUE. `note` ends the warning."""

    name: str
    harmless: tuple[int, ...] = ()
    fixed_vertex_only: bool = False
    note: str = ""
    enabled_by: str | None = None


_IGNORED = [
    IgnoredState("SeparateAlphaBlendEnable", (0,), note="alpha blends with SrcBlend, DestBlend and BlendOp"),
    IgnoredState("SrcBlendAlpha", enabled_by="SeparateAlphaBlendEnable"),
    IgnoredState("DestBlendAlpha", enabled_by="SeparateAlphaBlendEnable"),
    IgnoredState("BlendOpAlpha", enabled_by="SeparateAlphaBlendEnable"),
    IgnoredState("StencilEnable", (0,), note="there is no stencil buffer"),
    IgnoredState("FillMode", (ENUMS["FILL"]["SOLID"],), note="triangles are filled"),
    # D3D9 drivers shade PHONG as GOURAUD.
    IgnoredState("ShadeMode", (ENUMS["SHADE"]["GOURAUD"], ENUMS["SHADE"]["PHONG"]),
                 note="colours are interpolated (Gouraud)"),
    IgnoredState("DitherEnable", (0,)),
    IgnoredState("ColorVertex", (1,), fixed_vertex_only=True, note="the vertex colours are used"),
    IgnoredState("MultiSampleAntialias", (0,), note="ffpipe renders one sample per pixel"),
    IgnoredState("SRGBTexture", (0,), note="the texture is read as linear"),
    IgnoredState("MaxAnisotropy", (1,)),
    # Lighting = TRUE is the D3D9 default; only an effect that asks for it explicitly is told.
    IgnoredState("Lighting", (0,), fixed_vertex_only=True,
                 note="the vertex colours are used (COLOR0 diffuse, COLOR1 specular)"),
]
IGNORED_STATES: dict[str, IgnoredState] = {d.name.lower(): d for d in _IGNORED}
assert all(name in STATES for name in IGNORED_STATES)
ALIASES = {"zwriteenable": "ZWriteEnable", "alphablendenable": "AlphaBlendEnable",
           "texcoordindex": "TexCoordIndex", "colorwriteenable0": "ColorWriteEnable",
           "texturetransformflag": "TextureTransformFlags", "minfilter": "MinFilter",
           "sampler_state": "Sampler", "tfactor": "TextureFactor"}


def lookup_state(name: str) -> StateDef | None:
    """The state a (case-insensitive) name denotes, or None."""
    key = name.lower()
    if key in STATES:
        return STATES[key]
    alias = ALIASES.get(key)
    return STATES[alias.lower()] if alias else None


def state_names() -> list[str]:
    return [d.name for d in _DEFS]


def enum_value(enum: str, token: str) -> int | None:
    """The number of a value name (case-insensitive; a `D3DTOP_`-style prefix is accepted), or None."""
    table = ENUMS[enum]
    word = token.upper()
    if word in table:
        return table[word]
    if word.startswith("D3D") and "_" in word:
        return table.get(word.split("_", 1)[1])
    return None


def enum_name(enum: str, value: int) -> str:
    """The first name of an enum value, for messages and comments."""
    for name, number in ENUMS[enum].items():
        if number == value:
            return name
    return str(value)
