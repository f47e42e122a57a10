"""IR validation: every program any producer builds (front end, ffp lowering) goes through here, so the back
ends can trust the types, the variables and the links between the stages of a pass.

The checks recompute each expression's type from its operands and compare it with the type it carries.
A failure is an EffectError: with a span when the IR knows where the construct came from.
"""

from __future__ import annotations

from ..diagnostics import EffectError, Span
from . import nodes as ir
from .module import Pass
from .types import BOOL, FLOAT, INT, Type, mat, vec

# Fragment inputs that need no vertex output: defaults exist (COLOR0 diffuse, COLOR1 specular) or the
# rasterizer supplies them.
FRAGMENT_DEFAULT_INPUTS = ("COLOR0", "COLOR1", "VPOS0", "VFACE0")


def _declarations(program: ir.Program) -> tuple[tuple[str, list[ir.Var]], ...]:
    """Each variable list of `program` with the kind its members must have."""
    return (
        (ir.INPUT, program.inputs),
        (ir.OUTPUT, program.outputs),
        (ir.UNIFORM, program.uniforms),
        (ir.SAMPLER, program.samplers),
        (ir.LOCAL, program.locals),
    )


class _Checker:
    def __init__(self, program: ir.Program):
        self.program = program
        self.declared = {id(v) for _kind, vars_ in _declarations(program) for v in vars_}
        self.span: Span | None = program.span

    def fail(self, message: str) -> EffectError:
        return EffectError(
            f"invalid IR in {self.program.stage} program '{self.program.name}': {message}", self.span
        )

    # ---- statements

    def body(self, stmts: list[ir.Stmt]) -> None:
        for s in stmts:
            if s.span is not None:
                self.span = s.span
            if isinstance(s, ir.Assign):
                self.assign(s)
            elif isinstance(s, ir.If):
                self.condition(s.cond, "if condition")
                self.body(s.then_body)
                self.body(s.else_body)
            elif isinstance(s, ir.Discard):
                if self.program.stage != ir.FRAGMENT:
                    raise self.fail("discard outside a fragment program")
                self.condition(s.cond, "discard condition")
            elif isinstance(s, ir.Comment):
                pass
            else:
                raise self.fail(f"unknown statement {type(s).__name__}")

    def condition(self, e: ir.Expr, what: str) -> None:
        if self.expr(e) != BOOL:
            raise self.fail(f"{what} must be a scalar bool, got {e.type}")

    def assign(self, s: ir.Assign) -> None:
        self.var(s.target)
        if s.target.kind in (ir.INPUT, ir.UNIFORM, ir.SAMPLER):
            raise self.fail(f"assignment to {s.target.kind} '{s.target.name}'")
        value = self.expr(s.value)
        t = s.target.type
        if s.index is not None:
            if not t.is_array:
                raise self.fail(f"element assignment to '{s.target.name}', which is a {t}, not an array")
            self.array_index(s.index, s.target)
            t = t.element
        elif t.is_array:
            raise self.fail(f"assignment to the whole array '{s.target.name}' ({t})")
        if s.mask is None:
            want = t
        else:
            if not t.is_vector and t.shape != ():
                raise self.fail(f"write mask on {t} '{s.target.name}'")
            if not s.mask or len(set(s.mask)) != len(s.mask) or max(s.mask) >= t.size or min(s.mask) < 0:
                raise self.fail(f"bad write mask {s.mask} for {t} '{s.target.name}'")
            want = vec(len(s.mask), t.base)
        if value != want:
            raise self.fail(f"'{s.target.name}' ({want}) is assigned a {value}")

    # ---- expressions

    def var(self, v: ir.Var) -> None:
        if id(v) not in self.declared:
            raise self.fail(f"variable '{v.name}' is not declared in the program")

    def expr(self, e: ir.Expr) -> Type:
        t = self._expr(e)
        if t != e.type:
            raise self.fail(f"{type(e).__name__} claims type {e.type} but computes {t}")
        return t

    def _expr(self, e: ir.Expr) -> Type:
        if isinstance(e, ir.Const):
            if len(e.value) != e.type.size or e.type.is_sampler:
                raise self.fail(f"constant of {e.type} has {len(e.value)} values")
            return e.type
        if isinstance(e, ir.Ref):
            self.var(e.var)
            if e.var.type.is_array:
                raise self.fail(f"the array '{e.var.name}' ({e.var.type}) is read whole; read an element")
            return e.var.type
        if isinstance(e, ir.ArrayIndex):
            self.var(e.array)
            if not e.array.type.is_array:
                raise self.fail(f"'{e.array.name}' ({e.array.type}) is indexed as an array")
            self.array_index(e.index, e.array)
            return e.array.type.element
        if isinstance(e, ir.Swizzle):
            base = self.expr(e.base)
            if not (base.is_vector or base.shape == ()) or base.is_sampler:
                raise self.fail(f"swizzle of {base}")
            if not 1 <= len(e.comps) <= 4 or any(not 0 <= c < base.size for c in e.comps):
                raise self.fail(f"swizzle {e.comps} out of range for {base}")
            return vec(len(e.comps), base.base)
        if isinstance(e, ir.Index):
            base = self.expr(e.base)
            if base.is_matrix:
                if not 0 <= e.index < base.rows:
                    raise self.fail(f"row {e.index} out of range for {base}")
                return vec(base.cols, base.base)
            if base.is_vector:
                if not 0 <= e.index < base.size:
                    raise self.fail(f"component {e.index} out of range for {base}")
                return Type(base.base)
            raise self.fail(f"index into {base}")
        if isinstance(e, ir.Unary):
            t = self.expr(e.operand)
            self.numeric(t, f"'{e.op}'")
            if e.op == "!":
                if t.base != "bool":
                    raise self.fail(f"'!' of {t}")
                return t
            if e.op != "-" or t.base == "bool":
                raise self.fail(f"unary '{e.op}' of {t}")
            return t
        if isinstance(e, ir.Binary):
            return self.binary(e)
        if isinstance(e, ir.Call):
            return self.call(e)
        if isinstance(e, ir.Construct):
            count = 0
            for a in e.args:
                at = self.expr(a)
                self.numeric(at, "constructor argument")
                count += at.size
            if count != e.type.size and not (len(e.args) == 1 and e.args[0].type.shape == ()):
                raise self.fail(f"{e.type} constructor with {count} components")
            return e.type
        if isinstance(e, ir.Convert):
            src = self.expr(e.operand)
            self.numeric(src, "Convert")
            dst = e.type
            if not ir.reshape_allowed(src, dst) or dst.is_sampler:
                raise self.fail(f"Convert from {src} to {dst}")
            return dst
        if isinstance(e, ir.Select):
            cond = self.expr(e.cond)
            a, b = self.expr(e.if_true), self.expr(e.if_false)
            if a != b:
                raise self.fail(f"'?:' branches differ: {a} and {b}")
            if cond.base != "bool" or (cond.shape != () and cond.shape != a.shape):
                raise self.fail(f"'?:' condition {cond} for values {a}")
            return a
        if isinstance(e, ir.Sample):
            if e.sampler.kind != ir.SAMPLER or id(e.sampler) not in self.declared:
                raise self.fail(f"sample through '{e.sampler.name}', which is not a declared sampler")
            coord = self.expr(e.coord)
            if e.mode not in ir.SAMPLE_MODES:
                raise self.fail(f"unknown sample mode '{e.mode}'")
            if e.sampler.type.base not in ("sampler", "samplerCUBE", "sampler3D"):
                raise self.fail(f"sample through '{e.sampler.name}', a {e.sampler.type}, which no back end reads")
            want = vec(2 if e.sampler.type.base == "sampler" else 3) if e.mode == "plain" else vec(4)
            if coord != want:
                raise self.fail(f"sample ({e.mode}) coordinate must be {want}, got {coord}")
            return vec(4)
        raise self.fail(f"unknown expression {type(e).__name__}")

    def array_index(self, index: ir.Expr, array: ir.Var) -> None:
        if self.expr(index) != INT:
            raise self.fail(f"the index of '{array.name}' must be a scalar int, got {index.type}")

    def numeric(self, t: Type, what: str) -> None:
        if t.is_sampler:
            raise self.fail(f"{what} of a sampler")

    def binary(self, e: ir.Binary) -> Type:
        a, b = self.expr(e.left), self.expr(e.right)
        self.numeric(a, f"'{e.op}'")
        self.numeric(b, f"'{e.op}'")
        if e.op not in ir.BINARY_OPS:
            raise self.fail(f"unknown operator '{e.op}'")
        if a.base != b.base:
            raise self.fail(f"'{e.op}' of {a} and {b} (bases differ)")
        if a.shape != b.shape and a.shape != () and b.shape != ():
            raise self.fail(f"'{e.op}' of {a} and {b} (shapes differ)")
        shape = a.shape or b.shape
        if e.op in ("&&", "||"):
            if a.base != "bool":
                raise self.fail(f"'{e.op}' of {a}")
            return Type("bool", shape)
        if e.op in ir.COMPARISONS:
            return Type("bool", shape)
        if a.base == "bool":
            raise self.fail(f"arithmetic '{e.op}' on bool")
        return Type(a.base, shape)

    def call(self, e: ir.Call) -> Type:
        if e.func not in ir.INTRINSICS:
            raise self.fail(f"unknown intrinsic '{e.func}'")
        if e.func in ir.DERIVATIVES and self.program.stage != ir.FRAGMENT:
            raise self.fail(f"'{e.func}' outside a fragment program")
        ts = [self.expr(a) for a in e.args]
        for t in ts:
            self.numeric(t, f"'{e.func}'")
        n = len(ts)
        f = e.func

        def arity(k: int) -> None:
            if n != k:
                raise self.fail(f"'{f}' with {n} arguments")

        def same_shape() -> Type:
            shapes = {t.shape for t in ts if t.shape != ()}
            if len(shapes) > 1:
                raise self.fail(f"'{f}' arguments of different shapes: {', '.join(map(str, ts))}")
            shape = shapes.pop() if shapes else ()
            if len(shape) == 2:
                raise self.fail(f"'{f}' of a matrix")
            return Type("float", shape)

        if f in ir.UNARY_COMPONENTWISE:
            arity(1)
            return same_shape()
        if f in ir.COMPONENTWISE:
            arity(ir.COMPONENTWISE[f])
            return same_shape()
        if f in ("dot", "distance"):
            arity(2)
            same_shape()
            return FLOAT
        if f == "length":
            arity(1)
            return FLOAT
        if f in ("cross", "reflect"):
            arity(2)
            t = same_shape()
            if f == "cross" and t != vec(3):
                raise self.fail(f"cross of {ts[0]} and {ts[1]}")
            return t
        if f in ("any", "all"):
            arity(1)
            return BOOL
        if f == "transpose":
            arity(1)
            if not ts[0].is_matrix:
                raise self.fail(f"transpose of {ts[0]}")
            return mat(ts[0].cols, ts[0].rows)
        if f == "mul":
            arity(2)
            a, b = ts
            if a.is_vector and b.is_matrix and a.size == b.rows:
                return vec(b.cols)
            if a.is_matrix and b.is_vector and a.cols == b.size:
                return vec(a.rows)
            if a.is_matrix and b.is_matrix and a.cols == b.rows:
                return mat(a.rows, b.cols)
            if a.shape == () or b.shape == ():
                return Type("float", a.shape or b.shape)
            raise self.fail(f"mul of {a} and {b}")
        raise self.fail(f"no type rule for '{f}'")  # pragma: no cover - every INTRINSICS entry is handled


