"""Shader assembly text -> a list of `Instruction`s: the lark grammar in asm.lark, then the words split into
opcode and modifiers, register and source modifiers, swizzles. Positions map back to the effect file."""

from __future__ import annotations

import functools
import re
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from lark import Lark, Token, Transformer
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken, VisitError

from ...diagnostics import NOWHERE, EffectError, Span

_GRAMMAR = Path(__file__).with_name("asm.lark")
# A position in the assembly text (1-based line and column, length) -> its place in the effect file.
Locate = Callable[[int, int, int], Span]

_REGISTER = re.compile(r"([a-z]+?)(\d*)((?:_[a-z0-9]+)*)")
# Register names that are words of their own (matched before the letters-then-number rule).
_NAMED = ("opos", "ofog", "opts", "odepth", "od", "ot", "oc", "vpos", "vface", "al")


@functools.lru_cache(maxsize=1)
def _lark() -> Lark:
    return Lark(_GRAMMAR.read_text(encoding="utf-8"), parser="lalr", lexer="contextual",
                maybe_placeholders=True)


@dataclass
class Register:
    """A register as written: `kind` (`r`, `c`, `v`, `t`, `oPos` lower-cased to `opos`, ...) and number;
    `relative` holds the terms of `c[a0.x + 5]` (register terms and the constant offset)."""

    kind: str
    number: int | None
    span: Span
    relative: list[tuple[Register, str | None]] = field(default_factory=list)
    offset: int = 0

    def __str__(self) -> str:
        return f"{self.kind}{'' if self.number is None else self.number}"


@dataclass
class Operand:
    """One operand: a register with its source modifiers and swizzle (or write mask), or a number (`def`)."""

    span: Span
    register: Register | None = None
    number: float | None = None
    negate: bool = False
    complement: bool = False
    invert: bool = False  # `!b0`, `!p0`
    modifiers: tuple[str, ...] = ()
    swizzle: str | None = None
    swizzle_span: Span | None = None


@dataclass
class Instruction:
    """One instruction: opcode (lower case), its `_modifiers` (`_sat`, `_x2`, a comparison, a dcl usage),
    operands, whether it is co-issued (`+`), and its predicate `(p0.x)` / `(!p0)`."""

    opcode: str
    modifiers: tuple[str, ...]
    operands: list[Operand]
    span: Span
    coissue: bool = False
    predicate: Operand | None = None

    @property
    def text(self) -> str:
        return "_".join((self.opcode, *self.modifiers))


def split_register(word: str, span: Span) -> tuple[Register, tuple[str, ...]]:
    """`r0_bx2` -> register r0 and modifiers ('bx2',); `oPos`, `oT3`, `aL`, `c` (before `[...]`) too."""
    low = word.lower()
    for named in _NAMED:
        if low.startswith(named):
            rest = low[len(named):]
            m = re.fullmatch(r"(\d*)((?:_[a-z0-9]+)*)", rest)
            if m:
                number = int(m.group(1)) if m.group(1) else None
                return Register(named, number, span), tuple(x for x in m.group(2).split("_") if x)
    m = _REGISTER.fullmatch(low)
    if m is None:
        raise EffectError(f"'{word}' is not a register", span)
    number = int(m.group(2)) if m.group(2) else None
    return Register(m.group(1), number, span), tuple(x for x in m.group(3).split("_") if x)


class _ToInstructions(Transformer):
    def __init__(self, locate: Locate):
        super().__init__()
        self.locate = locate

    def span(self, tok: Token) -> Span:
        return self.locate(tok.line, tok.column, max(1, len(tok.value)))

    def start(self, items):
        return list(items)

    def version(self, items):
        tok = items[0]
        return Instruction("version", (str(tok).lower().replace(".", "_"),), [], self.span(tok))

    def bare(self, items):
        tok = items[0]
        return Instruction(str(tok).lower(), (), [], self.span(tok))

    def instr(self, items):
        plus, predicate, word, *operands = items
        parts = str(word).lower().split("_")
        return Instruction(parts[0], tuple(p for p in parts[1:] if p), list(operands), self.span(word),
                           coissue=plus is not None, predicate=predicate)

    def predicate(self, items):
        bang, word, swizzle = items
        reg, mods = split_register(str(word), self.span(word))
        return Operand(reg.span, reg, invert=bang is not None, modifiers=mods,
                       swizzle=str(swizzle).lower() if swizzle else None,
                       swizzle_span=self.span(swizzle) if swizzle else None)

    def reg_operand(self, items):
        minus, bang, complement, (reg, mods, swizzle, swizzle_span) = items
        first = next((t for t in (minus, bang, complement) if t is not None), None)
        span = self.span(first) if first is not None else reg.span
        if swizzle and "_" in swizzle:  # `r0.xyz_bx2`: modifiers after the swizzle
            swizzle, *more = swizzle.split("_")
            mods = mods + tuple(m for m in more if m)
        return Operand(span, reg, negate=minus is not None, complement=complement is not None,
                       invert=bang is not None, modifiers=mods, swizzle=swizzle or None,
                       swizzle_span=swizzle_span)

    def num_operand(self, items):
        minus, tok = items
        text = str(tok).rstrip("fFhH")
        try:
            value = float(text)
        except ValueError:
            raise EffectError(f"invalid number '{tok}'", self.span(tok)) from None
        return Operand(self.span(minus or tok), number=-value if minus is not None else value)

    def register(self, items):
        word, *rest = items
        swizzle = rest[-1]
        indices = [i for i in rest[:-1] if i is not None]
        reg, mods = split_register(str(word), self.span(word))
        for term in indices:
            if isinstance(term, int):
                reg.offset += term
            else:
                reg.relative.append(term)
        return (reg, mods, str(swizzle).lower() if swizzle is not None else None,
                self.span(swizzle) if swizzle is not None else None)

    def index_reg(self, items):
        word, comp = items
        reg, _mods = split_register(str(word), self.span(word))
        return (reg, str(comp).lower() if comp is not None else None)

    def index_num(self, items):
        tok = items[0]
        if not re.fullmatch(r"[0-9]+", str(tok)):
            raise EffectError(f"a register offset must be a whole number, got '{tok}'", self.span(tok))
        return int(str(tok))


