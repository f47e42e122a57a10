"""Lower the texture-stage chain of a pass (PixelShader = NULL) into an IR fragment program.

As Mesa lowers GL texenv state: the stage states are data (chain.py), each op emits its formula from the
table in ops.py, and the result is an ordinary program that no back end knows came from stages. Internal
uniforms (`ffp_tfactor`, `ffp_constant{n}`, ...) carry the state values, so one program serves every value of
them; their values go into the pass's constants.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ...ir.module import ParamRef
from ...ir.nodes import Assign, Comment, Expr, Program, Sample, Swizzle, Var
from ...ir.types import FLOAT, FLOAT4, Type, mat, vec
from .. import build as b
from ..program_builder import ProgramBuilder, UniformValue
from ..read import PassStates
from ..samplers import STAGE_SAMPLER
from ..states import TA_ALPHAREPLICATE, TA_COMPLEMENT, TA_SOURCE_MASK, enum_name
from ..texcoord import divisor_component, transform_count, ttff_span
from . import ops
from .after_pixel import emit_alpha_test, emit_clip_discard, emit_fog
from .chain import TA, Stage


@dataclass
class Bump:
    """What a BUMPENVMAP stage hands to the next one: its texel and the uniforms of its matrix/luminance."""

    stage: Stage
    texel: Var
    matrix: Expr
    luminance: tuple[Expr, Expr] | None  # (BumpEnvLScale, BumpEnvLOffset)


def as_color4(x: Expr) -> Expr:
    """A COLOR input of any width as float4 (missing components from (0, 0, 0, 1))."""
    n = x.type.size
    if x.type == FLOAT4:
        return x
    if n == 1:
        return b.float4(x, x, x, 1.0)
    return b.float4(x, *([0.0] * (3 - n)), 1.0) if n < 4 else b.swz(x, "xyzw")


class StageLowering:
    """Emits the chain of `stages` into a ProgramBuilder."""

    def __init__(self, states: PassStates, stages: list[Stage], builder: ProgramBuilder,
                 coord_semantic: Callable[[Stage], str], vertex_outputs: dict[str, Type]):
        self.states = states
        self.warn = states.diagnostics.warn
        self.stages = stages
        self.f = builder
        self.coord_semantic = coord_semantic
        self.vertex_outputs = vertex_outputs
        self.cur = self.f.local("cur", FLOAT4)
        # CURRENT starts as DIFFUSE: until a stage writes it, reads of CURRENT read DIFFUSE itself.
        self._cur_written = False
        self._temp: Var | None = None

    # -- registers and sources -------------------------------------------------------------------------------

    @property
    def diffuse(self) -> Expr:
        """DIFFUSE, declaring the COLOR0 input on first use (a chain that never reads it has no input)."""
        return as_color4(b.ref(self._color_input("COLOR0")))

    def _color_input(self, semantic: str) -> Var:
        type_ = self.vertex_outputs.get(semantic, FLOAT4)
        return self.f.input(semantic, type_)

    def specular(self) -> Expr:
        return as_color4(b.ref(self._color_input("COLOR1")))

    def temp(self) -> Var:
        if self._temp is None:
            self._temp = self.f.local("temp", FLOAT4, b.splat(0.0, FLOAT4))
        return self._temp

    def tfactor(self) -> Expr:
        value = self.states.color_or_ref("TextureFactor")
        var = b.ref(self.f.uniform("ffp_tfactor", FLOAT4, value))
        return b.sat(var) if isinstance(value, ParamRef) else var

    def constant(self, st: Stage) -> Expr:
        n = st.index
        if not self.states.is_set("Constant", n):
            self.warn(f"stage {n} reads Constant, which the pass never sets; ffpipe uses 0 (Wine and DXVK; "
                      "the documentation says 0xFFFFFFFF)", st.span)
        value = self.states.color_or_ref("Constant", n)
        var = b.ref(self.f.uniform(f"ffp_constant{n}", FLOAT4, value))
        return b.sat(var) if isinstance(value, ParamRef) else var

    def current(self, st: Stage | None = None) -> Expr:
        """CURRENT as a stage reads it (on stage 0, and until a stage writes it, that is DIFFUSE)."""
        if (st is not None and st.index == 0) or not self._cur_written:
            return self.diffuse
        return b.ref(self.cur)

    def cur_for_update(self) -> Expr:
        """CURRENT before a masked write: materialise the register first if no stage wrote it yet."""
        if not self._cur_written:
            self.f.emit(Assign(self.cur, self.diffuse))
            self._cur_written = True
        return b.ref(self.cur)

    def _cur_register(self) -> Var:
        self.cur_for_update()
        return self.cur

    def source(self, src: int, st: Stage, tex: Var | None) -> Expr:
        if src == TA["DIFFUSE"]:
            return self.diffuse
        if src == TA["CURRENT"]:
            return self.current(st)
        if src == TA["TEXTURE"]:
            assert tex is not None, "a stage reading TEXTURE samples it"
            return b.ref(tex)
        if src == TA["TFACTOR"]:
            return self.tfactor()
        if src == TA["SPECULAR"]:
            return self.specular()
        if src == TA["TEMP"]:
            return b.ref(self.temp())
        return self.constant(st)

    def arg(self, flags: int, st: Stage, tex: Var | None, is_color: bool, label: str) -> ops.Arg:
        """One argument with COMPLEMENT then ALPHAREPLICATE applied, in the group's shape."""
        src = self.source(flags & TA_SOURCE_MASK, st, tex)
        alpha = b.swz(src, "w")
        value = (b.swz(src, "www") if flags & TA_ALPHAREPLICATE else b.swz(src, "xyz")) if is_color else alpha
        if flags & TA_COMPLEMENT:
            alpha = b.sub(1.0, alpha)
            value = b.sub(1.0, value)
            var = self.f.local(label, value.type)
            self.f.emit(Assign(var, value, span=st.color_span if is_color else st.alpha_span))
            value = b.ref(var)
            if not is_color:
                alpha = value
        return ops.Arg(value, alpha)

    # -- one channel group -----------------------------------------------------------------------------------

    def group_value(self, st: Stage, is_color: bool, tex: Var | None) -> Expr:
        g = st.color if is_color else st.alpha
        if g.fallback:
            cur = self.current(st)
            return b.swz(cur, "xyz") if is_color else b.swz(cur, "w")
        prefix = "c" if is_color else "a"
        args = {i: self.arg(flags, st, tex, is_color, f"s{st.index}_{prefix}arg{i}")
                for i, flags in g.used_args()}
        blend = {
            "diffuse": lambda: b.swz(self.diffuse, "w"),
            "texture": lambda: b.swz(b.ref(tex), "w"),  # type: ignore[arg-type]
            "tfactor": lambda: b.swz(self.tfactor(), "w"),
            "current": lambda: b.swz(self.current(st), "w"),
        }
        emit = g.opdef.emit
        assert emit is not None
        return emit(ops.OpInputs(args, blend, is_color))

    # -- texture coordinates ---------------------------------------------------------------------------------

    def coordinate(self, st: Stage, bump: Bump | None) -> tuple[Expr, str]:
        """The coordinate stage `st` samples with and the Sample mode."""
        semantic = self.coord_semantic(st)
        out_type = self.vertex_outputs.get(semantic)
        span = self.states.first_span([("TexCoordIndex", st.index), ("TextureTransformFlags", st.index)]) \
            or st.span
        if out_type is None or out_type.base != "float" or out_type.is_matrix:
            self.warn(f"stage {st.index} samples with {semantic}, which the vertex program does not write; "
                      "ffpipe uses (0, 0)", span)
            coord: Expr = b.const(0.0, 0.0)
            width = 2
        else:
            coord = b.ref(self.f.input(semantic, out_type))
            width = out_type.size
        # The fixed-function vertex stage has applied TextureTransform already; under a vertex shader
        # D3D9 ignores the matrix. Only the PROJECTED divide happens here (texcoord.py).
        cs = st.coords
        count = transform_count(self.states, cs)
        divisor: Expr | None = None
        if cs.projected:
            k = divisor_component(count, width)
            if count == 1:
                self.warn(f"TextureTransformFlags[{st.index}] = COUNT1 | PROJECTED divides by the only "
                          "component; ffpipe does not project", span)
            elif k >= width:
                self.warn(f"TextureTransformFlags[{st.index}] = COUNT{count} | PROJECTED divides by "
                          f".{'xyzw'[k]}, which {semantic} ({width} components) lacks; ffpipe does not "
                          "project", ttff_span(self.states, st.index))
            elif k >= 1:
                divisor = b.comp(coord, k)
        uv = b.swz(coord, "xy") if width >= 2 else b.float2(coord, 0.0)
        if divisor is not None and bump is None:
            return b.float4(uv, 0.0, divisor), "proj"
        if divisor is not None:
            uv = b.div(uv, divisor)
        if bump is not None:
            uv = b.add(uv, self.perturbation(bump))
        return uv, "plain"

    def perturbation(self, bump: Bump) -> Expr:
        return bump_offset(b.ref(bump.texel), bump.matrix)

    def bump_uniforms(self, st: Stage) -> tuple[Expr, tuple[Expr, Expr] | None]:
        return bump_uniforms(self.states, self.f, st.index, st.color.op == ops.BUMPENVMAPLUMINANCE)

    # -- the chain -------------------------------------------------------------------------------------------

    def run(self) -> None:
        bump: Bump | None = None
        premodulate: tuple[bool, bool] | None = None
        last = len(self.stages) - 1
        for k, st in enumerate(self.stages):
            self.f.emit(Comment(st.describe("color"), st.color_span or st.span))
            if not st.is_bump and st.color.op != ops.DOTPRODUCT3:
                text = st.describe("alpha") if st.alpha_active else \
                    f"stage {st.index}: AlphaOp = {enum_name('TOP', st.alpha.op)} (alpha passes through)"
                self.f.emit(Comment(text, st.alpha_span or st.span))
            tex = self.sample(st, bump) if st.samples else None
            if premodulate is not None:
                self.apply_premodulate(st, tex, premodulate)
            bump, premodulate = None, None
            if st.is_bump:
                if tex is not None:
                    bump = Bump(st, tex, *self.bump_uniforms(st))
                continue
            color = self.group_value(st, True, tex)
            if st.color.op == ops.DOTPRODUCT3 and not st.color.fallback:
                d = self.f.local(f"s{st.index}_dot", FLOAT)
                assert isinstance(color, Swizzle)
                self.f.emit(Assign(d, color.base, span=st.color_span))
                color, alpha = b.swz(b.ref(d), "xxx"), b.ref(d)
            elif st.alpha_active:
                alpha = self.group_value(st, False, tex)
            else:
                alpha = b.swz(self.current(st), "w")
            target = self.cur
            if st.result == TA["TEMP"]:
                if k == last:
                    self.warn(f"stage {st.index} is the last active stage and its ResultArg is Temp; "
                              "the last stage always writes Current", self.states.span("ResultArg", st.index))
                else:
                    target = self.temp()
            self.f.emit(Assign(target, b.float4(color, alpha), span=st.color_span or st.span))
            if target is self.cur:
                self._cur_written = True
            if ops.PREMODULATE in (st.color.op, st.alpha.op):
                premodulate = (st.color.op == ops.PREMODULATE,
                               st.alpha_active and st.alpha.op == ops.PREMODULATE)

    def sample(self, st: Stage, bump: Bump | None) -> Var:
        coord, mode = self.coordinate(st, bump)
        sampler = self.f.sampler(STAGE_SAMPLER.format(st.index))
        tex = self.f.local(f"tex{st.index}", FLOAT4)
        span = st.texture.span or st.span
        self.f.emit(Assign(tex, Sample(sampler, coord, mode), span=span))
        if bump is not None and bump.luminance is not None:
            scale, offset = bump.luminance
            lum = b.sat(b.add(b.mul(b.swz(b.ref(bump.texel), "z"), scale), offset))
            self.f.emit(Comment(f"stage {st.index}: texel scaled by the luminance of stage "
                                f"{bump.stage.index} (BUMPENVMAPLUMINANCE)", bump.stage.color_span))
            self.f.emit(Assign(tex, b.mul(b.ref(tex), lum), span=bump.stage.color_span))
        return tex

    def apply_premodulate(self, st: Stage, tex: Var | None, which: tuple[bool, bool]) -> None:
        prev = self.stages[self.stages.index(st) - 1]
        if tex is None:
            self.warn(f"stage {prev.index} is PREMODULATE but stage {st.index} has no texture; "
                      "Current is not modulated", prev.span)
            return
        self.f.emit(Comment(f"stage {st.index}: Current modulated by this stage's texture "
                            f"(PREMODULATE on stage {prev.index})", prev.span))
        mask = (0, 1, 2) * which[0] + (3,) * which[1]
        swizzle = "xyzw"[0:3] * which[0] + "w" * which[1]
        if mask:
            cur, t = self.cur_for_update(), b.ref(tex)
            self.f.emit(Assign(self.cur, b.mul(b.swz(cur, swizzle), b.swz(t, swizzle)), mask, span=prev.span))

    # -- after the stages ------------------------------------------------------------------------------------

    def finish(self) -> None:
        """Specular add, fog, alpha test and the COLOR0 output (after the last stage)."""
        st = self.states
        if st.boolean("SpecularEnable"):
            self.f.emit(Comment("SpecularEnable: Current.rgb += Specular.rgb", st.span("SpecularEnable")))
            rgb = b.sat(b.add(b.swz(self.cur_for_update(), "xyz"), b.swz(self.specular(), "xyz")))
            self.f.emit(Assign(self.cur, rgb, (0, 1, 2), span=st.span("SpecularEnable")))
        if st.boolean("FogEnable"):
            emit_fog(st, self.f, self.vertex_outputs, self._cur_register)
        if st.boolean("AlphaTestEnable"):
            emit_alpha_test(st, self.f, lambda: b.swz(self.current(), "w"))
        out = self.f.output("COLOR0", FLOAT4)
        self.f.emit(Assign(out, self.current()))
        if not self._cur_written:
            self.f.program.locals.remove(self.cur)


