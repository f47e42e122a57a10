"""Apply a pass's output-merger and rasterizer state (RenderState, D3D9 enums) to the GL context."""

from __future__ import annotations

from typing import Any

from ..back.glsl import conventions
from ..ffp.states import ENUMS
from ..ir.module import RenderState
from .gl import FILL, FRONT_AND_BACK, GL, LINE, POINT, POINT_SPRITE_COORD_ORIGIN, UPPER_LEFT

# D3D FillMode -> glPolygonMode (POINT and WIREFRAME draw a triangle's vertices or edges)
_POLYGON_MODE = {ENUMS["FILL"]["POINT"]: POINT, ENUMS["FILL"]["WIREFRAME"]: LINE, ENUMS["FILL"]["SOLID"]: FILL}
# moderngl spells depth functions as operators.
_DEPTH_FUNC_TEXT = {0x0200: "0", 0x0201: "<", 0x0202: "==", 0x0203: "<=", 0x0204: ">", 0x0205: "!=",
                    0x0206: ">=", 0x0207: "1"}


def apply(ctx: Any, gl: GL, fbo: Any, state: RenderState) -> None:
    import moderngl

    if state.z_enable:  # D3DZB_TRUE and USEW; with the test off GL writes no depth either, as in D3D
        ctx.enable(moderngl.DEPTH_TEST)
        ctx.depth_func = _DEPTH_FUNC_TEXT[conventions.DEPTH_FUNC[state.z_func]]
    else:
        ctx.disable(moderngl.DEPTH_TEST)
    fbo.depth_mask = bool(state.z_write)

    front = conventions.cull_face(state.cull_mode)
    if front is None:
        ctx.disable(moderngl.CULL_FACE)
    else:
        ctx.enable(moderngl.CULL_FACE)
        ctx.front_face = "cw" if front == conventions.GL_CW else "ccw"
        ctx.cull_face = "back"

    if state.alpha_blend:
        ctx.enable(moderngl.BLEND)
        ctx.blend_func = conventions.blend_func(state.src_blend, state.dest_blend)
        ctx.blend_equation = conventions.BLEND_EQUATION[state.blend_op]
        gl.glBlendColor(*(float(c) for c in state.blend_factor))
    else:
        ctx.disable(moderngl.BLEND)
    fbo.color_mask = conventions.color_mask(state.color_write)
    # Points take their size from the vertex shader; lines are one pixel wide; flat colours come from the
    # first vertex of a primitive, D3D9's provoking vertex (GL's default is the last).
    ctx.enable(moderngl.PROGRAM_POINT_SIZE)
    ctx.line_width = 1.0
    gl.glPolygonMode(FRONT_AND_BACK, _POLYGON_MODE.get(state.fill_mode, FILL))
    ctx.provoking_vertex = moderngl.FIRST_VERTEX_CONVENTION if state.flat_shading else moderngl.LAST_VERTEX_CONVENTION
    gl.glPointParameteri(POINT_SPRITE_COORD_ORIGIN, UPPER_LEFT)
    fbo.use()  # moderngl applies the framebuffer's masks when it binds it


def reset_for_clear(fbo: Any) -> None:
    """glClear obeys the write masks: open them all before clearing."""
    fbo.color_mask = (True, True, True, True)
    fbo.depth_mask = True
    fbo.use()
