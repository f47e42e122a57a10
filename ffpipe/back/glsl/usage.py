"""Which variables a program body reads and writes: only read attributes become vertex inputs, and
inputs that a program assigns need a writable copy (GLSL `in` variables are read-only)."""

from __future__ import annotations

from collections.abc import Iterator

from ...ir.nodes import (
    ArrayIndex,
    Assign,
    Binary,
    Call,
    Construct,
    Convert,
    Discard,
    Expr,
    If,
    Index,
    Ref,
    Sample,
    Select,
    Stmt,
    Swizzle,
    Unary,
    Var,
)


def _children(e: Expr) -> Iterator[Expr]:
    if isinstance(e, (Swizzle, Index)):
        yield e.base
    elif isinstance(e, Unary):
        yield e.operand
    elif isinstance(e, Binary):
        yield e.left
        yield e.right
    elif isinstance(e, (Call, Construct)):
        yield from e.args
    elif isinstance(e, Convert):
        yield e.operand
    elif isinstance(e, Select):
        yield e.cond
        yield e.if_true
        yield e.if_false
    elif isinstance(e, Sample):
        yield e.coord
    elif isinstance(e, ArrayIndex):
        yield e.index


def _expr_vars(e: Expr, out: dict[int, Var]) -> None:
    if isinstance(e, Ref):
        out[id(e.var)] = e.var
    elif isinstance(e, Sample):
        out[id(e.sampler)] = e.sampler
    elif isinstance(e, ArrayIndex):
        out[id(e.array)] = e.array
    for child in _children(e):
        _expr_vars(child, out)


def _walk(body: list[Stmt], read: dict[int, Var], written: dict[int, Var]) -> None:
    for s in body:
        if isinstance(s, Assign):
            _expr_vars(s.value, read)
            written[id(s.target)] = s.target
            if s.index is not None:
                _expr_vars(s.index, read)
            if s.mask is not None or s.index is not None:  # a partial write keeps the rest: it reads the target
                read[id(s.target)] = s.target
        elif isinstance(s, If):
            _expr_vars(s.cond, read)
            _walk(s.then_body, read, written)
            _walk(s.else_body, read, written)
        elif isinstance(s, Discard):
            _expr_vars(s.cond, read)


def reads(body: list[Stmt]) -> set[int]:
    """ids of the Vars the body reads (including sampler variables)."""
    read: dict[int, Var] = {}
    _walk(body, read, {})
    return set(read)


def writes(body: list[Stmt]) -> set[int]:
    """ids of the Vars the body assigns."""
    written: dict[int, Var] = {}
    _walk(body, {}, written)
    return set(written)
