"""The fixed-function vertex program (VertexShader = NULL) as IR: transform, colours, texcoords, fog.

Lighting is not emulated: the mesh's vertex colours pass through (COLOR0 always, COLOR1 when the pixel
stage reads specular; the frame builder supplies D3D9's defaults for a mesh without them). Matrices are
uniforms that the binder fills by semantic (WORLDVIEWPROJECTION, ...). Each coordinate set n (a sampling
stage, or a TEXCOORDn a pixel shader reads) gets its own output TEXCOORDn: the mesh coordinate
TexCoordIndex names, or the camera-space coordinate its high bits generate, times TextureTransform[n] when
TextureTransformFlags has a count (spec.md 3.4), so the pixel stage reads TEXCOORDn.
"""

from __future__ import annotations

from collections.abc import Callable

from ..diagnostics import EffectError
from ..ir.nodes import VERTEX, Assign, Comment, Expr, Program, Var
from ..ir.types import FLOAT, FLOAT2, FLOAT3, FLOAT4, FLOAT4X4, mat, vec
from . import build as b
from .chain import Stage
from .program_builder import ProgramBuilder, UniformValue
from .read import PassStates
from .states import ENUMS, enum_name
from .texcoord import CoordSet, has_matrix, pad_coord, texture_matrix, transform_count, ttff_span

TCI = ENUMS["TSS_TCI"]
FOG = ENUMS["FOG"]

# Matrix uniforms of the fixed-function vertex stage: name -> semantic the binder fills them by.
MATRICES = {"ffp_worldviewproj": "WORLDVIEWPROJECTION", "ffp_worldview": "WORLDVIEW",
            "ffp_worldviewit": "WORLDVIEWINVERSETRANSPOSE"}


