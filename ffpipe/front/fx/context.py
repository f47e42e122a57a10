"""What HLSL lowering works in: the effect's global names, nested scopes, the Program being built and the
function being inlined."""

from __future__ import annotations

from dataclasses import dataclass, field

from ...diagnostics import Diagnostics, EffectError, Span, suggest
from ...ir import nodes as ir
from ...ir.module import Parameter
from ...ir.nodes import INPUT, LOCAL, OUTPUT, SAMPLER, UNIFORM, Const, Program, Var
from ...ir.types import SAMPLER2D, Type, parse_type_name
from . import ast
from .structs import Binding, HType, StructType, StructVar


@dataclass
class GlobalEnv:
    """The effect-level names a function body can see (filled by lower.py)."""

    structs: dict[str, StructType] = field(default_factory=dict)
    functions: dict[str, ast.FunctionDef] = field(default_factory=dict)
    parameters: dict[str, Parameter] = field(default_factory=dict)
    statics: dict[str, Const] = field(default_factory=dict)
    samplers: set[str] = field(default_factory=set)
    textures: set[str] = field(default_factory=set)
    others: set[str] = field(default_factory=set)  # declared names that are not values (string parameters)

    def resolve_type(self, name: str, span: Span, allow_void: bool = False) -> HType | None:
        """The type `name` spells (a struct or a built-in), or None for `void` where `allow_void`."""
        if name == "void":
            if allow_void:
                return None
            raise EffectError("'void' is not a type for a value", span)
        if name in self.structs:
            return self.structs[name]
        if name == "matrix":
            return Type("float", (4, 4))
        if name == "vector":
            return Type("float", (4,))
        t = parse_type_name(name)
        if t is None:
            if name.lower().startswith("texture"):
                raise EffectError("a texture cannot be a function parameter or local; pass a sampler", span)
            choices = [*self.structs, "float", "float2", "float3", "float4", "float3x3", "float4x4", "int", "bool"]
            raise EffectError(f"unknown type '{name}'" + suggest(name, choices), span)
        return t

    def global_names(self) -> set[str]:
        return {*self.parameters, *self.statics, *self.samplers, *self.textures, *self.functions, *self.others}


class Scope:
    def __init__(self, parent: Scope | None = None):
        self.parent = parent
        self.names: dict[str, Binding] = {}

    def lookup(self, name: str) -> Binding | None:
        scope: Scope | None = self
        while scope is not None:
            if name in scope.names:
                return scope.names[name]
            scope = scope.parent
        return None

    def visible(self) -> list[str]:
        out: list[str] = []
        scope: Scope | None = self
        while scope is not None:
            out += list(scope.names)
            scope = scope.parent
        return out


# Names a generated variable must not take (GLSL keywords and common built-ins).
_RESERVED = {
    "in", "out", "inout", "input", "output", "uniform", "texture", "sample", "filter", "active", "common",
    "partition", "smooth", "flat", "layout", "varying", "attribute", "precision", "main", "discard", "buffer",
    "shared", "patch", "subroutine", "lowp", "mediump", "highp", "mix", "fract", "mod", "inversesqrt", "invariant",
    "centroid", "noperspective", "coherent", "volatile", "restrict", "readonly", "writeonly", "resource", "struct",
    "union", "enum", "class", "template", "this", "goto", "inline", "noinline", "public", "static", "extern",
    "external", "interface", "long", "short", "double", "half", "fixed", "unsigned", "superp", "cast", "namespace",
    "using", "sizeof", "typedef", "vec2", "vec3", "vec4", "mat2", "mat3", "mat4", "float", "int", "bool", "void",
    "true", "false", "const", "if", "else", "for", "while", "do", "return", "break", "continue", "switch", "case",
    "default", "asm", "packed", "row_major", "column_major", "matrix", "vector", "sampler", "image", "dvec2",
    "dvec3", "dvec4", "uint",
}


class ProgramBuilder:
    """The Program being built: unique variable names, lazily created uniforms and samplers, the current
    statement list (`If` bodies push a new one)."""

    def __init__(self, stage: str, name: str, span: Span | None, taken: set[str]):
        self.program = Program(stage, name, span=span)
        self.taken = set(taken)
        self.uniforms: dict[str, Var] = {}
        self.samplers: dict[str, Var] = {}
        self.out: list[ir.Stmt] = self.program.body
        self.consts: set[int] = set()
        self.call_stack: list[str] = []

    def _unique(self, name: str) -> str:
        base = name.replace("__", "_").strip("_") or "v"
        if base[0].isdigit():
            base = "v" + base
        if base.startswith("gl_") or base.startswith("ffp_") or base in _RESERVED:
            base = base + "_"
        candidate, n = base, 1
        while candidate in self.taken:
            candidate, n = f"{base}_{n}", n + 1
        self.taken.add(candidate)
        return candidate

    def var(self, name: str, t: Type, kind: str, span: Span | None, semantic: str | None = None) -> Var:
        v = Var(self._unique(name), t, kind, semantic, span)
        {INPUT: self.program.inputs, OUTPUT: self.program.outputs, LOCAL: self.program.locals}[kind].append(v)
        return v

    def storage(self, name: str, t: HType, span: Span | None) -> Var | StructVar:
        """A local of type `t`: one Var, or one Var per (nested) struct field."""
        if isinstance(t, StructType):
            return StructVar(t, {n: self.storage(f"{name}_{n}", ft, sp) for n, ft, _s, sp in t.fields})
        return self.var(name, t, LOCAL, span)

    def uniform(self, param: Parameter) -> Var:
        if param.name not in self.uniforms:
            v = Var(param.name, param.type, UNIFORM, None, param.span)
            self.uniforms[param.name] = v
            self.program.uniforms.append(v)
        return self.uniforms[param.name]

    def sampler(self, name: str, span: Span | None) -> Var:
        if name not in self.samplers:
            v = Var(name, SAMPLER2D, SAMPLER, None, span)
            self.samplers[name] = v
            self.program.samplers.append(v)
        return self.samplers[name]

    def emit(self, stmt: ir.Stmt) -> None:
        self.out.append(stmt)

    def nested(self) -> _Nested:
        return _Nested(self)


class _Nested:
    """`with builder.nested() as body:` collects the statements of an If branch."""

    def __init__(self, builder: ProgramBuilder):
        self.builder = builder
        self.body: list[ir.Stmt] = []

    def __enter__(self) -> list[ir.Stmt]:
        self.saved = self.builder.out
        self.builder.out = self.body
        return self.body

    def __exit__(self, *exc: object) -> None:
        self.builder.out = self.saved


@dataclass
class InlineFrame:
    """The function being inlined: where its return value goes and the flag guarding early returns."""

    fn: ast.FunctionDef
    result: Var | StructVar | None
    flag: Var | None


class LowererBase:
    """What every layer of the HLSL lowerer shares. Without a builder it evaluates constants only (parameter
    initializers, state values), so anything that would emit code is an error there."""

    def __init__(self, env: GlobalEnv, diagnostics: Diagnostics, builder: ProgramBuilder | None = None):
        self.env = env
        self.diagnostics = diagnostics
        self.b = builder

    def _builder(self, span: Span) -> ProgramBuilder:
        if self.b is None:
            raise EffectError("not a constant expression", span)
        return self.b
