"""Every Direct3D-9-to-OpenGL convention the GLSL path applies, in one place.

The IR follows D3D9 (row-major matrices with row-vector `mul`, clip z in [0, w], pixel centres on integer
window coordinates, y down, clockwise front faces); GL differs in each. Everything that bridges the two
lives here so that it can be read, and checked, once:

- Matrices: an HLSL `floatRxC` (R rows of C) is uploaded row-major *unchanged* into a GLSL `matRxC`
  (R columns of C). Column i of the GLSL matrix is then HLSL row i, i.e. the GLSL value is the transpose of
  the HLSL one, and `mul` reverses its operands: mul(v, M) -> M * v, mul(M, v) -> v * M, mul(A, B) -> B * A.
  An array of matrices (`float4x3 Bones[20]`) is uploaded element after element in the same way, so every
  element follows the same rule.
- Arrays: an index outside the array reads (and writes) the nearest element, as the IR defines; GLSL
  leaves such an access undefined, so every run-time index is clamped in the shader.
- Clip space: z in [0, w] becomes z in [-w, w] at the end of the vertex shader, and positions move half a
  pixel so that D3D9 pixel centres land on GL's (the value comes from `ffpipe.frame.half_pixel_offset`).
- Texture coordinates: none. Images are uploaded top row first, so D3D (0, 0) = GL (s, t) = (0, 0).
- Points: gl_PointSize from PSIZE or the render state, clamped as D3D9 clamps; point sprites read
  gl_PointCoord (upper-left origin) unchanged. Lines: GL_LINES, one pixel wide, as D3D9 draws them.
- Flat shading: `flat` COLORn varyings and the first vertex as provoking vertex (D3D9's).
- Screen orientation: GL reads the bottom row first; `rows_top_first` flips once, on readback. GL's window
  y runs up, so the HLSL derivative ddy is the negated dFdy (`derivative`).
- Culling: D3D judges winding as seen on the screen, clockwise being front; see `cull_face`.
- Output-merger and sampler enums: D3D9 numbers (ffp.states) to GL enums.
"""

from __future__ import annotations

import numpy as np

from ...diagnostics import FfpipeError
from ...ffp.states import ENUMS
from ...ir.types import Type
from .syntax import arguments

# ---------------------------------------------------------------------------------------------- types

_VECTOR_PREFIX = {"float": "vec", "int": "ivec", "bool": "bvec"}


def glsl_type(t: Type) -> str:
    """The GLSL spelling of an IR type: float3 -> vec3, float4x3 -> mat4x3, float4x4 -> mat4, float4[8] ->
    vec4[8] (the array-type form, for constructors; declarations put the length after the name)."""
    if t.is_array:
        return f"{glsl_type(t.element)}{array_suffix(t)}"
    if t.is_sampler:
        return {"sampler": "sampler2D", "samplerCUBE": "samplerCube"}.get(t.base, t.base)
    if t.is_scalar:
        return t.base
    if t.is_vector:
        if t.shape[0] == 1:
            return t.base
        return f"{_VECTOR_PREFIX[t.base]}{t.shape[0]}"
    rows, cols = t.shape
    if t.base != "float":
        raise FfpipeError(f"GLSL has no {t.base} matrices ({t} is not supported by the GLSL back end)")
    if rows < 2 or cols < 2:
        raise FfpipeError(f"GLSL has no {rows}x{cols} matrices ({t} is not supported by the GLSL back end)")
    # HLSL rows become GLSL columns: floatRxC -> matRxC (R columns of C components).
    return f"mat{rows}" if rows == cols else f"mat{rows}x{cols}"


def array_suffix(t: Type) -> str:
    """What follows the name in a declaration: `[8]` for an array of 8, nothing otherwise."""
    return f"[{t.length}]" if t.is_array else ""


def array_subscript(index: str | int, length: int) -> str:
    """The subscript of an element read or write: a constant index clamped here, a run-time one in GLSL."""
    if isinstance(index, int):
        return f"[{min(max(index, 0), length - 1)}]"
    return f"[clamp({index}, 0, {length - 1})]"


