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
        "SRCCOLOR2": 16, "INVSRCCOLOR2": 17,
    },
    "BLENDOP": {"ADD": 1, "SUBTRACT": 2, "REVSUBTRACT": 3, "MIN": 4, "MAX": 5},
    "TEXF": {"NONE": 0, "POINT": 1, "LINEAR": 2, "ANISOTROPIC": 3, "PYRAMIDALQUAD": 6, "GAUSSIANQUAD": 7,
             "CONVOLUTIONMONO": 8},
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
    "STENCILOP": {"KEEP": 1, "ZERO": 2, "REPLACE": 3, "INCRSAT": 4, "DECRSAT": 5, "INVERT": 6, "INCR": 7,
                  "DECR": 8},
    # D3DMATERIALCOLORSOURCE: where the lighting equation takes a reflectance from.
    "MCS": {"MATERIAL": 0, "COLOR1": 1, "COLOR2": 2},
    "VBF": {"DISABLE": 0, "1WEIGHTS": 1, "2WEIGHTS": 2, "3WEIGHTS": 3, "TWEENING": 255, "0WEIGHTS": 256},
    "LIGHT": {"POINT": 1, "SPOT": 2, "DIRECTIONAL": 3},
    "DEGREE": {"LINEAR": 1, "QUADRATIC": 2, "CUBIC": 3, "QUINTIC": 5},
    "PATCHEDGE": {"DISCRETE": 0, "CONTINUOUS": 1},
    "WRAP": {"U": 1, "V": 2, "W": 4, "COORD_0": 1, "COORD_1": 2, "COORD_2": 4, "COORD_3": 8},
    "CLIPPLANE": {"CLIPPLANE0": 1, "CLIPPLANE1": 2, "CLIPPLANE2": 4, "CLIPPLANE3": 8, "CLIPPLANE4": 16,
                  "CLIPPLANE5": 32},
    # D3DFVF_*: the position type (XYZ ... XYZB5, XYZW), component flags and the texture-coordinate count.
    "FVF": {
        "XYZ": 0x002, "XYZRHW": 0x004, "XYZB1": 0x006, "XYZB2": 0x008, "XYZB3": 0x00A, "XYZB4": 0x00C,
        "XYZB5": 0x00E, "XYZW": 0x4002, "NORMAL": 0x010, "PSIZE": 0x020, "DIFFUSE": 0x040, "SPECULAR": 0x080,
        "TEX0": 0x000, "TEX1": 0x100, "TEX2": 0x200, "TEX3": 0x300, "TEX4": 0x400, "TEX5": 0x500,
        "TEX6": 0x600, "TEX7": 0x700, "TEX8": 0x800, "LASTBETA_UBYTE4": 0x1000, "LASTBETA_D3DCOLOR": 0x8000,
    },
}

TA_SOURCE_MASK = 0x0F
TA_COMPLEMENT = ENUMS["TA"]["COMPLEMENT"]
TA_ALPHAREPLICATE = ENUMS["TA"]["ALPHAREPLICATE"]
TCI_INDEX_MASK = 0xFFFF
TTFF_PROJECTED = ENUMS["TTFF"]["PROJECTED"]
FVF_POSITION_MASK = 0x400E
FVF_TEXCOUNT_MASK, FVF_TEXCOUNT_SHIFT = 0xF00, 8

# Value kinds a state can take. COLOR is a D3DCOLOR (stored as RGBA in [0, 1]); COLORVALUE a D3DCOLORVALUE
# (four floats, not clamped: light and material colours); VECTOR up to four floats (positions, directions,
# planes); CONSTANTS shader constant registers (a list of numbers or a parameter).
ENUM, FLAGS, BOOL, INT, FLOAT, COLOR, COLORVALUE, VECTOR, MATRIX, CONSTANTS, TEXTURE, SAMPLER, SHADER = (
    "enum", "flags", "bool", "int", "float", "color", "colorvalue", "vector", "matrix", "constants",
    "texture", "sampler", "shader")
# Where a state lives: render state, texture stage, sampler, light n, the material, a transform, a user clip
# plane, shader constant registers, or an object a pass binds.
RENDER, STAGE, SAMPLER_STATE, LIGHT, MATERIAL, TRANSFORM, CLIP, SHADER_CONSTANT, PASS_OBJECT = (
    "render", "stage", "sampler", "light", "material", "transform", "clip", "constant", "object")

