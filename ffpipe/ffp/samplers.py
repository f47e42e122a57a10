"""Sampler bindings of a pass: which texture each program sampler reads, through which typed SamplerState.

Two ways to bind, as in D3D9 effects: the fixed-function form `Texture[n] = <T>` with pass-level
`MinFilter[n] = ...`, and `Sampler[n] = (S)` naming a `sampler_state` object. For a compiled pixel shader the
program's sampler variables are bound by name to the effect's samplers.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..diagnostics import EffectError, Span, suggest
from ..ir.module import ParamRef, SamplerBinding, SamplerDecl, SamplerState, StateValue, TextureDecl
from ..ir.nodes import Program
from .read import PassStates, d3dcolor_to_rgba, pad_rgba
from .states import FILTER_FALLBACK, MAX_SAMPLERS, SAMPLER_STATE, STATES, enum_name, lookup_state

# Sampler state name -> SamplerState field.
SAMPLER_FIELDS = {
    "MinFilter": "min_filter", "MagFilter": "mag_filter", "MipFilter": "mip_filter",
    "AddressU": "address_u", "AddressV": "address_v", "AddressW": "address_w",
    "BorderColor": "border_color", "MipMapLodBias": "mip_lod_bias", "MaxMipLevel": "max_mip_level",
    "MaxAnisotropy": "max_anisotropy",
}

STAGE_SAMPLER = "ffp_stage{}"


def stage_index(name: str) -> int | None:
    """n for a sampler variable named STAGE_SAMPLER.format(n), else None."""
    prefix = STAGE_SAMPLER.format("")
    rest = name[len(prefix):]
    return int(rest) if name.startswith(prefix) and rest.isdigit() else None


@dataclass
class StageTexture:
    """What one sampler index of a pass binds: the texture name (or None), its state, and where it was set."""

    texture: str | None
    states: dict[str, StateValue] = field(default_factory=dict)
    span: Span | None = None
    sampler: str | None = None


def _canonical_sampler_states(decl: SamplerDecl) -> dict[str, StateValue]:
    out: dict[str, StateValue] = {}
    for key, value in decl.states.items():
        d = lookup_state(key)
        if d is not None and d.scope == SAMPLER_STATE:
            out[d.name] = value
    return out


class SamplerResolver:
    """Resolves the texture/sampler objects a pass names against the effect's declarations."""

    def __init__(self, states: PassStates):
        self.states = states
        self.effect = states.effect
        # The sampler_state objects the pass binds, for the ignored-state warnings.
        self.used: list[SamplerDecl] = []

    def texture_name(self, value: object, span: Span | None, what: str) -> str | None:
        if value is None:
            return None
        if isinstance(value, TextureDecl):
            return value.name
        name = value.name if isinstance(value, ParamRef) else value if isinstance(value, str) else None
        if name is None:
            raise EffectError(f"{what} expects a texture, not {value!r}", span)
        if name not in self.effect.textures:
            raise EffectError(f"{what} names '{name}', which is not a texture of the effect"
                              + suggest(name, self.effect.textures), span)
        return name

    def sampler_decl(self, value: object, span: Span | None, what: str) -> SamplerDecl | None:
        if value is None or isinstance(value, SamplerDecl):
            return value
        name = value.name if isinstance(value, ParamRef) else value if isinstance(value, str) else None
        if name is None:
            raise EffectError(f"{what} expects a sampler, not {value!r}", span)
        decl = self.effect.samplers.get(name)
        if decl is None:
            raise EffectError(f"{what} names '{name}', which is not a sampler of the effect"
                              + suggest(name, self.effect.samplers), span)
        return decl

    def stage(self, n: int) -> StageTexture:
        """Sampler index n as the pass binds it: Sampler[n] first, then Texture[n] and `MinFilter[n]`-style
        pass states on top (the explicit per-index assignment wins)."""
        result = StageTexture(texture=None)
        sampler_sv = self.states.get("Sampler", n)
        if sampler_sv is not None:
            decl = self.sampler_decl(sampler_sv.value, sampler_sv.span, f"Sampler[{n}]")
            if decl is not None:
                self.used.append(decl)
                result.sampler = decl.name
                result.texture = self.texture_name(decl.texture, decl.span, f"sampler '{decl.name}'") \
                    if decl.texture is not None else None
                result.states.update(_canonical_sampler_states(decl))
                result.span = sampler_sv.span
        texture_sv = self.states.get("Texture", n)
        if texture_sv is not None:
            result.texture = self.texture_name(texture_sv.value, texture_sv.span, f"Texture[{n}]")
            result.span = texture_sv.span
        for state_name in SAMPLER_FIELDS:
            sv = self.states.get(state_name, n)
            if sv is not None:
                result.states[state_name] = sv
        return result

    def sampler_state(self, values: dict[str, StateValue]) -> SamplerState:
        """Typed SamplerState from state name -> value (D3D9 defaults for the rest)."""
        state = SamplerState()
        for name, sv in values.items():
            attr = SAMPLER_FIELDS.get(name)
            if attr is None:
                continue
            value = sv.value
            if isinstance(value, ParamRef):
                value = self.states.parameter_value(value, name)
                value = value if name == "BorderColor" else value[0]
            if name == "BorderColor":
                if isinstance(value, int):
                    value = d3dcolor_to_rgba(value)
                value = pad_rgba(value)
            elif name == "MipMapLodBias":
                value = float(value)
            elif name in ("MinFilter", "MagFilter"):
                value = self._filter(name, int(value), sv)
            else:
                value = int(value)
            setattr(state, attr, value)
        return state

    def _filter(self, name: str, value: int, sv: StateValue) -> int:
        """The min/mag filter ffpipe samples with (FILTER_FALLBACK), warning where it differs."""
        if value not in FILTER_FALLBACK:
            return value
        used, note = FILTER_FALLBACK[value]
        if note:
            self.states.diagnostics.warn(f"{name} = {enum_name('TEXF', value)} is not emulated; {note}",
                                         sv.span)
        return used

    def binding(self, st: StageTexture) -> SamplerBinding:
        """The typed binding of a sampler index as `stage` read it."""
        return SamplerBinding(st.texture, self.sampler_state(st.states), st.span)

    def program_bindings(self, program: Program) -> dict[str, SamplerBinding]:
        """Bind a compiled program's sampler variables by name; pass-level states of the index a
        `Sampler[n] = (S)` puts S at override S's own states."""
        index_of: dict[str, int] = {}
        for n in range(MAX_SAMPLERS):
            sv = self.states.get("Sampler", n)
            if sv is not None and isinstance(sv.value, ParamRef):
                index_of.setdefault(sv.value.name, n)
        out: dict[str, SamplerBinding] = {}
        for var in program.samplers:
            stage = stage_index(var.name)
            if stage is not None:  # an assembly shader's s<n> / stage n: the pass's Sampler[n], Texture[n]
                out[var.name] = self.binding(self.stage(stage))
                continue
            decl = self.effect.samplers.get(var.name)
            if var.name in index_of:
                out[var.name] = self.binding(self.stage(index_of[var.name]))
                continue
            if decl is None:
                self.states.diagnostics.warn(
                    f"sampler '{var.name}' of program '{program.name}' is not declared with a sampler_state; "
                    "it reads no texture", var.span)
                out[var.name] = SamplerBinding(None, SamplerState(), var.span)
                continue
            self.used.append(decl)
            texture = self.texture_name(decl.texture, decl.span, f"sampler '{decl.name}'") \
                if decl.texture is not None else None
            out[var.name] = SamplerBinding(texture, self.sampler_state(_canonical_sampler_states(decl)),
                                           decl.span)
        return out


assert all(STATES[n.lower()].scope == SAMPLER_STATE for n in SAMPLER_FIELDS)
