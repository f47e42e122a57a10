"""HLSL functions -> one IR Program.

The entry function's parameters and return value become the program's inputs and outputs (by semantic);
every call to a user function is inlined; struct values are flattened into one variable per field; early
returns become structured code guarded by a flag. Expressions are type-checked with HLSL's conversions.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

from ..diagnostics import Diagnostics, EffectError, Span, suggest
from ..ir import nodes as ir
from ..ir.module import Parameter
from ..ir.nodes import (
    INPUT,
    LOCAL,
    OUTPUT,
    SAMPLER,
    UNIFORM,
    Assign,
    Const,
    Expr,
    If,
    Program,
    Ref,
    Select,
    Swizzle,
    Var,
    canonical_semantic,
)
from ..ir.types import BOOL, FLOAT, INT, SAMPLER2D, Type, parse_type_name, vec
from . import ast
from .conversions import (
    arithmetic_base,
    binary,
    cast,
    check_numeric,
    coerce,
    convert,
    match_shapes,
    to_condition,
    unary,
    with_base,
)
from .intrinsics import SAMPLE_FUNCTIONS, CallSite, known_functions, lower_intrinsic, lower_sample

# ---------------------------------------------------------------- struct values


@dataclass
class StructType:
    """A struct as declared: fields in order, each (name, type, semantic or None, span)."""

    name: str
    fields: list[tuple[str, Type | StructType, str | None, Span]]

    def field_type(self, name: str) -> Type | StructType | None:
        return next((t for n, t, _s, _sp in self.fields if n == name), None)

    def __str__(self) -> str:
        return self.name


HType = Type | StructType


@dataclass
class StructVar:
    """Storage of a struct: one IR variable (or nested struct) per field."""

    stype: StructType
    fields: dict[str, Var | StructVar]


@dataclass
class StructVal:
    """A struct-typed value: one expression (or nested struct value) per field."""

    stype: StructType
    fields: dict[str, Expr | StructVal]


Value = Expr | StructVal
Binding = Var | StructVar | Expr


def struct_value(storage: StructVar) -> StructVal:
    return StructVal(
        storage.stype,
        {k: struct_value(v) if isinstance(v, StructVar) else Ref(v) for k, v in storage.fields.items()},
    )


def zero_value(t: HType) -> Value:
    if isinstance(t, StructType):
        return StructVal(t, {n: zero_value(ft) for n, ft, _s, _sp in t.fields})
    return Const(t, (0.0,) * t.size)


# ---------------------------------------------------------------- what the effect provides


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
        if name == "void":
            if allow_void:
                return None
            raise EffectError("'void' is not a type for a value", span)
        if name in self.structs:
            return self.structs[name]
        if name in ("matrix",):
            return Type("float", (4, 4))
        if name in ("vector",):
            return Type("float", (4,))
        t = parse_type_name(name)
        if t is None:
            if name.lower().startswith("texture"):
                raise EffectError("a texture cannot be a function parameter or local; pass a sampler", span)
            choices = [
                *self.structs,
                "float",
                "float2",
                "float3",
                "float4",
                "float3x3",
                "float4x4",
                "int",
                "bool",
            ]
            raise EffectError(f"unknown type '{name}'" + suggest(name, choices), span)
        return t

    def global_names(self) -> set[str]:
        return {
            *self.parameters,
            *self.statics,
            *self.samplers,
            *self.textures,
            *self.functions,
            *self.others,
        }


# ---------------------------------------------------------------- scopes and program building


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
    "in",
    "out",
    "inout",
    "input",
    "output",
    "uniform",
    "texture",
    "sample",
    "filter",
    "active",
    "common",
    "partition",
    "smooth",
    "flat",
    "layout",
    "varying",
    "attribute",
    "precision",
    "main",
    "discard",
    "buffer",
    "shared",
    "patch",
    "subroutine",
    "lowp",
    "mediump",
    "highp",
    "mix",
    "fract",
    "mod",
    "inversesqrt",
    "invariant",
    "centroid",
    "noperspective",
    "coherent",
    "volatile",
    "restrict",
    "readonly",
    "writeonly",
    "resource",
    "struct",
    "union",
    "enum",
    "class",
    "template",
    "this",
    "goto",
    "inline",
    "noinline",
    "public",
    "static",
    "extern",
    "external",
    "interface",
    "long",
    "short",
    "double",
    "half",
    "fixed",
    "unsigned",
    "superp",
    "cast",
    "namespace",
    "using",
    "sizeof",
    "typedef",
    "vec2",
    "vec3",
    "vec4",
    "mat2",
    "mat3",
    "mat4",
    "float",
    "int",
    "bool",
    "void",
    "true",
    "false",
    "const",
    "if",
    "else",
    "for",
    "while",
    "do",
    "return",
    "break",
    "continue",
    "switch",
    "case",
    "default",
    "asm",
    "packed",
    "row_major",
    "column_major",
    "matrix",
    "vector",
    "sampler",
    "image",
    "dvec2",
    "dvec3",
    "dvec4",
    "uint",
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
class _Function:
    """The function being inlined: where its return value goes and the flag guarding early returns."""

    fn: ast.FunctionDef
    result: Var | StructVar | None
    flag: Var | None


@dataclass
class _LTarget:
    var: Var
    mask: tuple[int, ...] | None


def referenced_vars(stmts: list[ir.Stmt]) -> set[int]:
    """ids of the variables a statement list reads or writes."""
    found: set[int] = set()

    def expr(e: ir.Expr) -> None:
        if isinstance(e, ir.Ref):
            found.add(id(e.var))
        elif isinstance(e, ir.Sample):
            found.add(id(e.sampler))
        for name in ("base", "operand", "left", "right", "cond", "if_true", "if_false", "coord"):
            child = getattr(e, name, None)
            if isinstance(child, ir.Expr):
                expr(child)
        for a in getattr(e, "args", ()):
            expr(a)

    def body(items: list[ir.Stmt]) -> None:
        for s in items:
            if isinstance(s, ir.Assign):
                found.add(id(s.target))
                expr(s.value)
            elif isinstance(s, ir.If):
                expr(s.cond)
                body(s.then_body)
                body(s.else_body)
            elif isinstance(s, ir.Discard):
                expr(s.cond)

    body(stmts)
    return found


# ---------------------------------------------------------------- AST helpers


def _children(node: object):
    if isinstance(node, list):
        for item in node:
            yield from _children(item)
        return
    if dataclasses.is_dataclass(node) and not isinstance(node, type):
        yield node
        for f in dataclasses.fields(node):
            if f.name.endswith("span"):
                continue
            yield from _children(getattr(node, f.name))


def _root(expr: ast.Expr) -> str | None:
    while isinstance(expr, (ast.Member, ast.IndexExpr)):
        expr = expr.base
    return expr.name if isinstance(expr, ast.Name) else None


def assigned_names(body: ast.Stmt, functions: dict[str, ast.FunctionDef]) -> set[str]:
    """Names a body may write: assignment targets and arguments passed to out/inout parameters."""
    names: set[str] = set()
    for node in _children(body):
        if isinstance(node, ast.AssignStmt):
            names.add(_root(node.target) or "")
        elif isinstance(node, ast.CallExpr) and node.func in functions:
            for p, a in zip(functions[node.func].params, node.args, strict=False):
                if {"out", "inout"} & set(p.qualifiers):
                    names.add(_root(a) or "")
    return names


def _contains_return(stmt: ast.Stmt | None) -> bool:
    return any(isinstance(n, ast.ReturnStmt) for n in _children(stmt))


def _always_returns(stmts: list[ast.Stmt]) -> bool:
    for s in stmts:
        if isinstance(s, ast.ReturnStmt):
            return True
        if isinstance(s, ast.Block) and _always_returns(s.stmts):
            return True
        if (
            isinstance(s, ast.IfStmt)
            and s.else_body is not None
            and _always_returns([s.then_body])
            and _always_returns([s.else_body])
        ):
            return True
    return False


def _needs_flag(body: ast.Block) -> bool:
    """An early return needs a flag; one return as the last statement does not."""
    returns = sum(isinstance(n, ast.ReturnStmt) for n in _children(body))
    if returns == 0:
        return False
    last = body.stmts[-1] if body.stmts else None
    return not (returns == 1 and isinstance(last, ast.ReturnStmt))


_SWIZZLE_SETS = ("xyzw", "rgba")
_MAX_UNROLL = 256


def _swizzle_comps(name: str, size: int, t: Type, span: Span) -> tuple[int, ...]:
    for letters in _SWIZZLE_SETS:
        if all(ch in letters for ch in name):
            comps = tuple(letters.index(ch) for ch in name)
            break
    else:
        raise EffectError(f"invalid swizzle '.{name}' on {t}", span)
    if len(comps) > 4:
        raise EffectError(f"swizzle '.{name}' has more than 4 components", span)
    if max(comps) >= size:
        raise EffectError(f"swizzle '.{name}' reads past the end of {t}", span)
    return comps


def _swizzle(expr: Expr, comps: tuple[int, ...]) -> Expr:
    t = expr.type
    result = vec(len(comps), t.base)
    size = t.size
    if comps == tuple(range(size)) and result.shape == t.shape:
        return expr
    if isinstance(expr, Const):
        return Const(result, tuple(expr.value[c] for c in comps))
    if isinstance(expr, Swizzle):
        return _swizzle(expr.base, tuple(expr.comps[c] for c in comps))
    return Swizzle(expr, comps, result)


def _matrix_elements(name: str, t: Type, span: Span) -> list[tuple[int, int]]:
    """`._m01_m10` (0-based) or `._12` (1-based) on a matrix."""
    import re

    parts = re.findall(r"_m([0-3])([0-3])|_([1-4])([1-4])", name)
    if not parts or "".join(f"_m{a}{b}" if a else f"_{c}{d}" for a, b, c, d in parts) != name:
        raise EffectError(f"invalid matrix member '.{name}' on {t}", span)
    out = []
    for a, b, c, d in parts:
        r, col = (int(a), int(b)) if a else (int(c) - 1, int(d) - 1)
        if r >= t.rows or col >= t.cols:
            raise EffectError(f"'.{name}' reads past the end of {t}", span)
        out.append((r, col))
    return out


# ---------------------------------------------------------------- the lowerer


class HlslLowerer:
    """Lowers HLSL expressions and statements. Without a builder it evaluates constants only (parameter
    initializers, state values), so a name that is not a constant is an error there."""

    def __init__(self, env: GlobalEnv, diagnostics: Diagnostics, builder: ProgramBuilder | None = None):
        self.env = env
        self.diagnostics = diagnostics
        self.b = builder

    # ------------------------------------------------------------ constants

    def constant(self, node: ast.Expr, t: Type | None, what: str) -> Const:
        """Evaluate an initializer: numbers, `{...}` lists, constructors, simple arithmetic."""
        if isinstance(node, ast.InitList):
            items = [self.constant(i, None, what) for i in node.items]
            values = tuple(v for c in items for v in c.value)
            base = t.base if t is not None else "float"
            const = Const(Type(base, (len(values),)) if len(values) > 1 else Type(base), values)
            if t is not None and const.type.size != t.size and len(values) != 1:
                raise EffectError(f"{what} has {len(values)} values; {t} needs {t.size}", node.span)
            if t is not None:
                const = Const(t, tuple(float(v) for v in (values * t.size if len(values) == 1 else values)))
            return const
        value = self.value(node, Scope(), None)
        if not isinstance(value, Const):
            raise EffectError(f"{what} is not a constant", node.span)
        if t is None:
            return value
        if value.type.size == t.size and value.type.shape != t.shape and value.type.shape != ():
            return Const(t, tuple(float(v) for v in value.value))  # float4x4 M = float4x4(...) flattened
        result = coerce(value, t, node.span, self.diagnostics, what)
        assert isinstance(result, Const)
        return result

    # ------------------------------------------------------------ programs

    def compile_entry(self, fn: ast.FunctionDef, args: list[ast.Expr], span: Span) -> None:
        """Fill the builder's program from entry function `fn` called with the compile arguments `args`."""
        b = self._builder(span)
        scope = Scope()
        writes = assigned_names(fn.body, self.env.functions)
        pending = list(args)
        for p in fn.params:
            t = self.env.resolve_type(p.type_name, p.span)
            quals = set(p.qualifiers)
            direction = "out" if "out" in quals else "inout" if "inout" in quals else "in"
            uniform = "uniform" in quals or (
                p.semantic is None
                and not isinstance(t, StructType)
                and direction == "in"
                and (pending or p.default is not None or (isinstance(t, Type) and t.is_sampler))
            )
            if uniform:
                if pending:
                    arg = pending.pop(0)
                    value = self.value(arg, Scope(), None)
                    where = arg.span
                elif p.default is not None:
                    value, where = self.value(p.default, Scope(), None), p.default.span
                elif isinstance(t, Type) and t.is_sampler:
                    raise EffectError(
                        f"sampler parameter '{p.name}' of entry '{fn.name}' needs a sampler in "
                        f"compile ... {fn.name}(sampler)",
                        p.span,
                    )
                else:
                    raise EffectError(
                        f"uniform parameter '{p.name}' of entry '{fn.name}' needs a value: "
                        f"compile ... {fn.name}(value)",
                        p.span,
                    )
                scope.names[p.name] = self._bind_in(p, t, value, where, writes, fn.name)
                continue
            if direction == "inout":
                raise EffectError(
                    f"inout parameter '{p.name}' of an entry function is not supported; use in and out",
                    p.span,
                )
            kind = OUTPUT if direction == "out" else INPUT
            storage = self._io(p.name, t, kind, p.semantic, p.semantic_span or p.span, fn.name)
            if kind == INPUT and p.name in writes:
                copy = b.storage(p.name, t, p.span)
                self._store(
                    copy,
                    struct_value(storage) if isinstance(storage, StructVar) else Ref(storage),
                    p.span,
                    f"copy of '{p.name}'",
                )
                storage = copy
            elif kind == OUTPUT:
                self._store(storage, zero_value(t), p.span, f"'{p.name}'")
            scope.names[p.name] = storage
        if pending:
            raise EffectError(
                f"too many arguments in compile: '{fn.name}' has no more uniform parameters", pending[0].span
            )
        ret = self.env.resolve_type(fn.return_type, fn.span, allow_void=True)
        result: Var | StructVar | None = None
        if ret is not None:
            result = self._io(
                "out",
                ret,
                OUTPUT,
                fn.semantic,
                fn.semantic_span or fn.span,
                fn.name,
                what=f"the return value of entry '{fn.name}'",
            )
        elif fn.semantic:
            raise EffectError(f"void entry '{fn.name}' cannot have a semantic", fn.semantic_span or fn.span)
        self._inline_body(fn, scope, result)

    def _builder(self, span: Span) -> ProgramBuilder:
        if self.b is None:
            raise EffectError("not a constant expression", span)
        return self.b

    def _io(
        self,
        name: str,
        t: HType,
        kind: str,
        semantic: str | None,
        span: Span,
        entry: str,
        what: str | None = None,
    ) -> Var | StructVar:
        """Program inputs/outputs for an entry parameter or return value (a struct gives one per field)."""
        b = self._builder(span)
        if isinstance(t, StructType):
            if semantic is not None:
                raise EffectError(
                    f"a struct {'output' if kind == OUTPUT else 'input'} takes its semantics from its fields",
                    span,
                )
            fields: dict[str, Var | StructVar] = {}
            for fname, ft, fsem, fspan in t.fields:
                if isinstance(ft, StructType):
                    raise EffectError(
                        f"nested struct field '{fname}' in an entry signature is not supported", fspan
                    )
                if fsem is None:
                    role = "an output" if kind == OUTPUT else "an input"
                    raise EffectError(
                        f"field '{fname}' of '{t.name}' has no semantic, but is {role} of entry '{entry}'",
                        fspan,
                    )
                prefix = name if kind == INPUT else "out"
                fields[fname] = self._io_var(b, f"{prefix}_{fname}", ft, kind, fsem, fspan)
            return StructVar(t, fields)
        if t.is_sampler:
            raise EffectError("a sampler parameter of an entry must be uniform", span)
        if semantic is None:
            raise EffectError(f"{what or f'parameter {name!r} of entry {entry!r}'} has no semantic", span)
        return self._io_var(
            b, name if kind == INPUT or name != "out" else f"out_{semantic.lower()}", t, kind, semantic, span
        )

    def _io_var(self, b: ProgramBuilder, name: str, t: Type, kind: str, semantic: str, span: Span) -> Var:
        sem = canonical_semantic(semantic)
        existing = b.program.inputs if kind == INPUT else b.program.outputs
        if any(v.semantic == sem for v in existing):
            raise EffectError(
                f"semantic {sem} is used twice in the {'inputs' if kind == INPUT else 'outputs'}", span
            )
        return b.var(name, t, kind, span, sem)

    def _bind_in(
        self, p: ast.FuncParam, t: HType, value: Value | None, where: Span, writes: set[str], fn_name: str
    ) -> Binding:
        """An `in` parameter: share the argument when it is never written, else copy it to a local."""
        b = self._builder(where)
        what = f"argument '{p.name}' of '{fn_name}'"
        if value is None:
            raise EffectError(f"{what} has no value (the call returns void)", where)
        if isinstance(t, StructType):
            if not isinstance(value, StructVal) or value.stype.name != t.name:
                raise EffectError(f"{what} must be a {t.name}", where)
            storage = b.storage(f"{fn_name}_{p.name}", t, p.span)
            self._store(storage, value, where, what)
            return storage
        if isinstance(value, StructVal):
            raise EffectError(f"{what} must be {t}, got struct {value.stype.name}", where)
        if t.is_sampler:
            if not (isinstance(value, Ref) and value.var.kind == SAMPLER):
                raise EffectError(f"{what} must be a sampler", where)
            return value.var
        value = coerce(value, t, where, self.diagnostics, what)
        if p.name not in writes and isinstance(value, (Const, Ref)):
            return value.var if isinstance(value, Ref) else value
        local = b.var(f"{fn_name}_{p.name}" if b.call_stack else p.name, t, LOCAL, p.span)
        b.emit(Assign(local, value, None, where))
        return local

    def _inline_body(self, fn: ast.FunctionDef, scope: Scope, result: Var | StructVar | None) -> None:
        b = self._builder(fn.span)
        if result is not None and not _always_returns(fn.body.stmts):
            raise EffectError(f"'{fn.name}' does not return a value on every path", fn.span)
        flag = None
        if _needs_flag(fn.body):
            flag = b.var(f"{fn.name}_returned", BOOL, LOCAL, fn.span)
            b.emit(Assign(flag, Const(BOOL, (0.0,)), None, fn.span))
        b.call_stack.append(fn.name)
        try:
            self._block(fn.body.stmts, Scope(scope), _Function(fn, result, flag))
        finally:
            b.call_stack.pop()

    def _call_user(
        self, fn: ast.FunctionDef, node: ast.CallExpr, scope: Scope, ctx: _Function | None
    ) -> Value | None:
        b = self._builder(node.span)
        if fn.name in b.call_stack:
            raise EffectError(f"recursive call to '{fn.name}'", node.span)
        required = sum(1 for p in fn.params if p.default is None)
        if not required <= len(node.args) <= len(fn.params):
            want = str(len(fn.params)) if required == len(fn.params) else f"{required} to {len(fn.params)}"
            raise EffectError(
                f"'{fn.name}' takes {want} argument{'s' if want != '1' else ''}, got {len(node.args)}",
                node.span,
            )
        writes = assigned_names(fn.body, self.env.functions)
        inner = Scope()
        copy_out: list[tuple[_LTarget | StructVar, Var | StructVar, Span]] = []
        for i, p in enumerate(fn.params):
            t = self.env.resolve_type(p.type_name, p.span)
            arg = node.args[i] if i < len(node.args) else p.default
            assert arg is not None
            quals = set(p.qualifiers)
            if quals & {"out", "inout"}:
                target = self._lvalue(arg, scope)
                storage = b.storage(f"{fn.name}_{p.name}", t, p.span)
                if "inout" in quals:
                    self._store(storage, self._read_target(target), arg.span, f"argument '{p.name}'")
                copy_out.append((target, storage, arg.span))
                inner.names[p.name] = storage
            else:
                value = self.expr(arg, scope, ctx)
                inner.names[p.name] = self._bind_in(p, t, value, arg.span, writes, fn.name)
        ret = self.env.resolve_type(fn.return_type, fn.span, allow_void=True)
        result = b.storage(f"{fn.name}_result", ret, fn.span) if ret is not None else None
        self._inline_body(fn, inner, result)
        for target, storage, span in copy_out:
            value = struct_value(storage) if isinstance(storage, StructVar) else Ref(storage)
            self._assign_target(target, value, span, "an out argument")
        if result is None:
            return None
        return struct_value(result) if isinstance(result, StructVar) else Ref(result)

    # ------------------------------------------------------------ statements

    def _block(self, stmts: list[ast.Stmt], scope: Scope, ctx: _Function) -> None:
        b = self._builder(stmts[0].span if stmts else ctx.fn.span)
        for i, stmt in enumerate(stmts):
            self._stmt(stmt, scope, ctx)
            if isinstance(stmt, ast.ReturnStmt):
                return  # the rest is unreachable
            rest = stmts[i + 1 :]
            if rest and ctx.flag is not None and _contains_return(stmt):
                with b.nested() as body:
                    self._block(rest, scope, ctx)
                if body:
                    b.emit(If(ir.Unary("!", Ref(ctx.flag), BOOL), body, [], rest[0].span))
                return

    def _stmt(self, stmt: ast.Stmt, scope: Scope, ctx: _Function) -> None:
        b = self._builder(stmt.span)
        if isinstance(stmt, ast.DeclStmt):
            self._decl(stmt, scope, ctx)
        elif isinstance(stmt, ast.AssignStmt):
            self._assign_stmt(stmt, scope, ctx)
        elif isinstance(stmt, ast.ExprStmt):
            if isinstance(stmt.expr, ast.CallExpr) and stmt.expr.func == "clip":
                self._clip(stmt.expr, scope, ctx)
            else:
                self.expr(stmt.expr, scope, ctx)
        elif isinstance(stmt, ast.IfStmt):
            cond = to_condition(self.value(stmt.cond, scope, ctx), stmt.cond.span, "an if condition")
            with b.nested() as then_body:
                self._block([stmt.then_body], Scope(scope), ctx)
            with b.nested() as else_body:
                if stmt.else_body is not None:
                    self._block([stmt.else_body], Scope(scope), ctx)
            b.emit(If(cond, then_body, else_body, stmt.span))
        elif isinstance(stmt, ast.ReturnStmt):
            self._return(stmt, scope, ctx)
        elif isinstance(stmt, ast.DiscardStmt):
            self._require_fragment(stmt.span, "discard")
            b.emit(ir.Discard(ir.TRUE, stmt.span))
        elif isinstance(stmt, ast.ForStmt):
            self._for(stmt, scope, ctx)
        elif isinstance(stmt, ast.Block):
            self._block(stmt.stmts, Scope(scope), ctx)
        else:  # pragma: no cover - the parser builds no other statements
            raise EffectError(f"unsupported statement {type(stmt).__name__}", stmt.span)

    def _for(self, stmt: ast.ForStmt, scope: Scope, ctx: _Function) -> None:
        """Unroll a loop whose counter is declared in its header and takes constant values."""
        b = self._builder(stmt.span)
        loop = Scope(scope)
        if not isinstance(stmt.init, ast.DeclStmt):
            raise EffectError("a for loop must declare its counter: for (int i = 0; ...)", stmt.span)
        t = self.env.resolve_type(stmt.init.type_name, stmt.init.type_span)
        if not isinstance(t, Type) or t.shape != () or t.is_sampler:
            raise EffectError("a loop counter must be a scalar", stmt.init.type_span)
        for d in stmt.init.declarators:
            if d.init is None:
                raise EffectError(f"loop counter '{d.name}' needs a starting value", d.span)
            start = coerce(self.value(d.init, scope, ctx), t, d.init.span, self.diagnostics, "a loop counter")
            if not isinstance(start, Const):
                raise EffectError(
                    f"loop counter '{d.name}' must start at a constant (loops are unrolled)", d.init.span
                )
            loop.names[d.name] = start
        if assigned_names(stmt.body, self.env.functions) & set(loop.names):
            raise EffectError(
                "a loop counter cannot be written inside the loop (loops are unrolled)", stmt.span
            )
        if stmt.cond is None:
            raise EffectError("a for loop needs a condition (loops are unrolled)", stmt.span)
        guard = ctx.flag is not None and _contains_return(stmt.body)
        for n in range(_MAX_UNROLL + 1):
            cond = to_condition(self.value(stmt.cond, loop, ctx), stmt.cond.span, "a loop condition")
            if not isinstance(cond, Const):
                raise EffectError(
                    "the condition of a for loop must be constant (loops are unrolled)", stmt.cond.span
                )
            if not cond.value[0]:
                return
            if n == _MAX_UNROLL:
                raise EffectError(f"the loop runs more than {_MAX_UNROLL} times", stmt.span)
            if guard and n > 0:
                assert ctx.flag is not None
                with b.nested() as body:
                    self._block([stmt.body], Scope(loop), ctx)
                b.emit(If(ir.Unary("!", Ref(ctx.flag), BOOL), body, [], stmt.body.span))
            else:
                self._block([stmt.body], Scope(loop), ctx)
            self._loop_step(stmt, loop, ctx)

    def _loop_step(self, stmt: ast.ForStmt, loop: Scope, ctx: _Function) -> None:
        step = stmt.step
        if step is None:
            return
        if not (
            isinstance(step, ast.AssignStmt)
            and isinstance(step.target, ast.Name)
            and step.target.name in loop.names
        ):
            raise EffectError("a loop step must update the loop counter (i++, i += k)", stmt.span)
        current = loop.names[step.target.name]
        assert isinstance(current, Const)
        value = self.value(step.value, loop, ctx)
        if step.op != "=":
            value = binary(step.op[0], current, value, step.span, self.diagnostics)
        value = coerce(value, current.type, step.span, self.diagnostics, "the loop step")
        if not isinstance(value, Const):
            raise EffectError("a loop step must be constant (loops are unrolled)", step.value.span)
        loop.names[step.target.name] = value

    def _require_fragment(self, span: Span, what: str) -> None:
        b = self._builder(span)
        if b.program.stage != ir.FRAGMENT:
            raise EffectError(f"'{what}' is only allowed in a pixel shader", span)

    def _clip(self, node: ast.CallExpr, scope: Scope, ctx: _Function) -> None:
        self._require_fragment(node.span, "clip")
        if len(node.args) != 1:
            raise EffectError(f"'clip' takes 1 argument, got {len(node.args)}", node.span)
        x = with_base(self.value(node.args[0], scope, ctx), "float")
        below = binary("<", x, Const(FLOAT, (0.0,)), node.span, self.diagnostics)
        cond = below if below.type.shape == () else ir.Call("any", (below,), BOOL)
        self._builder(node.span).emit(ir.Discard(cond, node.span))

    def _decl(self, stmt: ast.DeclStmt, scope: Scope, ctx: _Function) -> None:
        b = self._builder(stmt.span)
        t = self.env.resolve_type(stmt.type_name, stmt.type_span)
        assert t is not None
        if isinstance(t, Type) and t.is_sampler:
            raise EffectError("a sampler cannot be a local variable", stmt.type_span)
        for d in stmt.declarators:
            if d.name in scope.names:
                raise EffectError(f"redefinition of '{d.name}'", d.span)
            prefix = f"{ctx.fn.name}_" if len(b.call_stack) > 1 else ""
            storage = b.storage(prefix + d.name, t, d.span)
            if d.init is not None:
                if isinstance(d.init, ast.InitList):
                    if isinstance(t, StructType):
                        raise EffectError(
                            "a struct initializer list is not supported; assign the fields", d.init.span
                        )
                    value: Value = self._init_list(d.init, t, scope, ctx)
                else:
                    value = self._need(self.expr(d.init, scope, ctx), d.init.span)
                self._store(storage, value, d.init.span, f"the initializer of '{d.name}'")
            else:
                self._store(storage, zero_value(t), d.span, f"'{d.name}'")
            if stmt.const and isinstance(storage, Var):
                b.consts.add(id(storage))
            scope.names[d.name] = storage

    def _init_list(self, node: ast.InitList, t: Type, scope: Scope, ctx: _Function) -> Expr:
        items = [self.value(i, scope, ctx) for i in node.items]
        if len(items) == 1 and items[0].type.shape == ():
            return coerce(items[0], t, node.span, self.diagnostics, "an initializer")
        return self._construct(t, items, node.span, "initializer list")

    def _assign_stmt(self, stmt: ast.AssignStmt, scope: Scope, ctx: _Function) -> None:
        target = self._lvalue(stmt.target, scope)
        value = self._need(self.expr(stmt.value, scope, ctx), stmt.value.span)
        if stmt.op != "=":
            if isinstance(target, StructVar) or isinstance(value, StructVal):
                raise EffectError(f"'{stmt.op}' does not apply to a struct", stmt.span)
            current = self._read_target(target)
            assert isinstance(current, Expr) and isinstance(value, Expr)
            value = binary(stmt.op[0], current, value, stmt.span, self.diagnostics)
        self._assign_target(target, value, stmt.value.span, "assignment")

    def _return(self, stmt: ast.ReturnStmt, scope: Scope, ctx: _Function) -> None:
        b = self._builder(stmt.span)
        if ctx.result is None:
            if stmt.value is not None:
                raise EffectError(f"void function '{ctx.fn.name}' cannot return a value", stmt.value.span)
        else:
            if stmt.value is None:
                raise EffectError(f"'{ctx.fn.name}' must return a value", stmt.span)
            value = self._need(self.expr(stmt.value, scope, ctx), stmt.value.span)
            self._store(ctx.result, value, stmt.value.span, f"the return value of '{ctx.fn.name}'")
        if ctx.flag is not None:
            b.emit(Assign(ctx.flag, Const(BOOL, (1.0,)), None, stmt.span))

    # ------------------------------------------------------------ storage and l-values

    def _store(self, storage: Var | StructVar, value: Value, span: Span, what: str) -> None:
        b = self._builder(span)
        if isinstance(storage, StructVar):
            if not isinstance(value, StructVal) or value.stype.name != storage.stype.name:
                got = value.stype.name if isinstance(value, StructVal) else str(value.type)
                raise EffectError(f"cannot convert {got} to {storage.stype.name} ({what})", span)
            for name, sub in storage.fields.items():
                self._store(sub, value.fields[name], span, what)
            return
        if isinstance(value, StructVal):
            raise EffectError(f"cannot convert {value.stype.name} to {storage.type} ({what})", span)
        b.emit(Assign(storage, coerce(value, storage.type, span, self.diagnostics, what), None, span))

    def _lvalue(self, node: ast.Expr, scope: Scope) -> _LTarget | StructVar:
        if isinstance(node, ast.Name):
            bound = scope.lookup(node.name)
            if isinstance(bound, StructVar):
                return bound
            if isinstance(bound, Var) and bound.kind in (LOCAL, OUTPUT):
                if self.b is not None and id(bound) in self.b.consts:
                    raise EffectError(f"cannot assign to const '{node.name}'", node.span)
                return _LTarget(bound, None)
            if bound is None and node.name not in self.env.global_names():
                raise EffectError(
                    f"undefined identifier '{node.name}'" + suggest(node.name, scope.visible()), node.span
                )
            what = "uniform parameter" if node.name in self.env.parameters else "constant"
            raise EffectError(f"cannot assign to {what} '{node.name}'", node.span)
        if isinstance(node, ast.Member):
            base = self._lvalue(node.base, scope)
            if isinstance(base, StructVar):
                if node.name not in base.fields:
                    raise EffectError(
                        f"'{base.stype.name}' has no field '{node.name}'" + suggest(node.name, base.fields),
                        node.name_span,
                    )
                sub = base.fields[node.name]
                return sub if isinstance(sub, StructVar) else _LTarget(sub, None)
            t = base.var.type
            if t.is_matrix:
                raise EffectError("assigning to matrix elements is not supported", node.name_span)
            size = len(base.mask) if base.mask is not None else t.size
            comps = _swizzle_comps(node.name, size, vec(size, t.base), node.name_span)
            if len(set(comps)) != len(comps):
                raise EffectError(
                    f"swizzle '.{node.name}' names a component twice; it cannot be assigned", node.name_span
                )
            mask = tuple(base.mask[c] for c in comps) if base.mask is not None else comps
            return _LTarget(base.var, mask)
        if isinstance(node, ast.IndexExpr):
            base = self._lvalue(node.base, scope)
            if isinstance(base, StructVar):
                raise EffectError("a struct cannot be indexed", node.span)
            t = base.var.type
            if t.is_matrix:
                raise EffectError("assigning to a matrix row is not supported", node.span)
            size = len(base.mask) if base.mask is not None else t.size
            i = self._const_index(node.index, size, str(t))
            mask = (base.mask[i],) if base.mask is not None else (i,)
            return _LTarget(base.var, mask)
        raise EffectError("cannot assign to this expression", node.span)

    def _read_target(self, target: _LTarget | StructVar) -> Value:
        if isinstance(target, StructVar):
            return struct_value(target)
        ref = Ref(target.var)
        return _swizzle(ref, target.mask) if target.mask is not None else ref

    def _assign_target(self, target: _LTarget | StructVar, value: Value, span: Span, what: str) -> None:
        if isinstance(target, StructVar):
            self._store(target, value, span, what)
            return
        if isinstance(value, StructVal):
            raise EffectError(f"cannot convert {value.stype.name} to {target.var.type} ({what})", span)
        var, mask = target.var, target.mask
        t = var.type
        if mask is not None and (t.shape == () or (mask == tuple(range(t.size)) and t.is_vector)):
            mask = None
        want = t if mask is None else vec(len(mask), t.base)
        value = coerce(value, want, span, self.diagnostics, what)
        self._builder(span).emit(Assign(var, value, mask, span))

    # ------------------------------------------------------------ expressions

    def _need(self, value: Value | None, span: Span) -> Value:
        if value is None:
            raise EffectError("a void function has no value", span)
        return value

    def value(self, node: ast.Expr, scope: Scope, ctx: _Function | None) -> Expr:
        """A non-struct value."""
        v = self._need(self.expr(node, scope, ctx), node.span)
        if isinstance(v, StructVal):
            raise EffectError(f"a {v.stype.name} struct cannot be used here", node.span)
        return v

    def expr(self, node: ast.Expr, scope: Scope, ctx: _Function | None) -> Value | None:
        if isinstance(node, ast.Number):
            return Const(INT if node.is_int else FLOAT, (node.value,))
        if isinstance(node, ast.BoolLit):
            return Const(BOOL, (1.0 if node.value else 0.0,))
        if isinstance(node, ast.StringLit):
            raise EffectError("a string is not a value here", node.span)
        if isinstance(node, ast.Name):
            return self._name(node, scope)
        if isinstance(node, ast.Member):
            return self._member(node, scope, ctx)
        if isinstance(node, ast.IndexExpr):
            base = self.value(node.base, scope, ctx)
            t = base.type
            if t.is_matrix:
                i = self._const_index(node.index, t.rows, str(t))
                row = vec(t.cols, t.base)
                if isinstance(base, Const):
                    return Const(row, base.value[i * t.cols : (i + 1) * t.cols])
                return ir.Index(base, i, row)
            if t.is_vector:
                i = self._const_index(node.index, t.size, str(t))
                return _swizzle(base, (i,))
            raise EffectError(f"{t} cannot be indexed", node.span)
        if isinstance(node, ast.CallExpr):
            return self._call(node, scope, ctx)
        if isinstance(node, ast.ConstructExpr):
            t = self._value_type(node.type_name, node.span)
            args = [self.value(a, scope, ctx) for a in node.args]
            return self._construct(t, args, node.span, f"{t} constructor")
        if isinstance(node, ast.CastExpr):
            t = self.env.resolve_type(node.type_name, node.span)
            if isinstance(t, StructType):
                return zero_value(t)
            assert t is not None
            return cast(self.value(node.operand, scope, ctx), t, node.span)
        if isinstance(node, ast.UnaryExpr):
            return unary(node.op, self.value(node.operand, scope, ctx), node.span)
        if isinstance(node, ast.BinaryExpr):
            left = self.value(node.left, scope, ctx)
            right = self.value(node.right, scope, ctx)
            return binary(node.op, left, right, node.span, self.diagnostics)
        if isinstance(node, ast.TernaryExpr):
            return self._ternary(node, scope, ctx)
        if isinstance(node, ast.InitList):
            raise EffectError("an initializer list '{...}' is only allowed in a declaration", node.span)
        raise EffectError(f"unsupported expression {type(node).__name__}", node.span)  # pragma: no cover

    def _value_type(self, name: str, span: Span) -> Type:
        t = self.env.resolve_type(name, span)
        if not isinstance(t, Type) or t.is_sampler:
            raise EffectError(f"'{name}' cannot be constructed", span)
        return t

    def _name(self, node: ast.Name, scope: Scope) -> Value:
        bound = scope.lookup(node.name)
        if isinstance(bound, Var):
            return Ref(bound)
        if isinstance(bound, StructVar):
            return struct_value(bound)
        if bound is not None:
            return bound
        env = self.env
        if node.name in env.statics:
            return env.statics[node.name]
        if node.name in env.parameters:
            if self.b is None:
                raise EffectError(f"'{node.name}' is a parameter, not a constant", node.span)
            return Ref(self.b.uniform(env.parameters[node.name]))
        if node.name in env.samplers:
            if self.b is None:
                raise EffectError(f"'{node.name}' is a sampler, not a constant", node.span)
            return Ref(self.b.sampler(node.name, node.span))
        if node.name in env.textures:
            raise EffectError(f"'{node.name}' is a texture; read it through a sampler with tex2D", node.span)
        if node.name in env.functions:
            raise EffectError(f"'{node.name}' is a function; call it with ()", node.span)
        choices = [*scope.visible(), *env.statics, *env.parameters, *env.samplers]
        raise EffectError(f"undefined identifier '{node.name}'" + suggest(node.name, choices), node.span)

    def _member(self, node: ast.Member, scope: Scope, ctx: _Function | None) -> Value:
        base = self._need(self.expr(node.base, scope, ctx), node.base.span)
        if isinstance(base, StructVal):
            if node.name not in base.fields:
                raise EffectError(
                    f"'{base.stype.name}' has no field '{node.name}'" + suggest(node.name, base.fields),
                    node.name_span,
                )
            return base.fields[node.name]
        t = base.type
        check_numeric(base, node.span, "a swizzle")
        if t.is_matrix:
            elems = _matrix_elements(node.name, t, node.name_span)
            parts: list[Expr] = [_swizzle(ir.Index(base, r, vec(t.cols, t.base)), (c,)) for r, c in elems]
            return (
                parts[0]
                if len(parts) == 1
                else self._construct(vec(len(parts), t.base), parts, node.span, "matrix swizzle")
            )
        comps = _swizzle_comps(node.name, t.size, t, node.name_span)
        return _swizzle(base, comps)

    def _const_index(self, node: ast.Expr, size: int, what: str) -> int:
        value = (
            self.value(node, Scope(), None)
            if not isinstance(node, ast.Number)
            else Const(INT if node.is_int else FLOAT, (node.value,))
        )
        if (
            not isinstance(value, Const)
            or value.type.shape != ()
            or value.type.base == "float"
            and value.value[0] != int(value.value[0])
        ):
            raise EffectError("an index must be a constant whole number", node.span)
        i = int(value.value[0])
        if not 0 <= i < size:
            raise EffectError(f"index {i} is out of range for {what} (0..{size - 1})", node.span)
        return i

    def _construct(self, t: Type, args: list[Expr], span: Span, what: str) -> Expr:
        for i, a in enumerate(args):
            check_numeric(a, span, f"argument {i + 1} of the {what}")
        if len(args) == 1 and args[0].type.shape == ():
            return convert(args[0], t)
        count = sum(a.type.size for a in args)
        if count != t.size:
            raise EffectError(f"{what} needs {t.size} components, got {count}", span)
        if len(args) == 1 and args[0].type.shape == t.shape:
            return with_base(args[0], t.base)
        args = [with_base(a, t.base) for a in args]
        if all(isinstance(a, Const) for a in args):
            return Const(t, tuple(v for a in args for v in a.value))  # type: ignore[union-attr]
        return ir.Construct(t, tuple(args))

    def _ternary(self, node: ast.TernaryExpr, scope: Scope, ctx: _Function | None) -> Expr:
        cond = with_base(self.value(node.cond, scope, ctx), "bool")
        a = self.value(node.if_true, scope, ctx)
        b = self.value(node.if_false, scope, ctx)
        base = "bool" if a.type.base == b.type.base == "bool" else arithmetic_base(a.type, b.type)
        a, b = match_shapes(
            [with_base(a, base), with_base(b, base)], node.span, self.diagnostics, "'?:'", broadcast=True
        )
        if cond.type.shape != ():
            if a.type.shape == ():
                a, b = convert(a, Type(base, cond.type.shape)), convert(b, Type(base, cond.type.shape))
            elif a.type.shape != cond.type.shape:
                raise EffectError(
                    f"the condition of '?:' is {cond.type} but its values are {a.type}", node.cond.span
                )
        if isinstance(cond, Const) and cond.type.shape == ():
            return a if cond.value[0] else b
        return Select(cond, a, b)

    def _call(self, node: ast.CallExpr, scope: Scope, ctx: _Function | None) -> Value | None:
        if node.func in self.env.functions:
            return self._call_user(self.env.functions[node.func], node, scope, ctx)
        site = CallSite(node.func, node.span, [a.span for a in node.args], self.diagnostics)
        if node.func in SAMPLE_FUNCTIONS:
            site.arity(node.args, 2)
            sampler = self.expr(node.args[0], scope, ctx)
            if not (isinstance(sampler, Ref) and sampler.var.kind == SAMPLER):
                raise EffectError(f"the first argument of '{node.func}' must be a sampler", node.args[0].span)
            return lower_sample(site, sampler.var, self.value(node.args[1], scope, ctx))
        if node.func == "clip":
            raise EffectError("'clip' is a statement and has no value", node.span)
        args = [self.value(a, scope, ctx) for a in node.args]
        result = lower_intrinsic(site, args)
        if result is None:
            choices = [*known_functions(), *self.env.functions]
            raise EffectError(f"unknown function '{node.func}'" + suggest(node.func, choices), node.span)
        return result
