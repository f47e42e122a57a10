"""`lower_pass`: turn a pass's states into the typed fields back ends read (render state, sampler bindings,
internal constants, fixed-function programs, vertex epilogue)."""

from __future__ import annotations

from collections.abc import Collection

from ..diagnostics import Diagnostics
from ..ir.module import Effect, Pass
from ..ir.nodes import Program
from .chain import Stage, read_chain
from .epilogue import vertex_epilogue
from .read import PassStates
from .render import lower_render_state
from .samplers import STAGE_SAMPLER, SamplerResolver
from .stages import lower_fragment
from .states import MAX_STAGES
from .vertex import build_fixed_vertex

FFP_FRAGMENT = "ffp_fragment"
FFP_VERTEX = "ffp_vertex"


def _shader(states: PassStates, name: str, current: Program | None, ffp_name: str) -> Program | None:
    """The compiled program a pass uses for VertexShader/PixelShader, or None for the fixed function."""
    sv = states.get(name)
    if sv is not None:
        return sv.value if isinstance(sv.value, Program) else None
    if current is not None and current.name != ffp_name:
        return current
    return None


def lower_pass(effect: Effect, pass_: Pass, diagnostics: Diagnostics, *,
               vertex_attributes: Collection[str] | None = None) -> None:
    """Fill pass_.render, .samplers, .constants, .fragment (PixelShader NULL/absent), .vertex (VertexShader
    NULL/absent) and apply the vertex epilogue. Running it again on the same pass gives the same result.

    `vertex_attributes`: the mesh semantics, when known; the fixed-function vertex program passes COLOR0 /
    COLOR1 through only when they are present (otherwise the epilogue's constants apply).
    """
    states = PassStates(effect, pass_, diagnostics)
    pass_.render = lower_render_state(states)
    resolver = SamplerResolver(states)
    constants = {k: v for k, v in pass_.constants.items() if not k.startswith("ffp_")}

    vertex = _shader(states, "VertexShader", pass_.vertex, FFP_VERTEX)
    fragment = _shader(states, "PixelShader", pass_.fragment, FFP_FRAGMENT)

    textures = [resolver.stage(n) for n in range(MAX_STAGES)] if fragment is None else []
    stages: list[Stage] = read_chain(states, textures) if fragment is None else []

    if vertex is None:
        vertex, coord_semantic = build_fixed_vertex(states, stages, constants, vertex_attributes)
    else:
        for st in stages:
            if st.texgen and st.samples:
                diagnostics.warn(f"TexCoordIndex[{st.index}] generates coordinates, which only the "
                                 "fixed-function vertex stage does; with a vertex shader ffpipe reads "
                                 f"TEXCOORD{st.coord_index}", states.span("TexCoordIndex", st.index))

        def coord_semantic(st: Stage) -> str:
            return f"TEXCOORD{st.coord_index}"

    samplers = {}
    if fragment is None:
        outputs = {v.semantic: v.type for v in vertex.outputs if v.semantic}
        fragment = lower_fragment(states, stages, constants, coord_semantic, outputs, FFP_FRAGMENT)
        for var in fragment.samplers:
            n = int(var.name[len(STAGE_SAMPLER.format("")):])
            st = textures[n]
            samplers[var.name] = resolver.stage_binding(n)[0] if st.texture else None
    else:
        samplers.update(resolver.program_bindings(fragment))
    if vertex.samplers:
        samplers.update(resolver.program_bindings(vertex))

    pass_.samplers = {k: v for k, v in samplers.items() if v is not None}
    pass_.constants = constants
    pass_.fragment = fragment
    pass_.vertex = vertex_epilogue(vertex, fragment)
