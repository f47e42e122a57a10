"""What HLSL lowering works in: the effect's global names, nested scopes, the Program being built and the
function being inlined."""

from __future__ import annotations

from dataclasses import dataclass, field

from ...diagnostics import Diagnostics, EffectError, Span, suggest
from ...ir import nodes as ir
from ...ir.module import Parameter
from ...ir.nodes import INPUT, LOCAL, OUTPUT, SAMPLER, UNIFORM, Const, Program, Var
from ...ir.types import INT, SAMPLER2D, Type, parse_type_name
from . import ast
from .structs import Binding, HType, StructType, StructVar


@dataclass
class GlobalEnv:
    """The effect-level names a function body can see (filled by lower.py)."""

    structs: dict[str, StructType] = field(default_factory=dict)
    functions: dict[str, ast.FunctionDef] = field(default_factory=dict)
    parameters: dict[str, Parameter] = field(default_factory=dict)
    statics: dict[str, Const] = field(default_factory=dict)
    # `static` globals whose initializer is not a constant: evaluated at the start of each program that reads
    # them (type, initializer); and the `static const` ones, which cannot be assigned.
    static_exprs: dict[str, tuple[Type, ast.Expr]] = field(default_factory=dict)
    static_consts: set[str] = field(default_factory=set)
    # The type of each sampler that is not 2D (samplerCUBE, sampler3D).
    sampler_types: dict[str, Type] = field(default_factory=dict)
    # Samplers declared `sampler` (no dimension): a texCUBE call reads one as a cube sampler, others as 2D.
    untyped_samplers: set[str] = field(default_factory=set)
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
        if name == "sampler1D":
            return SAMPLER2D  # a 1D texture is a one-row 2D one
        t = parse_type_name(name)
        if t is None:
            if name.lower().startswith("texture"):
                raise EffectError("a texture cannot be a function parameter or local; pass a sampler", span)
            choices = [*self.structs, "float", "float2", "float3", "float4", "float3x3", "float4x4", "int", "bool"]
            raise EffectError(f"unknown type '{name}'" + suggest(name, choices), span)
        return t

    def global_names(self) -> set[str]:
        return {*self.parameters, *self.statics, *self.static_exprs, *self.samplers, *self.textures,
                *self.functions, *self.others}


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


def _assigned(stmts: list[ir.Stmt]) -> set[int]:
    """ids of the variables a statement list assigns, in nested branches too."""
    out: set[int] = set()
    for s in stmts:
        if isinstance(s, ir.Assign):
            out.add(id(s.target))
        elif isinstance(s, ir.If):
            out |= _assigned(s.then_body) | _assigned(s.else_body)
    return out


class ProgramBuilder:
    """The Program being built: unique variable names, lazily created uniforms and samplers, the current
    statement list (`If` bodies push a new one).

    It also knows the value of every variable whose last assignment, on every path to the current point,
    stored a constant (`known`): loops are unrolled by evaluating their conditions with these values. A
    branch forgets what it assigns. A body guarded only by exit flags (`break`, `return`) keeps what it
    learns, as code after it runs only on the same path, until the loop or function ends (`speculating`)."""

    def __init__(self, stage: str, name: str, span: Span | None, taken: set[str]):
        self.program = Program(stage, name, span=span)
        self.taken = set(taken)
        self.uniforms: dict[str, Var] = {}
        self.samplers: dict[str, Var] = {}
        self.out: list[ir.Stmt] = self.program.body
        self.consts: set[int] = set()
        self.call_stack: list[str] = []
        self.constant_arrays: dict[int, Var] = {}
        self.statics: dict[str, Var] = {}  # `static` globals this program writes or computes, as locals
        self.known: dict[int, Const] = {}
        self.speculated: list[set[int]] = []
        self.continue_flags: set[int] = set()  # cleared at each iteration, so never speculated on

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

    def sampler(self, name: str, span: Span | None, t: Type = SAMPLER2D) -> Var:
        if name not in self.samplers:
            v = Var(name, t, SAMPLER, None, span)
            self.samplers[name] = v
            self.program.samplers.append(v)
        return self.samplers[name]

    def constant_array(self, value: Const, name: str, span: Span | None) -> Var:
        """A local array holding a constant one (a `static const` array read with a run-time index), filled
        once at the start of the program."""
        if id(value) not in self.constant_arrays:
            v = self.var(name, value.type, LOCAL, span)
            size = value.type.element.size
            fill = [ir.Assign(v, Const(value.type.element, value.value[k * size : (k + 1) * size]), None, span,
                              Const(INT, (float(k),))) for k in range(value.type.length or 0)]
            self.program.body[0:0] = fill
            self.constant_arrays[id(value)] = v
        return self.constant_arrays[id(value)]

    def emit(self, stmt: ir.Stmt) -> None:
        if isinstance(stmt, ir.Assign):
            whole = stmt.mask is None and stmt.index is None
            if whole and isinstance(stmt.value, Const) and not stmt.target.type.is_array:
                self.known[id(stmt.target)] = stmt.value
            else:
                self.known.pop(id(stmt.target), None)
        self.out.append(stmt)

    def known_value(self, var: Var) -> Const | None:
        return self.known.get(id(var))

    def nested(self, flags: set[int] | None = None) -> _Nested:
        """A branch body (what it assigns is unknown after it). With `flags`, the ids of the exit flags that
        alone guard it, the body is speculative: what it learns stays known, except about the flags, until
        the enclosing construct ends (`end_speculation`)."""
        return _Nested(self, flags)

    def begin_speculation(self) -> None:
        self.speculated.append(set())

    def end_speculation(self) -> None:
        """Forget what bodies guarded by this construct's exit flags learnt (code after it runs either way)."""
        done = self.speculated.pop()
        for v in done:
            self.known.pop(v, None)
        if self.speculated:
            self.speculated[-1] |= done


class _Nested:
    """`with builder.nested() as body:` collects the statements of an If branch."""

    def __init__(self, builder: ProgramBuilder, flags: set[int] | None):
        self.builder = builder
        self.flags = flags
        self.body: list[ir.Stmt] = []

    def __enter__(self) -> list[ir.Stmt]:
        self.saved = self.builder.out
        self.saved_known = dict(self.builder.known)
        self.builder.out = self.body
        return self.body

    def __exit__(self, *exc: object) -> None:
        b = self.builder
        b.out = self.saved
        assigned = _assigned(self.body)
        if self.flags is None or not b.speculated:
            b.known = self.saved_known
            assigned_now = assigned
        else:  # speculative: keep what the body learnt, except about exit flags
            b.speculated[-1] |= assigned
            assigned_now = assigned & self.flags
        for v in assigned_now:
            b.known.pop(v, None)


@dataclass
class LoopFrame:
    """A loop or switch being unrolled: the flags its `break` and (for a loop) `continue` set."""

    is_switch: bool
    broke: Var | None
    cont: Var | None = None


@dataclass
class InlineFrame:
    """The function being inlined: where its return value goes, the flag guarding early returns, and the
    loops and switches open in it (innermost last)."""

    fn: ast.FunctionDef
    result: Var | StructVar | None
    flag: Var | None
    loops: list[LoopFrame] = field(default_factory=list)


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
