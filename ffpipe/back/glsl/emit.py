"""Turn IR programs into GLSL shaders and the interface maps the GPU runtime binds by.

Naming by role keeps stages linkable without negotiation: attribute `a_<SEMANTIC>`, varying
`v_<SEMANTIC>` (the same name on both sides), uniform `u_<name>`, sampler `s_<name>`, fragment colour
`f_COLOR0`; locals get `l_`, writable input copies `i_`, the clip position `o_POSITION0`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import PurePath

from ... import __version__
from ...diagnostics import FfpipeError, UsageError
from ...ffp.states import ENUMS
from ...frame import POINTS, PRIMITIVE_VERTICES, TRIANGLES
from ...ir.module import Pass
from ...ir.nodes import FRAGMENT, VERTEX, Program, Var
from ...ir.types import FLOAT, FLOAT4, Type
from . import conventions, names, templates, usage
from .expressions import ExprPrinter, literal, zero_value
from .helpers import helper_source
from .statements import StatementWriter
from .syntax import XYZW
from .targets import Target
from .targets import target as lookup_target

FRAGMENT_OUTPUT = "f_COLOR0"
_FILL_POINT = ENUMS["FILL"]["POINT"]
# What a fragment input reads in components the vertex program did not write (D3D's (0, 0, 0, 1) default).
_INPUT_DEFAULT = (0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class Shading:
    """What a pass's GLSL depends on besides its programs: the primitive kind drawn (points write
    gl_PointSize) and the rasterizer states that change declarations: flat COLORn varyings (ShadeMode FLAT)
    and point-sprite texture coordinates (PointSpriteEnable, points only)."""

    primitive: str = TRIANGLES
    flat_colors: bool = False
    point_sprite: bool = False
    point_fill: bool = False  # triangles drawn as the points of their vertices (FillMode POINT)

    @classmethod
    def of(cls, pass_: Pass, primitive: str = TRIANGLES) -> Shading:
        if primitive not in PRIMITIVE_VERTICES:
            raise UsageError(f"unknown primitive kind '{primitive}' (one of {', '.join(PRIMITIVE_VERTICES)})")
        render = pass_.render
        return cls(primitive, render.flat_shading, render.point_sprite and primitive == POINTS,
                   primitive == TRIANGLES and render.fill_mode == _FILL_POINT)

    @property
    def draws_points(self) -> bool:
        """Whether the rasterizer draws points (then the vertex shader sizes them)."""
        return self.primitive == POINTS or self.point_fill


@dataclass
class GlslStage:
    """One shader and its interface. `inputs`/`outputs` map semantics to GLSL `in`/`out` names."""

    stage: str
    source: str
    uniforms: dict[str, Var] = field(default_factory=dict)  # GLSL name -> IR uniform
    samplers: dict[str, str] = field(default_factory=dict)  # GLSL name -> sampler variable name
    inputs: dict[str, str] = field(default_factory=dict)
    input_types: dict[str, Type] = field(default_factory=dict)
    outputs: dict[str, str] = field(default_factory=dict)
    output_types: dict[str, Type] = field(default_factory=dict)
    reads_vpos: bool = False  # the fragment shader needs the viewport uniform


@dataclass
class GlslPass:
    """A linked vertex + fragment shader pair and everything the runtime needs to feed it."""

    target: str
    vertex: str
    fragment: str
    uniforms: dict[str, Var]  # GLSL name -> IR uniform (from both programs); values by var.name
    samplers: dict[str, str]  # GLSL name -> sampler variable name (a key of Pass.samplers)
    attributes: dict[str, str]  # semantic -> GLSL attribute name
    attribute_types: dict[str, Type]  # semantic -> declared attribute type (float)
    varyings: dict[str, str]  # semantic -> GLSL name, written by the vertex and read by the fragment shader
    half_pixel: str = conventions.HALF_PIXEL_UNIFORM
    point_size: str | None = None  # vec3 uniform (PointSize, PointSize_Min, PointSize_Max) when drawing points


def emit_pass(pass_: Pass, target: str = "glsl330", primitive: str = TRIANGLES) -> GlslPass:
    """Both programs of a lowered pass as linked GLSL (run `ffpipe.ffp.lower_pass` first), for drawing
    `primitive`s (triangles, lines or points: see `Shading`)."""
    if pass_.vertex is None or pass_.fragment is None:
        missing = "vertex" if pass_.vertex is None else "fragment"
        raise FfpipeError(f"pass '{pass_.name}' has no {missing} program "
                          "(lower it with ffpipe.ffp.lower_pass)", pass_.span)
    programs = [pass_.vertex, pass_.fragment]
    uniform_names = _uniform_names(programs)
    sampler_names = _sampler_names(programs)
    shading = Shading.of(pass_, primitive)
    vs = emit_program(pass_.vertex, target, uniform_names=uniform_names, sampler_names=sampler_names,
                      pass_name=pass_.name, shading=shading)
    fs = emit_program(pass_.fragment, target, varying_types=vs.output_types, uniform_names=uniform_names,
                      sampler_names=sampler_names, pass_name=pass_.name, shading=shading)
    return GlslPass(
        target=target,
        vertex=vs.source,
        fragment=fs.source,
        uniforms={**vs.uniforms, **fs.uniforms},
        samplers={**vs.samplers, **fs.samplers},
        attributes=dict(vs.inputs),
        attribute_types=dict(vs.input_types),
        varyings={sem: name for sem, name in fs.inputs.items() if sem in vs.outputs},
        point_size=conventions.POINT_SIZE_UNIFORM if shading.draws_points else None,
    )


def emit_program(program: Program, target: str = "glsl330", *, varying_types: dict[str, Type] | None = None,
                 uniform_names: dict[str, str] | None = None, sampler_names: dict[str, str] | None = None,
                 pass_name: str | None = None, shading: Shading | None = None) -> GlslStage:
    """One program as a GLSL shader.

    For a fragment program, `varying_types` gives the types the vertex shader writes per semantic (inputs
    it lacks read (0, 0, 0, 1)); None declares every input with its own type. `shading` (default: triangles,
    smooth colours) says what is drawn.
    """
    tgt = lookup_target(target)
    if program.stage not in (VERTEX, FRAGMENT):
        raise UsageError(f"the GLSL back end emits vertex and fragment programs, not {program.stage} "
                         f"program '{program.name}'", program.span)
    return _StageEmitter(program, tgt, varying_types, uniform_names or _uniform_names([program]),
                         sampler_names or _sampler_names([program]), pass_name, shading or Shading()).emit()


def _uniform_names(programs: list[Program]) -> dict[str, str]:
    """IR uniform name -> GLSL name, shared by the stages of a pass (one name, one type)."""
    table = names.NameTable(reserved=conventions.RESERVED_UNIFORMS)
    out: dict[str, str] = {}
    types: dict[str, Var] = {}
    for p in programs:
        for u in p.uniforms:
            if u.name in types and types[u.name].type != u.type:
                raise FfpipeError(f"uniform '{u.name}' is {types[u.name].type} in one program and "
                                  f"{u.type} in another", u.span)
            types.setdefault(u.name, u)
            if u.name not in out:
                out[u.name] = table.fresh(names.UNIFORM, u.name)
    return out


def _sampler_names(programs: list[Program]) -> dict[str, str]:
    table = names.NameTable()
    out: dict[str, str] = {}
    for p in programs:
        for s in p.samplers:
            if s.name not in out:
                out[s.name] = table.fresh(names.SAMPLER, s.name)
    return out


def _components(text: str, t: Type) -> list[str]:
    """Per-component expressions of a scalar or vector value."""
    if t.is_scalar:
        return [text]
    return [f"{text}.{XYZW[i]}" for i in range(t.shape[0])]


def _adapt(text: str, src: Type, dst: Type) -> str:
    """A varying of type `src` read as `dst`: drop extra components, fill missing ones from (0, 0, 0, 1)."""
    if src == dst:
        return text
    n_src, n_dst = src.size, dst.size
    if src.shape == dst.shape:
        return f"{conventions.glsl_type(dst)}({text})"
    parts = (_components(text, src) + _defaults(dst.base, n_src, n_dst))[:n_dst]
    if dst.is_scalar:
        return parts[0] if src.base == dst.base else f"{dst.base}({parts[0]})"
    if n_dst <= n_src and not src.is_scalar:
        swizzled = f"{text}.{XYZW[:n_dst]}"
        return swizzled if src.base == dst.base else f"{conventions.glsl_type(dst)}({swizzled})"
    return f"{conventions.glsl_type(dst)}({', '.join(parts)})"


def _defaults(base: str, start: int, stop: int) -> list[str]:
    """Components start..stop-1 of the default (0, 0, 0, 1) as literals of `base`."""
    return [literal(_INPUT_DEFAULT[i], base) for i in range(start, stop)]


def _default_input(t: Type) -> str:
    parts = _defaults(t.base, 0, t.size)
    return parts[0] if t.is_scalar else f"{conventions.glsl_type(t)}({', '.join(parts)})"


class _StageEmitter:
    def __init__(self, program: Program, tgt: Target, varying_types: dict[str, Type] | None,
                 uniform_names: dict[str, str], sampler_names: dict[str, str], pass_name: str | None,
                 shading: Shading) -> None:
        self.p = program
        self.shading = shading
        self.target = tgt
        self.varying_types = varying_types
        self.uniform_names = uniform_names
        self.sampler_names = sampler_names
        self.pass_name = pass_name
        reserved = (*conventions.RESERVED_UNIFORMS, FRAGMENT_OUTPUT, *uniform_names.values(),
                    *sampler_names.values())
        self.names = names.NameTable(reserved=reserved)
        self.read = usage.reads(program.body)
        self.written = usage.writes(program.body)
        self.stage = GlslStage(program.stage, "")
        self.locals: list[dict[str, str]] = []
        self.inits: list[dict[str, str]] = []
        self.in_decls: list[dict[str, str]] = []
        self.out_decls: list[dict[str, str]] = []

    def emit(self) -> GlslStage:
        uniforms, samplers = self._bind_uniforms()
        if self.p.stage == VERTEX:
            self._vertex_inputs()
            position = self._vertex_outputs()
        else:
            self._fragment_inputs()
            self._fragment_output()
        for v in self.p.locals:
            name = self.names.bind(v, self.names.fresh(names.LOCAL, v.name))
            self.locals.append({"type": self._type(v), "name": name, "array": conventions.array_suffix(v.type),
                                "init": zero_value(v.type), "comment": ""})
        printer = ExprPrinter(self.names, self.p.stage)
        writer = StatementWriter(printer)
        writer.block(self.p.body)
        context = {
            "target": self.target,
            "header": self._header(),
            "uniforms": uniforms,
            "samplers": samplers,
            "helpers": helper_source(printer.helpers),
            "locals": self.locals,
            "inits": self.inits,
            "body": writer.lines,
            "varyings": self.out_decls if self.p.stage == VERTEX else self.in_decls,
        }
        if self.p.stage == VERTEX:
            epilogue = conventions.clip_space_epilogue(position)
            points = self.shading.draws_points
            if points:
                epilogue.append(conventions.point_size(self._point_size_source()))
            context.update(attributes=self.in_decls, half_pixel=conventions.HALF_PIXEL_UNIFORM, epilogue=epilogue,
                           point_size=conventions.POINT_SIZE_UNIFORM if points else None)
            self.stage.source = templates.render("vertex.glsl.j2", **context)
        else:
            context.update(output=FRAGMENT_OUTPUT,
                           viewport=conventions.VIEWPORT_UNIFORM if self.stage.reads_vpos else None)
            self.stage.source = templates.render("fragment.glsl.j2", **context)
        return self.stage

    # -- declarations

    def _type(self, v: Var) -> str:
        """The declared type (an array's element type: the length follows the name)."""
        try:
            return conventions.glsl_type(v.type.element)
        except FfpipeError as e:
            raise FfpipeError(f"{v.kind} '{v.name}': {e.message}", v.span) from None

    def _header(self) -> list[str]:
        where = f" of pass '{self.pass_name}'" if self.pass_name else ""
        lines = [f"ffpipe {__version__}: {self.p.stage} program '{self.p.name}'{where}"]
        if self.p.span is not None and self.p.span.source is not None:
            # the file name only: generated code must not depend on where the checkout lives
            lines.append(f"from {PurePath(self.p.span.path).name}:{self.p.span.line}")
        return [line.replace("\n", " ") for line in lines]

    def _bind_uniforms(self) -> tuple[list[dict[str, str]], list[dict[str, str]]]:
        uniforms, samplers = [], []
        for u in self.p.uniforms:
            name = self.names.bind(u, self.uniform_names[u.name])
            if id(u) in self.read:
                uniforms.append({"type": self._type(u), "name": name, "array": conventions.array_suffix(u.type),
                                 "source": u.name})
                self.stage.uniforms[name] = u
        for s in self.p.samplers:
            name = self.names.bind(s, self.sampler_names[s.name])
            if id(s) in self.read:
                glsl = conventions.glsl_type(s.type)
                if self.target.es and glsl == "sampler3D":  # GLSL ES gives sampler3D no default precision
                    glsl = "highp sampler3D"
                samplers.append({"type": glsl, "name": name, "source": s.name})
                self.stage.samplers[name] = s.name
        return uniforms, samplers

    def _semantic(self, v: Var) -> str:
        if not v.semantic:
            raise FfpipeError(f"{self.p.stage} {v.kind} '{v.name}' has no semantic", v.span)
        return v.semantic

    def _vertex_inputs(self) -> None:
        for v in self.p.inputs:
            if id(v) not in self.read:
                continue
            sem = self._semantic(v)
            if not (v.type.is_scalar or v.type.is_vector) or v.type.is_sampler:
                raise FfpipeError(f"vertex input '{v.name}' : {sem} must be a scalar or vector, not {v.type}",
                                  v.span)
            attr_type = v.type.with_base("float")  # mesh attributes are float32 arrays
            attr = names.ATTRIBUTE + names.sanitize(sem)
            self.names.reserve(attr)
            self.in_decls.append({"type": conventions.glsl_type(attr_type), "name": attr, "semantic": sem})
            self.stage.inputs[sem] = attr
            self.stage.input_types[sem] = attr_type
            self._bind_input(v, sem, attr, attr_type)

    def _bind_input(self, v: Var, sem: str, glsl_in: str, in_type: Type) -> None:
        """Read the `in` variable directly, or through a writable, converted copy."""
        if id(v) not in self.written and in_type == v.type:
            self.names.bind(v, glsl_in)
            return
        copy = self.names.bind(v, self.names.fresh(names.INPUT_COPY, sem))
        self.locals.append({"type": self._type(v), "name": copy, "init": _adapt(glsl_in, in_type, v.type),
                            "comment": ""})

    def _vertex_outputs(self) -> str:
        position = self.p.output("POSITION0")
        if position is None:
            raise FfpipeError(f"vertex program '{self.p.name}' writes no POSITION output", self.p.span)
        if position.type != FLOAT4:
            raise FfpipeError(f"the POSITION output of '{self.p.name}' is {position.type}, not float4",
                              position.span)
        for v in self.p.outputs:
            sem = self._semantic(v)
            if v is position:
                name = self.names.bind(v, self.names.fresh(names.OUTPUT, sem))
                self.locals.append({"type": "vec4", "name": name, "init": zero_value(v.type),
                                    "comment": "D3D clip space"})
                continue
            if v.type.base == "bool" or v.type.is_matrix:
                raise FfpipeError(f"vertex output '{v.name}' : {sem} cannot be {v.type} in GLSL", v.span)
            name = self.names.bind(v, names.VARYING + names.sanitize(sem))
            self.out_decls.append({"interpolation": self._interpolation(v.type, sem), "type": self._type(v),
                                   "name": name, "semantic": sem})
            self.inits.append({"name": name, "init": zero_value(v.type)})
            self.stage.outputs[sem] = name
            self.stage.output_types[sem] = v.type
        return self.names[position]

    def _point_size_source(self) -> str | None:
        """The GLSL value of the vertex program's PSIZE output (its first component), or None."""
        psize = self.p.output("PSIZE0")
        if psize is None:
            return None
        if psize.type.base != "float" or not (psize.type.is_scalar or psize.type.is_vector):
            raise FfpipeError(f"the PSIZE output of '{self.p.name}' is {psize.type}, not a float", psize.span)
        return _adapt(self.names[psize], psize.type, FLOAT)

    def _interpolation(self, t: Type, semantic: str) -> str:
        """`flat ` for integer varyings and, under ShadeMode FLAT, for the colours (COLORn) D3D9 holds at the
        provoking vertex's value; floats otherwise take GLSL's default, perspective-correct `smooth`."""
        if t.base == "int" or (self.shading.flat_colors and semantic.startswith("COLOR")):
            return "flat "
        return ""

    def _fragment_inputs(self) -> None:
        for v in self.p.inputs:
            if id(v) not in self.read:
                continue
            sem = self._semantic(v)
            if sem == "VPOS0":  # a system value, not a varying
                if v.type.base != "float" or v.type.size not in (2, 3, 4):
                    raise FfpipeError(f"fragment input '{v.name}' : VPOS must be float2..float4", v.span)
                copy = self.names.bind(v, self.names.fresh(names.INPUT_COPY, sem))
                self.locals.append({"type": self._type(v), "name": copy, "init": conventions.vpos(v.type.size),
                                    "comment": "D3D9 pixel position, y down"})
                self.stage.reads_vpos = True
                continue
            if self.shading.point_sprite and sem.startswith("TEXCOORD"):
                copy = self.names.bind(v, self.names.fresh(names.INPUT_COPY, sem))
                self.locals.append({"type": self._type(v), "name": copy,
                                    "init": _adapt(conventions.SPRITE_COORD, FLOAT4, v.type),
                                    "comment": "point sprite: (0, 0) top-left to (1, 1) bottom-right"})
                continue
            if self.varying_types is not None and sem not in self.varying_types:
                copy = self.names.bind(v, self.names.fresh(names.INPUT_COPY, sem))
                self.locals.append({"type": self._type(v), "name": copy, "init": _default_input(v.type),
                                    "comment": "not written by the vertex program"})
                continue
            in_type = v.type if self.varying_types is None else self.varying_types[sem]
            if in_type.base == "bool" or in_type.is_matrix or v.type.is_matrix:
                raise FfpipeError(f"fragment input '{v.name}' : {sem} cannot be {in_type} in GLSL", v.span)
            name = names.VARYING + names.sanitize(sem)
            self.names.reserve(name)
            self.in_decls.append({"interpolation": self._interpolation(in_type, sem),
                                  "type": conventions.glsl_type(in_type), "name": name, "semantic": sem})
            self.stage.inputs[sem] = name
            self.stage.input_types[sem] = in_type
            self._bind_input(v, sem, name, in_type)

    def _fragment_output(self) -> None:
        color = self.p.output("COLOR0")
        if color is None:
            raise FfpipeError(f"fragment program '{self.p.name}' writes no COLOR0 output", self.p.span)
        if color.type != FLOAT4:
            raise FfpipeError(f"the COLOR0 output of '{self.p.name}' is {color.type}, not float4", color.span)
        for v in self.p.outputs:
            if v is not color:
                raise FfpipeError(f"fragment output '{v.name}' : {v.semantic} is not supported (one COLOR0 "
                                  "render target)", v.span)
        self.names.bind(color, FRAGMENT_OUTPUT)
        self.inits.append({"name": FRAGMENT_OUTPUT, "init": zero_value(color.type)})
        self.stage.outputs["COLOR0"] = FRAGMENT_OUTPUT
        self.stage.output_types["COLOR0"] = color.type

