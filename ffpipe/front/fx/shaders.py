"""The values of VertexShader and PixelShader states: `compile`, `asm { ... }`, NULL (or 0), and named
shader variables, single or in arrays (`VertexShader vs[2] = { compile ..., compile ... };` used as
`VertexShader = (vs[CurNumBones]);`)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ...diagnostics import EffectError, Span, suggest
from ...ir.nodes import Program
from . import ast

# How a shader variable's type is spelled (case-insensitive, as D3DX reads it) -> the state it feeds.
SHADER_TYPES = {"vertexshader": "VertexShader", "pixelshader": "PixelShader"}
ShaderSource = ast.SVCompile | ast.AsmBlock


@dataclass
class ShaderObject:
    """A shader variable: its state kind and one source per element (one for a plain variable)."""

    name: str
    state: str
    sources: list[ShaderSource]
    is_array: bool
    span: Span


class ShaderTable:
    """The effect's shader variables, and every shader state value resolved to a Program (or None for NULL).

    Each source is compiled once, when a pass first uses it, so an unused fallback never has to compile.
    """

    def __init__(self, compile: Callable[[str, ast.SVCompile], Program],
                 assemble: Callable[[str, ast.AsmBlock], Program], index_value: Callable[[ast.Expr], int]):
        self.compile = compile
        self.assemble = assemble
        self.index_value = index_value
        self.objects: dict[str, ShaderObject] = {}
        self._programs: dict[int, Program] = {}

    def declare(self, item: ast.GlobalDecl, length: int | None) -> None:
        """Register `VertexShader name = compile ...;` or `VertexShader name[n] = { ... };`."""
        state = SHADER_TYPES[item.type_name.lower()]
        init = item.init
        if init is None:
            raise EffectError(f"shader variable '{item.name}' needs a value: = compile <profile> <function>()",
                              item.span)
        items = init.items if isinstance(init, ast.InitList) else [init]
        if length is None and isinstance(init, ast.InitList):
            raise EffectError(f"'{item.name}' is one shader; a list initializes an array ({state} "
                              f"{item.name}[{len(items)}] = {{ ... }})", init.span)
        if length is not None and len(items) != length:
            raise EffectError(f"'{item.name}' has {length} elements but {len(items)} shaders", init.span)
        for source in items:
            if not isinstance(source, (ast.SVCompile, ast.AsmBlock)):
                raise EffectError(f"a {state} is initialized with compile <profile> <function>(...) or "
                                  "asm { ... }", source.span)
        self.objects[item.name] = ShaderObject(item.name, state, list(items), length is not None, item.span)

    def resolve(self, state: str, sv: object) -> Program | None:
        """A state value of `VertexShader`/`PixelShader` (named by `state`) as the program it sets."""
        if isinstance(sv, ast.SVNull):
            return None
        if isinstance(sv, ast.SVCompile):
            return self.compile(state, sv)
        if isinstance(sv, ast.AsmBlock):
            return self.assemble(state, sv)
        if isinstance(sv, ast.SVTerms) and len(sv.terms) == 1:
            term = sv.terms[0]
            if isinstance(term, ast.Number) and term.value == 0:
                return None  # PixelShader = 0 is NULL
            if isinstance(term, ast.Name):
                return self._element(state, term.name, None, term.span)
        if isinstance(sv, ast.SVParam):
            return self._element(state, sv.name, None, sv.span)
        if isinstance(sv, ast.SVElement):
            return self._element(state, sv.name, sv.index, sv.span)
        span = getattr(sv, "span", None)
        raise EffectError(f"{state} takes compile <profile> <function>(...), asm {{ ... }}, a shader variable "
                          "or NULL", span)

    def _element(self, state: str, name: str, index: ast.Expr | None, span: Span) -> Program:
        obj = self.objects.get(name)
        if obj is None:
            raise EffectError(f"unknown shader '{name}'" + suggest(name, self.objects), span)
        if obj.state != state:
            raise EffectError(f"'{name}' is a {obj.state}; {state} needs a {state}", span)
        if obj.is_array and index is None:
            raise EffectError(f"'{name}' is an array of {len(obj.sources)} shaders; pick one: ({name}[i])", span)
        if not obj.is_array and index is not None:
            raise EffectError(f"'{name}' is one shader, not an array", index.span)
        k = 0
        if index is not None:
            k = self.index_value(index)
            if not 0 <= k < len(obj.sources):
                raise EffectError(f"index {k} is out of range for shader array '{name}' "
                                  f"(0..{len(obj.sources) - 1})", index.span)
        source = obj.sources[k]
        if id(source) not in self._programs:
            compiled = self.compile(state, source) if isinstance(source, ast.SVCompile) \
                else self.assemble(state, source)
            self._programs[id(source)] = compiled
        return self._programs[id(source)]
