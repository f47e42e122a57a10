"""The effect-level IR: parameters, textures, samplers, techniques and passes with their states.

The front end fills `Pass.states` and the programs it compiles; `ffp.lower_pass` then derives the typed
`render` state, the `samplers` bindings, the internal `constants` and (for PixelShader = NULL) the fragment
program, so back ends read only typed fields.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..diagnostics import EffectError, Source, Span
from .nodes import Program
from .types import Type


@dataclass(frozen=True)
class ParamRef:
    """A state value or binding that names an effect parameter (`<p>`, `(p)` or a bare `p`)."""

    name: str
    span: Span | None = None


@dataclass
class Parameter:
    """A uniform. `value` is the initializer as float numbers (row-major; an array's elements in order), or
    None. `register` is the constant register the effect asked for (`c4` from `: register(c4)`) and
    `packoffset` its packing offset (`c0.y`); both are recorded as written and do not change binding."""

    name: str
    type: Type
    semantic: str | None = None
    annotations: dict[str, object] = field(default_factory=dict)
    value: tuple[float, ...] | None = None
    span: Span | None = None
    register: str | None = None
    packoffset: str | None = None


@dataclass
class TextureDecl:
    """A texture parameter: an image file (`resource`, as the annotation writes it; the scene finds it) or a
    texture shader (`function`)."""

    name: str
    resource: str | None = None
    function: Program | None = None
    width: int = 256
    height: int = 256
    annotations: dict[str, object] = field(default_factory=dict)
    span: Span | None = None


@dataclass
class SamplerState:
    """Typed sampler state with D3D9 defaults (enum numbers from ffp.states)."""

    min_filter: int = 1
    mag_filter: int = 1
    mip_filter: int = 0
    address_u: int = 1
    address_v: int = 1
    address_w: int = 1
    border_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    mip_lod_bias: float = 0.0
    max_mip_level: int = 0
    max_anisotropy: int = 1


@dataclass
class SamplerDecl:
    """`sampler S = sampler_state { Texture = <T>; ... };` as written (state name -> value)."""

    name: str
    texture: str | None = None
    states: dict[str, StateValue] = field(default_factory=dict)
    span: Span | None = None
    register: str | None = None  # `: register(s2)` as written


@dataclass
class SamplerBinding:
    """What a sampler variable of a program reads: a texture (by TextureDecl name) through a state."""

    texture: str | None
    state: SamplerState
    span: Span | None = None


class PassShader:
    """A shader whose program depends on the states of the pass that uses it: D3D9 assembly reads its
    constant registers and bump matrices from them (`front/asm`). `ffp.lower_pass` asks it for the program
    of each pass; `consumes` names the state families it reads, which are then not reported as ignored."""

    name: str
    span: Span | None
    consumes: tuple[str, ...] = ()

    def program_for(self, states: object, constants: dict) -> Program:
        """The program under `states` (an `ffp.read.PassStates`); its uniforms' values go into `constants`."""
        raise NotImplementedError


@dataclass
class StateValue:
    """One resolved state assignment.

    `value` is an int (enum/flags, combined with |), bool, float, a tuple of floats (colour as RGBA in [0, 1],
    matrix row-major), a ParamRef, a Program (`compile ...`), a PassShader (`asm { ... }`), a SamplerDecl
    (inline `sampler_state`), or None for NULL.
    """

    value: object
    span: Span | None = None


@dataclass
class RenderState:
    """What the output merger and rasterizer need, typed (enum numbers from ffp.states)."""

    cull_mode: int = 3
    z_enable: bool = True
    z_write: bool = True
    z_func: int = 4
    alpha_blend: bool = False
    src_blend: int = 2
    dest_blend: int = 1
    blend_op: int = 1
    blend_factor: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)
    color_write: int = 0xF
    # Points: the size (pixels) when the vertex program writes no PSIZE, the clamp every size goes through,
    # and PointSpriteEnable (texture coordinates run over the point's square).
    point_size: float = 1.0
    point_size_min: float = 1.0
    point_size_max: float = 64.0
    point_sprite: bool = False
    flat_shading: bool = False  # ShadeMode = FLAT: COLORn take the provoking (first) vertex's values
    fill_mode: int = 3  # FillMode: SOLID (3) fills triangles, WIREFRAME (2) draws edges, POINT (1) vertices


@dataclass
class Pass:
    name: str
    states: dict[tuple[str, int | None], StateValue] = field(default_factory=dict)
    vertex: Program | None = None
    fragment: Program | None = None
    render: RenderState = field(default_factory=RenderState)
    samplers: dict[str, SamplerBinding] = field(default_factory=dict)
    constants: dict[str, tuple[float, ...] | ParamRef] = field(default_factory=dict)
    annotations: dict[str, object] = field(default_factory=dict)
    span: Span | None = None

    def state(self, name: str, index: int | None = None) -> StateValue | None:
        """The assignment to a state (canonical name from ffp.states), or None when the pass leaves it."""
        return self.states.get((name, index))


@dataclass
class Technique:
    """A technique and its passes. `error` is set when a pass fails to compile, lower or validate (D3DX's
    ValidateTechnique fails): the technique is kept, so tools can list it, but is never drawn."""

    name: str
    passes: list[Pass] = field(default_factory=list)
    annotations: dict[str, object] = field(default_factory=dict)
    span: Span | None = None
    error: EffectError | None = None

    @property
    def valid(self) -> bool:
        return self.error is None


@dataclass
class Effect:
    source: Source
    parameters: dict[str, Parameter] = field(default_factory=dict)
    textures: dict[str, TextureDecl] = field(default_factory=dict)
    samplers: dict[str, SamplerDecl] = field(default_factory=dict)
    techniques: list[Technique] = field(default_factory=list)
    # The -I folders the effect was loaded with; texture files are searched there too.
    include_dirs: list[str] = field(default_factory=list)

    @property
    def path(self) -> str:
        return self.source.path

    def require_valid_techniques(self) -> Effect:
        """The effect itself, or the error of its first invalid technique raised (for callers that want every
        technique to work, as before D3DX validated techniques one by one)."""
        for t in self.techniques:
            if t.error is not None:
                raise t.error
        return self

    def technique(self, name: str | None) -> Technique:
        """By name (case-sensitive), or the first when name is None; KeyError when absent."""
        if name is None:
            return self.techniques[0]
        for t in self.techniques:
            if t.name == name:
                return t
        raise KeyError(name)