class FixedVertex:
    """Builds the program; eye-space position and normal are computed once, when a stage or fog needs them."""

    def __init__(self, states: PassStates, constants: dict[str, UniformValue]):
        self.states = states
        self.v = ProgramBuilder("ffp_vertex", constants, VERTEX, input_prefix="in_")
        self.pos = b.ref(self.v.input("POSITION0", FLOAT4))
        self._eye_pos: Expr | None = None
        self._eye_normal: Expr | None = None

    def matrix(self, name: str) -> Var:
        return self.v.bound_uniform(name, FLOAT4X4, MATRICES[name])

    def eye_position(self) -> Expr:
        if self._eye_pos is None:
            var = self.v.local("eye_pos", FLOAT3)
            self.v.emit(Assign(var, b.swz(b.matmul(self.pos, b.ref(self.matrix("ffp_worldview"))), "xyz")))
            self._eye_pos = b.ref(var)
        return self._eye_pos

    def eye_normal(self) -> Expr:
        if self._eye_normal is None:
            var = self.v.local("eye_normal", FLOAT3)
            n = b.ref(self.v.input("NORMAL0", FLOAT3))
            m3 = b.convert(b.ref(self.matrix("ffp_worldviewit")), mat(3, 3))
            value: Expr = b.matmul(n, m3)
            if self.states.boolean("NormalizeNormals"):
                value = b.call("normalize", value)
            self.v.emit(Assign(var, value))
            self._eye_normal = b.ref(var)
        return self._eye_normal

    def texgen(self, st: CoordSet) -> Expr:
        gen = st.texgen
        if gen == TCI["CAMERASPACENORMAL"]:
            return b.float4(self.eye_normal(), 1.0)
        if gen == TCI["CAMERASPACEPOSITION"]:
            return b.float4(self.eye_position(), 1.0)
        r = b.call("reflect", b.call("normalize", self.eye_position()), self.eye_normal())
        if gen == TCI["CAMERASPACEREFLECTIONVECTOR"]:
            return b.float4(r, 1.0)
        # SPHEREMAP: the references give no formula for D3D9's conventions, so this is ffpipe's choice (the
        # one effects/chrome.fx computes in HLSL). D3D eye space has y up and looks down +z, so the sphere
        # faces the eye along -z: m = 2 |r - (0, 0, 1)| = 2 sqrt(rx^2 + ry^2 + (rz - 1)^2). Texture v grows
        # downward, so a reflection pointing up samples the top of the image: v = 0.5 - ry / m.
        span = self.states.span("TexCoordIndex", st.index)
        self.states.diagnostics.warn(
            f"TexCoordIndex[{st.index}] = SPHEREMAP: D3D9 documents no formula; ffpipe uses "
            "u = r.x / m + 0.5, v = 0.5 - r.y / m, m = 2 |r - (0, 0, 1)| with r the eye-space reflection "
            "(the eye looks down +z, y up; texture v grows downward)", span)
        self.v.emit(Comment("SPHEREMAP: m = 2 |r - (0, 0, 1)|, u = r.x / m + 0.5, v = 0.5 - r.y / m "
                            "(eye space y up, texture v down)", span))
        rv = self.v.local(f"sphere_r{st.index}", FLOAT3)
        self.v.emit(Assign(rv, r))
        m = b.mul(2.0, b.call("length", b.sub(b.ref(rv), b.const(0.0, 0.0, 1.0)), type_=FLOAT))
        u = b.add(b.div(b.swz(b.ref(rv), "x"), m), 0.5)
        v = b.sub(0.5, b.div(b.swz(b.ref(rv), "y"), m))
        return b.float4(u, v, 0.0, 1.0)

    def fog(self) -> None:
        st = self.states
        table, vertex = st.integer("FogTableMode"), st.integer("FogVertexMode")
        mode = table or vertex
        if mode == FOG["NONE"]:
            return
        span = st.first_span([("FogTableMode", None), ("FogVertexMode", None), ("FogEnable", None)])
        if table:
            st.diagnostics.warn("FogTableMode (pixel fog) is evaluated per vertex from the eye-space depth "
                                "and interpolated", span)
        p = self.eye_position()
        d = b.call("length", p, type_=FLOAT) if st.boolean("RangeFogEnable") else b.swz(p, "z")

        def param(name: str, uniform: str) -> Expr:
            return b.ref(self.v.scalar_uniform(uniform, st.number_or_ref(name)))

        if mode == FOG["LINEAR"]:
            start, end = param("FogStart", "ffp_fogstart"), param("FogEnd", "ffp_fogend")
            factor: Expr = b.sat(b.div(b.sub(end, d), b.sub(end, start)))
        else:
            x = b.mul(d, param("FogDensity", "ffp_fogdensity"))
            if mode == FOG["EXP2"]:
                x = b.mul(x, x)
            factor = b.call("exp", b.binary("-", 0.0, x))
        self.v.emit(Comment(f"fog factor ({'table' if table else 'vertex'} mode {enum_name('FOG', mode)})",
                            span))
        self.v.emit(Assign(self.v.output("FOG0", FLOAT), factor, span=span))

    def build(self, coords: list[CoordSet], specular: bool) -> Program:
        st = self.states
        self.v.emit(Comment("fixed-function vertex stage: POSITION0 * World * View * Projection"))
        self.v.emit(Assign(self.v.output("POSITION0", FLOAT4),
                           b.matmul(self.pos, b.ref(self.matrix("ffp_worldviewproj")))))
        colours = ("COLOR0", "COLOR1") if specular else ("COLOR0",)
        self.v.emit(Comment(f"no lighting: the vertex colours pass through ({', '.join(colours)})"))
        for semantic in colours:
            self.v.emit(Assign(self.v.output(semantic, FLOAT4), b.ref(self.v.input(semantic, FLOAT4))))
        for cs in coords:
            self.texcoord(cs)
        if st.boolean("FogEnable"):
            self.fog()
        return self.v.finish()

    def texcoord(self, cs: CoordSet) -> None:
        """TEXCOORDn for coordinate set n: passed through or generated, then times TextureTransform[n]."""
        st = self.states
        n = cs.index
        span = st.span("TexCoordIndex", n)
        if cs.texgen:
            if cs.texgen not in TCI.values():
                raise EffectError(f"TexCoordIndex[{n}] has unknown generation flags {cs.texgen:#x}", span)
            self.v.emit(Comment(f"stage {n}: TexCoordIndex = {enum_name('TSS_TCI', cs.texgen)}", span))
            coord, width = self.texgen(cs), 4
        else:
            coord, width = b.ref(self.v.input(f"TEXCOORD{cs.coord_index}", FLOAT2)), 2
        count = transform_count(st, cs)
        if has_matrix(count):
            tspan = ttff_span(st, n)
            m = self.v.uniform(f"ffp_textransform{n}", FLOAT4X4, texture_matrix(st, n))
            self.v.emit(Comment(f"stage {n}: TextureTransformFlags COUNT{count}: coordinate (padded with 1) "
                                f"* TextureTransform[{n}]", tspan))
            coord, width = b.swz(b.matmul(pad_coord(coord, width), b.ref(m)), "xyzw"[:count]), count
            span = tspan
        self.v.emit(Assign(self.v.output(f"TEXCOORD{n}", vec(width)), coord, span=span))


def build_fixed_vertex(states: PassStates, coords: list[CoordSet], specular: bool,
                       constants: dict[str, UniformValue]) -> tuple[Program, Callable[[Stage], str]]:
    """The program and the TEXCOORD semantic each stage reads from it."""
    program = FixedVertex(states, constants).build(coords, specular)
    program.span = states.pass_.span
    return program, lambda stage: f"TEXCOORD{stage.index}"
