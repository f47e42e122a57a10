"""HLSL calls: intrinsics and texture sampling (type rules in intrinsics.py), and user functions, which are
inlined: arguments bound to parameters (shared when never written, else copied), out/inout arguments copied
back, the body lowered in place with its return value stored to a result variable."""

from __future__ import annotations

from ...diagnostics import EffectError, Span, suggest
from ...ir.nodes import FRAGMENT, LOCAL, SAMPLER, Assign, Call, Const, Ref, Var
from ...ir.types import BOOL, SAMPLER3D, SAMPLERCUBE
from . import ast
from .ast_queries import always_returns, assigned_names, needs_return_flag
from .context import InlineFrame, Scope
from .conversions import binary, coerce
from .intrinsics import (
    CUBE_FUNCTIONS,
    REFUSED,
    SAMPLE_FUNCTIONS,
    TEX1D_FUNCTIONS,
    VOLUME_FUNCTIONS,
    CallSite,
    known_functions,
    lower_intrinsic,
    lower_sample,
    lower_tex1d,
)
from .lvalues import LTarget
from .statements import StatementLowerer
from .structs import Binding, HType, StructType, StructVal, StructVar, Value, stored_value


class CallLowerer(StatementLowerer):
    """The call layer of the lowerer."""

    def _call(self, node: ast.CallExpr, scope: Scope, ctx: InlineFrame | None) -> Value | None:
        if node.func in self.env.functions:
            return self._call_user(self.env.functions[node.func], node, scope, ctx)
        site = CallSite(node.func, node.span, [a.span for a in node.args], self.diagnostics)
        if node.func in REFUSED:
            raise EffectError(f"'{node.func}': {REFUSED[node.func]}", node.span)
        if node.func in (*SAMPLE_FUNCTIONS, *TEX1D_FUNCTIONS, *CUBE_FUNCTIONS, *VOLUME_FUNCTIONS):
            site.arity(node.args, 2)
            sampler = self._sampler_arg(node, scope, ctx)
            if not (isinstance(sampler, Ref) and sampler.var.kind == SAMPLER):
                raise EffectError(f"the first argument of '{node.func}' must be a sampler", node.args[0].span)
            coord = self.value(node.args[1], scope, ctx)
            if node.func in TEX1D_FUNCTIONS:
                return lower_tex1d(site, sampler.var, coord)
            return lower_sample(site, sampler.var, coord)
        if node.func == "clip":
            raise EffectError("'clip' is a statement and has no value", node.span)
        if node.func in ("ddx", "ddy", "fwidth"):
            b = self._builder(node.span)
            if b.program.stage != FRAGMENT:
                raise EffectError(f"'{node.func}' is only available in a pixel shader", node.span)
        if node.func in ("sincos", "modf"):
            return self._out_intrinsic(node, site, scope, ctx)
        args = [self.value(a, scope, ctx) for a in node.args]
        result = lower_intrinsic(site, args)
        if result is None:
            choices = [*known_functions(), *self.env.functions]
            raise EffectError(f"unknown function '{node.func}'" + suggest(node.func, choices), node.span)
        return result

    def _sampler_arg(self, node: ast.CallExpr, scope: Scope, ctx: InlineFrame | None) -> Value | None:
        """The sampler a texture read names; an untyped global `sampler` read by texCUBE is a cube sampler, by
        tex3D a volume sampler."""
        arg = node.args[0]
        t = SAMPLERCUBE if node.func in CUBE_FUNCTIONS else SAMPLER3D if node.func in VOLUME_FUNCTIONS else None
        if (t is not None and isinstance(arg, ast.Name) and arg.name in self.env.untyped_samplers
                and scope.lookup(arg.name) is None):
            return Ref(self._builder(arg.span).sampler(arg.name, arg.span, t))
        return self.expr(arg, scope, ctx)

    def _out_intrinsic(self, node: ast.CallExpr, site: CallSite, scope: Scope, ctx: InlineFrame | None) -> Value | None:
        """sincos(x, out s, out c), and modf(x, out ip), which returns x - ip with ip = trunc(x) (both parts
        keep the sign of x)."""
        want = 3 if node.func == "sincos" else 2
        if len(node.args) != want:
            raise EffectError(f"'{node.func}' takes {want} arguments, got {len(node.args)}", node.span)
        (x,) = site.floats([self.value(node.args[0], scope, ctx)])
        if node.func == "sincos":
            for arg, func in zip(node.args[1:], ("sin", "cos"), strict=True):
                self._assign_target(self._lvalue(arg, scope), Call(func, (x,), x.type), arg.span, f"'{func}'")
            return None
        whole = Call("trunc", (x,), x.type)
        self._assign_target(self._lvalue(node.args[1], scope), whole, node.args[1].span, "'modf'")
        return binary("-", x, whole, node.span, self.diagnostics)

    def _call_user(
        self, fn: ast.FunctionDef, node: ast.CallExpr, scope: Scope, ctx: InlineFrame | None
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
        copy_out: list[tuple[LTarget | StructVar, Var | StructVar, Span]] = []
        for i, p in enumerate(fn.params):
            t = self.sized(self.env.resolve_type(p.type_name, p.span), p.array_size, p.span)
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
            self._assign_target(target, stored_value(storage), span, "an out argument")
        return None if result is None else stored_value(result)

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
        self._store(local, value, where, what)
        return local

    def _inline_body(self, fn: ast.FunctionDef, scope: Scope, result: Var | StructVar | None) -> None:
        b = self._builder(fn.span)
        if result is not None and not always_returns(fn.body.stmts):
            raise EffectError(f"'{fn.name}' does not return a value on every path", fn.span)
        flag = None
        if needs_return_flag(fn.body):
            flag = b.var(f"{fn.name}_returned", BOOL, LOCAL, fn.span)
            b.emit(Assign(flag, Const(BOOL, (0.0,)), None, fn.span))
        b.call_stack.append(fn.name)
        b.begin_speculation()
        try:
            self._block(fn.body.stmts, Scope(scope), InlineFrame(fn, result, flag))
        finally:
            b.call_stack.pop()
            b.end_speculation()
