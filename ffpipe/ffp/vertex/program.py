"""The fixed-function vertex program (VertexShader absent or NULL) as IR, assembled from one module per
concern: transform.py (the matrices), blending.py (vertex blending and tweening), pretransformed.py
(POSITIONT vertices), lighting.py (COLOR0/COLOR1 when Lighting is TRUE), texgen.py (the texture
coordinates), fog.py (the fog factor and the table-fog depth), clip_planes.py (user clip planes) and
points.py (the point size).

With Lighting FALSE the vertex colours pass through: the diffuse, white when the vertices have none, and
the specular, (0, 0, 0, 1) when they have none. With Lighting TRUE and SpecularEnable FALSE the vertex
specular still passes through unlit. COLOR1 is written only when the pixel stage reads it.
"""

from __future__ import annotations

from collections.abc import Callable

from ...ir.nodes import VERTEX, Assign, Comment, Expr, Program
from ...ir.types import FLOAT3, FLOAT4, FLOAT4X4, mat
from .. import build as b
from ..host_values import MatrixProduct
from ..pixel.chain import Stage
from ..program_builder import ProgramBuilder, UniformValue
from ..read import PassStates
from ..states import MISSING_VERTEX_COLORS
from ..texcoord import CoordSet
from .blending import Blend, blend_key, tweened
from .clip_planes import emit_clip_distances, enabled_planes
from .elements import VertexElements
from .fog import emit_vertex_fog, fog_mode
from .lighting import Lighting
from .points import emit_point_size
from .pretransformed import pretransformed_clip
from .texgen import emit_texcoord
from .transform import Transforms


class FixedVertex:
    """Builds the program; eye-space position and normal are computed once, when something needs them."""

    def __init__(self, states: PassStates, constants: dict[str, UniformValue]):
        self.states = states
        self.elements = VertexElements(states)
        self.transforms = Transforms(states)
        self.pretransformed = self.elements.declared("POSITIONT0")
        self.blend = blend_key(states)
        self.v = ProgramBuilder("ffp_vertex", constants, VERTEX, input_prefix="in_")
        self._pos: Expr | None = None
        self._blending: Blend | None = None
        self._eye_pos: Expr | None = None
        self._eye_normal: Expr | None = None

    @property
    def pos(self) -> Expr:
        """The object-space position, w = 1 (the fixed-function stage ignores the w of an XYZW position)."""
        if self._pos is None:
            self._pos = b.float4(b.swz(tweened(self, "POSITION", 4), "xyz"), 1.0)
        return self._pos

    @property
    def blending(self) -> Blend | None:
        if self.blend.matrices and self._blending is None:
            self._blending = Blend(self)
        return self._blending

    def eye_position(self) -> Expr:
        if self._eye_pos is None:
            blend = self.blending
            if blend is not None:
                value = blend.eye_position(self.pos)
            else:
                wv = self.v.uniform("ffp_worldview", FLOAT4X4, self.transforms.world_view())
                value = b.swz(b.matmul(self.pos, b.ref(wv)), "xyz")
            var = self.v.local("eye_pos", FLOAT3)
            self.v.emit(Assign(var, value))
            self._eye_pos = b.ref(var)
        return self._eye_pos

    def eye_normal(self) -> Expr:
        """N * inverse-transpose(upper 3x3 of World * View), renormalised only with NormalizeNormals."""
        if self._eye_normal is None:
            normal = tweened(self, "NORMAL", 3)
            blend = self.blending
            if blend is not None:
                value = blend.eye_normal(normal)
            else:
                m3 = self.v.uniform("ffp_normalmatrix", mat(3, 3), self.transforms.normal_matrix())
                value = b.matmul(normal, b.ref(m3))
            if self.states.boolean("NormalizeNormals"):
                value = b.safe_normalize(value)
            var = self.v.local("eye_normal", FLOAT3)
            self.v.emit(Assign(var, value))
            self._eye_normal = b.ref(var)
        return self._eye_normal

    def vertex_color(self, semantic: str) -> Expr:
        """The vertices' COLOR0 / COLOR1, or D3D9's default when they are known to have none."""
        if self.elements.has(semantic):
            return b.ref(self.v.input(semantic, FLOAT4))
        return b.const(*MISSING_VERTEX_COLORS[semantic])

    def clip_position(self) -> Expr:
        if self.pretransformed:
            return pretransformed_clip(self)
        self.v.emit(Comment("fixed-function vertex stage: POSITION0 * World * View * Projection"))
        if self.blending is not None:
            proj = self.v.uniform("ffp_projection", FLOAT4X4, MatrixProduct((self.transforms.projection,)))
            return b.matmul(b.float4(self.eye_position(), 1.0), b.ref(proj))
        wvp = self.v.uniform("ffp_worldviewproj", FLOAT4X4, self.transforms.world_view_projection())
        return b.matmul(self.pos, b.ref(wvp))

    def colors(self, specular: bool, fog_alpha: bool) -> Expr | None:
        """Write COLOR0 (and COLOR1 when `specular`); return the specular when `fog_alpha` (fog reads its
        alpha)."""
        st, v = self.states, self.v
        wanted = specular or fog_alpha
        spec: Expr | None = None
        if st.boolean("Lighting") and not self.pretransformed:
            diffuse, spec = Lighting(self).emit(wanted)
        else:
            why = "pre-transformed vertices are not lit" if self.pretransformed else "Lighting FALSE"
            v.emit(Comment(f"{why}: the vertex colours pass through", st.span("Lighting")))
            diffuse = self.vertex_color("COLOR0")
        v.emit(Assign(v.output("COLOR0", FLOAT4), diffuse))
        if wanted and spec is None:
            spec = self.vertex_color("COLOR1")
        if specular:
            out = v.output("COLOR1", FLOAT4)
            v.emit(Assign(out, spec))
            spec = b.ref(out)
        return spec if fog_alpha else None

    def build(self, coords: list[CoordSet], specular: bool) -> Program:
        st, v = self.states, self.v
        clip = v.output("POSITION0", FLOAT4)
        v.emit(Assign(clip, self.clip_position()))
        fog = st.boolean("FogEnable")
        mode = fog_mode(st)
        # Pre-transformed vertices carry their own vertex fog, in the specular alpha.
        fog_alpha = fog and (mode is None or (mode[0] == "vertex" and self.pretransformed))
        spec = self.colors(specular, fog_alpha)
        for cs in coords:
            emit_texcoord(self, cs)
        if fog:
            emit_vertex_fog(self, b.ref(clip), spec)
        if not self.pretransformed and enabled_planes(st):
            emit_clip_distances(st, v, b.float4(self.eye_position(), 1.0), eye_space=True)
        emit_point_size(self)
        return v.finish()


def build_fixed_vertex(states: PassStates, coords: list[CoordSet], specular: bool,
                       constants: dict[str, UniformValue]) -> tuple[Program, Callable[[Stage], str]]:
    """The program and the TEXCOORD semantic each stage reads from it."""
    program = FixedVertex(states, constants).build(coords, specular)
    program.span = states.pass_.span
    return program, lambda stage: f"TEXCOORD{stage.index}"