# ------------------------------------------------------------------------------------------- matrices


def mul(a: str, a_type: Type, b: str, b_type: Type) -> str:
    """HLSL `mul(a, b)` in GLSL, for operands already printed as `a` and `b`."""
    if a_type.is_scalar or b_type.is_scalar:
        return f"({a} * {b})"
    if a_type.is_vector and b_type.is_vector:
        return f"dot({a}, {b})"
    # Every GLSL value is the transpose of its HLSL value (a vector is its own transpose), and
    # (AB)^T = B^T A^T: mul(v, M) -> M * v, mul(M, v) -> v * M, mul(A, B) -> B * A.
    return f"({b} * {a})"


def matrix_constructor(t: Type, components: list[str]) -> str:
    """A matrix from its HLSL components in row-major order: GLSL constructors fill column by column, and
    GLSL column i is HLSL row i, so the order carries over unchanged."""
    return f"{glsl_type(t)}({arguments(components)})"


def matrix_row(m: str, index: int) -> str:
    """HLSL `M[i]` (row i) is GLSL column i."""
    return f"{m}[{index}]"


def matrix_block(m: str, t: Type) -> str:
    """HLSL `(floatRxC)M`, the upper-left R rows and C columns, is GLSL's matrix-from-matrix constructor,
    which keeps the first R columns and C rows."""
    return f"{glsl_type(t)}({m})"


def uniform_data(value: np.ndarray, t: Type) -> np.ndarray:
    """The components to upload for a uniform of HLSL type `t`: row-major as given, unchanged (a GLSL
    matRxC reads them column by column, so its columns are the HLSL rows). Ints and bools go as int32."""
    dtype = np.float32 if t.base == "float" else np.int32
    data = np.ascontiguousarray(np.asarray(value, dtype=np.float64).reshape(-1), dtype=dtype)
    if data.size != t.size:
        raise FfpipeError(f"a {t} uniform needs {t.size} values, got {data.size}")
    return data


def derivative(func: str, x: str) -> str:
    """HLSL ddx/ddy: GL's window x runs the same way as D3D's, but its y runs up where D3D's runs down, so
    ddy is the negated dFdy (llvmpipe takes both per row/column of the 2x2 quad, as the interpreter does)."""
    return f"dFdx({x})" if func == "ddx" else f"(-dFdy({x}))"


def transpose(m: str) -> str:
    """transpose() commutes with the layout mapping: the GLSL transpose of M^T is M, the layout of M^T."""
    return f"transpose({m})"


# ----------------------------------------------------------------------------------------- clip space

HALF_PIXEL_UNIFORM = "u_half_pixel"


def clip_space_epilogue(position: str) -> list[str]:
    """Statements ending every vertex shader: D3D clip space (z in [0, w]) to GL, then D3D9 pixel centres."""
    return [
        f"gl_Position = {position};",
        "gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;",
        f"gl_Position.xy += {HALF_PIXEL_UNIFORM} * gl_Position.w;",
    ]


VIEWPORT_UNIFORM = "u_viewport"  # (width, height) in pixels, for VPOS

# ------------------------------------------------------------------------------------------- points

POINT_SIZE_UNIFORM = "u_point_size"  # (PointSize, PointSize_Min, PointSize_Max) in pixels
RESERVED_UNIFORMS = (HALF_PIXEL_UNIFORM, VIEWPORT_UNIFORM, POINT_SIZE_UNIFORM)


def point_size(psize: str | None) -> str:
    """The statement that sizes a point: the vertex program's PSIZE (else the render state's PointSize),
    clamped to [PointSize_Min, PointSize_Max] as D3D9 clamps both. D3D9 and GL agree on what a size is: the
    side of a screen-aligned square centred on the vertex, in pixels (GL_PROGRAM_POINT_SIZE is on)."""
    size = psize if psize is not None else f"{POINT_SIZE_UNIFORM}.x"
    return f"gl_PointSize = clamp({size}, {POINT_SIZE_UNIFORM}.y, {POINT_SIZE_UNIFORM}.z);"


