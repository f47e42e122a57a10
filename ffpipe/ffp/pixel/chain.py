"""The texture-stage chain as data: the active stages of a pass with every state resolved (the "key").

Reading the states once, here, lets the fragment lowering (stages.py) and the fixed-function vertex program
(vertex/) agree on which stages run, which of them sample, and with which coordinates.
"""

from __future__ import annotations

from dataclasses import dataclass

from ...diagnostics import EffectError, Span
from ..read import PassStates
from ..samplers import StageTexture
from ..states import ENUMS, MAX_STAGES, TA_ALPHAREPLICATE, TA_COMPLEMENT, TA_SOURCE_MASK, enum_name
from ..texcoord import CoordSet
from . import ops

TA = ENUMS["TA"]
SOURCES = {TA[n] for n in ("DIFFUSE", "CURRENT", "TEXTURE", "TFACTOR", "SPECULAR", "TEMP", "CONSTANT")}

_ARG_DISPLAY = {"DIFFUSE": "Diffuse", "CURRENT": "Current", "TEXTURE": "Texture", "TFACTOR": "TFactor",
                "SPECULAR": "Specular", "TEMP": "Temp", "CONSTANT": "Constant"}


def arg_display(value: int) -> str:
    """'Texture | AlphaReplicate', as an effect would write it (for comments)."""
    parts = [_ARG_DISPLAY.get(enum_name("TA", value & TA_SOURCE_MASK), str(value & TA_SOURCE_MASK))]
    if value & TA_COMPLEMENT:
        parts.append("Complement")
    if value & TA_ALPHAREPLICATE:
        parts.append("AlphaReplicate")
    return " | ".join(parts)


@dataclass
class Group:
    """One channel group of a stage (colour or alpha): its op and ARG0/ARG1/ARG2 flags."""

    op: int
    args: tuple[int, int, int]
    # Treated as SELECTARG1(CURRENT) because its arguments read a texture that is not bound.
    fallback: bool = False

    @property
    def opdef(self) -> ops.OpDef:
        return ops.OPS[self.op]

    def used_args(self) -> list[tuple[int, int]]:
        """(argument number, flags) of the arguments the op reads."""
        return [(i, self.args[i]) for i in self.opdef.args]

    def reads(self, source: int) -> bool:
        return any(flags & TA_SOURCE_MASK == source for _, flags in self.used_args())

    def reads_texture(self) -> bool:
        return self.reads(TA["TEXTURE"]) or self.opdef.blend == "texture"


@dataclass
class Stage:
    index: int
    color: Group
    alpha: Group
    result: int
    tci: int
    ttff: int
    texture: StageTexture
    span: Span | None
    color_span: Span | None
    alpha_span: Span | None
    samples: bool = False

    @property
    def is_bump(self) -> bool:
        return self.color.op in ops.BUMP_OPS

    @property
    def alpha_active(self) -> bool:
        """Whether the AlphaOp computes anything (DISABLE passes alpha through; bump and DOTPRODUCT3 colour
        ops decide the alpha themselves)."""
        return not (self.alpha.op == ops.DISABLE or self.alpha.op in ops.BUMP_OPS
                    or self.color.op == ops.DOTPRODUCT3 or self.is_bump)

    @property
    def coords(self) -> CoordSet:
        return CoordSet(self.index, self.tci, self.ttff)

    @property
    def coord_index(self) -> int:
        return self.coords.coord_index

    @property
    def texgen(self) -> int:
        return self.coords.texgen

    def reads(self, source: int) -> bool:
        """Whether the groups the lowering evaluates read `source` (a fallback group reads only CURRENT)."""
        if self.is_bump:
            return False
        groups = [self.color] + ([self.alpha] if self.alpha_active else [])
        return any(not g.fallback and g.reads(source) for g in groups)

    def describe(self, group: str) -> str:
        g = self.color if group == "color" else self.alpha
        name = "ColorOp" if group == "color" else "AlphaOp"
        prefix = "Color" if group == "color" else "Alpha"
        args = ", ".join(arg_display(flags) for _, flags in g.used_args())
        text = f"stage {self.index}: {name} = {enum_name('TOP', g.op)}"
        if args:
            text += f" ({args})"
        if g.fallback:
            text += f"; no texture bound: SELECTARG1 (Current) [{prefix}Arg reads Texture]"
        return text


