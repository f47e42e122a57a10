"""HLSL statements -> IR statements: declarations, assignments, if, clip/discard, returns, and for loops,
which are unrolled. Code after a statement that may return early is guarded by the function's return flag."""

from __future__ import annotations

from ...diagnostics import EffectError, Span
from ...ir import nodes as ir
from ...ir.nodes import Assign, Const, Expr, If, Ref, Var
from ...ir.types import BOOL, FLOAT, Type
from . import ast
from .ast_queries import assigned_names, contains_return
from .context import InlineFrame, Scope
from .conversions import binary, coerce, to_condition, with_base
from .lvalues import AssignmentLowerer
from .structs import StructType, StructVal, StructVar, Value, zero_value

MAX_UNROLL = 256  # the most iterations a for loop may run (it is unrolled)


def _not_returned(flag: Var) -> Expr:
    return ir.Unary("!", Ref(flag), BOOL)


class StatementLowerer(AssignmentLowerer):
    """The statement layer of the lowerer: one function body, inlined into the builder's current list."""

    def _block(self, stmts: list[ast.Stmt], scope: Scope, ctx: InlineFrame) -> None:
        b = self._builder(stmts[0].span if stmts else ctx.fn.span)
        for i, stmt in enumerate(stmts):
            self._stmt(stmt, scope, ctx)
            if isinstance(stmt, ast.ReturnStmt):
                return  # the rest is unreachable
            rest = stmts[i + 1 :]
            if rest and ctx.flag is not None and contains_return(stmt):
                with b.nested() as body:
                    self._block(rest, scope, ctx)
                if body:
                    b.emit(If(_not_returned(ctx.flag), body, [], rest[0].span))
                return

    def _stmt(self, stmt: ast.Stmt, scope: Scope, ctx: InlineFrame) -> None:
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

    def _for(self, stmt: ast.ForStmt, scope: Scope, ctx: InlineFrame) -> None:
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
        guard = ctx.flag is not None and contains_return(stmt.body)
        for n in range(MAX_UNROLL + 1):
            cond = to_condition(self.value(stmt.cond, loop, ctx), stmt.cond.span, "a loop condition")
            if not isinstance(cond, Const):
                raise EffectError(
                    "the condition of a for loop must be constant (loops are unrolled)", stmt.cond.span
                )
            if not cond.value[0]:
                return
            if n == MAX_UNROLL:
                raise EffectError(f"the loop runs more than {MAX_UNROLL} times", stmt.span)
            if guard and n > 0:
                assert ctx.flag is not None
                with b.nested() as body:
                    self._block([stmt.body], Scope(loop), ctx)
                b.emit(If(_not_returned(ctx.flag), body, [], stmt.body.span))
            else:
                self._block([stmt.body], Scope(loop), ctx)
            self._loop_step(stmt, loop, ctx)

    def _loop_step(self, stmt: ast.ForStmt, loop: Scope, ctx: InlineFrame) -> None:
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

    def _clip(self, node: ast.CallExpr, scope: Scope, ctx: InlineFrame) -> None:
        self._require_fragment(node.span, "clip")
        if len(node.args) != 1:
            raise EffectError(f"'clip' takes 1 argument, got {len(node.args)}", node.span)
        x = with_base(self.value(node.args[0], scope, ctx), "float")
        below = binary("<", x, Const(FLOAT, (0.0,)), node.span, self.diagnostics)
        cond = below if below.type.shape == () else ir.Call("any", (below,), BOOL)
        self._builder(node.span).emit(ir.Discard(cond, node.span))

    def _decl(self, stmt: ast.DeclStmt, scope: Scope, ctx: InlineFrame) -> None:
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

    def _init_list(self, node: ast.InitList, t: Type, scope: Scope, ctx: InlineFrame) -> Expr:
        items = [self.value(i, scope, ctx) for i in node.items]
        if len(items) == 1 and items[0].type.shape == ():
            return coerce(items[0], t, node.span, self.diagnostics, "an initializer")
        return self._construct(t, items, node.span, "initializer list")

    def _assign_stmt(self, stmt: ast.AssignStmt, scope: Scope, ctx: InlineFrame) -> None:
        target = self._lvalue(stmt.target, scope)
        value = self._need(self.expr(stmt.value, scope, ctx), stmt.value.span)
        if stmt.op != "=":
            if isinstance(target, StructVar) or isinstance(value, StructVal):
                raise EffectError(f"'{stmt.op}' does not apply to a struct", stmt.span)
            current = self._read_target(target)
            assert isinstance(current, Expr) and isinstance(value, Expr)
            value = binary(stmt.op[0], current, value, stmt.span, self.diagnostics)
        self._assign_target(target, value, stmt.value.span, "assignment")

    def _return(self, stmt: ast.ReturnStmt, scope: Scope, ctx: InlineFrame) -> None:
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