# D3D9 point-sprite texture coordinates run from (0, 0) at the top-left of the square to (1, 1) at its
# bottom-right. gl_PointCoord with GL_POINT_SPRITE_COORD_ORIGIN = GL_UPPER_LEFT (set by the GPU back end) has
# t = 0 at the top of GL's window, which is the top of the image after the readback flip: no flip here.
SPRITE_COORD = "vec4(gl_PointCoord, 0.0, 1.0)"


def vpos(components: int) -> str:
    """D3D9 VPOS, the pixel's integer position with y down, from GL's gl_FragCoord (centres at +0.5, y up)."""
    xy = f"vec2(gl_FragCoord.x - 0.5, {VIEWPORT_UNIFORM}.y - gl_FragCoord.y - 0.5)"
    return xy if components == 2 else f"vec{components}({xy}{', 0.0' if components > 2 else ''}" + \
        (", 1.0)" if components == 4 else ")")


def rows_top_first(pixels: np.ndarray) -> np.ndarray:
    """GL readback returns the bottom row first; ffpipe images have row 0 at the top of the screen."""
    return np.ascontiguousarray(pixels[::-1])


# ------------------------------------------------------------------------------------------- culling

GL_CW, GL_CCW = 0x0900, 0x0901


def cull_face(cull_mode: int) -> int | None:
    """The GL front face to declare (culling GL_BACK), or None to disable culling.

    D3D judges winding as the viewer sees the screen. Its window y runs down, so a triangle that looks
    clockwise has a positive signed area in D3D window coordinates and a negative one in GL's (y up): the
    formula flips, but both name what the viewer sees in the same way. So D3D CCW (cull what looks
    counter-clockwise) is GL "front = CW, cull back", and D3D CW is GL "front = CCW, cull back".
    """
    cull = ENUMS["CULL"]
    if cull_mode == cull["CCW"]:
        return GL_CW
    if cull_mode == cull["CW"]:
        return GL_CCW
    return None


# -------------------------------------------------------------------------------------- output merger

_CMP = ENUMS["CMP"]
DEPTH_FUNC: dict[int, int] = {
    _CMP["NEVER"]: 0x0200, _CMP["LESS"]: 0x0201, _CMP["EQUAL"]: 0x0202, _CMP["LESSEQUAL"]: 0x0203,
    _CMP["GREATER"]: 0x0204, _CMP["NOTEQUAL"]: 0x0205, _CMP["GREATEREQUAL"]: 0x0206, _CMP["ALWAYS"]: 0x0207,
}

_BL = ENUMS["BLEND"]
GL_ZERO, GL_ONE, GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA = 0, 1, 0x0302, 0x0303
BLEND_FACTOR: dict[int, int] = {
    _BL["ZERO"]: GL_ZERO, _BL["ONE"]: GL_ONE, _BL["SRCCOLOR"]: 0x0300, _BL["INVSRCCOLOR"]: 0x0301,
    _BL["SRCALPHA"]: GL_SRC_ALPHA, _BL["INVSRCALPHA"]: GL_ONE_MINUS_SRC_ALPHA, _BL["DESTALPHA"]: 0x0304,
    _BL["INVDESTALPHA"]: 0x0305, _BL["DESTCOLOR"]: 0x0306, _BL["INVDESTCOLOR"]: 0x0307,
    _BL["SRCALPHASAT"]: 0x0308, _BL["BLENDFACTOR"]: 0x8001, _BL["INVBLENDFACTOR"]: 0x8002,
    # Only meaningful as SrcBlend (see blend_func); as a DestBlend they read as their first half.
    _BL["BOTHSRCALPHA"]: GL_SRC_ALPHA, _BL["BOTHINVSRCALPHA"]: GL_ONE_MINUS_SRC_ALPHA,
}