def validate_program(program: ir.Program) -> None:
    """Check types and declarations throughout `program`; raise EffectError on the first problem."""
    checker = _Checker(program)
    names: set[str] = set()
    for _kind, vars_ in _declarations(program):
        for v in vars_:
            if v.name in names and v.kind in (ir.LOCAL, ir.INPUT, ir.OUTPUT):
                raise checker.fail(f"two variables are named '{v.name}'")
            names.add(v.name)
    for kind, vars_ in _declarations(program):
        for v in vars_:
            if v.kind != kind:
                raise checker.fail(f"'{v.name}' is listed as {kind} but is {v.kind}")
            if kind in (ir.INPUT, ir.OUTPUT) and not v.semantic:
                raise checker.fail(f"{kind} '{v.name}' has no semantic")
            if v.type.is_array and kind not in (ir.UNIFORM, ir.LOCAL):
                raise checker.fail(f"{kind} '{v.name}' is an array ({v.type}); only uniforms and locals may be")
    for vars_ in (program.inputs, program.outputs):
        sems = [v.semantic for v in vars_]
        if len(set(sems)) != len(sems):
            raise checker.fail("a semantic is used twice")
    if program.stage == ir.VERTEX and program.output("POSITION0") is None:
        raise EffectError(f"vertex program '{program.name}' does not output POSITION0", program.span)
    if program.stage in (ir.FRAGMENT, ir.TEXTURE) and program.output("COLOR0") is None:
        raise EffectError(f"{program.stage} program '{program.name}' does not output COLOR0", program.span)
    checker.body(program.body)


def validate_pass(pass_: Pass) -> None:
    """Validate the pass's programs and that the vertex program writes every input the fragment program
    reads (COLOR0/COLOR1 have defaults)."""
    for program in (pass_.vertex, pass_.fragment):
        if program is not None:
            validate_program(program)
    if pass_.vertex is None or pass_.fragment is None:
        return
    produced = {v.semantic for v in pass_.vertex.outputs}
    for v in pass_.fragment.inputs:
        if v.semantic in FRAGMENT_DEFAULT_INPUTS or v.semantic in produced:
            continue
        have = ", ".join(sorted(s for s in produced if s)) or "nothing"
        raise EffectError(
            f"pass '{pass_.name}': the pixel shader reads {v.semantic}, which the vertex shader "
            f"'{pass_.vertex.name}' does not write (it writes {have})",
            pass_.span,
        )