_WORDS = {"WORD": "an instruction or register", "NUMBER": "a number", "VERSION": "a version (vs_1_1, ps_2_0, ...)",
          "ZERO_OP": "an instruction", "COMMA": "','", "RSQB": "']'", "RPAR": "')'", "DOT": "'.'",
          "$END": "the end of the block"}


def _describe(expected: set[str]) -> str:
    words = sorted({_WORDS.get(e, e.lower()) for e in expected})
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " or " + words[-1]


def is_register(word: str) -> bool:
    """Whether a word names a register (`r0`, `oPos`, `c12`), not an instruction."""
    from .registers import NAMES, UNNUMBERED

    try:
        reg, _mods = split_register(word, NOWHERE)
    except EffectError:
        return False
    return reg.kind in NAMES and reg.kind != "l" and (reg.number is not None or reg.kind in UNNUMBERED)


def _missing_comma(text: str, end: int, locate: Locate) -> EffectError | None:
    """Two registers with only blanks between them on one line before position `end`: the comma between is
    missing (`mov r0 v0`)."""
    blank = re.sub(r"(?s)//[^\n]*|;[^\n]*|/\*.*?\*/", lambda m: re.sub(r"[^\n]", " ", m.group()), text[:end])
    words = list(re.finditer(r"[A-Za-z_][A-Za-z0-9_]*", blank))
    for first, second in zip(words, words[1:], strict=False):
        between = blank[first.end():second.start()]
        if not between.strip() and "\n" not in between and is_register(first.group()) \
                and is_register(second.group()):
            line = blank.count("\n", 0, second.start()) + 1
            col = second.start() - (blank.rfind("\n", 0, second.start()) + 1) + 1
            return EffectError(f"expected ',' before '{second.group()}'", locate(line, col, len(second.group())))
    return None


def parse_assembly(text: str, locate: Locate) -> list[Instruction]:
    """The instructions of `text`; a syntax error is a located EffectError."""
    try:
        tree = _lark().parse(text)
    except UnexpectedInput as exc:
        end = len(text) if isinstance(exc, UnexpectedToken) and exc.token.type == "$END" else exc.pos_in_stream
        missing = _missing_comma(text, end or 0, locate)
        if missing is not None:
            raise missing from None
        raise _syntax_error(exc, text, locate) from None
    try:
        return _ToInstructions(locate).transform(tree)
    except VisitError as exc:
        if isinstance(exc.orig_exc, EffectError):
            raise exc.orig_exc from None
        raise


def _syntax_error(exc: UnexpectedInput, text: str, locate: Locate) -> EffectError:
    if isinstance(exc, UnexpectedCharacters):
        return EffectError(f"unexpected character '{text[exc.pos_in_stream]}' in shader assembly",
                           locate(exc.line, exc.column, 1))
    assert isinstance(exc, UnexpectedToken)
    tok, expected = exc.token, _describe(set(exc.expected))
    if tok.type == "$END":
        lines = text.splitlines() or [""]
        words = re.findall(r"[A-Za-z_][A-Za-z0-9_]*", re.sub(r"(?s)//[^\n]*|;[^\n]*|/\*.*?\*/", " ", text))
        after = f" after '{words[-1]}'" if words else ""
        return EffectError(f"the shader assembly ends early{after}; expected {expected}",
                           locate(len(lines), len(lines[-1]) + 1, 1))
    return EffectError(f"unexpected '{tok.value}' in shader assembly; expected {expected}",
                       locate(tok.line, tok.column, max(1, len(tok.value))))
