"""Inline vertices of a scene: a vertex format (elements with a D3DDECLTYPE each) and rows of numbers, turned
into the float attributes a Geometry holds, as a D3D9 vertex fetch would expand them.

An element is written `USAGE[n][:TYPE]` (`POSITION`, `COLOR1`, `TEXCOORD1:FLOAT3`). Without a type it takes
its usage's usual one (`USAGE_TYPES`); BLENDWEIGHT takes as many floats (1 to 3) as the row leaves for it.
A row gives each element's numbers in order: a D3DCOLOR is one number 0xAARRGGBB and reads as RGBA in [0, 1];
UBYTE4 and SHORTn are whole numbers in their range, read unchanged; the `N` types are divided by their
largest value; FLOAT16 types are rounded to half precision.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import numpy as np

from ..diagnostics import EffectError, Span, suggest
from .yaml_nodes import Located, fail, number, sequence, string


@dataclass(frozen=True)
class DeclType:
    """A D3DDECLTYPE: `numbers` a row gives, `components` the element then has; whole numbers in
    [low, high] when `low` is not None, divided by `scale`; `half` rounds to float16."""

    name: str
    numbers: int
    components: int
    low: int | None = None
    high: int | None = None
    scale: float = 1.0
    half: bool = False


DECL_TYPES: dict[str, DeclType] = {t.name: t for t in [
    *(DeclType(f"FLOAT{n}", n, n) for n in range(1, 5)),
    DeclType("D3DCOLOR", 1, 4, 0, 0xFFFFFFFF),
    DeclType("UBYTE4", 4, 4, 0, 255),
    DeclType("UBYTE4N", 4, 4, 0, 255, 255.0),
    DeclType("SHORT2", 2, 2, -32768, 32767),
    DeclType("SHORT4", 4, 4, -32768, 32767),
    DeclType("SHORT2N", 2, 2, -32767, 32767, 32767.0),
    DeclType("SHORT4N", 4, 4, -32767, 32767, 32767.0),
    DeclType("USHORT2N", 2, 2, 0, 65535, 65535.0),
    DeclType("USHORT4N", 4, 4, 0, 65535, 65535.0),
    DeclType("FLOAT16_2", 2, 2, half=True),
    DeclType("FLOAT16_4", 4, 4, half=True),
]}

# D3DDECLUSAGE -> the type an element without one takes (None: BLENDWEIGHT, FLOAT1..3 by what the row leaves).
USAGE_TYPES: dict[str, str | None] = {
    "POSITION": "FLOAT3", "POSITIONT": "FLOAT4", "NORMAL": "FLOAT3", "COLOR": "D3DCOLOR", "TEXCOORD": "FLOAT2",
    "PSIZE": "FLOAT1", "BLENDWEIGHT": None, "BLENDINDICES": "UBYTE4", "TANGENT": "FLOAT3", "BINORMAL": "FLOAT3",
    "FOG": "FLOAT1", "DEPTH": "FLOAT1",
}
MAX_USAGE_INDEX = 15
_ELEMENT = re.compile(r"\s*([A-Za-z]+?)(\d*)\s*(?::\s*([A-Za-z0-9_]+))?\s*$")


@dataclass(frozen=True)
class VertexElement:
    """One element: canonical semantic (`COLOR0`), its type (None: BLENDWEIGHT sized by the rows), span."""

    semantic: str
    type: DeclType | None
    span: Span | None = None

    @property
    def written(self) -> str:
        return self.semantic if self.type is None else f"{self.semantic}:{self.type.name}"


def parse_element(v: Located) -> VertexElement:
    text = string(v, "a vertex element")
    match = _ELEMENT.match(text)
    usage = match.group(1).upper() if match else text
    if not match or usage not in USAGE_TYPES:
        raise fail(f"unknown vertex element '{text}'" + suggest(usage, USAGE_TYPES)
                   + f" (elements: {', '.join(USAGE_TYPES)}, each with an optional index and :TYPE)", v,
                   "a vertex element")
    index = int(match.group(2) or 0)
    if index > MAX_USAGE_INDEX:
        raise fail(f"vertex element '{text}': the usage index must lie in 0..{MAX_USAGE_INDEX}", v, text)
    type_name = match.group(3).upper() if match.group(3) else USAGE_TYPES[usage]
    if type_name is not None and type_name not in DECL_TYPES:
        raise fail(f"unknown vertex type '{match.group(3)}'" + suggest(type_name, DECL_TYPES)
                   + f" (types: {', '.join(DECL_TYPES)})", v, text)
    return VertexElement(f"{usage}{index}", DECL_TYPES[type_name] if type_name else None, v.span)


def parse_format(v: Located) -> list[VertexElement]:
    """The elements of `format:`: each semantic once, exactly one of POSITION0 and POSITIONT0."""
    elements: list[VertexElement] = []
    for item in sequence(v, "the vertex format"):
        element = parse_element(item)
        if any(e.semantic == element.semantic for e in elements):
            raise fail(f"vertex element {element.semantic} is given twice", item, "the vertex format")
        elements.append(element)
    positions = [e for e in elements if e.semantic in ("POSITION0", "POSITIONT0")]
    if len(positions) != 1:
        raise fail("a vertex format has exactly one of POSITION (transformed by World, View and Projection) "
                   "and POSITIONT (pre-transformed: x, y in pixels, z depth, rhw)", v, "the vertex format")
    sized = [e for e in elements if e.type is None]
    if len(sized) > 1:
        raise fail("only one BLENDWEIGHT element may go without a type", item, "the vertex format")
    return elements


def _widths(elements: list[VertexElement], row_length: int, row: Located) -> list[int]:
    """Numbers per element; a BLENDWEIGHT without a type takes what the row leaves (1 to 3)."""
    fixed = sum(e.type.numbers for e in elements if e.type is not None)
    widths = [e.type.numbers if e.type is not None else row_length - fixed for e in elements]
    if any(e.type is None for e in elements) and not 1 <= row_length - fixed <= 3:
        raise fail(f"vertex row has {row_length} numbers: the other elements take {fixed}, which leaves "
                   f"{row_length - fixed} for BLENDWEIGHT (1 to 3)", row, "vertex row 0")
    return widths


def vertex_attributes(elements: list[VertexElement], data: Located) -> dict[str, np.ndarray]:
    """`data` (a list of rows of numbers) as float32 (V, components) attributes by canonical semantic."""
    rows = sequence(data, "vertex data")
    if not rows:
        raise fail("vertex data has no rows", data, "vertex data")
    widths = _widths(elements, len(sequence(rows[0], "vertex row 0")), rows[0])
    expected = sum(widths)
    values = np.empty((len(rows), expected), dtype=np.float64)
    for r, row in enumerate(rows):
        items = sequence(row, f"vertex row {r}")
        if len(items) != expected:
            parts = " + ".join(str(w) for w in widths)
            raise fail(f"vertex row {r} has {len(items)} numbers; the format "
                       f"[{', '.join(e.written for e in elements)}] takes {expected} ({parts})", row,
                       f"vertex row {r}")
        values[r] = [number(item, f"an item of vertex row {r}") for item in items]
    out: dict[str, np.ndarray] = {}
    start = 0
    for element, width in zip(elements, widths, strict=True):
        block = values[:, start:start + width]
        decl = element.type or DECL_TYPES[f"FLOAT{width}"]
        _check_range(decl, element, block, rows, start)
        out[element.semantic] = _expand(decl, block)
        start += width
    return out


def _check_range(decl: DeclType, element: VertexElement, block: np.ndarray, rows: list[Located], start: int) -> None:
    if decl.low is None:
        return
    bad = (block != np.floor(block)) | (block < decl.low) | (block > decl.high)
    if bad.any():
        r, c = (int(x) for x in np.argwhere(bad)[0])
        item = sequence(rows[r], "a vertex row")[start + c]
        hint = " (0xAARRGGBB)" if decl.name == "D3DCOLOR" else ""
        raise EffectError(f"{element.semantic} is {decl.name}: it takes whole numbers in "
                          f"{_hex(decl, decl.low)}..{_hex(decl, decl.high)}{hint}", item.span)


def _hex(decl: DeclType, x: int | None) -> str:
    return f"0x{x:08X}" if decl.name == "D3DCOLOR" else str(x)


def _expand(decl: DeclType, block: np.ndarray) -> np.ndarray:
    if decl.name == "D3DCOLOR":
        word = block[:, 0].astype(np.uint64)
        argb = np.stack([(word >> np.uint64(s)) & np.uint64(0xFF) for s in (16, 8, 0, 24)], axis=1)
        return (argb.astype(np.float64) / 255.0).astype(np.float32)
    if decl.half:
        return block.astype(np.float16).astype(np.float32)
    return (block / decl.scale).astype(np.float32)