MAX_STAGES = 8
MAX_SAMPLERS = 16
MAX_LIGHT_INDEX = 0x7FFFFFFF  # D3D9 lights are numbered by any DWORD; at most 8 are enabled at once
MAX_ACTIVE_LIGHTS = 8
MAX_WORLD_MATRICES = 256  # WorldTransform[0..255], D3DTS_WORLDMATRIX(n) = 256 + n
MAX_CLIP_PLANES = 6
MAX_SHADER_CONSTANTS = 256


@dataclass(frozen=True)
class StateDef:
    """One state: canonical `name`, value `kind`, `scope`, `default`, `enum` table for enum/flags kinds, and
    `number`, its D3D9 enum value (D3DRS_*, D3DTSS_*, D3DSAMP_*; D3DTS_* for transforms; None for states
    that exist only in effect files).

    `default` may be a pair (stage 0, stages 1..7) for stage states whose default differs on stage 0.
    `indexed` states take `[n]` (a stage, sampler, light, matrix, plane or register) and `max_index`
    bounds it. A MATRIX default of None means "the host's": the scene's camera supplies World, View and
    Projection, and an unset TextureTransform is the identity.
    """

    name: str
    kind: str
    scope: str
    default: object = None
    enum: str | None = None
    indexed: bool = False
    max_index: int = 0
    number: int | None = None

    def default_for(self, index: int | None) -> object:
        if isinstance(self.default, tuple) and self.kind in (ENUM, FLAGS):
            return self.default[0] if not index else self.default[1]
        if self.name == "TexCoordIndex":
            return index or 0
        return self.default


def _render(number: int | None, name: str, kind: str, default: object, enum: str | None = None) -> StateDef:
    return StateDef(name, kind, RENDER, default, enum, number=number)


def _stage(number: int | None, name: str, kind: str, default: object, enum: str | None = None) -> StateDef:
    return StateDef(name, kind, STAGE, default, enum, indexed=True, max_index=MAX_STAGES - 1, number=number)


def _sampler(number: int, name: str, kind: str, default: object, enum: str | None = None) -> StateDef:
    return StateDef(name, kind, SAMPLER_STATE, default, enum, indexed=True, max_index=MAX_SAMPLERS - 1,
                    number=number)


def _light(name: str, kind: str, default: object, enum: str | None = None) -> StateDef:
    return StateDef(name, kind, LIGHT, default, enum, indexed=True, max_index=MAX_LIGHT_INDEX)


def _material(name: str, kind: str, default: object) -> StateDef:
    return StateDef(name, kind, MATERIAL, default)


def _constants(name: str) -> StateDef:
    return StateDef(name, CONSTANTS, SHADER_CONSTANT, None, indexed=True, max_index=MAX_SHADER_CONSTANTS - 1)


WHITE = (1.0, 1.0, 1.0, 1.0)
TRANSPARENT_BLACK = (0.0, 0.0, 0.0, 0.0)
_ONES = 0xFFFFFFFF

