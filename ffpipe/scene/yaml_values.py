"""Device states as a scene writes them: `Name` or `Name[index]` keys and YAML values, resolved by the
state's kind with the tables of ffp/states.py.

The rules are an effect's (front/fx/state_values.py), written the YAML way: value names (`Directional`,
`"Texture | AlphaReplicate"`, case-insensitive, a `D3DTA_`-style prefix accepted) or whole numbers for enums
and flags (`|` only for flags, one texture-argument source at most); `true`/`false` or a number for booleans;
a D3DCOLOR `0xAARRGGBB` or a list of four numbers for colours (light and material colours also take three);
a list of three or four numbers for vectors; 16 numbers (D3DMATRIX rows, flat or as four lists) for matrices;
a file (relative to the scene) for `Texture[n]`; `null` for no texture or shader. Numbers must be finite.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from ..diagnostics import EffectError, Span, suggest
from ..ffp import states as S
from ..ffp.read import Key
from ..front.fx.state_values import d3dcolor
from ..ir.module import StateValue, TextureDecl
from .yaml_nodes import Located, fail, mapping, number, numbers, whole

_STATE_KEY = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?:\[\s*([0-9]+)\s*\])?\s*$")
_HEX = re.compile(r"\s*0[xX][0-9a-fA-F]{1,8}\s*$")

# How many numbers a kind written as a list takes (() = any count).
_COUNTS: dict[str, tuple[int, ...]] = {S.COLOR: (4,), S.COLORVALUE: (3, 4), S.VECTOR: (3, 4), S.MATRIX: (16,),
                                       S.CONSTANTS: ()}
_KIND_WORDS = {
    S.BOOL: "true or false", S.INT: "a whole number", S.FLOAT: "a number",
    S.COLOR: "a colour (0xAARRGGBB or [r, g, b, a])", S.COLORVALUE: "a colour ([r, g, b, a], [r, g, b] or 0xAARRGGBB)",
    S.VECTOR: "a vector ([x, y, z] or [x, y, z, w])", S.MATRIX: "a matrix (16 numbers, D3DMATRIX rows)",
    S.CONSTANTS: "shader constants (numbers)", S.TEXTURE: "an image file or null",
}

# A file named by `Texture[n]`, as the TextureDecl the state holds (the path resolved and checked).
TextureFile = Callable[[Located], TextureDecl]


def state_key(key: str, span: Span | None) -> tuple[S.StateDef, int | None]:
    """The state and index a key names (indexed states default to index 0); located errors for unknown
    states, bad indices and an index on a state that takes none."""
    match = _STATE_KEY.match(key)
    if not match:
        raise EffectError(f"'{key}' is not a state name (Name or Name[index])", span)
    name, index_text = match.group(1), match.group(2)
    d = S.lookup_state(name)
    if d is None:
        raise EffectError(f"unknown state '{name}'" + suggest(name, S.state_names()), span)
    if not d.indexed:
        if index_text is not None:
            raise EffectError(f"{d.name} takes no index", span)
        return d, None
    index = int(index_text) if index_text is not None else 0
    if index > d.max_index:
        raise EffectError(f"index {index} is out of range for {d.name} (0..{d.max_index})", span)
    return d, index


def label(d: S.StateDef, index: int | None) -> str:
    return d.name if index is None else f"{d.name}[{index}]"


def _expected(d: S.StateDef) -> str:
    if d.enum is not None:
        return "one of " + ", ".join(S.ENUMS[d.enum])
    return _KIND_WORDS.get(d.kind, d.kind)


def _term_span(v: Located, start: int, length: int) -> Span | None:
    """The span of part of a one-line scalar (a term of `A | B`), else the scalar's."""
    if v.span is None or v.text is None or "\n" in v.text:
        return v.span
    return Span(v.span.source, v.span.line, v.span.col + start, max(1, length))


def _enum(d: S.StateDef, v: Located, what: str) -> int:
    assert d.enum is not None
    if isinstance(v.value, int) and not isinstance(v.value, bool):
        return whole(v, what, 0, 0xFFFFFFFF)
    if not isinstance(v.value, (str, bool)):
        raise fail(f"{what} takes {_expected(d)}", v, what)
    text = v.text if v.text is not None else str(v.value)
    terms = [(m.group(0), m.start()) for m in re.finditer(r"[^|\s]+", text)]
    if len(terms) != len(text.split("|")) or not terms:
        raise fail(f"'{text}' is not a value for {what}; expected {_expected(d)}", v, what)
    if len(terms) > 1 and d.kind != S.FLAGS:
        raise EffectError(f"{what} takes one value; '|' combines only flags", _term_span(v, *_at(terms[1])))
    total, sources = 0, 0
    for term, start in terms:
        found = _term_number(term) if term[0].isdigit() else S.enum_value(d.enum, term)
        if found is None:
            raise EffectError(f"'{term}' is not a valid value for {what}; expected {_expected(d)}"
                              + suggest(term, S.ENUMS[d.enum]), _term_span(v, start, len(term)))
        if d.enum == "TA" and not term[0].isdigit() and found < S.TA_COMPLEMENT:
            sources += 1
            if sources > 1:
                raise EffectError(f"{what} combines two sources; only COMPLEMENT and ALPHAREPLICATE may be "
                                  "added with '|'", _term_span(v, start, len(term)))
        total |= found
    return total


