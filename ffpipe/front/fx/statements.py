"""HLSL statements -> IR statements: declarations, assignments, if, clip/discard, returns, and for loops,
which are unrolled. Code after a statement that may return early is guarded by the function's return flag."""

from __future__ import annotations

from ...diagnostics import EffectError, Span
from ...ir import nodes as ir
from ...ir.nodes import LOCAL, Assign, Const, Expr, If, Ref, Var
from ...ir.types import BOOL, FLOAT, INT, Type
from . import ast
from .ast_queries import assigned_names, contains_break, contains_continue, contains_return
from .context import InlineFrame, LoopFrame, Scope
from .conversions import binary, coerce, components, to_condition, with_base
from .lvalues import AssignmentLowerer
from .structs import StructType, StructVal, StructVar, Value, zero_value

MAX_UNROLL = 256  # the most iterations a for loop may run (it is unrolled)


def _none_set(flags: list[Var]) -> Expr:
    """`!f1 && !f2 ...`: no exit flag is set."""
    cond: Expr = ir.Unary("!", Ref(flags[0]), BOOL)
    for f in flags[1:]:
        cond = ir.Binary("&&", cond, ir.Unary("!", Ref(f), BOOL), BOOL)
    return cond


_TRUE, _FALSE = Const(BOOL, (1.0,)), Const(BOOL, (0.0,))


