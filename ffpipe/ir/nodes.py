"""IR expressions, statements and programs: the one language both back ends execute.

A `Program` is straight-line structured code (assignments, if/else, discard) over variables; functions
are inlined and structs flattened by the front end, so back ends never see either. Uniforms and locals may
be arrays (`ir.types.array`); expressions read one element at a time (`ArrayIndex`) and an `Assign` with an
`index` writes one. Every expression
carries its result type. Values follow HLSL semantics: matrices are row-major `M[row][col]`, `mul(v, M)`
is a row vector times a matrix, and binary operators work per component (one operand may be a scalar of
the same base type, which is broadcast).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..diagnostics import Span
from .types import BOOL, FLOAT4, Type

# Variable kinds.
INPUT, OUTPUT, LOCAL, UNIFORM, SAMPLER = "input", "output", "local", "uniform", "sampler"


@dataclass(eq=False)
class Var:
    """A named storage location. Identity matters: two Vars with one name are two variables.

    `semantic` (canonical form, see `canonical_semantic`) links program inputs/outputs across stages and to
    mesh attributes; a uniform's `name` is the effect parameter (or internal constant) it reads; a sampler's
    `name` is the key into `Pass.samplers`.
    """

    name: str
    type: Type
    kind: str
    semantic: str | None = None
    span: Span | None = None

    def __repr__(self) -> str:
        sem = f" : {self.semantic}" if self.semantic else ""
        return f"<{self.kind} {self.type} {self.name}{sem}>"


class Expr:
    """Base of every expression; `type` is the result type."""

    type: Type


@dataclass(eq=False)
class Const(Expr):
    """A literal; `value` holds `type.size` numbers, row-major for matrices."""

    type: Type
    value: tuple[float, ...]


@dataclass(eq=False)
class Ref(Expr):
    """Read a variable."""

    var: Var

    @property
    def type(self) -> Type:  # type: ignore[override]
        return self.var.type


@dataclass(eq=False)
class Swizzle(Expr):
    """Pick components of a vector or scalar by index (0..3), e.g. `.zyx` is (2, 1, 0)."""

    base: Expr
    comps: tuple[int, ...]
    type: Type


@dataclass(eq=False)
class Index(Expr):
    """A constant index: a matrix row (`M[1]` is a vector) or a vector component."""

    base: Expr
    index: int
    type: Type


@dataclass(eq=False)
class ArrayIndex(Expr):
    """Element `index` of the array variable `array` (a uniform or a local): `C[2]`, `C[a0.x + 3]`.

    `index` is a scalar int expression, a `Const` when the index is constant. An index outside
    [0, length) reads the nearest element: the index is clamped, as D3D9 constant-register reads are
    defined whatever the address register holds. A float index is the front end's to convert (with its
    source language's rounding), so every back end sees the same integer.
    """

    array: Var
    index: Expr

    @property
    def type(self) -> Type:  # type: ignore[override]
        return self.array.type.element


@dataclass(eq=False)
class Unary(Expr):
    """`-x` (op '-') or logical not (op '!')."""

    op: str
    operand: Expr
    type: Type


BINARY_OPS = ("+", "-", "*", "/", "<", "<=", ">", ">=", "==", "!=", "&&", "||")
COMPARISONS = ("<", "<=", ">", ">=", "==", "!=")


@dataclass(eq=False)
class Binary(Expr):
    """Per-component arithmetic, comparison or logic; comparisons and logic give bool of the operand shape."""

    op: str
    left: Expr
    right: Expr
    type: Type


# Intrinsics a Call may name; the front end checks argument types, back ends implement each one.
INTRINSICS = (
    "mul", "dot", "cross", "normalize", "length", "distance", "max", "min", "clamp", "saturate", "lerp",
    "pow", "exp", "exp2", "log", "log2", "sqrt", "rsqrt", "abs", "reflect", "sin", "cos", "tan", "frac",
    "floor", "ceil", "step", "smoothstep", "sign", "fmod", "transpose", "any", "all", "acos", "asin", "atan",
    "atan2", "sinh", "cosh", "tanh", "trunc", "ddx", "ddy",
)
# Screen-space derivatives (fragment programs only): ddx is the change to the next pixel right, ddy to the
# next pixel down (D3D9's y), both within the pixel's 2x2 quad (per row for ddx, per column for ddy).
DERIVATIVES = ("ddx", "ddy")

# Classes of intrinsics by how they type-check (the front end and the validator both read these).
UNARY_COMPONENTWISE = ("saturate", "abs", "sqrt", "rsqrt", "exp", "exp2", "log", "log2", "sin", "cos", "tan",
                       "frac", "floor", "ceil", "sign", "normalize", "acos", "asin", "atan", "sinh", "cosh",
                       "tanh", "trunc", "ddx", "ddy")
# Per-component functions of several arguments of one shape -> their argument count.
COMPONENTWISE = {"max": 2, "min": 2, "pow": 2, "step": 2, "fmod": 2, "atan2": 2, "clamp": 3, "lerp": 3,
                 "smoothstep": 3}


@dataclass(eq=False)
class Call(Expr):
    """An intrinsic from INTRINSICS. `mul` follows HLSL: mul(vector, matrix) is a row vector times M."""

    func: str
    args: tuple[Expr, ...]
    type: Type


@dataclass(eq=False)
class Construct(Expr):
    """`float4(a.xyz, 1)`: the components of `args` in order fill the result (row-major for matrices)."""

    type: Type
    args: tuple[Expr, ...]


@dataclass(eq=False)
class Convert(Expr):
    """Change base type and/or shrink: vector to its first n components, matrix to its upper-left block,
    scalar to a vector/matrix filled with it, int/bool to float and back."""

    operand: Expr
    type: Type


def reshape_allowed(src: Type, dst: Type) -> bool:
    """Whether a Convert may take a `src` value to the shape of `dst`: same shape, a scalar filling it, a
    vector to its leading components (or first one), or a matrix to its upper-left block."""
    return (
        src.shape == dst.shape
        or src.shape == ()
        or (src.is_vector and (dst.is_vector or dst.shape == ()) and src.size >= dst.size)
        or (src.is_matrix and dst.is_matrix and src.rows >= dst.rows and src.cols >= dst.cols)
    )


@dataclass(eq=False)
class Select(Expr):
    """`cond ? a : b` per component; `cond` is bool, scalar or of the result's shape."""

    cond: Expr
    if_true: Expr
    if_false: Expr

    @property
    def type(self) -> Type:  # type: ignore[override]
        return self.if_true.type


