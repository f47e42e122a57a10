"""The fixed-function vertex program (VertexShader = NULL) as IR: transform, colours, texcoords, fog.

Lighting is out of scope. Matrices are uniforms that the binder fills by semantic (WORLDVIEWPROJECTION, ...).
Each sampling stage n gets its own output TEXCOORDn: the mesh coordinate TexCoordIndex names, or the
camera-space coordinate its high bits generate (spec.md 3.4), so the fragment lowering reads TEXCOORDn.
"""

from __future__ import annotations

from collections.abc import Callable, Collection

from ..diagnostics import EffectError
from ..ir.module import ParamRef
from ..ir.nodes import INPUT, OUTPUT, UNIFORM, VERTEX, Assign, Comment, Expr, Program, Var
from ..ir.types import FLOAT, FLOAT2, FLOAT3, FLOAT4, FLOAT4X4, Type, mat
from . import build as b
from .chain import Stage
from .read import PassStates
from .states import ENUMS

TCI = ENUMS["TSS_TCI"]
FOG = ENUMS["FOG"]

UniformValue = tuple[float, ...] | ParamRef

# Matrix uniforms of the fixed-function vertex stage: name -> semantic the binder fills them by.
MATRICES = {"ffp_worldviewproj": "WORLDVIEWPROJECTION", "ffp_worldview": "WORLDVIEW",
            "ffp_worldviewit": "WORLDVIEWINVERSETRANSPOSE"}


class VertexBuilder:
    def __init__(self, constants: dict[str, UniformValue]):
        self.program = Program(VERTEX, "ffp_vertex")
        self.constants = constants
        self._vars: dict[tuple[str, str], Var] = {}

    def _get(self, kind: str, name: str, type_: Type, semantic: str | None, bucket: list[Var]) -> Var:
        key = (kind, semantic if kind != UNIFORM else name)
        if key not in self._vars:
            self._vars[key] = Var(name, type_, kind, semantic)
            bucket.append(self._vars[key])
        return self._vars[key]

    def input(self, semantic: str, type_: Type) -> Var:
        return self._get(INPUT, f"in_{semantic.lower()}", type_, semantic, self.program.inputs)

    def output(self, semantic: str, type_: Type) -> Var:
        return self._get(OUTPUT, f"out_{semantic.lower()}", type_, semantic, self.program.outputs)

    def matrix(self, name: str) -> Var:
        return self._get(UNIFORM, name, FLOAT4X4, MATRICES[name], self.program.uniforms)

    def uniform(self, name: str, type_: Type, value: UniformValue) -> Var:
        self.constants[name] = value
        return self._get(UNIFORM, name, type_, None, self.program.uniforms)

    def emit(self, stmt) -> None:
        self.program.body.append(stmt)


