"""HLSL structs, flattened: the IR has no struct type, so a struct is stored as one variable per field and
its value is one expression per field."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TypeVar

from ...diagnostics import EffectError, Span, suggest
from ...ir.nodes import Const, Expr, Ref, Var
from ...ir.types import Type


@dataclass
class StructType:
    """A struct as declared: fields in order, each (name, type, semantic or None, span)."""

    name: str
    fields: list[tuple[str, Type | StructType, str | None, Span]]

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

_Field = TypeVar("_Field")


def stored_value(storage: Var | StructVar) -> Value:
    """What a storage holds now: a Ref to the variable, or a StructVal of Refs to its fields."""
    if isinstance(storage, StructVar):
        return StructVal(storage.stype, {k: stored_value(v) for k, v in storage.fields.items()})
    return Ref(storage)


def zero_value(t: HType) -> Value:
    if isinstance(t, StructType):
        return StructVal(t, {n: zero_value(ft) for n, ft, _s, _sp in t.fields})
    return Const(t, (0.0,) * t.size)


def struct_field(stype: StructType, fields: dict[str, _Field], name: str, span: Span) -> _Field:
    """Field `name` of a struct's storage or value; a misspelt name is an error that suggests the nearest."""
    if name not in fields:
        raise EffectError(f"'{stype.name}' has no field '{name}'" + suggest(name, fields), span)
    return fields[name]
