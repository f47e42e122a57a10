"""Where values are stored: assignment targets (a variable with an optional write mask, or a struct's
storage), reading them back for compound assignment and inout arguments, and type-checked stores."""

from __future__ import annotations

from dataclasses import dataclass

from ...diagnostics import EffectError, Span, suggest
from ...ir.nodes import LOCAL, OUTPUT, ArrayIndex, Assign, Const, Expr, Ref, Var
from ...ir.types import INT, Type, vec
from . import ast
from .context import Scope
from .conversions import coerce
from .expressions import ExpressionLowerer
from .structs import StructVal, StructVar, Value, stored_value, struct_field
from .swizzles import swizzle, swizzle_components


@dataclass
class LTarget:
    """A variable being assigned, through `mask` (component indices) when only some components are written;
    with `index`, element `index` of an array variable."""

    var: Var
    mask: tuple[int, ...] | None
    index: Expr | None = None

    @property
    def type(self) -> Type:
        """The type written through: the element's when an array element is assigned."""
        return self.var.type.element if self.index is not None else self.var.type


def elements(value: Expr) -> list[Expr]:
    """Each element of an array value (a constant, or a named array), in order."""
    t = value.type
    size = t.element.size
    if isinstance(value, Const):
        return [Const(t.element, value.value[k * size : (k + 1) * size]) for k in range(t.length or 0)]
    assert isinstance(value, Ref)
    return [ArrayIndex(value.var, Const(INT, (float(k),))) for k in range(t.length or 0)]


class AssignmentLowerer(ExpressionLowerer):
    """The storage layer of the lowerer: l-values and stores."""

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
        if storage.type.is_array:  # an array is copied element by element
            if value.type != storage.type:
                raise EffectError(f"cannot convert {value.type} to {storage.type} ({what})", span)
            for k, element in enumerate(elements(value)):
                b.emit(Assign(storage, element, None, span, Const(INT, (float(k),))))
            return
        b.emit(Assign(storage, coerce(value, storage.type, span, self.diagnostics, what), None, span))

    def _lvalue(self, node: ast.Expr, scope: Scope) -> LTarget | StructVar:
        if isinstance(node, ast.Name):
            bound = scope.lookup(node.name)
            if isinstance(bound, StructVar):
                return bound
            if isinstance(bound, Var) and bound.kind in (LOCAL, OUTPUT):
                if self.b is not None and id(bound) in self.b.consts:
                    raise EffectError(f"cannot assign to const '{node.name}'", node.span)
                return LTarget(bound, None)
            env = self.env
            if bound is None and node.name not in env.static_consts and (
                    node.name in env.statics or node.name in env.static_exprs):
                return LTarget(self.static_local(node.name, node.span), None)  # a static global the program writes
            if bound is None and node.name not in self.env.global_names():
                raise EffectError(
                    f"undefined identifier '{node.name}'" + suggest(node.name, scope.visible()), node.span
                )
            what = "uniform parameter" if node.name in self.env.parameters else "constant"
            raise EffectError(f"cannot assign to {what} '{node.name}'", node.span)
        if isinstance(node, ast.Member):
            base = self._lvalue(node.base, scope)
            if isinstance(base, StructVar):
                sub = struct_field(base.stype, base.fields, node.name, node.name_span)
                return sub if isinstance(sub, StructVar) else LTarget(sub, None)
            t = base.type
            if t.is_matrix:
                raise EffectError("assigning to matrix elements is not supported", node.name_span)
            if t.is_array:
                raise EffectError(f"the array {t} has no components; index it first (A[i].{node.name})",
                                  node.name_span)
            size = len(base.mask) if base.mask is not None else t.size
            comps = swizzle_components(node.name, size, vec(size, t.base), node.name_span)
            if len(set(comps)) != len(comps):
                raise EffectError(
                    f"swizzle '.{node.name}' names a component twice; it cannot be assigned", node.name_span
                )
            mask = tuple(base.mask[c] for c in comps) if base.mask is not None else comps
            return LTarget(base.var, mask, base.index)
        if isinstance(node, ast.IndexExpr):
            base = self._lvalue(node.base, scope)
            if isinstance(base, StructVar):
                raise EffectError("a struct cannot be indexed", node.span)
            t = base.type
            if t.is_array:
                return LTarget(base.var, None, self.array_index(node.index, t, scope, None))
            if t.is_matrix:
                raise EffectError("assigning to a matrix row is not supported", node.span)
            size = len(base.mask) if base.mask is not None else t.size
            i = self._const_index(node.index, size, str(t))
            mask = (base.mask[i],) if base.mask is not None else (i,)
            return LTarget(base.var, mask, base.index)
        raise EffectError("cannot assign to this expression", node.span)

    def _read_target(self, target: LTarget | StructVar) -> Value:
        if isinstance(target, StructVar):
            return stored_value(target)
        known = self.b.known_value(target.var) if self.b is not None and target.index is None else None
        ref: Expr = known or (Ref(target.var) if target.index is None else ArrayIndex(target.var, target.index))
        return swizzle(ref, target.mask) if target.mask is not None else ref

    def _assign_target(self, target: LTarget | StructVar, value: Value, span: Span, what: str) -> None:
        if isinstance(target, StructVar):
            self._store(target, value, span, what)
            return
        var, mask = target.var, target.mask
        t = target.type
        whole = mask is None or t.shape == () or (mask == tuple(range(t.size)) and t.is_vector)
        if whole and target.index is None:
            self._store(var, value, span, what)  # the mask covers the whole variable
            return
        if isinstance(value, StructVal):
            raise EffectError(f"cannot convert {value.stype.name} to {t} ({what})", span)
        if whole:
            mask = None
            value = coerce(value, t, span, self.diagnostics, what)
        else:
            assert mask is not None
            value = coerce(value, vec(len(mask), t.base), span, self.diagnostics, what)
        self._builder(span).emit(Assign(var, value, mask, span, target.index))
