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

from ...ir.nodes import VERTEX, Assign, Comment, Expr, Program, Var
from ...ir.types import FLOAT3, FLOAT4, FLOAT4X4, mat
from .. import build as b
from ..pixel.chain import Stage
from ..program_builder import ProgramBuilder, UniformValue
from ..read import PassStates
from ..texcoord import CoordSet
from .fog import emit_vertex_fog
from .texgen import emit_texcoord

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
            emit_texcoord(self, cs)
        if st.boolean("FogEnable"):
            emit_vertex_fog(self)
        return self.v.finish()


def build_fixed_vertex(states: PassStates, coords: list[CoordSet], specular: bool,
                       constants: dict[str, UniformValue]) -> tuple[Program, Callable[[Stage], str]]:
    """The program and the TEXCOORD semantic each stage reads from it."""
    program = FixedVertex(states, constants).build(coords, specular)
    program.span = states.pass_.span
    return program, lambda stage: f"TEXCOORD{stage.index}"
