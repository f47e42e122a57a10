"""HLSL expressions -> IR expressions: literals, names, members and swizzles, indexing, constructors, casts,
operators and `?:`, type-checked with HLSL's conversions; also constant evaluation for initializers."""

from __future__ import annotations

from abc import ABC, abstractmethod

from ...diagnostics import EffectError, Span, suggest
from ...ir import nodes as ir
from ...ir.nodes import Const, Expr, Ref, Select, Var
from ...ir.types import BOOL, FLOAT, INT, SAMPLER2D, Type, array, vec
from . import ast
from .context import InlineFrame, LowererBase, Scope
from .conversions import arithmetic_base, binary, cast, check_numeric, coerce, convert, match_shapes, unary, with_base
from .structs import HType, StructType, StructVal, StructVar, Value, stored_value, struct_field, zero_value
from .swizzles import matrix_elements, swizzle, swizzle_components


class ExpressionLowerer(LowererBase, ABC):
    """The expression layer of the lowerer; calls are left to `CallLowerer`, which may inline a whole body."""

    @abstractmethod
    def _call(self, node: ast.CallExpr, scope: Scope, ctx: InlineFrame | None) -> Value | None: ...

    def constant(self, node: ast.Expr, t: Type | None, what: str) -> Const:
        """Evaluate an initializer: numbers, `{...}` lists, constructors, simple arithmetic."""
        if isinstance(node, (ast.SVCompile, ast.AsmBlock)):
            raise EffectError("a shader is a value only of a VertexShader or PixelShader variable", node.span)
        if isinstance(node, ast.InitList):
            values = tuple(v for item in node.items for v in self.constant(item, None, what).value)
            if t is None:
                return Const(Type("float", (len(values),)) if len(values) > 1 else FLOAT, values)
            if len(values) == 1:
                values *= t.size  # one value fills the type
            elif len(values) != t.size:
                raise EffectError(f"{what} has {len(values)} values; {t} needs {t.size}", node.span)
            return Const(t, tuple(float(v) for v in values))
        value = self.value(node, Scope(), None)
        if not isinstance(value, Const):
            raise EffectError(f"{what} is not a constant", node.span)
        if t is None:
            return value
        if value.type.size == t.size and value.type.shape != t.shape and value.type.shape != ():
            return Const(t, tuple(float(v) for v in value.value))  # float4x4 M = float4x4(...) flattened
        result = coerce(value, t, node.span, self.diagnostics, what)
        assert isinstance(result, Const)
        return result

    def _need(self, value: Value | None, span: Span) -> Value:
        if value is None:
            raise EffectError("a void function has no value", span)
        return value

    def value(self, node: ast.Expr, scope: Scope, ctx: InlineFrame | None) -> Expr:
        """A non-struct, non-array value."""
        v = self.storage_value(node, scope, ctx)
        if v.type.is_array:
            raise EffectError(f"the array {v.type} cannot be used as a whole here; index it (A[i])", node.span)
        return v

    def storage_value(self, node: ast.Expr, scope: Scope, ctx: InlineFrame | None) -> Expr:
        """A non-struct value, arrays included (what an index, a copy or an array argument takes)."""
        v = self._need(self.expr(node, scope, ctx), node.span)
        if isinstance(v, StructVal):
            raise EffectError(f"a {v.stype.name} struct cannot be used here", node.span)
        return v

    def sized(self, t: HType, size: ast.Expr | None, span: Span) -> HType:
        """`t`, or an array of `t` when the declaration gives a size (`float4 C[4]`)."""
        if size is None:
            return t
        if isinstance(t, StructType) or t.is_sampler or t.is_array:
            raise EffectError(f"arrays of {'samplers' if isinstance(t, Type) and t.is_sampler else t} are "
                              "not supported", span)
        return array(t, self.array_length(size))

    def array_length(self, size: ast.Expr) -> int:
        """The length a declaration's `[size]` gives: a constant whole number, at least 1."""
        n = self.value(size, Scope(), None)
        if not isinstance(n, Const) or n.type.shape != () or n.value[0] != int(n.value[0]) or n.value[0] < 1:
            raise EffectError("an array size must be a constant whole number of at least 1", size.span)
        return int(n.value[0])

    def _element(self, base: Expr, node: ast.IndexExpr, scope: Scope, ctx: InlineFrame | None) -> Expr:
        """`A[i]` for an array value: a constant element, or an ArrayIndex (a float index truncates, as an
        HLSL conversion to int does; a run-time index out of range reads the nearest element)."""
        t = base.type
        index = self.array_index(node.index, t, scope, ctx)
        if isinstance(index, Const):
            k, size = int(index.value[0]), t.element.size
            if isinstance(base, Const):
                return Const(t.element, base.value[k * size : (k + 1) * size])
        if isinstance(base, Const):
            name = node.base.name if isinstance(node.base, ast.Name) else "array"
            base = Ref(self._builder(node.span).constant_array(base, name, node.span))
        if not isinstance(base, Ref):  # pragma: no cover - arrays are only ever named
            raise EffectError("only a named array can be indexed", node.span)
        return ir.ArrayIndex(base.var, index)

    def array_index(self, node: ast.Expr, t: Type, scope: Scope, ctx: InlineFrame | None) -> Expr:
        """The int index of an element of array type `t`; a constant one is checked against the length."""
        index = self.value(node, scope, ctx)
        if index.type.shape != () or index.type.is_sampler:
            raise EffectError(f"an array index must be a scalar, got {index.type}", node.span)
        index = convert(index, INT)
        if isinstance(index, Const) and not 0 <= index.value[0] < (t.length or 0):
            raise EffectError(f"index {int(index.value[0])} is out of range for {t} (0..{(t.length or 0) - 1})",
                              node.span)
        return index

    def expr(self, node: ast.Expr, scope: Scope, ctx: InlineFrame | None) -> Value | None:
        if isinstance(node, ast.Number):
            return Const(INT if node.is_int else FLOAT, (node.value,))
        if isinstance(node, ast.BoolLit):
            return Const(BOOL, (1.0 if node.value else 0.0,))
        if isinstance(node, ast.StringLit):
            raise EffectError("a string is not a value here", node.span)
        if isinstance(node, ast.Name):
            return self._name(node, scope)
        if isinstance(node, ast.Member):
            return self._member(node, scope, ctx)
        if isinstance(node, ast.IndexExpr):
            base = self.storage_value(node.base, scope, ctx)
            t = base.type
            if t.is_array:
                return self._element(base, node, scope, ctx)
            if not (t.is_matrix or t.is_vector):
                raise EffectError(f"{t} cannot be indexed", node.span)
            index = self.value(node.index, scope, ctx)
            if not isinstance(index, Const):
                return self._run_time_component(base, index, node.index.span)
            if t.is_matrix:
                i = self._const_index(node.index, t.rows, str(t))
                row = vec(t.cols, t.base)
                if isinstance(base, Const):
                    return Const(row, base.value[i * t.cols : (i + 1) * t.cols])
                return ir.Index(base, i, row)
            i = self._const_index(node.index, t.size, str(t))
            return swizzle(base, (i,))
        if isinstance(node, ast.CallExpr):
            return self._call(node, scope, ctx)
        if isinstance(node, ast.ConstructExpr):
            t = self._value_type(node.type_name, node.span)
            args = [self.value(a, scope, ctx) for a in node.args]
            return self._construct(t, args, node.span, f"{t} constructor")
        if isinstance(node, ast.CastExpr):
            t = self.env.resolve_type(node.type_name, node.span)
            if isinstance(t, StructType):
                return zero_value(t)
            assert t is not None
            return cast(self.value(node.operand, scope, ctx), t, node.span)
        if isinstance(node, ast.UnaryExpr):
            return unary(node.op, self.value(node.operand, scope, ctx), node.span)
        if isinstance(node, ast.BinaryExpr):
            left = self.value(node.left, scope, ctx)
            right = self.value(node.right, scope, ctx)
            return binary(node.op, left, right, node.span, self.diagnostics)
        if isinstance(node, ast.TernaryExpr):
            return self._ternary(node, scope, ctx)
        if isinstance(node, ast.InitList):
            raise EffectError("an initializer list '{...}' is only allowed in a declaration", node.span)
        raise EffectError(f"unsupported expression {type(node).__name__}", node.span)  # pragma: no cover

    def _value_type(self, name: str, span: Span) -> Type:
        t = self.env.resolve_type(name, span)
        if not isinstance(t, Type) or t.is_sampler:
            raise EffectError(f"'{name}' cannot be constructed", span)
        return t

    def _name(self, node: ast.Name, scope: Scope) -> Value:
        bound = scope.lookup(node.name)
        if isinstance(bound, Var) and self.b is not None and (known := self.b.known_value(bound)) is not None:
            return known
        if isinstance(bound, (Var, StructVar)):
            return stored_value(bound)
        if bound is not None:
            return bound
        env = self.env
        if self.b is not None and (node.name in self.b.statics or node.name in env.static_exprs):
            local = self.static_local(node.name, node.span)
            known = self.b.known_value(local)
            return known if known is not None else Ref(local)
        if node.name in env.statics:
            return env.statics[node.name]
        if node.name in env.parameters:
            if self.b is None:
                raise EffectError(f"'{node.name}' is a parameter, not a constant", node.span)
            return Ref(self.b.uniform(env.parameters[node.name]))
        if node.name in env.samplers:
            if self.b is None:
                raise EffectError(f"'{node.name}' is a sampler, not a constant", node.span)
            t = env.sampler_types.get(node.name, SAMPLER2D)
            return Ref(self.b.sampler(node.name, node.span, t))
        if node.name in env.textures:
            raise EffectError(f"'{node.name}' is a texture; read it through a sampler with tex2D", node.span)
        if node.name in env.functions:
            raise EffectError(f"'{node.name}' is a function; call it with ()", node.span)
        choices = [*scope.visible(), *env.statics, *env.parameters, *env.samplers]
        raise EffectError(f"undefined identifier '{node.name}'" + suggest(node.name, choices), node.span)

    def static_local(self, name: str, span: Span) -> Var:
        """The program's own copy of a `static` global (one it writes, or whose initializer is computed),
        filled at the start of the program with the global's initial value."""
        b = self._builder(span)
        if name not in b.statics:
            if name in self.env.static_exprs:
                t, init = self.env.static_exprs[name]
            else:
                t, init = self.env.statics[name].type, None
            local = b.var(name, t, ir.LOCAL, span)
            with b.nested() as body:
                value = self.env.statics[name] if init is None else self.storage_value(init, Scope(), None)
                if t.is_array:
                    self._store_array(local, value, span)
                else:
                    value = coerce(value, t, span, self.diagnostics, f"the initializer of '{name}'")
                    b.emit(ir.Assign(local, value, None, span))
            b.program.body[0:0] = body
            if len(body) == 1 and isinstance(value, Const) and not t.is_array:
                b.known[id(local)] = value
            b.statics[name] = local
        return b.statics[name]

    def _store_array(self, local: Var, value: Expr, span: Span) -> None:
        size = local.type.element.size
        if not isinstance(value, Const) or value.type != local.type:
            raise EffectError(f"the initializer of static array '{local.name}' must be a constant", span)
        for k in range(local.type.length or 0):
            self._builder(span).emit(ir.Assign(local, Const(local.type.element, value.value[k * size:(k + 1) * size]),
                                               None, span, Const(INT, (float(k),))))

    def _member(self, node: ast.Member, scope: Scope, ctx: InlineFrame | None) -> Value:
        base = self._need(self.expr(node.base, scope, ctx), node.base.span)
        if isinstance(base, StructVal):
            return struct_field(base.stype, base.fields, node.name, node.name_span)
        t = base.type
        check_numeric(base, node.span, "a swizzle")
        if t.is_matrix:
            elems = matrix_elements(node.name, t, node.name_span)
            parts: list[Expr] = [swizzle(ir.Index(base, r, vec(t.cols, t.base)), (c,)) for r, c in elems]
            return (
                parts[0]
                if len(parts) == 1
                else self._construct(vec(len(parts), t.base), parts, node.span, "matrix swizzle")
            )
        comps = swizzle_components(node.name, t.size, t, node.name_span)
        return swizzle(base, comps)

    def _run_time_component(self, base: Expr, index: Expr, span: Span) -> Expr:
        """`v[i]` or `M[i]` with a run-time `i`: a chain of selects, the last component (or row) for any index
        past the end and the first for a negative one, as an array read clamps."""
        t = base.type
        if index.type.shape != () or index.type.is_sampler:
            raise EffectError(f"an index must be a scalar, got {index.type}", span)
        i = convert(index, INT)
        count = t.rows if t.is_matrix else t.size
        parts: list[Expr] = ([ir.Index(base, k, vec(t.cols, t.base)) for k in range(count)] if t.is_matrix
                             else [swizzle(base, (k,)) for k in range(count)])
        result = parts[-1]
        for k in range(count - 2, -1, -1):
            result = Select(binary("<=", i, Const(INT, (float(k),)), span, self.diagnostics), parts[k], result)
        return result

    def _const_index(self, node: ast.Expr, size: int, what: str) -> int:
        value = self.value(node, Scope(), None)
        if (
            not isinstance(value, Const)
            or value.type.shape != ()
            or value.type.base == "float"
            and value.value[0] != int(value.value[0])
        ):
            raise EffectError("an index must be a constant whole number", node.span)
        i = int(value.value[0])
        if not 0 <= i < size:
            raise EffectError(f"index {i} is out of range for {what} (0..{size - 1})", node.span)
        return i

    def _construct(self, t: Type, args: list[Expr], span: Span, what: str) -> Expr:
        for i, a in enumerate(args):
            check_numeric(a, span, f"argument {i + 1} of the {what}")
        if len(args) == 1 and args[0].type.shape == ():
            return convert(args[0], t)
        count = sum(a.type.size for a in args)
        if count != t.size:
            raise EffectError(f"{what} needs {t.size} components, got {count}", span)
        if len(args) == 1 and args[0].type.shape == t.shape:
            return with_base(args[0], t.base)
        args = [with_base(a, t.base) for a in args]
        if all(isinstance(a, Const) for a in args):
            return Const(t, tuple(v for a in args for v in a.value))  # type: ignore[union-attr]
        return ir.Construct(t, tuple(args))

    def _ternary(self, node: ast.TernaryExpr, scope: Scope, ctx: InlineFrame | None) -> Expr:
        cond = with_base(self.value(node.cond, scope, ctx), "bool")
        a = self.value(node.if_true, scope, ctx)
        b = self.value(node.if_false, scope, ctx)
        base = "bool" if a.type.base == b.type.base == "bool" else arithmetic_base(a.type, b.type)
        a, b = match_shapes(
            [with_base(a, base), with_base(b, base)], node.span, self.diagnostics, "'?:'", broadcast=True
        )
        if cond.type.shape != ():
            if a.type.shape == ():
                a, b = convert(a, Type(base, cond.type.shape)), convert(b, Type(base, cond.type.shape))
            elif a.type.shape != cond.type.shape:
                raise EffectError(
                    f"the condition of '?:' is {cond.type} but its values are {a.type}", node.cond.span
                )
        if isinstance(cond, Const) and cond.type.shape == ():
            return a if cond.value[0] else b
        return Select(cond, a, b)
