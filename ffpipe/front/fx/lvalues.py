"""Where values are stored: assignment targets (a variable with an optional write mask, or a struct's
storage), reading them back for compound assignment and inout arguments, and type-checked stores."""

from __future__ import annotations

from dataclasses import dataclass

from ...diagnostics import EffectError, Span, suggest
from ...ir.nodes import LOCAL, OUTPUT, Assign, Ref, Var
from ...ir.types import vec
from . import ast
from .context import Scope
from .conversions import coerce
from .expressions import ExpressionLowerer
from .structs import StructVal, StructVar, Value, stored_value, struct_field
from .swizzles import swizzle, swizzle_components


@dataclass
class LTarget:
    """A variable being assigned, through `mask` (component indices) when only some components are written."""

    var: Var
    mask: tuple[int, ...] | None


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
            t = base.var.type
            if t.is_matrix:
                raise EffectError("assigning to matrix elements is not supported", node.name_span)
            size = len(base.mask) if base.mask is not None else t.size
            comps = swizzle_components(node.name, size, vec(size, t.base), node.name_span)
            if len(set(comps)) != len(comps):
                raise EffectError(
                    f"swizzle '.{node.name}' names a component twice; it cannot be assigned", node.name_span
                )
            mask = tuple(base.mask[c] for c in comps) if base.mask is not None else comps
            return LTarget(base.var, mask)
        if isinstance(node, ast.IndexExpr):
            base = self._lvalue(node.base, scope)
            if isinstance(base, StructVar):
                raise EffectError("a struct cannot be indexed", node.span)
            t = base.var.type
            if t.is_matrix:
                raise EffectError("assigning to a matrix row is not supported", node.span)
            size = len(base.mask) if base.mask is not None else t.size
            i = self._const_index(node.index, size, str(t))
            mask = (base.mask[i],) if base.mask is not None else (i,)
            return LTarget(base.var, mask)
        raise EffectError("cannot assign to this expression", node.span)

    def _read_target(self, target: LTarget | StructVar) -> Value:
        if isinstance(target, StructVar):
            return stored_value(target)
        ref = Ref(target.var)
        return swizzle(ref, target.mask) if target.mask is not None else ref

    def _assign_target(self, target: LTarget | StructVar, value: Value, span: Span, what: str) -> None:
        if isinstance(target, StructVar):
            self._store(target, value, span, what)
            return
        var, mask = target.var, target.mask
        t = var.type
        if mask is None or t.shape == () or (mask == tuple(range(t.size)) and t.is_vector):
            self._store(var, value, span, what)  # the mask covers the whole variable
            return
        if isinstance(value, StructVal):
            raise EffectError(f"cannot convert {value.stype.name} to {t} ({what})", span)
        value = coerce(value, vec(len(mask), t.base), span, self.diagnostics, what)
        self._builder(span).emit(Assign(var, value, mask, span))
