"""Resolve a state assignment's value with the tables in ffp/states.py: enum names, flags joined by `|`,
numbers, D3DCOLORs, parameter references. Every mistake names the state and lists or suggests valid values."""

from __future__ import annotations

from collections.abc import Callable, Collection

from ...diagnostics import EffectError, Span, suggest
from ...ffp import states as S
from ...ir.module import ParamRef
from . import ast

# How each value kind is described in messages.
_KIND_WORDS = {
    S.BOOL: "TRUE or FALSE",
    S.INT: "a whole number",
    S.FLOAT: "a number",
    S.COLOR: "a colour (0xAARRGGBB or float4(r, g, b, a))",
    S.COLORVALUE: "a colour (float4(r, g, b, a), or 0xAARRGGBB)",
    S.VECTOR: "a vector (float3(x, y, z) or float4(...))",
    S.CONSTANTS: "shader constants (a parameter, float4(...) or {numbers})",
    S.MATRIX: "a matrix ({16 numbers} or float4x4(...))",
    S.TEXTURE: "a texture (<T>)",
    S.SAMPLER: "a sampler ((S) or sampler_state {...})",
    S.SHADER: "a shader (compile ..., asm { ... } or NULL)",
}


def d3dcolor(value: int) -> tuple[float, float, float, float]:
    """0xAARRGGBB -> (R, G, B, A) / 255."""
    v = value & 0xFFFFFFFF
    return (((v >> 16) & 255) / 255.0, ((v >> 8) & 255) / 255.0, (v & 255) / 255.0, ((v >> 24) & 255) / 255.0)


# Kinds written with numbers (a constructor or a braced list), and how many numbers each takes (() = any).
_NUMERIC_KINDS = (S.COLOR, S.COLORVALUE, S.VECTOR, S.MATRIX, S.CONSTANTS, S.FLOAT, S.INT, S.BOOL)
_COUNTS: dict[str, tuple[int, ...]] = {S.COLOR: (4,), S.COLORVALUE: (3, 4), S.VECTOR: (3, 4), S.MATRIX: (16,),
                                       S.CONSTANTS: ()}


