"""A checked `Shader` -> one IR `Program` for one pass.

Registers become IR variables: temporaries `r<n>` (and ps_1_1..1_3's texture registers `t<n>`) are float4
locals, inputs and outputs are program inputs and outputs by canonical semantic, constant registers are the
`def` values or what the pass's `VertexShaderConstant[n]` / `PixelShaderConstant[n]` states feed them
(`constants.py`). Flow control is structured: `if` on a register becomes an IR `If`, `if b<n>`, `rep` and
`loop` are decided or unrolled at compile time from their constants (so `aL` is a number in each
iteration), a `break` under a dynamic condition sets a flag that guards the rest of the loop, and `call`
inlines the subroutine.

ps_1_x precision model: float32 arithmetic, and every value written to a register clamped to [-1, 1] (the
range D3D9 guarantees ps_1_x registers hold); constants are clamped to [-1, 1] when read.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager

from ...diagnostics import EffectError, Span
from ...ffp import build as b
from ...ffp.pixel.stages import bump_offset, bump_uniforms
from ...ffp.program_builder import ProgramBuilder, UniformValue
from ...ffp.read import PassStates
from ...ffp.samplers import STAGE_SAMPLER
from ...ffp.texcoord import coord_set, divisor_component, transform_count
from ...ir.nodes import (
    FRAGMENT,
    VERTEX,
    ArrayIndex,
    Assign,
    Comment,
    Const,
    Convert,
    Discard,
    Expr,
    If,
    Program,
    Sample,
    Select,
    Stmt,
    Unary,
    Var,
)
from ...ir.types import BOOL, FLOAT, FLOAT4, INT, Type, array, vec
from .assemble import IfBlock, Item, LoopBlock, Shader, read_swizzle, write_mask
from .constants import Registers
from .instructions import ARITH, COMPARISONS, FLOWCTL, INSTRUCTIONS, NOP, PHASE, SHIFTS, TEX, OpDef, pick
from .registers import DX8_INPUTS, fixed_output_semantic, spelled
from .syntax import Instruction, Operand, Register

BOOL4 = Type("bool", (4,))
# Statements an unrolled shader may grow to before ffpipe refuses it.
MAX_STATEMENTS = 20000
MAX_CALL_DEPTH = 8


class _Loop:
    """A loop being unrolled: `aL` of this iteration and the flag a conditional break sets."""

    def __init__(self, counter: int | None, depth: int):
        self.counter = counter
        self.flag: Var | None = None
        self.depth = depth  # dynamic ifs around the loop: a break under more of them is conditional


class Lowering:
    """Lowers one Shader for one pass. The instruction formulas call `src`, `texcoord`, `sample`, ..."""

    def __init__(self, shader: Shader, states: PassStates, constants: dict[str, UniformValue]):
        self.shader = shader
        self.profile = shader.profile
        self.registers = Registers(states, shader.stage)
        self.states = states
        self.diagnostics = states.diagnostics
        self.constants = constants
        self.f = ProgramBuilder(shader.name, self.constants, shader.stage, input_prefix="in_")
        self.out: list[Stmt] = []
        self.ins: Instruction | None = None
        self.comparison = ""
        self.loops: list[_Loop] = []
        self.pads: list[Expr] = []
        self.pad_spans: list[Span] = []
        self.statements = 0
        self.warned: set[tuple[str, int]] = set()
        self.array: Var | None = None
        self.written_outputs: set[str] = set()
        self.call_depth = 0
        self.dynamic = 0

    # ------------------------------------------------------------ the driver

    def run(self) -> Program:
        self.block(self.shader.body)
        if self.pads:
            raise EffectError("a texm3x2pad / texm3x3pad is not followed by the instruction that uses it",
                              self.pad_spans[0])
        if self.shader.stage == FRAGMENT and self.profile.pixel1:
            out = self.f.output("COLOR0", FLOAT4)
            self.out.append(Assign(out, b.ref(self.temp("r", 0))))
        self.f.body = self.out
        program = self.f.finish()
        program.span = self.shader.span
        self._check_outputs(program)
        return program

    def _check_outputs(self, program: Program) -> None:
        if program.stage == VERTEX and program.output("POSITION0") is None:
            raise EffectError("this vertex shader never writes its position "
                              f"({'o0 declared dcl_position' if self.profile.family == 'vs_3' else 'oPos'})",
                              self.shader.span)
        if program.stage == FRAGMENT and program.output("COLOR0") is None:
            raise EffectError("this pixel shader never writes oC0", self.shader.span)

    def emit(self, stmt: Stmt) -> None:
        self.statements += 1
        if self.statements > MAX_STATEMENTS:
            raise EffectError(f"the shader unrolls to more than {MAX_STATEMENTS} statements", self._span())
        self.out.append(stmt)

    @contextmanager
    def into(self, body: list[Stmt]) -> Iterator[None]:
        saved, self.out = self.out, body
        try:
            yield
        finally:
            self.out = saved

    def _span(self) -> Span | None:
        return self.ins.span if self.ins is not None else self.shader.span

    # ------------------------------------------------------------ structure

    def block(self, items: list[Item]) -> bool:
        """Lower `items`; True when a `break` ends this block for certain (the loop stops unrolling)."""
        k = 0
        while k < len(items):
            item = items[k]
            if isinstance(item, IfBlock):
                ended = self.if_block(item)
            elif isinstance(item, LoopBlock):
                self.loop_block(item)
                ended = False
            else:
                pair = items[k + 1] if k + 1 < len(items) else None
                if isinstance(pair, Instruction) and pair.coissue:
                    self.coissued(item, pair)
                    k += 2
                    continue
                ended = self.instruction(item)
            k += 1
            if ended:
                return True
            loop = self.loops[-1] if self.loops else None
            if loop is not None and loop.flag is not None and k < len(items) and self._flag_new(loop):
                guard = If(Unary("!", b.ref(loop.flag), BOOL), [], span=self._span())
                self.emit(guard)
                with self.into(guard.then_body):
                    return self.block(items[k:])
        return False

    def _flag_new(self, loop: _Loop) -> bool:
        """Whether the statements just lowered may have set the loop's break flag (and the rest is unguarded)."""
        return any(_sets(s, loop.flag) for s in self.out)

    def if_block(self, item: IfBlock) -> bool:
        ins = item.opening
        self.ins = ins
        static = self.static_condition(ins)
        if static is not None:
            return self.block(item.then_body if static else item.else_body)
        stmt = If(self.condition(ins), [], [], span=ins.span)
        self.emit(stmt)
        self.dynamic += 1
        try:
            with self.into(stmt.then_body):
                self.block(item.then_body)
            with self.into(stmt.else_body):
                self.block(item.else_body)
        finally:
            self.dynamic -= 1
        return False

    def static_condition(self, ins: Instruction) -> bool | None:
        """`if b<n>` (and `callnz l, b<n>`): decided by the boolean constant; None for a dynamic condition."""
        operand = ins.operands[-1]
        reg = operand.register
        if reg is None or reg.kind != "b":
            return None
        value = self.registers.boolean(self.shader, reg.number or 0, operand.span)
        return value != operand.invert

    def condition(self, ins: Instruction) -> Expr:
        """The scalar bool of `if_comp a, b` / `break_comp a, b` / a predicate operand `p0.x`."""
        if ins.modifiers and ins.modifiers[0] in COMPARISONS and len(ins.operands) == 2:
            a = pick(self.read(ins.operands[0]), (0,))
            c = pick(self.read(ins.operands[1]), (0,))
            return b.binary(COMPARISONS[ins.modifiers[0]], a, c)
        operand = ins.operands[-1]
        if operand.register is None or operand.register.kind != "p":
            raise EffectError(f"'{ins.opcode}' takes a comparison (_gt, _lt, ...) or a predicate p0.x",
                              operand.span)
        value = b.comp(self.predicate(), read_swizzle(operand)[0])
        return Unary("!", value, BOOL) if operand.invert else value

    def loop_block(self, item: LoopBlock) -> None:
        ins = item.opening
        self.ins = ins
        counter = ins.operands[-1]
        reg = counter.register
        assert reg is not None
        count, start, step = self.registers.integer(self.shader, reg.number or 0, counter.span)
        loop = _Loop(start if ins.opcode == "loop" else None, self.dynamic)
        self.emit(Comment(f"{ins.text} {spelled(reg.kind, reg.number)}: {count} iterations, unrolled", ins.span))
        self.loops.append(loop)
        outer = self.out
        try:
            k = 0
            while k < count:
                loop.counter = start + k * step if ins.opcode == "loop" else None
                if self.block(item.body):
                    break
                k += 1
                if loop.flag is not None and k < count and self._flag_new(loop):
                    guard = If(Unary("!", b.ref(loop.flag), BOOL), [], span=ins.span)
                    self.emit(guard)
                    self.out = guard.then_body
        finally:
            self.loops.pop()
            self.out = outer

    # ------------------------------------------------------------ instructions

    def coissued(self, first: Instruction, second: Instruction) -> None:
        """`mul r0.rgb, ... + mov r0.a, ...`: both read their sources before either writes."""
        values = []
        for ins in (first, second):
            self.ins = ins
            op = INSTRUCTIONS[ins.opcode]
            value = self.compute(ins, op)
            temp = self.f.local(f"pair{len(values)}", FLOAT4)
            self.emit(Assign(temp, value, span=ins.span))
            values.append((ins, op, b.ref(temp)))
        for ins, op, value in values:
            self.ins = ins
            self.write(ins, op, value)

    def instruction(self, ins: Instruction) -> bool:
        self.ins = ins
        op = INSTRUCTIONS[ins.opcode]
        if op.kind in (NOP, PHASE):
            return False
        if op.kind == FLOWCTL:
            return self.flow(ins)
        if ins.opcode == "texkill":
            self.texkill(ins)
            return False
        value = self.compute(ins, op)
        if value is not None:
            self.write(ins, op, value)
        return False

    def compute(self, ins: Instruction, op: OpDef) -> Expr | None:
        self.comparison = COMPARISONS.get(ins.modifiers[0], "") if ins.modifiers else ""
        assert op.formula is not None, ins.opcode
        return op.formula(self)

    def flow(self, ins: Instruction) -> bool:
        if ins.opcode == "break" or ins.opcode == "breakp":
            if not self.loops:
                raise EffectError(f"'{ins.opcode}' outside rep/loop", ins.span)
            loop = self.loops[-1]
            if ins.opcode == "break" and not ins.operands:
                if self.dynamic > loop.depth:
                    self._set_flag(loop, None, ins)
                    return False
                return True
            self._set_flag(loop, self.condition(ins), ins)
            return False
        if ins.opcode in ("call", "callnz"):
            self.call(ins)
            return False
        raise EffectError(f"'{ins.opcode}' inside if, rep or loop is not supported (a subroutine returns at its "
                          "end)", ins.span)

    def _set_flag(self, loop: _Loop, cond: Expr | None, ins: Instruction) -> None:
        if loop.flag is None:
            loop.flag = self.f.local(f"broken{len(self.loops)}", BOOL, Const(BOOL, (0.0,)))
        value = Const(BOOL, (1.0,)) if cond is None else b.binary("||", b.ref(loop.flag), cond)
        self.emit(Assign(loop.flag, value, span=ins.span))

    def call(self, ins: Instruction) -> None:
        label = ins.operands[0].register
        if label is None or label.kind != "l" or label.number is None:
            raise EffectError(f"'{ins.opcode}' calls a label l0, l1, ...", ins.operands[0].span)
        body = self.shader.subroutines.get(label.number)
        if body is None:
            raise EffectError(f"there is no label l{label.number}", ins.operands[0].span)
        if self.call_depth >= MAX_CALL_DEPTH:
            raise EffectError(f"calls nest deeper than {MAX_CALL_DEPTH} (recursion is not supported)", ins.span)
        self.call_depth += 1
        try:
            if ins.opcode == "call":
                self.block(body)
                return
            static = self.static_condition(ins)
            if static is not None:
                if static:
                    self.block(body)
                return
            stmt = If(self.condition(ins), [], span=ins.span)
            self.emit(stmt)
            self.dynamic += 1
            with self.into(stmt.then_body):
                self.block(body)
            self.dynamic -= 1
        finally:
            self.call_depth -= 1

    def texkill(self, ins: Instruction) -> None:
        operand = ins.operands[0]
        reg = operand.register
        assert reg is not None
        if self.profile.family in ("ps_1_1", "ps_1_2"):
            value = b.swz(self.texcoord(reg.number or 0), "xyz")
        else:
            value = self.read(operand)
            value = value if self.profile.family not in ("ps_1_4",) else b.swz(value, "xyz")
        zero = b.splat(0.0, value.type)
        self.emit(Discard(b.call("any", b.binary("<", value, zero), type_=BOOL), span=ins.span))

    # ------------------------------------------------------------ reading operands

    @property
    def _operands(self) -> list[Operand]:
        assert self.ins is not None
        op = INSTRUCTIONS[self.ins.opcode]
        return self.ins.operands[1:] if op.dest else self.ins.operands

    def src(self, i: int) -> Expr:
        """Source operand i (after the destination) as float4, swizzled, with its source modifiers."""
        return self.read(self._operands[i])

    def src_register(self, i: int, offset: int) -> Expr:
        """The register `offset` after source i's (m4x4 reads c<n>, c<n+1>, ...), unswizzled."""
        operand = self._operands[i]
        assert operand.register is not None
        return self.register_value(operand.register, offset, operand.span)

    def read(self, operand: Operand) -> Expr:
        reg = operand.register
        assert reg is not None
        value = self.register_value(reg, 0, operand.span)
        comps = read_swizzle(operand)
        if comps != (0, 1, 2, 3):
            value = b.swz(value, "".join("xyzw"[c] for c in comps))
        for m in operand.modifiers:
            if m == "bias":
                value = b.sub(value, 0.5)
            elif m == "bx2":
                value = b.mul(b.sub(value, 0.5), 2.0)
            elif m == "x2":
                value = b.mul(value, 2.0)
            elif m == "abs":
                value = b.call("abs", value)
            elif m in ("dz", "db", "dw", "da"):
                k = 2 if m in ("dz", "db") else 3
                d = b.comp(value, k)
                value = b.float4(b.div(b.swz(value, "xy"), d), b.div(b.comp(value, 2), d) if k == 3 else 1.0, 1.0)
        if operand.complement:
            value = b.sub(1.0, value)
        if operand.negate:
            value = Unary("-", value, value.type)
        return value

    def register_value(self, reg: Register, offset: int, span: Span) -> Expr:
        """The float4 a register holds (`offset` registers further on)."""
        kind = reg.kind
        number = self.address(reg, span) + offset if not (reg.relative and self._dynamic(reg)) else None
        if kind == "c":
            if number is None:
                return self.relative_constant(reg, offset, span)
            return self.constant(number, span)
        if kind == "r":
            return b.ref(self.temp("r", number or 0))
        if kind == "t":
            if self.profile.family in ("ps_1_1", "ps_1_2"):
                return b.ref(self.temp("t", number or 0))
            return self.texcoord(number or 0)
        if kind == "v":
            return b.ref(self.input_register(number or 0, span))
        if kind == "vpos":
            return b.float4(b.ref(self.f.input("VPOS0", vec(2))), 0.0, 0.0)
        if kind == "vface":
            return b.swz(b.ref(self.f.input("VFACE0", FLOAT)), "xxxx")
        if kind == "p":
            raise EffectError("the predicate register is read by if, breakp, callnz and (p0) prefixes", span)
        if kind in ("i", "b", "s", "l", "al"):
            raise EffectError(f"'{spelled(kind, number)}' cannot be read as a value here", span)
        raise EffectError(f"'{spelled(kind, number)}' cannot be read", span)  # pragma: no cover

    def _dynamic(self, reg: Register) -> bool:
        return any(term.kind == "a" for term, _comp in reg.relative)

    def address(self, reg: Register, span: Span) -> int:
        """A register number, with `aL` terms of the iteration being unrolled added."""
        number = (reg.number or 0) + reg.offset
        for term, _comp in reg.relative:
            if term.kind == "al":
                loop = next((lp for lp in reversed(self.loops) if lp.counter is not None), None)
                if loop is None:
                    raise EffectError("aL is used outside a loop", term.span)
                number += loop.counter  # type: ignore[operator]
        return number

    def temp(self, kind: str, number: int) -> Var:
        return self.f.local(f"{kind}{number}", FLOAT4)  # IR locals start at 0, as D3D9 registers do

    def input_register(self, number: int, span: Span) -> Var:
        shader = self.shader
        decl = shader.declarations.get(("v", number))
        if shader.stage == VERTEX:
            if decl is not None and decl.semantic:
                semantic = decl.semantic
            elif self.profile.family == "vs_1" and number in DX8_INPUTS:
                semantic = DX8_INPUTS[number]
            else:
                raise EffectError(f"v{number} is read but not declared (dcl_position v{number}, ...)", span)
        elif self.profile.family == "ps_3":
            if decl is None or not decl.semantic:
                raise EffectError(f"v{number} is read but not declared (dcl_texcoord0 v{number}, ...)", span)
            semantic = decl.semantic
        else:
            semantic = f"COLOR{number}"
        return self.f.input(semantic, FLOAT4)

    def texcoord(self, n: int) -> Expr:
        """Texture coordinate set n (the TEXCOORDn input) as float4."""
        return b.ref(self.f.input(f"TEXCOORD{n}", FLOAT4))

    def stage_coordinate(self, n: int) -> tuple[Expr, str]:
        """What ps_1_1 .. ps_1_3's `tex t<n>` samples with: coordinate set n, divided by the component
        TextureTransformFlags[n] = COUNTm | PROJECTED names (the last one, w, without a count)."""
        coord = self.texcoord(n)
        cs = coord_set(self.states, n)
        if not cs.projected:
            return b.swz(coord, "xy"), "plain"
        k = divisor_component(transform_count(self.states, cs), 4)
        return b.float4(b.swz(coord, "xy"), 0.0, b.comp(coord, k)), "proj"

    def constant(self, n: int, span: Span) -> Expr:
        value = self.constant_value(n, span)
        if self.profile.pixel1:
            value = b.call("clamp", value, b.splat(-1.0, FLOAT4), b.splat(1.0, FLOAT4))
        return value

    def constant_value(self, n: int, span: Span) -> Expr:
        """c<n>: its `def`, else what the pass's states feed it, else 0 (with a warning)."""
        if n in self.shader.floats:
            return Const(FLOAT4, self.shader.floats[n])
        value = self.registers.float_register(n, self.f, self.constants)
        if value is not None:
            return value
        if ("c", n) not in self.warned:
            self.warned.add(("c", n))
            state = "VertexShaderConstant" if self.shader.stage == VERTEX else "PixelShaderConstant"
            self.diagnostics.warn(f"c{n} is read but neither a def nor {state}[{n}] sets it; it reads 0", span)
        return b.splat(0.0, FLOAT4)

    def relative_constant(self, reg: Register, offset: int, span: Span) -> Expr:
        """`c[a0.x + n]`: an element of a local array holding the constant registers."""
        if self.array is None:
            fed = self.registers.set_numbers()
            top = max([*self.shader.floats, *fed, 0]) + 1
            self.array = self.f.local("c", array(FLOAT4, top))
            init: list[Stmt] = []
            for n in range(top):
                known = n in self.shader.floats or n in fed
                value = self.constant(n, span) if known else b.splat(0.0, FLOAT4)
                init.append(Assign(self.array, value, index=Const(INT, (float(n),))))
            self.f.prologue.extend(init)
        index: Expr = Const(INT, (float(self.address(reg, span) + offset),))
        for term, comp in reg.relative:
            if term.kind == "a":
                a0 = b.comp(b.ref(self.temp("a", 0)), "xyzw".index(comp or "x"))
                index = b.add(index, Convert(a0, INT))
        return ArrayIndex(self.array, index)

    def predicate(self) -> Expr:
        return b.ref(self.f.local("p0", BOOL4, Const(BOOL4, (0.0,) * 4)))

    # ------------------------------------------------------------ texture helpers for the formulas

    @property
    def dest_number(self) -> int:
        assert self.ins is not None
        reg = self.ins.operands[0].register
        assert reg is not None
        return reg.number or 0

    def sampler_number(self, i: int) -> int:
        reg = self._operands[i].register
        if reg is None or reg.kind != "s":
            raise EffectError("the sampler operand is a sampler register s0, s1, ...", self._operands[i].span)
        return reg.number or 0

    def sample(self, stage: int, coord: Expr, mode: str = "plain") -> Expr:
        if self.shader.stage == VERTEX:
            raise EffectError("texture reads in a vertex shader are not supported", self._span())
        if self.profile.major >= 2 and ("s", stage) not in self.shader.declarations:
            raise EffectError(f"s{stage} is sampled but not declared (dcl_2d s{stage})", self._span())
        sampler = self.f.sampler(STAGE_SAMPLER.format(stage))
        return Sample(sampler, coord, mode)

    def bump_offset(self, stage: int, texel: Expr) -> Expr:
        matrix, _ = bump_uniforms(self.states, self.f, stage, False, "asm_")
        return bump_offset(texel, matrix)

    def bump_luminance(self, stage: int) -> tuple[Expr, Expr]:
        _, luminance = bump_uniforms(self.states, self.f, stage, True, "asm_")
        assert luminance is not None
        return luminance

    def push_pad(self, value: Expr) -> None:
        var = self.f.local(f"pad{len(self.pads)}", FLOAT)
        self.emit(Assign(var, value, span=self._span()))
        self.pads.append(b.ref(var))
        self.pad_spans.append(self._span())  # type: ignore[arg-type]

    def take_pads(self, count: int) -> list[Expr]:
        if len(self.pads) != count:
            raise EffectError(f"'{self.ins.opcode if self.ins else ''}' needs {count} texm pad instruction(s) "
                              "right before it", self._span())
        pads, self.pads, self.pad_spans = self.pads, [], []
        return pads

    # ------------------------------------------------------------ writing the destination

    def write(self, ins: Instruction, op: OpDef, value: Expr | None) -> None:
        if value is None:
            return
        dest = ins.operands[0]
        reg = dest.register
        assert reg is not None
        mask = write_mask(dest) or tuple("xyzw".index(c) for c in op.mask)
        if reg.kind == "p":
            target = self.f.local("p0", BOOL4, Const(BOOL4, (0.0,) * 4))
            self.assign(ins, target, value, mask)
            return
        for m in ins.modifiers:
            if m in SHIFTS and op.kind in (ARITH, TEX):
                value = b.mul(value, SHIFTS[m])
        if "sat" in ins.modifiers:
            value = b.sat(value)
        if reg.kind == "a":
            # mova, and vs_1_1's mov to a0, round to the nearest integer (halves away from zero).
            value = b.mul(b.call("sign", value), b.call("floor", b.add(b.call("abs", value), 0.5)))
            self.assign(ins, self.temp("a", 0), value, mask)
            return
        if self.profile.pixel1 and reg.kind in ("r", "t"):
            value = b.call("clamp", value, b.splat(-1.0, FLOAT4), b.splat(1.0, FLOAT4))
        if reg.kind in ("r", "t"):
            self.assign(ins, self.temp(reg.kind, reg.number or 0), value, mask)
            return
        target, scalar = self.output(reg, dest.span)
        if scalar:
            self.assign(ins, target, pick(value, mask[:1]), None)
            return
        self.assign(ins, target, value, mask)

    def output(self, reg: Register, span: Span) -> tuple[Var, bool]:
        if reg.kind == "o":
            number = self.address(reg, span)
            decl = self.shader.declarations.get(("o", number))
            if decl is None or not decl.semantic:
                raise EffectError(f"o{number} is written but not declared (dcl_position o{number}, ...)", span)
            semantic, scalar = decl.semantic, False
        else:
            semantic, scalar = fixed_output_semantic(reg.kind, self.address(reg, span) if reg.number is not None
                                                     else None)
        t = FLOAT if scalar else FLOAT4
        fresh = semantic not in self.written_outputs
        var = self.f.output(semantic, t)
        if fresh:
            self.written_outputs.add(semantic)
            self.f.prologue.append(Assign(var, Const(t, (0.0,) if scalar else (0.0, 0.0, 0.0, 1.0))))
        return var, scalar

    def assign(self, ins: Instruction, target: Var, value: Expr, mask: tuple[int, ...] | None) -> None:
        full = mask is None or mask == (0, 1, 2, 3)
        letters = "xyzw"
        if not full and target.type.is_vector:
            value = pick(value, mask)  # type: ignore[arg-type]
        if ins.predicate is not None:
            pred = ins.predicate
            comps = read_swizzle(pred)
            chosen = mask if not full else (0, 1, 2, 3)
            cond = b.swz(self.predicate(), "".join(letters[comps[c]] for c in chosen))  # type: ignore
            if pred.invert:
                cond = Unary("!", cond, cond.type)
            old = b.ref(target) if full else b.swz(b.ref(target), "".join(letters[c] for c in chosen))  # type: ignore
            value = Select(cond, value, old)
        self.emit(Assign(target, value, None if full or not target.type.is_vector else mask, span=ins.span))


def _sets(stmt: Stmt, flag: Var | None) -> bool:
    if isinstance(stmt, Assign):
        return stmt.target is flag
    if isinstance(stmt, If):
        return any(_sets(s, flag) for s in stmt.then_body + stmt.else_body)
    return False


def lower_shader(shader: Shader, states: PassStates, constants: dict[str, UniformValue]) -> Program:
    """The IR program of `shader` under one pass's `states`; its uniforms' values go into `constants`."""
    return Lowering(shader, states, constants).run()