def _term_number(term: str) -> int | None:
    """A whole number written inside a flags value (`0x10`, `32`), or None."""
    if re.fullmatch(r"0[xX][0-9a-fA-F]+", term):
        return int(term, 16)
    return int(term) if term.isdigit() else None


def _at(term: tuple[str, int]) -> tuple[int, int]:
    return term[1], len(term[0])


def state_value(d: S.StateDef, index: int | None, v: Located, texture_file: TextureFile) -> StateValue:
    """The StateValue a scene's YAML value gives state `d` (at `index`)."""
    what = label(d, index)
    kind = d.kind
    if v.is_null:
        if kind in (S.TEXTURE, S.SHADER):
            return StateValue(None, v.span)
        raise fail(f"{what} has no value; it takes {_expected(d)}", v, what)
    if kind in (S.ENUM, S.FLAGS):
        return StateValue(_enum(d, v, what), v.span)
    if kind == S.BOOL:
        if isinstance(v.value, bool):
            return StateValue(v.value, v.span)
        if isinstance(v.value, (int, float)):
            return StateValue(number(v, what) != 0, v.span)
        raise fail(f"{what} takes true or false, got '{v.text}'", v, what)
    if kind == S.INT:
        return StateValue(whole(v, what), v.span)
    if kind == S.FLOAT:
        return StateValue(number(v, what), v.span)
    if kind in _COUNTS:
        return StateValue(_numbers(d, v, what), v.span)
    if kind == S.TEXTURE:
        return StateValue(texture_file(v), v.span)
    if kind == S.SHADER:
        raise fail(f"{what} in a scene can only be null: a scene draws shaders through its effects", v, what)
    raise fail(f"{what} binds an effect's sampler_state, which a scene has none of; set the sampler states "
               f"themselves (MinFilter[{index or 0}], AddressU[{index or 0}], ...)", v, what)


def _numbers(d: S.StateDef, v: Located, what: str) -> tuple[float, ...]:
    if d.kind in (S.COLOR, S.COLORVALUE):
        return colour(v, what, _COUNTS[d.kind], _expected(d))
    if not isinstance(v.value, list):
        if d.kind == S.CONSTANTS:
            return (number(v, what),)
        raise fail(f"{what} takes {_expected(d)}", v, what)
    return _counted(numbers(v, what), _COUNTS[d.kind], v, what)


def _counted(values: list[float], counts: tuple[int, ...], v: Located, what: str) -> tuple[float, ...]:
    if counts and len(values) not in counts:
        raise fail(f"{what} takes {' or '.join(str(n) for n in counts)} numbers, got {len(values)}", v, what)
    return tuple(values)


def colour(v: Located, what: str, counts: tuple[int, ...] = (4,), expected: str | None = None) -> tuple[float, ...]:
    """A D3DCOLOR `0xAARRGGBB` (YAML reads it as an integer; quoted hex text works too) as RGBA in [0, 1],
    or a list of `counts` numbers as written."""
    if isinstance(v.value, list):
        return _counted(numbers(v, what), counts, v, what)
    word = v.value if isinstance(v.value, int) and not isinstance(v.value, bool) else None
    if isinstance(v.value, str) and _HEX.match(v.value):
        word = int(v.value, 16)
    if word is None:
        raise fail(f"{what} takes {expected or _KIND_WORDS[S.COLOR]}, got '{v.text}'", v, what)
    if not 0 <= word <= 0xFFFFFFFF:
        raise fail(f"{what}: a D3DCOLOR is 0x00000000..0xFFFFFFFF", v, what)
    return d3dcolor(word)


def device_states(v: Located, what: str, texture_file: TextureFile) -> dict[Key, StateValue]:
    """A mapping of state keys to values (a scene's `device:` or a draw's `states:`); null is no states."""
    if v.is_null:
        return {}
    out: dict[Key, StateValue] = {}
    for key, value in mapping(v, what).items():
        span = v.key_span(key)
        try:
            d, index = state_key(key, span)
        except EffectError as err:
            raise fail(err.message, Located(key, span), what) from None
        if (d.name, index) in out:
            raise fail(f"{label(d, index)} is set twice in {what}", Located(key, span), what)
        out[(d.name, index)] = state_value(d, index, value, texture_file)
    return out