def bump_offset(texel: Expr, matrix: Expr) -> Expr:
    """(du, dv) of a bump texel times a BumpEnvMat (row vector): u + M00 du + M10 dv. The RGBA8 texel is read
    as the signed pair a bump-map format holds: (255 x - 128) / 127."""
    du = b.div(b.sub(b.mul(b.swz(texel, "x"), 255.0), 128.0), 127.0)
    dv = b.div(b.sub(b.mul(b.swz(texel, "y"), 255.0), 128.0), 127.0)
    return b.matmul(b.float2(du, dv), matrix)


def bump_uniforms(states: PassStates, f: ProgramBuilder, n: int, luminance: bool,
                  prefix: str = "ffp_") -> tuple[Expr, tuple[Expr, Expr] | None]:
    """Stage n's BumpEnvMat as a float2x2 expression over uniforms (and BumpEnvLScale/LOffset when
    `luminance`); the uniforms are named `<prefix>bumpenvmat<n>`, ... and take the states' values."""
    entries = [states.number_or_ref(f"BumpEnvMat{ij}", n) for ij in ("00", "01", "10", "11")]
    if all(isinstance(e, float) for e in entries):
        matrix: Expr = b.ref(f.uniform(f"{prefix}bumpenvmat{n}", mat(2, 2), tuple(entries)))  # type: ignore[arg-type]
    else:
        # A parameter can stand for one entry only: give each entry its own uniform.
        parts = [b.ref(f.scalar_uniform(f"{prefix}bumpenvmat{n}_{ij}", e))
                 for ij, e in zip(("00", "01", "10", "11"), entries, strict=True)]
        matrix = b.construct(mat(2, 2), *parts)
    if not luminance:
        return matrix, None
    scale = states.number_or_ref("BumpEnvLScale", n)
    offset = states.number_or_ref("BumpEnvLOffset", n)
    if isinstance(scale, float) and isinstance(offset, float):
        lum = b.ref(f.uniform(f"{prefix}bumpenvl{n}", vec(2), (scale, offset)))
        scale_e, offset_e = b.swz(lum, "x"), b.swz(lum, "y")
    else:
        scale_e = b.ref(f.scalar_uniform(f"{prefix}bumpenvl{n}_scale", scale))
        offset_e = b.ref(f.scalar_uniform(f"{prefix}bumpenvl{n}_offset", offset))
    return matrix, (scale_e, offset_e)


def lower_fragment(states: PassStates, stages: list[Stage], constants: dict[str, UniformValue],
                   coord_semantic: Callable[[Stage], str], vertex_outputs: dict[str, Type],
                   name: str = "ffp_fragment") -> Program:
    builder = ProgramBuilder(name, constants)
    lowering = StageLowering(states, stages, builder, coord_semantic, vertex_outputs)
    lowering.run()
    lowering.finish()
    emit_clip_discard(builder, vertex_outputs)
    program = builder.finish()
    program.span = states.pass_.span
    return program

