"""HLSL functions -> one IR Program.

The entry function's parameters and return value become the program's inputs and outputs (by semantic), its
uniform parameters take the compile arguments; the body is lowered by the layers below (calls.py inlines
every user function, statements.py unrolls loops and guards early returns, lvalues.py flattens struct
storage, expressions.py type-checks with HLSL's conversions).
"""

from __future__ import annotations

from ...diagnostics import EffectError, Span
from ...ir import nodes as ir
from ...ir.nodes import INPUT, OUTPUT, Var, canonical_semantic
from ...ir.rewrite import variables
from ...ir.types import INT, Type
from . import ast
from .ast_queries import assigned_names
from .calls import CallLowerer
from .context import GlobalEnv, ProgramBuilder, Scope
from .structs import HType, StructType, StructVar, stored_value, zero_value

__all__ = ["GlobalEnv", "HlslLowerer", "ProgramBuilder", "Scope", "StructType", "referenced_vars"]


class HlslLowerer(CallLowerer):
    """The whole lowerer: entry functions on top of the call, statement, storage and expression layers.
    Without a builder it evaluates constants only (parameter initializers, state values)."""

    def compile_entry(self, fn: ast.FunctionDef, args: list[ast.Expr], span: Span) -> None:
        """Fill the builder's program from entry function `fn` called with the compile arguments `args`."""
        b = self._builder(span)
        scope = Scope()
        self._copy_out: list[ir.Stmt] = []
        writes = assigned_names(fn.body, self.env.functions)
        pending = list(args)
        for p in fn.params:
            t = self.sized(self.env.resolve_type(p.type_name, p.span), p.array_size, p.span)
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
                self._store(copy, stored_value(storage), p.span, f"copy of '{p.name}'")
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
            where = fn.semantic_span or fn.span
            what = f"the return value of entry '{fn.name}'"
            result = self._io("out", ret, OUTPUT, fn.semantic, where, fn.name, what=what)
        elif fn.semantic:
            raise EffectError(f"void entry '{fn.name}' cannot have a semantic", fn.semantic_span or fn.span)
        self._inline_body(fn, scope, result)
        for stmt in self._copy_out:  # array outputs, element by element
            b.emit(stmt)

    def _io(
        self, name: str, t: HType, kind: str, semantic: str | None, span: Span, entry: str, what: str | None = None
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
                if ft.is_array:
                    fields[fname] = self._io_array(b, f"{prefix}_{fname}", ft, kind, fsem, fspan)
                else:
                    fields[fname] = self._io_var(b, f"{prefix}_{fname}", ft, kind, fsem, fspan)
            return StructVar(t, fields)
        if t.is_sampler:
            raise EffectError("a sampler parameter of an entry must be uniform", span)
        if t.is_array:
            raise EffectError("an array parameter of an entry must be a struct field (float2 uv[2] : TEXCOORD0)",
                              span)
        if semantic is None:
            raise EffectError(f"{what or f'parameter {name!r} of entry {entry!r}'} has no semantic", span)
        return self._io_var(
            b, name if kind == INPUT or name != "out" else f"out_{semantic.lower()}", t, kind, semantic, span
        )

    def _io_array(self, b: ProgramBuilder, name: str, t: Type, kind: str, semantic: str, span: Span) -> Var:
        """`float2 uv[2] : TEXCOORD0`: one input or output per element, with consecutive semantic indices
        (TEXCOORD0, TEXCOORD1), read or written through a local array."""
        sem = canonical_semantic(semantic)
        stem = sem.rstrip("0123456789")
        first = int(sem[len(stem):])
        local = b.var(name, t, ir.LOCAL, span)
        for k in range(t.length or 0):
            element = self._io_var(b, f"{name}{k}", t.element, kind, f"{stem}{first + k}", span)
            index = ir.Const(INT, (float(k),))
            if kind == INPUT:
                b.emit(ir.Assign(local, ir.Ref(element), None, span, index))
            else:
                self._copy_out.append(ir.Assign(element, ir.ArrayIndex(local, index), None, span))
        return local

    def _io_var(self, b: ProgramBuilder, name: str, t: Type, kind: str, semantic: str, span: Span) -> Var:
        sem = canonical_semantic(semantic)
        existing = b.program.inputs if kind == INPUT else b.program.outputs
        if any(v.semantic == sem for v in existing):
            raise EffectError(
                f"semantic {sem} is used twice in the {'inputs' if kind == INPUT else 'outputs'}", span
            )
        return b.var(name, t, kind, span, sem)


def referenced_vars(stmts: list[ir.Stmt]) -> set[int]:
    """ids of the variables a statement list reads or writes."""
    return {id(v) for v in variables(stmts)}