class StatementLowerer(AssignmentLowerer):
    """The statement layer of the lowerer: one function body, inlined into the builder's current list.

    Loops are unrolled. A loop's condition must be known while lowering: a `for` counter is a constant of
    the loop's scope, and a `while`/`do` condition reads the values the builder knows (`ProgramBuilder.known`).
    `break`, `continue` and early `return` set flags; the statements after one, and later iterations, are
    guarded by them (and dropped when a flag is known to be set)."""

    def _block(self, stmts: list[ast.Stmt], scope: Scope, ctx: InlineFrame) -> None:
        for i, stmt in enumerate(stmts):
            self._stmt(stmt, scope, ctx)
            if isinstance(stmt, (ast.ReturnStmt, ast.BreakStmt, ast.ContinueStmt)):
                return  # the rest is unreachable
            rest = stmts[i + 1 :]
            flags = self._exits(stmt, ctx)
            if rest and flags:
                self._guarded(flags, lambda rest=rest: self._block(rest, scope, ctx), rest[0].span)
                return

    def _exits(self, stmt: object, ctx: InlineFrame) -> list[Var]:
        """The flags `stmt` may set that end the statements after it: return, break, continue."""
        flags = []
        if ctx.flag is not None and contains_return(stmt):
            flags.append(ctx.flag)
        if ctx.loops and ctx.loops[-1].broke is not None and contains_break(stmt):
            flags.append(ctx.loops[-1].broke)
        loop = next((f for f in reversed(ctx.loops) if not f.is_switch), None)
        if loop is not None and loop.cont is not None and contains_continue(stmt):
            flags.append(loop.cont)
        return flags

    def _guarded(self, flags: list[Var], emit, span: Span) -> None:
        """Run `emit` where none of `flags` is set: directly when all are known clear, not at all when one
        is known set, else inside `if (!f1 && ...)`."""
        b = self._builder(span)
        live = []
        for f in flags:
            known = b.known_value(f)
            if known is None:
                live.append(f)
            elif known.value[0]:
                return
        if not live:
            emit()
            return
        # Only `continue` flags are cleared again inside the construct; a body guarded by the others keeps
        # what it learns (see ProgramBuilder).
        speculative = not any(id(f) in b.continue_flags for f in live)
        with b.nested({id(f) for f in flags} if speculative else None) as body:
            emit()
        if body:
            b.emit(If(_none_set(live), body, [], span))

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
            if isinstance(cond, Const):  # only the branch taken is lowered
                taken = stmt.then_body if cond.value[0] else stmt.else_body
                if taken is not None:
                    self._block([taken], Scope(scope), ctx)
                return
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
        elif isinstance(stmt, (ast.ForStmt, ast.WhileStmt, ast.DoStmt)):
            self._loop(stmt, scope, ctx)
        elif isinstance(stmt, ast.SwitchStmt):
            self._switch(stmt, scope, ctx)
        elif isinstance(stmt, (ast.BreakStmt, ast.ContinueStmt)):
            self._jump(stmt, ctx)
        elif isinstance(stmt, ast.Block):
            self._block(stmt.stmts, Scope(scope), ctx)
        else:  # pragma: no cover - the parser builds no other statements
            raise EffectError(f"unsupported statement {type(stmt).__name__}", stmt.span)

    def _jump(self, stmt: ast.BreakStmt | ast.ContinueStmt, ctx: InlineFrame) -> None:
        word = "break" if isinstance(stmt, ast.BreakStmt) else "continue"
        frames = ctx.loops if word == "break" else [f for f in ctx.loops if not f.is_switch]
        if not frames:
            where = "a loop or switch" if word == "break" else "a loop"
            raise EffectError(f"'{word}' outside {where}", stmt.span)
        flag = frames[-1].broke if word == "break" else frames[-1].cont
        assert flag is not None  # made for every loop whose body holds one
        self._builder(stmt.span).emit(Assign(flag, _TRUE, None, stmt.span))

    def _flag(self, name: str, needed: bool, span: Span) -> Var | None:
        if not needed:
            return None
        b = self._builder(span)
        flag = b.var(name, BOOL, LOCAL, span)
        b.emit(Assign(flag, _FALSE, None, span))
        return flag

    def _loop(self, stmt: ast.ForStmt | ast.WhileStmt | ast.DoStmt, scope: Scope, ctx: InlineFrame) -> None:
        """Unroll a loop: each iteration tests the condition (after the body for `do`), which must be known."""
        b = self._builder(stmt.span)
        loop = Scope(scope)
        word = {ast.ForStmt: "for", ast.WhileStmt: "while", ast.DoStmt: "do-while"}[type(stmt)]
        if isinstance(stmt, ast.ForStmt):
            self._for_header(stmt, loop, ctx)
        frame = LoopFrame(False, self._flag("loop_broke", contains_break(stmt.body), stmt.span),
                          self._flag("loop_continued", contains_continue(stmt.body), stmt.span))
        if frame.cont is not None:
            b.continue_flags.add(id(frame.cont))
        ctx.loops.append(frame)
        b.begin_speculation()
        exits = [f for f in (ctx.flag if contains_return(stmt.body) else None, frame.broke) if f is not None]
        try:
            for n in range(MAX_UNROLL + 1):
                if not (isinstance(stmt, ast.DoStmt) and n == 0) and not self._holds(stmt, loop, ctx, word):
                    return
                if any(getattr(b.known_value(f), "value", (0.0,))[0] for f in exits):
                    return  # every path has left the loop
                if n == MAX_UNROLL:
                    raise EffectError(f"the loop runs more than {MAX_UNROLL} times (loops are unrolled)",
                                      stmt.span)
                if frame.cont is not None:
                    b.emit(Assign(frame.cont, _FALSE, None, stmt.span))

                def body() -> None:
                    self._block([stmt.body], Scope(loop), ctx)
                    if isinstance(stmt, ast.ForStmt):
                        self._loop_step(stmt, loop, ctx)

                self._guarded(exits, body, stmt.body.span)
        finally:
            ctx.loops.pop()
            b.end_speculation()

    def _holds(self, stmt: ast.ForStmt | ast.WhileStmt | ast.DoStmt, loop: Scope, ctx: InlineFrame,
               word: str) -> bool:
        """Whether the loop runs (again): its condition, which must be known while lowering."""
        if stmt.cond is None:
            raise EffectError(f"a {word} loop needs a condition (loops are unrolled)", stmt.span)
        cond = to_condition(self.value(stmt.cond, loop, ctx), stmt.cond.span, "a loop condition")
        if not isinstance(cond, Const):
            raise EffectError(
                f"the condition of a {word} loop must be known when the shader is compiled (loops are "
                "unrolled): it may not depend on inputs, parameters, textures or on values set in branches",
                stmt.cond.span,
            )
        return bool(cond.value[0])

    def _for_header(self, stmt: ast.ForStmt, loop: Scope, ctx: InlineFrame) -> None:
        """The counters a for loop declares: constants of the loop's scope, stepped by `_loop_step`."""
        if not isinstance(stmt.init, ast.DeclStmt):
            raise EffectError("a for loop must declare its counter: for (int i = 0; ...)", stmt.span)
        t = self.env.resolve_type(stmt.init.type_name, stmt.init.type_span)
        if not isinstance(t, Type) or t.shape != () or t.is_sampler or any(d.array_size for d in stmt.init.declarators):
            raise EffectError("a loop counter must be a scalar", stmt.init.type_span)
        for d in stmt.init.declarators:
            if d.init is None:
                raise EffectError(f"loop counter '{d.name}' needs a starting value", d.span)
            start = coerce(self.value(d.init, loop.parent or loop, ctx), t, d.init.span, self.diagnostics,
                           "a loop counter")
            if not isinstance(start, Const):
                raise EffectError(
                    f"loop counter '{d.name}' must start at a constant (loops are unrolled)", d.init.span
                )
            loop.names[d.name] = start
        if assigned_names(stmt.body, self.env.functions) & set(loop.names):
            raise EffectError(
                "a loop counter cannot be written inside the loop (loops are unrolled)", stmt.span
            )

    def _switch(self, stmt: ast.SwitchStmt, scope: Scope, ctx: InlineFrame) -> None:
        """A switch as a chain of guarded blocks: a group runs when its label matches or the group before it
        fell through; `break` sets the switch's flag, which guards the groups after it."""
        b = self._builder(stmt.span)
        selector = self.value(stmt.selector, scope, ctx)
        if selector.type.shape != () or selector.type.base == "bool" or selector.type.is_sampler:
            raise EffectError(f"a switch selects on a scalar int, not {selector.type}", stmt.selector.span)
        selector = with_base(selector, "int")
        if not isinstance(selector, Const):
            held = b.var("switch_value", selector.type, LOCAL, stmt.selector.span)
            b.emit(Assign(held, selector, None, stmt.selector.span))
            selector = Ref(held)
        labels: list[list[Const | None]] = []
        seen: dict[float, Span] = {}
        for group in stmt.groups:
            values: list[Const | None] = []
            for label in group.labels:
                if label is None:
                    if None in seen:
                        raise EffectError("a switch has two 'default' labels", group.span)
                    seen[None] = group.span  # type: ignore[index]
                    values.append(None)
                    continue
                value = self.value(label, scope, ctx)
                if not isinstance(value, Const) or value.type.shape != () or value.value[0] != int(value.value[0]):
                    raise EffectError("a case label must be a constant whole number", label.span)
                if value.value[0] in seen:
                    raise EffectError(f"case {int(value.value[0])} appears twice in the switch", label.span)
                seen[value.value[0]] = label.span
                values.append(Const(selector.type, (value.value[0],)))
            labels.append(values)
        cases = [v for values in labels for v in values if v is not None]
        frame = LoopFrame(True, self._flag("switch_broke", contains_break(stmt.groups), stmt.span))
        matched = self._flag("switch_matched", True, stmt.span)
        assert matched is not None
        ctx.loops.append(frame)
        b.begin_speculation()
        try:
            for i, (group, values) in enumerate(zip(stmt.groups, labels, strict=True)):
                enter = self._switch_entry(selector, values, cases, matched, group.span)
                earlier = [s for g in stmt.groups[:i] for s in g.stmts]
                exits = self._exits(earlier, ctx) if earlier else []

                def run(group=group, enter=enter) -> None:
                    if isinstance(enter, Const):
                        if enter.value[0]:
                            b.emit(Assign(matched, _TRUE, None, group.span))
                            self._block(group.stmts, Scope(scope), ctx)
                        return
                    with b.nested() as body:
                        b.emit(Assign(matched, _TRUE, None, group.span))
                        self._block(group.stmts, Scope(scope), ctx)
                    b.emit(If(enter, body, [], group.span))

                self._guarded(exits, run, group.span)
        finally:
            ctx.loops.pop()
            b.end_speculation()

    def _switch_entry(self, selector: Expr, values: list[Const | None], cases: list[Const], matched: Var,
                      span: Span) -> Expr:
        """When a group runs: it was fallen into, or the selector equals one of its labels (for `default`,
        none of the switch's labels)."""
        b = self._builder(span)
        held = b.known_value(matched)
        cond: Expr = held if held is not None else Ref(matched)
        for value in values:
            if value is None:
                test: Expr = _TRUE
                for case in cases:
                    test = binary("&&", test, binary("!=", selector, case, span, self.diagnostics), span,
                                  self.diagnostics)
            else:
                test = binary("==", selector, value, span, self.diagnostics)
            cond = binary("||", cond, test, span, self.diagnostics)
        return cond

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
        element = self.env.resolve_type(stmt.type_name, stmt.type_span)
        assert element is not None
        if isinstance(element, Type) and element.is_sampler:
            raise EffectError("a sampler cannot be a local variable", stmt.type_span)
        for d in stmt.declarators:
            if d.name in scope.names:
                raise EffectError(f"redefinition of '{d.name}'", d.span)
            t = self.sized(element, d.array_size, d.span)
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
        if t.is_array:
            return self._array_init(node, t, scope, ctx)
        items = [self.value(i, scope, ctx) for i in node.items]
        if len(items) == 1 and items[0].type.shape == ():
            return coerce(items[0], t, node.span, self.diagnostics, "an initializer")
        return self._construct(t, items, node.span, "initializer list")

    def _array_init(self, node: ast.InitList, t: Type, scope: Scope, ctx: InlineFrame) -> Expr:
        """`{a, b, ...}` for an array: its components in order, nested lists flattened, filling each element
        in turn. The value is a constant, or a local array filled element by element."""
        parts: list[Expr] = []

        def flatten(item: ast.Expr) -> None:
            if isinstance(item, ast.InitList):
                for sub in item.items:
                    flatten(sub)
                return
            value = with_base(self.value(item, scope, ctx), t.base)
            parts.extend(components(value))

        flatten(node)
        if len(parts) != t.size:
            raise EffectError(f"the initializer has {len(parts)} values; {t} needs {t.size}", node.span)
        size = t.element.size
        chunks = [parts[k * size : (k + 1) * size] for k in range(t.length or 0)]
        values = [self._construct(t.element, chunk, node.span, "initializer list") for chunk in chunks]
        if all(isinstance(v, Const) for v in values):
            return Const(t, tuple(x for v in values for x in v.value))  # type: ignore[union-attr]
        b = self._builder(node.span)
        local = b.var("init", t, LOCAL, node.span)
        for k, v in enumerate(values):
            b.emit(Assign(local, v, None, node.span, Const(INT, (float(k),))))
        return Ref(local)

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
