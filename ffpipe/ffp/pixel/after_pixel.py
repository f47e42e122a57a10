"""What D3D9 does to a pixel's colour after the pixel stage, before blending: fog and the alpha test.

One implementation serves both pixel stages: the texture-stage chain (stages.py) calls these on its
CURRENT register, and a compiled pixel shader gets them appended to a copy of its program, because D3D9
applies the alpha test after any pixel shader and (vertex) fog after ps_1_x / ps_2_x shaders.
"""

from __future__ import annotations

import re
from collections.abc import Callable

from ...diagnostics import EffectError
from ...ir.module import ParamRef
from ...ir.nodes import TRUE, Assign, Comment, Discard, Expr, Program, Var
from ...ir.types import FLOAT, FLOAT4, Type
from .. import build as b
from ..fog import FOG_DEPTH, fog_factor, fog_mode
from ..program_builder import ProgramBuilder, UniformValue
from ..read import PassStates
from ..states import ENUMS, enum_name

CMP = ENUMS["CMP"]
# Discard when the alpha test fails: the comparison that is true exactly when `a FUNC ref` is false.
_FAIL = {CMP["LESS"]: ">=", CMP["EQUAL"]: "!=", CMP["LESSEQUAL"]: ">", CMP["GREATER"]: "<=",
         CMP["NOTEQUAL"]: "==", CMP["GREATEREQUAL"]: "<"}

MARKER = "ffp after the pixel shader: clip planes, fog and alpha test"
CLIP_DISTANCE_STEM = "CLIPDISTANCE"
# `compile ps_2_0 main()`, or an assembly block's version: `asm { ps_3_0 ...` (`ps.1.1` spelled with dots).
_PROFILE = re.compile(r"(?:compile\s+|asm\s*\{(?:\s|//[^\n]*|;[^\n]*)*)([A-Za-z0-9_.]+)", re.IGNORECASE)


def emit_fog(states: PassStates, f: ProgramBuilder, vertex_outputs: dict[str, Type],
             color: Callable[[], Var]) -> None:
    """rgb = lerp(FogColor, rgb, fog factor) on the float4 `color()`. The factor is table fog's, computed
    here from the pixel's interpolated FOGDEPTH0 when the vertex stage hands one on, else FOG0's."""
    span = states.span("FogEnable")
    mode = fog_mode(states)
    if FOG_DEPTH in vertex_outputs and mode is not None and mode[0] == "table":
        def uniform(name: str, state: str) -> Expr:
            return b.ref(f.scalar_uniform(name, states.number_or_ref(state)))

        depth = b.comp(b.ref(f.input(FOG_DEPTH, vertex_outputs[FOG_DEPTH])), 0)
        f.emit(Comment(f"table fog ({enum_name('FOG', mode[1])}) of the pixel's depth", span))
        factor: Expr = fog_factor(uniform, mode[1], depth)
    elif (fog_type := vertex_outputs.get("FOG0")) is not None:
        factor = b.sat(b.comp(b.ref(f.input("FOG0", fog_type)), 0))
    else:
        states.diagnostics.warn("FogEnable is TRUE but the vertex program writes no FOG0; ffpipe uses the "
                                "fog factor 1 (no fog)", span)
        return
    fog_color = b.swz(b.ref(f.uniform("ffp_fogcolor", FLOAT4, states.color_or_ref("FogColor"))), "xyz")
    f.emit(Comment("FogEnable: rgb = lerp(FogColor, rgb, fog factor)", span))
    fog = f.local("fog", FLOAT)
    f.emit(Assign(fog, factor, span=span))
    target = color()
    rgb = b.add(b.mul(b.swz(b.ref(target), "xyz"), b.ref(fog)), b.mul(fog_color, b.sub(1.0, b.ref(fog))))
    f.emit(Assign(target, rgb, (0, 1, 2), span=span))


def emit_clip_discard(f: ProgramBuilder, vertex_outputs: dict[str, Type]) -> None:
    """Discard the pixel where an interpolated user clip distance (CLIPDISTANCEi) is negative."""
    for semantic, type_ in sorted(vertex_outputs.items()):
        if semantic.startswith(CLIP_DISTANCE_STEM):
            f.emit(Comment(f"user clip plane {semantic[len(CLIP_DISTANCE_STEM):]}: discard where the distance < 0"))
            f.emit(Discard(b.binary("<", b.comp(b.ref(f.input(semantic, type_)), 0), 0.0)))


def emit_alpha_test(states: PassStates, f: ProgramBuilder, alpha: Callable[[], Expr]) -> None:
    """Discard where round(sat(alpha) * 255) AlphaFunc AlphaRef fails (the comparison D3D9 makes on the
    8-bit value)."""
    func = states.integer("AlphaFunc")
    span = states.first_span([("AlphaFunc", None), ("AlphaRef", None), ("AlphaTestEnable", None)])
    f.emit(Comment(f"AlphaTestEnable: keep the pixel where round(alpha * 255) {enum_name('CMP', func)} AlphaRef",
                   span))
    if func == CMP["ALWAYS"]:
        return
    if func == CMP["NEVER"]:
        f.emit(Discard(TRUE, span=span))
        return
    if func not in _FAIL:
        raise EffectError(f"AlphaFunc = {func} is not a comparison", states.span("AlphaFunc"))
    ref_value = states.raw("AlphaRef")
    value = ref_value if isinstance(ref_value, ParamRef) else float(states.integer("AlphaRef") & 0xFF)
    ref = b.ref(f.scalar_uniform("ffp_alpharef", value))
    a8 = b.call("floor", b.add(b.mul(b.sat(alpha()), 255.0), 0.5))
    f.emit(Discard(b.binary(_FAIL[func], a8, ref), span=span))


def shader_profile(program: Program) -> str | None:
    """The profile a compiled program names (`compile ps_2_0 main()`), read from the source at its span;
    None when the program did not come from such text."""
    span = program.span
    if span is None or span.source is None or span.line <= 0:
        return None
    lines = span.source.text.splitlines(keepends=True)
    offset = sum(len(line) for line in lines[: span.line - 1]) + span.col - 1
    match = _PROFILE.match(span.source.text, offset)
    return match.group(1).lower().replace(".", "_") if match else None


def fog_applies(program: Program) -> bool:
    """D3D9 fogs after ps_1_x and ps_2_x shaders; a ps_3_0 shader computes its own fog."""
    profile = shader_profile(program)
    return profile is None or not profile.startswith("ps_3")


def extend_pixel_shader(states: PassStates, program: Program, constants: dict[str, UniformValue],
                        vertex_outputs: dict[str, Type]) -> Program:
    """`program` itself when the pass enables neither fog nor the alpha test; otherwise a copy with them
    appended after its own statements (the program may be shared by other passes, so it is not changed)."""
    fog = states.boolean("FogEnable") and fog_applies(program)
    test = states.boolean("AlphaTestEnable")
    clip = any(s.startswith(CLIP_DISTANCE_STEM) for s in vertex_outputs)
    out = program.output("COLOR0")
    if not (fog or test or clip) or out is None or out.type != FLOAT4:
        return program
    f = ProgramBuilder.extending(program, constants)
    f.emit(Comment(MARKER, states.first_span([("FogEnable", None), ("AlphaTestEnable", None)])))
    emit_clip_discard(f, vertex_outputs)
    if fog:
        emit_fog(states, f, vertex_outputs, lambda: out)
    if test:
        emit_alpha_test(states, f, lambda: b.swz(b.ref(out), "w"))
    return f.finish()
