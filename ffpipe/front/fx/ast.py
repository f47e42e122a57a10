"""The effect file as written: plain dataclasses, every node with the Span of its first token.

Types are kept as their spellings (`float3`, `VS_OUTPUT`); `lower.py` resolves names and types.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ...diagnostics import Span

# ---------------------------------------------------------------- expressions


class Expr:
    span: Span


@dataclass
class Number(Expr):
    """A numeric literal; `is_int` when written without a point or exponent (hex included)."""

    value: float
    is_int: bool
    text: str
    span: Span


@dataclass
class BoolLit(Expr):
    value: bool
    span: Span


@dataclass
class StringLit(Expr):
    """A string; only meaningful as the initializer of a `string` parameter."""

    value: str
    span: Span


@dataclass
class Name(Expr):
    name: str
    span: Span


@dataclass
class Member(Expr):
    """`base.name`: a struct field or a swizzle."""

    base: Expr
    name: str
    span: Span
    name_span: Span


@dataclass
class IndexExpr(Expr):
    base: Expr
    index: Expr
    span: Span


@dataclass
class CallExpr(Expr):
    """`f(args)`: an intrinsic or a user function."""

    func: str
    args: list[Expr]
    span: Span


@dataclass
class ConstructExpr(Expr):
    """`float4(args)`."""

    type_name: str
    args: list[Expr]
    span: Span


@dataclass
class CastExpr(Expr):
    """`(float3x3)M`, or `(STRUCT)0` (struct zero initialisation)."""

    type_name: str
    operand: Expr
    span: Span


@dataclass
class UnaryExpr(Expr):
    op: str
    operand: Expr
    span: Span


@dataclass
class BinaryExpr(Expr):
    op: str
    left: Expr
    right: Expr
    span: Span


@dataclass
class TernaryExpr(Expr):
    cond: Expr
    if_true: Expr
    if_false: Expr
    span: Span


@dataclass
class InitList(Expr):
    """`{a, b, {c, d}}`."""

    items: list[Expr]
    span: Span


# ---------------------------------------------------------------- statements


class Stmt:
    span: Span


@dataclass
class Declarator:
    name: str
    init: Expr | None
    span: Span
    semantic: str | None = None
    array_size: Expr | None = None


@dataclass
class DeclStmt(Stmt):
    type_name: str
    type_span: Span
    declarators: list[Declarator]
    span: Span
    const: bool = False


@dataclass
class AssignStmt(Stmt):
    """`target op value` with op one of = += -= *= /=."""

    target: Expr
    op: str
    value: Expr
    span: Span


@dataclass
class ExprStmt(Stmt):
    expr: Expr
    span: Span


@dataclass
class IfStmt(Stmt):
    cond: Expr
    then_body: Stmt
    else_body: Stmt | None
    span: Span


@dataclass
class ReturnStmt(Stmt):
    value: Expr | None
    span: Span


@dataclass
class DiscardStmt(Stmt):
    span: Span


@dataclass
class ForStmt(Stmt):
    """`for (init; cond; step) body`; `init` is a DeclStmt or AssignStmt, `step` an AssignStmt."""

    init: Stmt | None
    cond: Expr | None
    step: Stmt | None
    body: Stmt
    span: Span


@dataclass
class WhileStmt(Stmt):
    cond: Expr
    body: Stmt
    span: Span


@dataclass
class DoStmt(Stmt):
    """`do body while (cond);`: the body runs before the first test."""

    body: Stmt
    cond: Expr
    span: Span


@dataclass
class BreakStmt(Stmt):
    span: Span


@dataclass
class ContinueStmt(Stmt):
    span: Span


@dataclass
class SwitchGroup:
    """Statements after one or more labels; a label is a case value, or None for `default`."""

    labels: list[Expr | None]
    stmts: list[Stmt]
    span: Span


@dataclass
class SwitchStmt(Stmt):
    selector: Expr
    groups: list[SwitchGroup]
    span: Span


@dataclass
class Block(Stmt):
    stmts: list[Stmt]
    span: Span


# ---------------------------------------------------------------- effect level


@dataclass
class Annotation:
    type_name: str
    name: str
    value: object
    span: Span
    value_span: Span


@dataclass
class Field:
    type_name: str
    name: str
    semantic: str | None
    span: Span
    semantic_span: Span | None = None
    array_size: Expr | None = None


@dataclass
class StructDef:
    name: str
    fields: list[Field]
    span: Span


@dataclass
class FuncParam:
    qualifiers: list[str]
    type_name: str
    name: str
    semantic: str | None
    default: Expr | None
    span: Span
    semantic_span: Span | None = None
    array_size: Expr | None = None


@dataclass
class FunctionDef:
    storage: list[str]
    return_type: str
    name: str
    params: list[FuncParam]
    semantic: str | None
    body: Block
    span: Span
    semantic_span: Span | None = None


@dataclass
class SamplerBlock(Expr):
    """`sampler_state { ... }` as an initializer or a state value."""

    states: list[StateAssign]
    span: Span


@dataclass
class Binding:
    """`: register(c4)` (`kind` "register", `value` "c4", `profile` for `register(vs, c4)`) or
    `: packoffset(c0.y)` (`kind` "packoffset")."""

    kind: str
    value: str
    span: Span
    profile: str | None = None


@dataclass
class GlobalDecl:
    storage: list[str]
    type_name: str
    name: str
    semantic: str | None
    annotations: list[Annotation]
    init: Expr | None
    span: Span
    type_span: Span
    array_size: Expr | None = None
    bindings: list[Binding] = field(default_factory=list)


@dataclass
class AsmBlock(Expr):
    """`asm { ... }`: a shader in D3D9 assembly, kept as the text between the braces. `body_span` is where
    that text starts (the character after `{`)."""

    text: str
    span: Span
    body_span: Span

# State values.


class StateValueExpr:
    span: Span


@dataclass
class SVTerms(StateValueExpr):
    """Names and numbers joined by `|`: `Texture | AlphaReplicate`, `Linear`, `0xdd333333`, `-1.5`."""

    terms: list[Name | Number]
    span: Span


@dataclass
class SVParam(StateValueExpr):
    """`<name>` or `(name)`."""

    name: str
    span: Span


@dataclass
class SVNull(StateValueExpr):
    span: Span


@dataclass
class SVCompile(StateValueExpr):
    profile: str
    entry: str
    args: list[Expr]
    span: Span
    profile_span: Span
    entry_span: Span


@dataclass
class SVElement(StateValueExpr):
    """`(name[index])`, `<name[index]>` or `name[index]`: an element of a shader array."""

    name: str
    index: Expr
    span: Span


@dataclass
class SVList(StateValueExpr):
    items: list[Expr]
    span: Span


@dataclass
class SVConstruct(StateValueExpr):
    type_name: str
    args: list[Expr]
    span: Span


@dataclass
class SVSampler(StateValueExpr):
    block: SamplerBlock
    span: Span


@dataclass
class StateAssign:
    name: str
    index: int | None
    value: StateValueExpr
    span: Span
    index_span: Span | None = None


@dataclass
class PassDef:
    name: str | None
    annotations: list[Annotation]
    states: list[StateAssign]
    span: Span


@dataclass
class TechniqueDef:
    name: str | None
    annotations: list[Annotation]
    passes: list[PassDef]
    span: Span


@dataclass
class EffectFile:
    """Everything at the top level, in file order."""

    items: list[StructDef | FunctionDef | GlobalDecl | TechniqueDef] = field(default_factory=list)