class FixedVertex:
    """Builds the program; eye-space position and normal are computed once, when a stage or fog needs them."""

    def __init__(self, states: PassStates, constants: dict[str, UniformValue]):
        self.states = states
        self.v = VertexBuilder(constants)
        self.pos = b.ref(self.v.input("POSITION0", FLOAT4))
        self._eye_pos: Expr | None = None
        self._eye_normal: Expr | None = None

    def eye_position(self) -> Expr:
        if self._eye_pos is None:
            var = Var("eye_pos", FLOAT3, "local")
            self.v.program.locals.append(var)
            self.v.emit(Assign(var, b.swz(b.matmul(self.pos, b.ref(self.v.matrix("ffp_worldview"))), "xyz")))
            self._eye_pos = b.ref(var)
        return self._eye_pos

    def eye_normal(self) -> Expr:
        if self._eye_normal is None:
            var = Var("eye_normal", FLOAT3, "local")
            self.v.program.locals.append(var)
            n = b.ref(self.v.input("NORMAL0", FLOAT3))
            m3 = b.convert(b.ref(self.v.matrix("ffp_worldviewit")), mat(3, 3))
            value: Expr = b.matmul(n, m3)
            if self.states.boolean("NormalizeNormals"):
                value = b.call("normalize", value)
            self.v.emit(Assign(var, value))
            self._eye_normal = b.ref(var)
        return self._eye_normal

    def texgen(self, st: Stage) -> Expr:
        gen = st.texgen
        if gen == TCI["CAMERASPACENORMAL"]:
            return b.float4(self.eye_normal(), 1.0)
        if gen == TCI["CAMERASPACEPOSITION"]:
            return b.float4(self.eye_position(), 1.0)
        r = b.call("reflect", b.call("normalize", self.eye_position()), self.eye_normal())
        if gen == TCI["CAMERASPACEREFLECTIONVECTOR"]:
            return b.float4(r, 1.0)
        self.states.diagnostics.warn(
            f"TexCoordIndex[{st.index}] = SPHEREMAP: D3D9 documents no formula; ffpipe uses "
            "u, v = r.xy / (2 |r - (0, 0, 1)|) + 0.5 with r the eye-space reflection (the eye looks down +z)",
            self.states.span("TexCoordIndex", st.index))
        rv = Var(f"sphere_r{st.index}", FLOAT3, "local")
        self.v.program.locals.append(rv)
        self.v.emit(Assign(rv, r))
        m = b.mul(2.0, b.call("length", b.sub(b.ref(rv), b.const(0.0, 0.0, 1.0)), type_=FLOAT))
        uv = b.add(b.div(b.swz(b.ref(rv), "xy"), m), 0.5)
        return b.float4(uv, 0.0, 1.0)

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
            value = st.number_or_ref(name)
            return b.ref(self.v.uniform(uniform, FLOAT, value if isinstance(value, ParamRef) else (value,)))

        if mode == FOG["LINEAR"]:
            start, end = param("FogStart", "ffp_fogstart"), param("FogEnd", "ffp_fogend")
            factor: Expr = b.sat(b.div(b.sub(end, d), b.sub(end, start)))
        else:
            x = b.mul(d, param("FogDensity", "ffp_fogdensity"))
            if mode == FOG["EXP2"]:
                x = b.mul(x, x)
            factor = b.call("exp", b.binary("-", 0.0, x))
        self.v.emit(Comment(f"fog factor ({'table' if table else 'vertex'} mode "
                            f"{next(k for k, v in FOG.items() if v == mode)})", span))
        self.v.emit(Assign(self.v.output("FOG0", FLOAT), factor, span=span))

    def build(self, stages: list[Stage], attributes: Collection[str] | None) -> Program:
        st = self.states
        self.v.emit(Comment("fixed-function vertex stage: POSITION0 * World * View * Projection"))
        self.v.emit(Assign(self.v.output("POSITION0", FLOAT4),
                           b.matmul(self.pos, b.ref(self.v.matrix("ffp_worldviewproj")))))
        have = {s.upper() for s in attributes} if attributes is not None else set()
        for semantic in ("COLOR0", "COLOR1"):
            if semantic in have:
                self.v.emit(Assign(self.v.output(semantic, FLOAT4), b.ref(self.v.input(semantic, FLOAT4))))
        if st.boolean("Lighting") and "COLOR0" not in have:
            st.diagnostics.warn("Lighting is TRUE (the D3D9 default) but ffpipe does not light; it is "
                                "treated as FALSE and the diffuse colour is white", st.span("Lighting"))
        for stage in stages:
            if not stage.samples:
                continue
            out_sem = f"TEXCOORD{stage.index}"
            span = st.span("TexCoordIndex", stage.index)
            if stage.texgen:
                name = next((k for k, v in TCI.items() if v == stage.texgen), None)
                if name is None:
                    raise EffectError(f"TexCoordIndex[{stage.index}] has unknown generation flags "
                                      f"{stage.texgen:#x}", span)
                self.v.emit(Comment(f"stage {stage.index}: TexCoordIndex = {name}", span))
                self.v.emit(Assign(self.v.output(out_sem, FLOAT4), self.texgen(stage), span=span))
            else:
                source = b.ref(self.v.input(f"TEXCOORD{stage.coord_index}", FLOAT2))
                self.v.emit(Assign(self.v.output(out_sem, FLOAT2), source, span=span))
        if st.boolean("FogEnable"):
            self.fog()
        return self.v.program


def build_fixed_vertex(states: PassStates, stages: list[Stage], constants: dict[str, UniformValue],
                       attributes: Collection[str] | None) -> tuple[Program, Callable[[Stage], str]]:
    """The program and the TEXCOORD semantic each stage reads from it."""
    program = FixedVertex(states, constants).build(stages, attributes)
    program.span = states.pass_.span
    return program, lambda stage: f"TEXCOORD{stage.index}"