def _check_arg(states: PassStates, name: str, n: int) -> int:
    value = states.integer(name, n)
    if value & TA_SOURCE_MASK not in SOURCES or value & ~(TA_SOURCE_MASK | TA_COMPLEMENT | TA_ALPHAREPLICATE):
        raise EffectError(f"{name}[{n}] = {value:#x} is not a texture argument (a source among "
                          "Diffuse, Current, Texture, TFactor, Specular, Temp, Constant, with Complement and "
                          "AlphaReplicate)", states.span(name, n))
    return value


def _check_op(states: PassStates, name: str, n: int) -> int:
    value = states.integer(name, n)
    if value not in ops.OPS:
        raise EffectError(f"{name}[{n}] = {value} is not a texture operation", states.span(name, n))
    return value


def read_chain(states: PassStates, textures: list[StageTexture]) -> list[Stage]:
    """The active stages in order: the chain ends at the first stage whose ColorOp is DISABLE."""
    stages: list[Stage] = []
    for n in range(MAX_STAGES):
        color_op = _check_op(states, "ColorOp", n)
        if color_op == ops.DISABLE:
            break
        color = Group(color_op, tuple(_check_arg(states, f"ColorArg{i}", n) for i in range(3)))  # type: ignore[arg-type]
        alpha = Group(_check_op(states, "AlphaOp", n),
                      tuple(_check_arg(states, f"AlphaArg{i}", n) for i in range(3)))  # type: ignore[arg-type]
        result = states.integer("ResultArg", n)
        if result not in (TA["CURRENT"], TA["TEMP"]):
            raise EffectError(f"ResultArg[{n}] must be Current or Temp", states.span("ResultArg", n))
        color_keys = [("ColorOp", n)] + [(f"ColorArg{i}", n) for i in (1, 2, 0)]
        alpha_keys = [("AlphaOp", n)] + [(f"AlphaArg{i}", n) for i in (1, 2, 0)]
        stages.append(Stage(
            index=n, color=color, alpha=alpha, result=result,
            tci=states.integer("TexCoordIndex", n), ttff=states.integer("TextureTransformFlags", n),
            texture=textures[n],
            span=states.first_span(color_keys + alpha_keys + [("Texture", n), ("Sampler", n)]),
            color_span=states.first_span(color_keys), alpha_span=states.first_span(alpha_keys),
        ))
    _resolve_textures(states, stages)
    return stages


def _resolve_textures(states: PassStates, stages: list[Stage]) -> None:
    """Apply the unbound-texture rule and decide which stages sample their texture."""
    for k, st in enumerate(stages):
        bound = st.texture.texture is not None
        groups = [("color", st.color)]
        if st.alpha_active:
            groups.append(("alpha", st.alpha))
        for label, g in groups:
            if st.is_bump or bound or not g.reads_texture():
                continue
            g.fallback = True
            prefix = "Color" if label == "color" else "Alpha"
            keys = [(f"{prefix}Op", st.index)] + [(f"{prefix}Arg{i}", st.index) for i, _ in g.used_args()]
            if any(states.is_set(name, idx) for name, idx in keys):
                states.diagnostics.warn(
                    f"stage {st.index}: {prefix}Op {enum_name('TOP', g.op)} reads Texture but no texture is "
                    f"bound to stage {st.index}; ffpipe treats it as SELECTARG1 (Current), as Wine does",
                    states.first_span(keys))
        if st.is_bump and not bound:
            states.diagnostics.warn(f"stage {st.index}: {enum_name('TOP', st.color.op)} has no bump texture "
                                    "bound; the next stage is not perturbed", st.color_span)
        prev = stages[k - 1] if k else None
        premodulated = prev is not None and ops.PREMODULATE in (prev.color.op, prev.alpha.op)
        st.samples = bound and (
            st.is_bump
            or (not st.color.fallback and st.color.reads_texture())
            or (st.alpha_active and not st.alpha.fallback and st.alpha.reads_texture())
            or premodulated)


def reads_specular(states: PassStates, stages: list[Stage]) -> bool:
    """Whether the lowered chain reads SPECULAR (an argument, or the SpecularEnable add)."""
    return states.boolean("SpecularEnable") or any(st.reads(TA["SPECULAR"]) for st in stages)
