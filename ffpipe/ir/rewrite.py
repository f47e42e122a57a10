"""Generic IR traversal: copy statements with some variables replaced by others, list the variables used, or
ask whether a program takes screen-space derivatives."""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Mapping

from .nodes import DERIVATIVES, Call, Expr, Program, Stmt, Var


def substitute(node: object, mapping: Mapping[Var, Var]) -> object:
    """A copy of `node` (an Expr, a Stmt, or a list/tuple of them) in which every Var in `mapping` is replaced.

    Vars not in the mapping are kept as they are (identity), so two substituted copies of one program share
    only what the mapping names.
    """
    if isinstance(node, Var):
        return mapping.get(node, node)
    if isinstance(node, list):
        return [substitute(n, mapping) for n in node]
    if isinstance(node, tuple):
        return tuple(substitute(n, mapping) for n in node)
    if isinstance(node, (Expr, Stmt)) and dataclasses.is_dataclass(node):
        changes = {f.name: substitute(getattr(node, f.name), mapping)
                   for f in dataclasses.fields(node) if f.name != "span"}
        return dataclasses.replace(node, **changes)
    return node


def variables(node: object) -> Iterator[Var]:
    """Every Var that `node` (an Expr, a Stmt, or a list/tuple of them) reads or writes, repeats included."""
    if isinstance(node, Var):
        yield node
    elif isinstance(node, (list, tuple)):
        for n in node:
            yield from variables(n)
    elif isinstance(node, (Expr, Stmt)) and dataclasses.is_dataclass(node):
        for f in dataclasses.fields(node):
            if f.name != "span":
                yield from variables(getattr(node, f.name))


def expressions(node: object) -> Iterator[Expr]:
    """Every expression in `node` (an Expr, a Stmt, or a list/tuple of them), subexpressions included."""
    if isinstance(node, (list, tuple)):
        for n in node:
            yield from expressions(n)
    elif isinstance(node, (Expr, Stmt)) and dataclasses.is_dataclass(node):
        if isinstance(node, Expr):
            yield node
        for f in dataclasses.fields(node):
            if f.name != "span":
                yield from expressions(getattr(node, f.name))


def takes_derivatives(program: Program) -> bool:
    """Whether the program calls ddx or ddy, which need its invocations in 2x2 quads."""
    return any(isinstance(e, Call) and e.func in DERIVATIVES for e in expressions(program.body))
