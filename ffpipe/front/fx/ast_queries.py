"""Facts about a function body read from its AST before it is lowered: which names it writes (an argument
never written is shared, not copied) and how it returns (early returns need a guard flag)."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator

from . import ast


def _children(node: object) -> Iterator[object]:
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
        elif isinstance(node, ast.CallExpr) and node.func in ("sincos", "modf"):  # intrinsics with out arguments
            names.update(_root(a) or "" for a in node.args[1:])
        elif isinstance(node, ast.CallExpr) and node.func in functions:
            for p, a in zip(functions[node.func].params, node.args, strict=False):
                if {"out", "inout"} & set(p.qualifiers):
                    names.add(_root(a) or "")
    return names


def contains_return(stmt: ast.Stmt | None) -> bool:
    return any(isinstance(n, ast.ReturnStmt) for n in _children(stmt))


_LOOPS = (ast.ForStmt, ast.WhileStmt, ast.DoStmt)


def _own(node: object, kind: type, opaque: tuple[type, ...]) -> bool:
    """Whether `node` holds a `kind` statement outside the constructs in `opaque` (which own their own)."""
    if isinstance(node, kind):
        return True
    if isinstance(node, list):
        return any(_own(n, kind, opaque) for n in node)
    if not dataclasses.is_dataclass(node) or isinstance(node, (type, opaque)):
        return False
    return any(_own(getattr(node, f.name), kind, opaque) for f in dataclasses.fields(node)
               if not f.name.endswith("span"))


def contains_break(stmt: object) -> bool:
    """A `break` that leaves the construct around `stmt` (not one inside a nested loop or switch)."""
    return _own(stmt, ast.BreakStmt, (*_LOOPS, ast.SwitchStmt))


def contains_continue(stmt: object) -> bool:
    """A `continue` of the loop around `stmt` (a switch passes it on; a nested loop keeps its own)."""
    return _own(stmt, ast.ContinueStmt, _LOOPS)


def always_returns(stmts: list[ast.Stmt]) -> bool:
    for s in stmts:
        if isinstance(s, ast.ReturnStmt):
            return True
        if isinstance(s, ast.Block) and always_returns(s.stmts):
            return True
        if (
            isinstance(s, ast.IfStmt)
            and s.else_body is not None
            and always_returns([s.then_body])
            and always_returns([s.else_body])
        ):
            return True
    return False


def needs_return_flag(body: ast.Block) -> bool:
    """An early return needs a flag; one return as the last statement does not."""
    returns = sum(isinstance(n, ast.ReturnStmt) for n in _children(body))
    if returns == 0:
        return False
    last = body.stmts[-1] if body.stmts else None
    return not (returns == 1 and isinstance(last, ast.ReturnStmt))
