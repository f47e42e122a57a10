"""Check parsed assembly against its model and the instruction table, and give it structure: a `Shader`.

Every check reports at the instruction or operand it concerns: an unknown instruction, one its model does
not have, a wrong operand count, a register the model lacks, a write mask that is not allowed, unbalanced
flow control. Nothing here depends on a pass; `lower.py` turns a Shader into IR once per pass.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from ...diagnostics import EffectError, Span, suggest
from ...ir.nodes import FRAGMENT, VERTEX
from .instructions import (
    ARITH,
    COMPARISONS,
    DECL,
    DEF,
    FLOWCTL,
    INSTRUCTIONS,
    NO_EFFECT,
    SHIFTS,
    SOURCE_MODIFIERS,
    OpDef,
)
from .profiles import PROFILES, Profile, lookup_profile
from .registers import (
    NAMES,
    OUTPUTS,
    SAMPLER_TYPES,
    UNNUMBERED,
    WRITABLE,
    spelled,
    usage_semantic,
)
from .syntax import Instruction, Locate, Operand, Register, is_register, parse_assembly

COMPONENTS = {"x": 0, "y": 1, "z": 2, "w": 3, "r": 0, "g": 1, "b": 2, "a": 3}
# ps_1_1 .. ps_1_3 write all four components, the colour or the alpha.
_PS1_MASKS = ((0, 1, 2, 3), (0, 1, 2), (3,))
_OTHER_DIALECTS = (("!!ARB", "an ARB assembly program"), ("!!NV", "an NV assembly program"),
                   ("#version", "GLSL"), ("void", "a high-level shader (HLSL or GLSL)"))


@dataclass
class IfBlock:
    """`if ... [else] ... endif` (the condition is the opening instruction)."""

    opening: Instruction
    then_body: list = field(default_factory=list)
    else_body: list = field(default_factory=list)


@dataclass
class LoopBlock:
    """`rep i# ... endrep` or `loop aL, i# ... endloop`."""

    opening: Instruction
    body: list = field(default_factory=list)


Item = Instruction | IfBlock | LoopBlock


@dataclass
class Declaration:
    """`dcl_<usage> v0.xy` (semantic) or `dcl_2d s0` (sampler type)."""

    semantic: str | None
    sampler: str | None
    span: Span


@dataclass
class Shader:
    """One checked assembly program: model, structured body, subroutines by label, `def`s and `dcl`s."""

    name: str
    profile: Profile
    body: list[Item]
    span: Span
    subroutines: dict[int, list[Item]] = field(default_factory=dict)
    floats: dict[int, tuple[float, ...]] = field(default_factory=dict)
    ints: dict[int, tuple[int, ...]] = field(default_factory=dict)
    bools: dict[int, bool] = field(default_factory=dict)
    declarations: dict[tuple[str, int | None], Declaration] = field(default_factory=dict)
    def_spans: dict[tuple[str, int], Span] = field(default_factory=dict)

    @property
    def stage(self) -> str:
        return self.profile.stage


def write_mask(op: Operand) -> tuple[int, ...] | None:
    """The components a destination operand writes (None: all)."""
    if op.swizzle is None:
        return None
    return tuple(COMPONENTS[c] for c in op.swizzle)


def read_swizzle(op: Operand) -> tuple[int, int, int, int]:
    """A source swizzle as four components; a shorter one repeats its last component (`.xy` is .xyyy)."""
    if op.swizzle is None:
        return (0, 1, 2, 3)
    comps = [COMPONENTS[c] for c in op.swizzle]
    return tuple((comps + [comps[-1]] * 4)[:4])  # type: ignore[return-value]


class _Checker:
    def __init__(self, profile: Profile):
        self.profile = profile
        self.family = profile.family

    def fail(self, message: str, span: Span) -> EffectError:
        return EffectError(message, span)

    # ---- one instruction

    def op(self, ins: Instruction) -> OpDef:
        op = INSTRUCTIONS.get(ins.opcode)
        if op is None:
            if is_register(ins.text):
                raise self.fail(f"'{ins.text}' is a register, not an instruction (is a ',' missing before it?)",
                                ins.span)
            raise self.fail(f"unknown instruction '{ins.text}'" + suggest(ins.opcode, INSTRUCTIONS), ins.span)
        if self.family not in op.families:
            have = sorted(p.name for p in PROFILES.values() if p.family in op.families)
            where = f" (it is in {', '.join(have)})" if have else ""
            raise self.fail(f"'{ins.opcode}' is not an instruction of {self.profile.name}{where}", ins.span)
        if op.refused:
            raise self.fail(f"'{ins.opcode}': {op.refused}", ins.span)
        return op

    def operand_count(self, ins: Instruction, op: OpDef) -> None:
        want = op.operand_count(self.family)
        compared = ins.opcode in ("if", "break", "setp") and ins.modifiers and ins.modifiers[0] in COMPARISONS
        if compared and op.compared is not None:
            want = op.compared
        if len(ins.operands) != want:
            raise self.fail(f"'{ins.text}' takes {want} operand{'s' if want != 1 else ''}, "
                            f"got {len(ins.operands)}", ins.span)

    def modifiers(self, ins: Instruction, op: OpDef) -> None:
        mods = list(ins.modifiers)
        if op.kind == DECL or op.kind == DEF:
            return
        if ins.opcode in ("if", "break", "setp") and mods and mods[0] in COMPARISONS:
            mods = mods[1:]
        elif ins.opcode == "setp":
            raise self.fail("setp needs a comparison: setp_gt, setp_lt, setp_ge, setp_le, setp_eq or setp_ne",
                            ins.span)
        for m in mods:
            if m == "sat" or m in NO_EFFECT:
                continue
            if m in SHIFTS and self.profile.pixel1:
                continue
            what = "an instruction modifier" if m in SHIFTS else "a modifier"
            raise self.fail(f"'_{m}' is not {what} of {self.profile.name} ('{ins.text}')", ins.span)

    # ---- registers

    def register(self, reg: Register) -> None:
        count = self.profile.registers.get(reg.kind)
        name = spelled(reg.kind, reg.number)
        if count is None:
            what = NAMES.get(reg.kind)
            if what is None:
                raise self.fail(f"'{name}' is not a register", reg.span)
            raise self.fail(f"{self.profile.name} has no {what} ('{name}')", reg.span)
        if reg.kind in UNNUMBERED:
            if reg.number is not None:
                raise self.fail(f"'{name}' takes no number", reg.span)
            return
        if reg.number is None and not reg.relative:
            raise self.fail(f"register '{name}' needs a number", reg.span)
        if reg.number is not None and reg.number >= count and not reg.relative:
            raise self.fail(f"'{name}' is not valid in {self.profile.name}, which has "
                            f"{spelled(reg.kind, 0)}..{spelled(reg.kind, count - 1)}", reg.span)
        if reg.relative:
            if reg.kind not in ("c", "v", "o"):
                raise self.fail(f"relative addressing of a {NAMES[reg.kind]} is not allowed", reg.span)
            for term, comp in reg.relative:
                ok = (term.kind == "a" and term.number == 0 and comp in ("x", "y", "z", "w")) or term.kind == "al"
                if not ok or (term.kind == "a" and self.family == "vs_1" and comp != "x"):
                    raise self.fail(f"a register address is a0.x{'' if self.family == 'vs_1' else ' (.y, .z, .w)'} "
                                    f"or aL, not '{spelled(term.kind, term.number)}"
                                    f"{'.' + comp if comp else ''}'", term.span)
                self.register(term)

    def swizzle(self, op: Operand, dest: bool) -> None:
        if op.swizzle is None:
            return
        span = op.swizzle_span or op.span
        text = op.swizzle
        if not 1 <= len(text) <= 4 or any(c not in COMPONENTS for c in text) or \
                (set(text) & set("xyzw") and set(text) & set("rgba")):
            raise self.fail(f"'.{text}' is not a {'write mask' if dest else 'swizzle'}", span)
        if dest:
            comps = [COMPONENTS[c] for c in text]
            if comps != sorted(set(comps)):
                raise self.fail(f"write mask '.{text}' must name components in order, each once", span)

    def destination(self, ins: Instruction, op: OpDef, operand: Operand) -> None:
        reg = operand.register
        if reg is None:
            raise self.fail(f"the destination of '{ins.opcode}' must be a register", operand.span)
        if operand.negate or operand.complement or operand.invert or operand.modifiers:
            raise self.fail("a destination takes no source modifiers", operand.span)
        self.register(reg)
        if reg.kind not in WRITABLE:
            raise self.fail(f"'{spelled(reg.kind, reg.number)}' cannot be written", reg.span)
        if reg.kind == "t" and self.family not in ("ps_1_1", "ps_1_2"):
            raise self.fail(f"texture registers are read-only in {self.profile.name}", reg.span)
        if reg.kind == "a" and ins.opcode not in ("mov", "mova"):
            raise self.fail("the address register is written only by mov (vs_1_1) or mova", reg.span)
        if reg.kind == "p" and ins.opcode != "setp":
            raise self.fail("the predicate register is written only by setp", reg.span)
        if reg.kind == "odepth":
            raise self.fail("oDepth: writing depth is not supported", reg.span)
        if reg.kind == "oc" and reg.number:
            raise self.fail(f"oC{reg.number}: multiple render targets are not supported (only oC0)", reg.span)
        self.swizzle(operand, True)
        mask = write_mask(operand)
        if mask is not None:
            if self.family in ("ps_1_1", "ps_1_2") and mask not in _PS1_MASKS:
                raise self.fail(f"write mask '.{operand.swizzle}' is not allowed in {self.profile.name} "
                                "(.rgba, .rgb or .a)", operand.swizzle_span or operand.span)
            allowed = {COMPONENTS[c] for c in op.mask}
            if not set(mask) <= allowed:
                raise self.fail(f"write mask '.{operand.swizzle}' is not allowed for '{ins.opcode}' "
                                f"(at most .{op.mask})", operand.swizzle_span or operand.span)

    def source(self, ins: Instruction, operand: Operand) -> None:
        if operand.register is None:
            raise self.fail(f"'{ins.opcode}' takes registers, not numbers", operand.span)
        reg = operand.register
        self.register(reg)
        if reg.kind in OUTPUTS:
            raise self.fail(f"'{spelled(reg.kind, reg.number)}' is an output and cannot be read", reg.span)
        if reg.kind == "a" and ins.opcode not in ("mova",):
            raise self.fail("the address register is read only inside a register address, c[a0.x + n]",
                            reg.span)
        self.swizzle(operand, False)
        if operand.complement and operand.negate:
            raise self.fail("a source takes either negation or the complement 1-x, not both", operand.span)
        if operand.complement and not self.profile.pixel1:
            raise self.fail(f"the complement 1-x is a source modifier of ps_1_x, not {self.profile.name}",
                            operand.span)
        for m in operand.modifiers:
            allowed = SOURCE_MODIFIERS.get(m)
            if allowed is None or self.family not in allowed:
                raise self.fail(f"'_{m}' is not a source modifier of {self.profile.name}", reg.span)


def _other_dialect(text: str) -> str | None:
    head = re.sub(r"(?s)//[^\n]*|/\*.*?\*/", " ", text).lstrip()
    for start, what in _OTHER_DIALECTS:
        if head.startswith(start):
            return what
    return None


def assemble(text: str, locate: Locate, span: Span, stage: str, name: str) -> Shader:
    """Check and structure the assembly `text` of an `asm { ... }` block at `span` for `stage`."""
    dialect = _other_dialect(text)
    if dialect is not None:
        raise EffectError(f"not D3D9 shader assembly: this block holds {dialect}; ffpipe reads vs_*/ps_* "
                          "assembly in asm { ... }", span)
    instructions = parse_assembly(text, locate)
    if not instructions or instructions[0].opcode != "version":
        where = instructions[0].span if instructions else span
        raise EffectError("not D3D9 shader assembly: an asm block starts with its version (vs_1_1, vs_2_0, "
                          "ps_1_4, ps_2_0, ...)", where)
    version = instructions[0]
    profile = lookup_profile(version.modifiers[0])
    if profile is None:
        raise EffectError(f"unknown shader version '{version.modifiers[0]}'"
                          + suggest(version.modifiers[0], PROFILES), version.span)
    want = "vs" if stage == VERTEX else "ps"
    if profile.stage != stage:
        state = "VertexShader" if stage == VERTEX else "PixelShader"
        raise EffectError(f"{state} needs a {want}_* program, got {profile.name}", version.span)
    shader = Shader(name, profile, [], span)
    check = _Checker(profile)
    for ins in instructions[1:]:
        if ins.opcode == "version":
            raise EffectError("a second version line in one asm block", ins.span)
        op = check.op(ins)
        check.operand_count(ins, op)
        check.modifiers(ins, op)
        if ins.coissue and (not profile.pixel1 or op.kind != ARITH):
            raise EffectError("'+' pairs two arithmetic instructions of ps_1_x", ins.span)
        if op.kind == DECL:
            _declare(shader, ins)
            continue
        if op.kind == DEF:
            _define(shader, ins)
            continue
        operands = list(ins.operands)
        if op.dest and operands:
            check.destination(ins, op, operands[0])
            operands = operands[1:]
        if op.kind == FLOWCTL:
            _flow_operands(check, ins)
            continue
        for operand in operands:
            check.source(ins, operand)
        if ins.predicate is not None:
            reg = ins.predicate.register
            if reg is None or reg.kind != "p" or "p" not in profile.registers:
                raise EffectError("a predicate is (p0), (p0.x) or (!p0...)", ins.predicate.span)
    _structure(shader, instructions[1:])
    if profile.stage == FRAGMENT and profile.family == "ps_1_4":
        phases = [i for i in instructions if i.opcode == "phase"]
        if len(phases) > 1:
            raise EffectError("ps_1_4 has one phase instruction", phases[1].span)
    return shader


def _flow_operands(check: _Checker, ins: Instruction) -> None:
    for operand in ins.operands:
        if operand.register is None:
            raise check.fail(f"'{ins.opcode}' takes registers, not numbers", operand.span)
        reg = operand.register
        if reg.kind == "l":
            continue
        check.register(reg)
        check.swizzle(operand, False)


def _declare(shader: Shader, ins: Instruction) -> None:
    (operand,) = ins.operands
    reg = operand.register
    if reg is None:
        raise EffectError("dcl declares a register", operand.span)
    _Checker(shader.profile).register(reg)
    key = (reg.kind, reg.number)
    usage = ins.modifiers[0] if ins.modifiers else None
    if reg.kind == "s":
        if usage not in SAMPLER_TYPES:
            raise EffectError(f"a sampler is declared dcl_2d, dcl_cube or dcl_volume, not '{ins.text}'", ins.span)
        if usage != "2d":
            raise EffectError(f"dcl_{usage}: ffpipe samples 2D textures only", ins.span)
        shader.declarations[key] = Declaration(None, usage, ins.span)
        return
    semantic = None
    if usage is not None and usage not in NO_EFFECT:
        semantic = usage_semantic(usage)
        if semantic is None:
            raise EffectError(f"unknown usage 'dcl_{usage}'" + suggest(usage.rstrip("0123456789"),
                              ("position", "normal", "texcoord", "color", "fog", "psize", "tangent",
                               "binormal", "blendweight", "blendindices")), ins.span)
    elif reg.kind == "v" and shader.stage == VERTEX:
        raise EffectError("a vertex input is declared with its usage: dcl_position v0, dcl_texcoord0 v1, ...",
                          ins.span)
    if reg.kind == "o" and key in shader.declarations:
        raise EffectError(f"o{reg.number} is declared twice; packing two semantics into one output register "
                          "is not supported", ins.span)
    shader.declarations[key] = Declaration(semantic, None, ins.span)


def _define(shader: Shader, ins: Instruction) -> None:
    target, *values = ins.operands
    reg = target.register
    kind = {"def": "c", "defi": "i", "defb": "b"}[ins.opcode]
    if reg is None or reg.kind != kind or reg.number is None or reg.relative:
        raise EffectError(f"{ins.opcode} defines a {NAMES[kind]} ({kind}0, {kind}1, ...)", target.span)
    _Checker(shader.profile).register(reg)
    shader.def_spans[(kind, reg.number)] = ins.span
    if kind == "b":
        (value,) = values
        word = value.register.kind if value.register is not None else None
        if word not in ("true", "false"):
            raise EffectError("defb takes true or false", value.span)
        shader.bools[reg.number] = word == "true"
        return
    numbers = []
    for v in values:
        if v.number is None:
            raise EffectError(f"{ins.opcode} takes four numbers", v.span)
        if kind == "i" and v.number != int(v.number):
            raise EffectError("defi takes whole numbers", v.span)
        numbers.append(v.number)
    if kind == "i":
        shader.ints[reg.number] = tuple(int(n) for n in numbers)
    else:
        shader.floats[reg.number] = tuple(float(n) for n in numbers)


_OPENERS = {"if": ("else", "endif"), "rep": ("endrep",), "loop": ("endloop",)}
_CLOSERS = {"else": "if", "endif": "if", "endrep": "rep", "endloop": "loop"}


def _structure(shader: Shader, instructions: list[Instruction]) -> None:
    """Nest if/rep/loop blocks; split off the subroutines that follow `label`s."""
    root: list[Item] = []
    stack: list[tuple[IfBlock | LoopBlock, list[Item]]] = []
    current = root
    label: int | None = None
    for ins in instructions:
        if ins.opcode in ("dcl", "def", "defi", "defb"):
            continue
        if ins.opcode == "label":
            if stack:
                raise EffectError("label inside a block", ins.span)
            reg = ins.operands[0].register
            if reg is None or reg.kind != "l" or reg.number is None:
                raise EffectError("label takes l0, l1, ...", ins.operands[0].span)
            label = reg.number
            if label in shader.subroutines:
                raise EffectError(f"label l{label} is defined twice", ins.span)
            current = shader.subroutines.setdefault(label, [])
            continue
        if ins.opcode in _OPENERS:
            block: IfBlock | LoopBlock = IfBlock(ins) if ins.opcode == "if" else LoopBlock(ins)
            current.append(block)
            stack.append((block, current))
            current = block.then_body if isinstance(block, IfBlock) else block.body
            continue
        if ins.opcode in _CLOSERS:
            opener = _CLOSERS[ins.opcode]
            if not stack or stack[-1][0].opening.opcode != opener:
                raise EffectError(f"'{ins.opcode}' without a matching '{opener}'", ins.span)
            block, outer = stack[-1]
            if ins.opcode == "else":
                assert isinstance(block, IfBlock)
                if current is block.else_body:
                    raise EffectError("a second 'else' in one if", ins.span)
                current = block.else_body
                continue
            stack.pop()
            current = outer
            continue
        if ins.opcode == "ret" and not stack:
            current = []  # code after a top-level ret is unreachable
            continue
        if ins.coissue and (not current or not isinstance(current[-1], Instruction)):
            raise EffectError("'+' co-issues an instruction with the one before it", ins.span)
        current.append(ins)
    if stack:
        opening = stack[-1][0].opening
        raise EffectError(f"'{opening.opcode}' is never closed", opening.span)
    shader.body = root