class StateResolver:
    """Turns one parsed value into the Python value StateValue carries, for a known StateDef.

    `constant(expr)` evaluates a constructor or list item to floats; `parameters`, `textures` and `samplers`
    say which names exist; `shader` resolves a VertexShader/PixelShader value (compile, asm, a shader object,
    NULL) and `sampler_block` builds inline sampler states.
    """

    def __init__(
        self,
        constant: Callable[[ast.Expr], tuple[float, ...]],
        parameters: Collection[str],
        textures: Collection[str],
        samplers: Collection[str],
        shader: Callable[[str, ast.StateValueExpr], object],
        sampler_block: Callable[[ast.SamplerBlock], object],
    ):
        self.constant = constant
        self.parameters = parameters
        self.textures = textures
        self.samplers = samplers
        self.shader = shader
        self.sampler_block = sampler_block

    def resolve(self, d: S.StateDef, sv: ast.StateValueExpr) -> object:
        kind = d.kind
        if kind == S.SHADER:
            return self.shader(d.name, sv)
        if isinstance(sv, ast.SVNull):
            if kind in (S.TEXTURE, S.SAMPLER):
                return None
            raise EffectError(f"NULL is not a value for {d.name}; expected {self._expected(d)}", sv.span)
        if kind == S.TEXTURE:
            return self._object(d, sv, self.textures, "texture")
        if kind == S.SAMPLER:
            if isinstance(sv, ast.SVSampler):
                return self.sampler_block(sv.block)
            return self._object(d, sv, self.samplers, "sampler")
        if isinstance(sv, ast.SVParam):
            return self._param(sv.name, sv.span)
        if isinstance(sv, ast.SVTerms):
            return self._terms(d, sv)
        if isinstance(sv, (ast.SVConstruct, ast.SVList)) and kind in _NUMERIC_KINDS:
            return self._numbers(d, sv)
        raise EffectError(f"{d.name} expects {self._expected(d)}", sv.span)

    # ---- pieces

    def _param(self, name: str, span: Span) -> ParamRef:
        if name not in self.parameters:
            raise EffectError(f"unknown parameter '{name}'" + suggest(name, self.parameters), span)
        return ParamRef(name, span)

    def _object(self, d: S.StateDef, sv: ast.StateValueExpr, names: set[str], what: str) -> ParamRef:
        if isinstance(sv, ast.SVParam):
            name, span = sv.name, sv.span
        elif isinstance(sv, ast.SVTerms) and len(sv.terms) == 1 and isinstance(sv.terms[0], ast.Name):
            name, span = sv.terms[0].name, sv.terms[0].span
        else:
            raise EffectError(f"{d.name} expects {_KIND_WORDS[d.kind]}", sv.span)
        if name not in names:
            raise EffectError(f"unknown {what} '{name}'" + suggest(name, names), span)
        return ParamRef(name, span)

    def _expected(self, d: S.StateDef) -> str:
        if d.enum is not None:
            return "one of " + ", ".join(S.ENUMS[d.enum])
        return _KIND_WORDS[d.kind]

    def _bad_name(self, d: S.StateDef, term: ast.Name) -> EffectError:
        choices = list(S.ENUMS[d.enum]) if d.enum else ["TRUE", "FALSE"] if d.kind == S.BOOL else []
        hint = suggest(term.name, choices) if choices else ""
        return EffectError(
            f"'{term.name}' is not a valid value for {d.name}; expected {self._expected(d)}{hint}", term.span
        )

    def _terms(self, d: S.StateDef, sv: ast.SVTerms) -> object:
        terms = sv.terms
        if len(terms) > 1 and d.kind != S.FLAGS:
            raise EffectError(f"{d.name} takes one value; '|' combines only flags", terms[1].span)
        if d.kind in (S.ENUM, S.FLAGS):
            return self._enum_terms(d, terms)
        (term,) = terms
        if isinstance(term, ast.Name):
            if d.kind == S.BOOL and term.name.upper() in ("TRUE", "FALSE"):
                return term.name.upper() == "TRUE"
            if term.name in self.parameters:
                return ParamRef(term.name, term.span)
            raise self._bad_name(d, term)
        if d.kind == S.BOOL:
            return term.value != 0
        if d.kind == S.INT:
            if term.value != int(term.value):
                raise EffectError(f"{d.name} takes a whole number, got '{term.text}'", term.span)
            return int(term.value)
        if d.kind == S.FLOAT:
            return float(term.value)
        if d.kind == S.CONSTANTS:
            return (float(term.value),)
        if d.kind in (S.COLOR, S.COLORVALUE):
            if not term.is_int:
                raise EffectError(
                    f"{d.name} takes a colour as 0xAARRGGBB or float4(r, g, b, a), got '{term.text}'",
                    term.span,
                )
            return d3dcolor(int(term.value))
        raise EffectError(f"{d.name} expects {self._expected(d)}", term.span)

    def _enum_terms(self, d: S.StateDef, terms: list[ast.Name | ast.Number]) -> object:
        assert d.enum is not None
        total = 0
        sources = []
        for term in terms:
            if isinstance(term, ast.Number):
                if not term.is_int or term.value < 0:
                    raise EffectError(
                        f"{d.name} takes a value name or a whole number, got '{term.text}'", term.span
                    )
                value = int(term.value)
            else:
                found = S.enum_value(d.enum, term.name)
                if found is None:
                    if len(terms) == 1 and term.name in self.parameters:
                        return ParamRef(term.name, term.span)
                    raise self._bad_name(d, term)
                value = found
            if d.enum == "TA" and isinstance(term, ast.Name) and value < S.TA_COMPLEMENT:
                sources.append(term)
            total |= value
        if d.enum == "TA" and len(sources) > 1:
            raise EffectError(
                f"{d.name} combines two sources; only COMPLEMENT and ALPHAREPLICATE may be added with '|'",
                sources[1].span,
            )
        return total

    def _numbers(self, d: S.StateDef, sv: ast.SVConstruct | ast.SVList) -> object:
        if isinstance(sv, ast.SVConstruct):
            values = self.constant(ast.ConstructExpr(sv.type_name, sv.args, sv.span))
        else:
            values = tuple(v for item in sv.items for v in self.constant(item))
        counts = _COUNTS.get(d.kind, (1,))
        if counts and len(values) not in counts:
            want = " or ".join(str(n) for n in counts)
            raise EffectError(
                f"{d.name} takes {want} number{'s' if counts != (1,) else ''}, got {len(values)}", sv.span
            )
        if d.kind == S.BOOL:
            return values[0] != 0
        if d.kind == S.INT:
            return int(values[0])
        if d.kind == S.FLOAT:
            return float(values[0])
        return tuple(float(v) for v in values)