SAMPLE_MODES = ("plain", "proj", "bias", "lod")


@dataclass(eq=False)
class Sample(Expr):
    """A texture read through a sampler variable; result float4 RGBA in [0, 1].

    Through a 2D sampler, mode 'plain': coord is float2 (u, v); 'proj': float4, sample at (x/w, y/w); 'bias' /
    'lod': float4 with the LOD bias / explicit level in w. (u, v) = (0, 0) is the top-left of the stored image.
    Through a samplerCUBE, coord is a float3 direction for 'plain' and (x, y, z, w) for the others: 'proj'
    reads direction xyz / w, 'bias' / 'lod' the direction xyz with the bias / level in w.
    Through a sampler3D likewise with (u, v, w) for xyz; w = 0 is the first depth slice.
    """

    sampler: Var
    coord: Expr
    mode: str = "plain"
    type: Type = FLOAT4


class Stmt:
    """Base of every statement."""

    span: Span | None


@dataclass(eq=False)
class Assign(Stmt):
    """`target = value`, or with `mask` (component indices) `target.xz = value`; value has the masked shape.

    With `index` (a scalar int expression), the target is an array local and the statement writes element
    `index` (clamped into range, as `ArrayIndex` reads), through `mask` when given: `a[i].xz = value`.
    """

    target: Var
    value: Expr
    mask: tuple[int, ...] | None = None
    span: Span | None = None
    index: Expr | None = None


@dataclass(eq=False)
class If(Stmt):
    """Structured branch on a scalar bool."""

    cond: Expr
    then_body: list[Stmt]
    else_body: list[Stmt] = field(default_factory=list)
    span: Span | None = None


@dataclass(eq=False)
class Discard(Stmt):
    """Kill the fragment where `cond` (scalar bool) holds; only in fragment programs."""

    cond: Expr
    span: Span | None = None


@dataclass(eq=False)
class Comment(Stmt):
    """Provenance for readers of generated code ("stage 0: ColorOp = MODULATE4X"); no effect on values."""

    text: str
    span: Span | None = None


VERTEX, FRAGMENT, TEXTURE = "vertex", "fragment", "texture"


@dataclass(eq=False)
class Program:
    """One executable stage.

    vertex: inputs are mesh attributes by semantic, outputs include POSITION0 (D3D clip space, z in [0, w]).
    fragment: inputs are interpolated vertex outputs by semantic (COLOR0 diffuse, COLOR1 specular,
    TEXCOORDn, FOG0), output COLOR0 (float4, before the output merger).
    texture: a texture shader evaluated per texel; inputs POSITION0 (uv) and PSIZE0 (texel size), output COLOR0.

    A program is not changed once it is lowered and validated: both back ends cache their translation of it
    by identity (GLSL text, the interpreter's closure tree). To vary one, build a new Program.
    """

    stage: str
    name: str
    inputs: list[Var] = field(default_factory=list)
    outputs: list[Var] = field(default_factory=list)
    uniforms: list[Var] = field(default_factory=list)
    samplers: list[Var] = field(default_factory=list)
    locals: list[Var] = field(default_factory=list)
    body: list[Stmt] = field(default_factory=list)
    span: Span | None = None
    profile: str | None = None  # the shader model it was compiled for (`vs_2_0`), as the effect wrote it

    def input(self, semantic: str) -> Var | None:
        return next((v for v in self.inputs if v.semantic == semantic), None)

    def output(self, semantic: str) -> Var | None:
        return next((v for v in self.outputs if v.semantic == semantic), None)


TRUE = Const(BOOL, (1.0,))

_SEMANTIC_ALIASES = {"SV_POSITION": "POSITION", "SV_TARGET": "COLOR", "DIFFUSE": "COLOR", "SPECULAR": "COLOR1"}


def canonical_semantic(text: str) -> str:
    """Upper case with an explicit index: `position` -> POSITION0, `TexCoord3` -> TEXCOORD3, SV_Target -> COLOR0."""
    s = text.strip().upper()
    s = _SEMANTIC_ALIASES.get(s, s)
    stem = s.rstrip("0123456789")
    index = s[len(stem):] or "0"
    return f"{stem}{int(index)}"
