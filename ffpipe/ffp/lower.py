"""`lower_pass`: turn a pass's states into the typed fields back ends read (render state, sampler bindings,
internal constants, fixed-function programs, vertex epilogue)."""

from __future__ import annotations

from ..diagnostics import Diagnostics
from ..ir.module import Effect, Pass, PassShader, StateValue
from ..ir.nodes import Program
from .epilogue import vertex_epilogue
from .ignored import warn_ignored_states, warn_unemulated_inputs
from .pixel.after_pixel import extend_pixel_shader
from .pixel.chain import Stage, read_chain, reads_specular
from .pixel.stages import lower_fragment
from .program_builder import UniformValue
from .read import DeviceLike, PassStates
from .render import lower_render_state
from .samplers import STAGE_SAMPLER, SamplerResolver
from .states import MAX_STAGES
from .texcoord import CoordSet, coord_set, has_matrix, matrix_is_identity, transform_count, ttff_span
from .vertex.clip_planes import with_clip_distances
from .vertex.fog import with_fog_depth
from .vertex.program import build_fixed_vertex

FFP_FRAGMENT = "ffp_fragment"
FFP_VERTEX = "ffp_vertex"


def _shader(states: PassStates, name: str, current: Program | None, ffp_name: str,
            constants: dict[str, UniformValue], consumed: list[str]) -> Program | None:
    """The compiled program a pass uses for VertexShader/PixelShader, or None for the fixed function; an
    assembly shader (a PassShader) gives its program for this pass and adds the states it reads to
    `consumed`."""
    sv = states.get(name)
    if sv is not None:
        if isinstance(sv.value, PassShader):
            consumed.extend(sv.value.consumes)
            return sv.value.program_for(states, constants)
        return sv.value if isinstance(sv.value, Program) else None
    if current is not None and current.name != ffp_name:
        # A pass built without the state: record it, so lowering again starts from this program and not
        # from the copy this lowering makes of it.
        states.pass_.states[(name, None)] = StateValue(current, current.span)
        return current
    return None


def _shader_coord_sets(states: PassStates, fragment: Program) -> list[CoordSet]:
    """The coordinate sets a compiled pixel shader reads from the fixed-function vertex stage."""
    indices = sorted({int(v.semantic[len("TEXCOORD"):]) for v in fragment.inputs
                      if v.semantic and v.semantic.startswith("TEXCOORD")})
    return [coord_set(states, n) for n in indices if n < MAX_STAGES]


def _warn_vertex_shader_states(states: PassStates, stages: list[Stage]) -> None:
    """Fixed-function vertex states a vertex shader makes D3D9 ignore (coordinate generation,
    TextureTransform)."""
    for st in stages:
        if not st.samples:
            continue
        if st.texgen:
            states.diagnostics.warn(f"TexCoordIndex[{st.index}] generates coordinates, which only the "
                                    "fixed-function vertex stage does; with a vertex shader ffpipe reads "
                                    f"TEXCOORD{st.coord_index}", states.span("TexCoordIndex", st.index))
        count = transform_count(states, st.coords)
        if has_matrix(count) and not matrix_is_identity(states, st.index):
            states.diagnostics.warn(
                f"TextureTransform[{st.index}] is ignored under a vertex shader (as in D3D9, only the "
                "fixed-function vertex stage applies it); TextureTransformFlags COUNT"
                f"{count} only picks the component PROJECTED divides by", ttff_span(states, st.index))


def lower_pass(effect: Effect, pass_: Pass, diagnostics: Diagnostics, device: DeviceLike | None = None) -> None:
    """Fill pass_.render, .samplers, .constants, .fragment (PixelShader NULL/absent, or a compiled one with
    fog / alpha test appended), .vertex (VertexShader NULL/absent) and apply the vertex epilogue, reading
    each state from the pass, else from `device` (the host's device state), else its D3D9 default. Running
    it again on the same pass gives the same result.
    """
    states = PassStates(effect, pass_, diagnostics, device)
    pass_.render = lower_render_state(states)
    resolver = SamplerResolver(states)
    constants = {k: v for k, v in pass_.constants.items() if not k.startswith("ffp_")}

    consumed: list[str] = []
    vertex = _shader(states, "VertexShader", pass_.vertex, FFP_VERTEX, constants, consumed)
    shader = _shader(states, "PixelShader", pass_.fragment, FFP_FRAGMENT, constants, consumed)

    textures = [resolver.stage(n) for n in range(MAX_STAGES)] if shader is None else []
    stages: list[Stage] = read_chain(states, textures) if shader is None else []

    fixed_vertex = vertex is None
    if vertex is None:
        if shader is None:
            coords = [st.coords for st in stages if st.samples]
            specular = reads_specular(states, stages)
        else:
            coords = _shader_coord_sets(states, shader)
            specular = shader.input("COLOR1") is not None
        vertex, coord_semantic = build_fixed_vertex(states, coords, specular, constants)
    else:
        _warn_vertex_shader_states(states, stages)
        vertex = with_fog_depth(states, with_clip_distances(states, vertex, constants), constants)

        def coord_semantic(st: Stage) -> str:
            return f"TEXCOORD{st.coord_index}"

    outputs = {v.semantic: v.type for v in vertex.outputs if v.semantic}
    samplers = {}
    if shader is None:
        fragment = lower_fragment(states, stages, constants, coord_semantic, outputs, FFP_FRAGMENT)
        for var in fragment.samplers:
            st = textures[int(var.name[len(STAGE_SAMPLER.format("")):])]
            samplers[var.name] = resolver.binding(st) if st.texture else None
    else:
        fragment = extend_pixel_shader(states, shader, constants, outputs)
        samplers.update(resolver.program_bindings(fragment))
        warn_unemulated_inputs(states, fragment)
    if vertex.samplers:
        samplers.update(resolver.program_bindings(vertex))
    warn_ignored_states(states, resolver.used, fixed_vertex, tuple(consumed))

    pass_.samplers = {k: v for k, v in samplers.items() if v is not None}
    pass_.constants = constants
    pass_.fragment = fragment
    pass_.vertex = vertex_epilogue(vertex, fragment)