_DEFS = [
    # Render states (D3DRENDERSTATETYPE), in the order of d3d9types.h.
    _render(7, "ZEnable", ENUM, 1, "ZB"),
    _render(8, "FillMode", ENUM, 3, "FILL"),
    _render(9, "ShadeMode", ENUM, 2, "SHADE"),
    _render(14, "ZWriteEnable", BOOL, True),
    _render(15, "AlphaTestEnable", BOOL, False),
    _render(16, "LastPixel", BOOL, True),
    _render(19, "SrcBlend", ENUM, 2, "BLEND"),
    _render(20, "DestBlend", ENUM, 1, "BLEND"),
    _render(22, "CullMode", ENUM, 3, "CULL"),
    _render(23, "ZFunc", ENUM, 4, "CMP"),
    _render(24, "AlphaRef", INT, 0),
    _render(25, "AlphaFunc", ENUM, 8, "CMP"),
    _render(26, "DitherEnable", BOOL, False),
    _render(27, "AlphaBlendEnable", BOOL, False),
    _render(28, "FogEnable", BOOL, False),
    _render(29, "SpecularEnable", BOOL, False),
    _render(34, "FogColor", COLOR, TRANSPARENT_BLACK),
    _render(35, "FogTableMode", ENUM, 0, "FOG"),
    _render(36, "FogStart", FLOAT, 0.0),
    _render(37, "FogEnd", FLOAT, 1.0),
    _render(38, "FogDensity", FLOAT, 1.0),
    _render(48, "RangeFogEnable", BOOL, False),
    _render(52, "StencilEnable", BOOL, False),
    _render(53, "StencilFail", ENUM, 1, "STENCILOP"),
    _render(54, "StencilZFail", ENUM, 1, "STENCILOP"),
    _render(55, "StencilPass", ENUM, 1, "STENCILOP"),
    _render(56, "StencilFunc", ENUM, 8, "CMP"),
    _render(57, "StencilRef", INT, 0),
    _render(58, "StencilMask", INT, _ONES),
    _render(59, "StencilWriteMask", INT, _ONES),
    _render(60, "TextureFactor", COLOR, WHITE),
    *(_render(128 + n, f"Wrap{n}", FLAGS, 0, "WRAP") for n in range(8)),
    _render(136, "Clipping", BOOL, True),
    _render(137, "Lighting", BOOL, True),
    _render(139, "Ambient", COLOR, TRANSPARENT_BLACK),
    _render(140, "FogVertexMode", ENUM, 0, "FOG"),
    _render(141, "ColorVertex", BOOL, True),
    _render(142, "LocalViewer", BOOL, True),
    _render(143, "NormalizeNormals", BOOL, False),
    _render(145, "DiffuseMaterialSource", ENUM, 1, "MCS"),
    _render(146, "SpecularMaterialSource", ENUM, 2, "MCS"),
    _render(147, "AmbientMaterialSource", ENUM, 0, "MCS"),
    _render(148, "EmissiveMaterialSource", ENUM, 0, "MCS"),
    _render(151, "VertexBlend", ENUM, 0, "VBF"),
    _render(152, "ClipPlaneEnable", FLAGS, 0, "CLIPPLANE"),
    _render(154, "PointSize", FLOAT, 1.0),
    _render(155, "PointSize_Min", FLOAT, 1.0),
    _render(156, "PointSpriteEnable", BOOL, False),
    _render(157, "PointScaleEnable", BOOL, False),
    _render(158, "PointScale_A", FLOAT, 1.0),
    _render(159, "PointScale_B", FLOAT, 0.0),
    _render(160, "PointScale_C", FLOAT, 0.0),
    _render(161, "MultiSampleAntialias", BOOL, True),
    _render(162, "MultiSampleMask", INT, _ONES),
    _render(163, "PatchEdgeStyle", ENUM, 0, "PATCHEDGE"),
    _render(165, "DebugMonitorToken", INT, 0),
    _render(166, "PointSize_Max", FLOAT, 64.0),
    _render(167, "IndexedVertexBlendEnable", BOOL, False),
    _render(168, "ColorWriteEnable", FLAGS, 0xF, "COLORWRITE"),
    _render(170, "TweenFactor", FLOAT, 0.0),
    _render(171, "BlendOp", ENUM, 1, "BLENDOP"),
    _render(172, "PositionDegree", ENUM, 3, "DEGREE"),
    _render(173, "NormalDegree", ENUM, 1, "DEGREE"),
    _render(174, "ScissorTestEnable", BOOL, False),
    _render(175, "SlopeScaleDepthBias", FLOAT, 0.0),
    _render(176, "AntialiasedLineEnable", BOOL, False),
    _render(178, "MinTessellationLevel", FLOAT, 1.0),
    _render(179, "MaxTessellationLevel", FLOAT, 1.0),
    _render(180, "AdaptiveTess_X", FLOAT, 0.0),
    _render(181, "AdaptiveTess_Y", FLOAT, 0.0),
    _render(182, "AdaptiveTess_Z", FLOAT, 1.0),
    _render(183, "AdaptiveTess_W", FLOAT, 0.0),
    _render(184, "EnableAdaptiveTessellation", BOOL, False),
    _render(185, "TwoSidedStencilMode", BOOL, False),
    _render(186, "CCW_StencilFail", ENUM, 1, "STENCILOP"),
    _render(187, "CCW_StencilZFail", ENUM, 1, "STENCILOP"),
    _render(188, "CCW_StencilPass", ENUM, 1, "STENCILOP"),
    _render(189, "CCW_StencilFunc", ENUM, 8, "CMP"),
    _render(190, "ColorWriteEnable1", FLAGS, 0xF, "COLORWRITE"),
    _render(191, "ColorWriteEnable2", FLAGS, 0xF, "COLORWRITE"),
    _render(192, "ColorWriteEnable3", FLAGS, 0xF, "COLORWRITE"),
    _render(193, "BlendFactor", COLOR, WHITE),
    _render(194, "SRGBWriteEnable", BOOL, False),
    _render(195, "DepthBias", FLOAT, 0.0),
    *(_render(198 + n - 8, f"Wrap{n}", FLAGS, 0, "WRAP") for n in range(8, 16)),
    _render(206, "SeparateAlphaBlendEnable", BOOL, False),
    _render(207, "SrcBlendAlpha", ENUM, 2, "BLEND"),
    _render(208, "DestBlendAlpha", ENUM, 1, "BLEND"),
    _render(209, "BlendOpAlpha", ENUM, 1, "BLENDOP"),
    # Effect-only render states (ID3DXEffect's names, no D3DRS_ number).
    _render(None, "FVF", FLAGS, 0, "FVF"),
    _render(None, "PatchSegments", FLOAT, 0.0),
    _render(None, "NPatchMode", FLOAT, 0.0),
    # Texture stage states (D3DTEXTURESTAGESTATETYPE).
    _stage(1, "ColorOp", ENUM, (4, 1), "TOP"),
    _stage(2, "ColorArg1", FLAGS, 2, "TA"),
    _stage(3, "ColorArg2", FLAGS, 1, "TA"),
    _stage(4, "AlphaOp", ENUM, (2, 1), "TOP"),
    _stage(5, "AlphaArg1", FLAGS, 2, "TA"),
    _stage(6, "AlphaArg2", FLAGS, 1, "TA"),
    _stage(7, "BumpEnvMat00", FLOAT, 0.0),
    _stage(8, "BumpEnvMat01", FLOAT, 0.0),
    _stage(9, "BumpEnvMat10", FLOAT, 0.0),
    _stage(10, "BumpEnvMat11", FLOAT, 0.0),
    _stage(11, "TexCoordIndex", FLAGS, 0, "TSS_TCI"),
    _stage(22, "BumpEnvLScale", FLOAT, 0.0),
    _stage(23, "BumpEnvLOffset", FLOAT, 0.0),
    _stage(24, "TextureTransformFlags", FLAGS, 0, "TTFF"),
    _stage(26, "ColorArg0", FLAGS, 1, "TA"),
    _stage(27, "AlphaArg0", FLAGS, 1, "TA"),
    _stage(28, "ResultArg", FLAGS, 1, "TA"),
    _stage(32, "Constant", COLOR, TRANSPARENT_BLACK),
    _stage(16, "TextureTransform", MATRIX, None),  # D3DTS_TEXTURE0 + n
    # Sampler states (D3DSAMPLERSTATETYPE; also written inside `sampler_state { ... }` without an index).
    _sampler(1, "AddressU", ENUM, 1, "TADDRESS"),
    _sampler(2, "AddressV", ENUM, 1, "TADDRESS"),
    _sampler(3, "AddressW", ENUM, 1, "TADDRESS"),
    _sampler(4, "BorderColor", COLOR, TRANSPARENT_BLACK),
    _sampler(5, "MagFilter", ENUM, 1, "TEXF"),
    _sampler(6, "MinFilter", ENUM, 1, "TEXF"),
    _sampler(7, "MipFilter", ENUM, 0, "TEXF"),
    _sampler(8, "MipMapLodBias", FLOAT, 0.0),
    _sampler(9, "MaxMipLevel", INT, 0),
    _sampler(10, "MaxAnisotropy", INT, 1),
    _sampler(11, "SRGBTexture", BOOL, False),
    _sampler(12, "ElementIndex", INT, 0),
    _sampler(13, "DMapOffset", INT, 0),
    # Lights (D3DLIGHT9 members). The defaults are the light LightEnable creates when nothing was set:
    # directional, white diffuse with alpha 0, pointing down +z.
    _light("LightType", ENUM, 3, "LIGHT"),
    _light("LightDiffuse", COLORVALUE, (1.0, 1.0, 1.0, 0.0)),
    _light("LightSpecular", COLORVALUE, TRANSPARENT_BLACK),
    _light("LightAmbient", COLORVALUE, TRANSPARENT_BLACK),
    _light("LightPosition", VECTOR, (0.0, 0.0, 0.0)),
    _light("LightDirection", VECTOR, (0.0, 0.0, 1.0)),
    _light("LightRange", FLOAT, 0.0),
    _light("LightFalloff", FLOAT, 0.0),
    _light("LightAttenuation0", FLOAT, 0.0),
    _light("LightAttenuation1", FLOAT, 0.0),
    _light("LightAttenuation2", FLOAT, 0.0),
    _light("LightTheta", FLOAT, 0.0),
    _light("LightPhi", FLOAT, 0.0),
    _light("LightEnable", BOOL, False),
    # The material (D3DMATERIAL9).
    _material("MaterialDiffuse", COLORVALUE, TRANSPARENT_BLACK),
    _material("MaterialAmbient", COLORVALUE, TRANSPARENT_BLACK),
    _material("MaterialSpecular", COLORVALUE, TRANSPARENT_BLACK),
    _material("MaterialEmissive", COLORVALUE, TRANSPARENT_BLACK),
    _material("MaterialPower", FLOAT, 0.0),
    # Transforms (D3DTRANSFORMSTATETYPE; TextureTransform is a stage state above).
    StateDef("WorldTransform", MATRIX, TRANSFORM, None, indexed=True, max_index=MAX_WORLD_MATRICES - 1,
             number=256),
    StateDef("ViewTransform", MATRIX, TRANSFORM, None, number=2),
    StateDef("ProjectionTransform", MATRIX, TRANSFORM, None, number=3),
    # User clip planes (a, b, c, d).
    StateDef("ClipPlane", VECTOR, CLIP, TRANSPARENT_BLACK, indexed=True, max_index=MAX_CLIP_PLANES - 1),
    # Shader constant registers, float (plain, F, and the 1..4 register forms), integer and boolean.
    *(_constants(f"{stage}ShaderConstant{suffix}") for stage in ("Vertex", "Pixel")
      for suffix in ("", "F", "I", "B", "1", "2", "3", "4")),
    # Objects bound by a pass.
    StateDef("Texture", TEXTURE, PASS_OBJECT, None, indexed=True, max_index=MAX_SAMPLERS - 1),
    StateDef("Sampler", SAMPLER, PASS_OBJECT, None, indexed=True, max_index=MAX_SAMPLERS - 1),
    StateDef("VertexShader", SHADER, PASS_OBJECT, None),
    StateDef("PixelShader", SHADER, PASS_OBJECT, None),
]

