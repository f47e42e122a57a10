"""The typed output-merger and rasterizer state of a pass (RenderState) from its render states."""

from __future__ import annotations

from ..diagnostics import EffectError
from ..ir.module import ParamRef, RenderState
from .read import PassStates, pad_rgba
from .states import ENUMS


def lower_render_state(states: PassStates) -> RenderState:
    """Defaults come from states.py; a state naming a parameter reads the parameter's initializer."""
    z_enable = states.integer("ZEnable")
    if z_enable == ENUMS["ZB"]["USEW"]:
        states.diagnostics.warn("ZEnable = USEW: ffpipe uses a z-buffer (w-buffering is not emulated)",
                                states.span("ZEnable"))
    blend_factor = states.color_or_ref("BlendFactor")
    if isinstance(blend_factor, ParamRef):
        blend_factor = pad_rgba(states.parameter_value(blend_factor, "BlendFactor"))
    return RenderState(
        cull_mode=states.integer("CullMode"),
        z_enable=z_enable != 0,
        z_write=states.boolean("ZWriteEnable"),
        z_func=states.integer("ZFunc"),
        alpha_blend=states.boolean("AlphaBlendEnable"),
        src_blend=states.integer("SrcBlend"),
        dest_blend=states.integer("DestBlend"),
        blend_op=states.integer("BlendOp"),
        blend_factor=tuple(blend_factor),  # type: ignore[arg-type]
        color_write=states.integer("ColorWriteEnable") & 0xF,
        point_size=_number(states, "PointSize"),
        point_size_min=_number(states, "PointSize_Min"),
        point_size_max=_number(states, "PointSize_Max"),
        point_sprite=states.boolean("PointSpriteEnable"),
        flat_shading=states.integer("ShadeMode") == ENUMS["SHADE"]["FLAT"],
        fill_mode=_fill_mode(states),
    )


def _fill_mode(states: PassStates) -> int:
    mode = states.integer("FillMode")
    if mode not in ENUMS["FILL"].values():
        raise EffectError(f"FillMode = {mode} is not a fill mode (POINT, WIREFRAME, SOLID)", states.span("FillMode"))
    return mode


def _number(states: PassStates, name: str) -> float:
    """A float state the rasterizer needs as a number (a parameter reads its initializer)."""
    value = states.number_or_ref(name)
    return float(states.parameter_value(value, name)[0]) if isinstance(value, ParamRef) else value