_BO = ENUMS["BLENDOP"]
BLEND_EQUATION: dict[int, int] = {
    _BO["ADD"]: 0x8006, _BO["SUBTRACT"]: 0x800A, _BO["REVSUBTRACT"]: 0x800B, _BO["MIN"]: 0x8007,
    _BO["MAX"]: 0x8008,
}


def blend_func(src_blend: int, dest_blend: int) -> tuple[int, int]:
    """(GL source factor, GL destination factor); D3D's BOTH(INV)SRCALPHA as SrcBlend sets both."""
    if src_blend == _BL["BOTHSRCALPHA"]:
        return GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA
    if src_blend == _BL["BOTHINVSRCALPHA"]:
        return GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA
    return _lookup(BLEND_FACTOR, src_blend, "SrcBlend"), _lookup(BLEND_FACTOR, dest_blend, "DestBlend")


def color_mask(color_write: int) -> tuple[bool, bool, bool, bool]:
    """D3DCOLORWRITEENABLE bits (RED=1, GREEN=2, BLUE=4, ALPHA=8) as GL's (r, g, b, a) mask."""
    bits = ENUMS["COLORWRITE"]
    return tuple(bool(color_write & bits[c]) for c in ("RED", "GREEN", "BLUE", "ALPHA"))  # type: ignore[return-value]


# ------------------------------------------------------------------------------------------- samplers

GL_NEAREST, GL_LINEAR = 0x2600, 0x2601
_TEXF = ENUMS["TEXF"]
# MinFilter/MagFilter: POINT is nearest; LINEAR and the filters GL lacks (anisotropic, pyramidal, gaussian)
# are bilinear. NONE as a min/mag filter is treated as POINT.
_FILTER_LINEAR = {_TEXF["LINEAR"], _TEXF["ANISOTROPIC"], _TEXF["PYRAMIDALQUAD"], _TEXF["GAUSSIANQUAD"]}
# (min filter is linear, mip filter is linear) -> GL_*_MIPMAP_*
_MIPMAP_FILTER = {(False, False): 0x2700, (True, False): 0x2701, (False, True): 0x2702, (True, True): 0x2703}

_TA = ENUMS["TADDRESS"]
ADDRESS_MODE: dict[int, int] = {
    _TA["WRAP"]: 0x2901,  # GL_REPEAT
    _TA["MIRROR"]: 0x8370,  # GL_MIRRORED_REPEAT
    _TA["CLAMP"]: 0x812F,  # GL_CLAMP_TO_EDGE
    _TA["BORDER"]: 0x812D,  # GL_CLAMP_TO_BORDER
    _TA["MIRRORONCE"]: 0x8743,  # GL_MIRROR_CLAMP_TO_EDGE, core since GL 4.4
}


def mag_filter(filter_: int) -> int:
    return GL_LINEAR if filter_ in _FILTER_LINEAR else GL_NEAREST


def min_filter(filter_: int, mip_filter: int) -> int:
    """GL min filter from D3D MinFilter and MipFilter (NONE: no mipmapping, POINT/LINEAR: between levels)."""
    linear = filter_ in _FILTER_LINEAR
    if mip_filter == _TEXF["NONE"]:
        return GL_LINEAR if linear else GL_NEAREST
    return _MIPMAP_FILTER[(linear, mip_filter in _FILTER_LINEAR)]


def address_mode(mode: int) -> int:
    return _lookup(ADDRESS_MODE, mode, "texture address mode")


def min_lod(max_mip_level: int, mip_filter: int) -> float:
    """D3D MaxMipLevel names the most detailed level a mipmapped sampler may use: GL's minimum LOD."""
    return float(max_mip_level) if mip_filter != _TEXF["NONE"] else 0.0


def _lookup(table: dict[int, int], value: int, what: str) -> int:
    try:
        return table[value]
    except KeyError:
        raise FfpipeError(f"{what} {value} has no OpenGL equivalent") from None