STATES: dict[str, StateDef] = {d.name.lower(): d for d in _DEFS}

# Colours a vertex stage hands on when nothing supplies them (a mesh without the attribute, a vertex program
# that does not write the output): white diffuse, and specular (0, 0, 0, 1) (DXVK's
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
    which ignoring it renders what D3D9 renders; None: every value is harmless) warns; `fixed_vertex_only`:
    D3D9 itself reads it only in the fixed-function vertex stage, so under a vertex shader it is ignored
    there too; `enabled_by`: D3D9 reads it only while that boolean state is TRUE. `note` ends the warning
    and says, in the state list of the docs, why ignoring it is safe or what is lost."""

    name: str
    harmless: tuple[float, ...] | None = ()
    fixed_vertex_only: bool = False
    note: str = ""
    enabled_by: str | None = None


def _ignored_family(names: list[str], **kw: object) -> list[IgnoredState]:
    return [IgnoredState(name, **kw) for name in names]  # type: ignore[arg-type]


_STENCIL = ["StencilFail", "StencilZFail", "StencilPass", "StencilFunc", "StencilRef", "StencilMask",
            "StencilWriteMask"]
_TESSELLATION = [("PatchEdgeStyle", 0), ("PatchSegments", 0), ("NPatchMode", 0), ("PositionDegree", 3),
                 ("NormalDegree", 1), ("MinTessellationLevel", 1), ("MaxTessellationLevel", 1),
                 ("AdaptiveTess_X", 0), ("AdaptiveTess_Y", 0), ("AdaptiveTess_Z", 1), ("AdaptiveTess_W", 0),
                 ("EnableAdaptiveTessellation", 0)]

_IGNORED = [
    IgnoredState("SeparateAlphaBlendEnable", (0,), note="alpha blends with SrcBlend, DestBlend and BlendOp"),
    IgnoredState("SrcBlendAlpha", enabled_by="SeparateAlphaBlendEnable"),
    IgnoredState("DestBlendAlpha", enabled_by="SeparateAlphaBlendEnable"),
    IgnoredState("BlendOpAlpha", enabled_by="SeparateAlphaBlendEnable"),
    IgnoredState("StencilEnable", (0,), note="there is no stencil buffer"),
    *_ignored_family(_STENCIL, enabled_by="StencilEnable"),
    IgnoredState("TwoSidedStencilMode", (0,), note="there is no stencil buffer"),
    *_ignored_family(["CCW_StencilFail", "CCW_StencilZFail", "CCW_StencilPass", "CCW_StencilFunc"],
                     enabled_by="TwoSidedStencilMode"),
    IgnoredState("DitherEnable", (0,), note="an 8-bit-per-channel target is written without dithering"),
    IgnoredState("LastPixel", (1,), note="lines end where the rasterizer's rule ends them"),
    *_ignored_family([f"Wrap{n}" for n in range(16)], harmless=(0,),
                     note="texture coordinates are not wrapped cylindrically"),
    IgnoredState("Clipping", (1,), note="primitives are always clipped"),
    IgnoredState("MultiSampleAntialias", (0,), note="ffpipe renders one sample per pixel"),
    IgnoredState("MultiSampleMask", (0xFFFFFFFF,), note="ffpipe renders one sample per pixel"),
    IgnoredState("DebugMonitorToken", None, note="it only talks to a debug monitor"),
    *[IgnoredState(name, (value,), note="there is no tessellation") for name, value in _TESSELLATION],
    IgnoredState("ScissorTestEnable", (0,), note="there is no scissor rectangle"),
    IgnoredState("SlopeScaleDepthBias", (0,), note="depth is not biased"),
    IgnoredState("DepthBias", (0,), note="depth is not biased"),
    IgnoredState("AntialiasedLineEnable", (0,), note="lines are aliased"),
    *_ignored_family(["ColorWriteEnable1", "ColorWriteEnable2", "ColorWriteEnable3"], harmless=None,
                     note="there is one render target"),
    IgnoredState("SRGBWriteEnable", (0,), note="colours are written as linear"),
    IgnoredState("SRGBTexture", (0,), note="the texture is read as linear"),
    IgnoredState("MaxAnisotropy", (1,)),
    IgnoredState("ElementIndex", (0,), note="there is one element per texture"),
    IgnoredState("DMapOffset", (0,), note="there are no displacement maps"),
    *_ignored_family([f"{stage}ShaderConstant{suffix}" for stage in ("Vertex", "Pixel")
                      for suffix in ("", "F", "I", "B", "1", "2", "3", "4")],
                     note="only assembly shaders (asm { ... }) read them, and then they are emulated; HLSL "
                          "shaders take their constants by parameter"),
]
IGNORED_STATES: dict[str, IgnoredState] = {d.name.lower(): d for d in _IGNORED}
assert all(name in STATES for name in IGNORED_STATES), set(IGNORED_STATES) - set(STATES)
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


def all_states() -> list[StateDef]:
    """Every state, in table order (render, stage, sampler, light, material, transform, ...)."""
    return list(_DEFS)


def state_by_number(scope: str, number: int) -> StateDef | None:
    """The state of `scope` (RENDER, STAGE, SAMPLER_STATE) whose D3D9 enum value is `number`, or None."""
    for d in _DEFS:
        if d.scope == scope and d.number == number:
            return d
    return None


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
