"""AST -> IR Effect: parameters with constant initializers, textures (images and texture shaders),
samplers, techniques and passes with resolved states, and a Program for every `compile`."""

from __future__ import annotations

import re

from ...diagnostics import Diagnostics, EffectError, Source, Span, suggest
from ...ffp import states as S
from ...ir.module import Effect, Parameter, ParamRef, Pass, SamplerDecl, StateValue, Technique, TextureDecl
from ...ir.nodes import FRAGMENT, TEXTURE, VERTEX, Const, Program
from ...ir.types import FLOAT4, SAMPLER2D, Type
from ..asm import AsmShader, assemble_block
from . import ast
from .context import GlobalEnv, ProgramBuilder, Scope
from .program import HlslLowerer, referenced_vars
from .shaders import SHADER_TYPES, ShaderTable
from .state_values import StateResolver
from .structs import StructType, zero_value

VERTEX_PROFILES = ("vs_1_1", "vs_2_0", "vs_2_a", "vs_2_sw", "vs_3_0")
PIXEL_PROFILES = ("ps_1_1", "ps_1_2", "ps_1_3", "ps_1_4", "ps_2_0", "ps_2_a", "ps_2_b", "ps_2_sw", "ps_3_0")
# Annotation names that give a texture's image file (the DirectX SDK and FX Composer spellings).
RESOURCE_ANNOTATIONS = ("resourcename", "name", "file")
TEXTURE_SHADER_INPUTS = ("POSITION0", "PSIZE0")
# `register(...)` names: a float (c), int (i) or bool (b) constant register, or a sampler (s).
_REGISTER = re.compile(r"([cibs])([0-9]+)")
_PACKOFFSET = re.compile(r"c[0-9]+(?:\.[xyzw])?")


class EffectLowerer:
    def __init__(self, tree: ast.EffectFile, source: Source, diagnostics: Diagnostics):
        self.tree = tree
        self.source = source
        self.diagnostics = diagnostics
        self.effect = Effect(source)
        self.env = GlobalEnv()
        self.defined: dict[str, Span] = {}
        self.consts = HlslLowerer(self.env, diagnostics)
        self.shaders = ShaderTable(self._compile, self._assemble, self._state_index)
        self._registers: dict[tuple[str, int], str] = {}  # (bank, index) -> the parameter bound there
        # The resolver sees the effect's tables as they fill, so a state can name any global declared before it.
        self.resolver = StateResolver(
            self._state_constant, self.effect.parameters, self.effect.textures, self.effect.samplers,
            self.shaders.resolve, self._inline_sampler,
        )
        self._inline_name = "sampler"

    # ------------------------------------------------------------ driver

    def run(self) -> Effect:
        techniques: list[ast.TechniqueDef] = []
        texture_functions: list[tuple[TextureDecl, str, Span]] = []
        for item in self.tree.items:
            if isinstance(item, ast.StructDef):
                self._define(item.name, item.span)
                self.env.structs[item.name] = self._struct(item)
            elif isinstance(item, ast.FunctionDef):
                self._define(item.name, item.span)
                self.env.functions[item.name] = item
            elif isinstance(item, ast.GlobalDecl):
                self._define(item.name, item.span)
                found = self._global(item)
                if found is not None:
                    texture_functions.append(found)
            elif isinstance(item, ast.TechniqueDef):
                techniques.append(item)
        for decl, function, span in texture_functions:
            fn = self.env.functions.get(function)
            if fn is None:
                raise EffectError(
                    f"texture shader function '{function}' is not defined"
                    + suggest(function, self.env.functions),
                    span,
                )
            decl.function = self._program(TEXTURE, fn, [], span)
        names: dict[str, Span] = {}
        for i, tech in enumerate(techniques):
            technique = self._technique(tech, i)
            if technique.name in names:
                raise EffectError(
                    f"redefinition of technique '{technique.name}'",
                    tech.span,
                    [f"first defined at {_where(names[technique.name])}"],
                )
            names[technique.name] = tech.span
            self.effect.techniques.append(technique)
        return self.effect

    def _define(self, name: str, span: Span) -> None:
        if name in self.defined:
            raise EffectError(
                f"redefinition of '{name}'", span, [f"first defined at {_where(self.defined[name])}"]
            )
        self.defined[name] = span

    # ------------------------------------------------------------ declarations

    def _struct(self, item: ast.StructDef) -> StructType:
        fields = []
        seen: set[str] = set()
        for f in item.fields:
            if f.name in seen:
                raise EffectError(f"duplicate field '{f.name}' in struct '{item.name}'", f.span)
            seen.add(f.name)
            t = self.env.resolve_type(f.type_name, f.span)
            assert t is not None
            if isinstance(t, Type) and t.is_sampler:
                raise EffectError("a sampler cannot be a struct field", f.span)
            t = self.consts.sized(t, f.array_size, f.span)
            fields.append((f.name, t, f.semantic, f.semantic_span or f.span))
        return StructType(item.name, fields)

    def _annotations(self, items: list[ast.Annotation]) -> dict[str, object]:
        out: dict[str, object] = {}
        for a in items:
            value = a.value
            if isinstance(value, ast.InitList):
                value = tuple(self.consts.constant(value, None, f"annotation '{a.name}'").value)
            out[a.name] = value
        return out

    def _global(self, item: ast.GlobalDecl) -> tuple[TextureDecl, str, Span] | None:
        """Register one global; a texture shader's function is returned for compiling after all globals."""
        type_name = item.type_name
        if type_name.lower() in SHADER_TYPES:
            self.shaders.declare(item, self.consts.array_length(item.array_size) if item.array_size else None)
            return None
        if item.array_size is not None and (type_name.lower().startswith("texture") or type_name == "string"):
            raise EffectError(f"arrays of {type_name} are not supported", item.array_size.span)
        if type_name.lower().startswith("texture"):
            return self._texture(item)
        if type_name == "string":
            if item.init is not None and not isinstance(item.init, ast.StringLit):
                raise EffectError(f"string '{item.name}' needs a string initializer", item.init.span)
            self.env.others.add(item.name)
            return None
        t = self.env.resolve_type(type_name, item.type_span)
        if isinstance(t, StructType):
            raise EffectError(
                "struct parameters are not supported; declare one parameter per field", item.type_span
            )
        assert t is not None
        if t.is_sampler:
            if item.array_size is not None:
                raise EffectError("arrays of samplers are not supported", item.array_size.span)
            if t.base != "sampler":
                self.env.sampler_types[item.name] = t
            elif type_name == "sampler":
                self.env.untyped_samplers.add(item.name)
            self._sampler(item)
            return None
        t = self.consts.sized(t, item.array_size, item.span)
        if isinstance(item.init, ast.SamplerBlock):
            raise EffectError(f"sampler_state initializes a sampler, not {t}", item.init.span)
        init = None
        if "static" in item.storage:
            if "const" in item.storage:
                self.env.static_consts.add(item.name)
            try:
                init = self.consts.constant(item.init, t, f"the initializer of '{item.name}'") if item.init else None
            except EffectError:  # computed (normalize(...)): each program that reads it evaluates it first
                assert item.init is not None
                self.env.static_exprs[item.name] = (t, item.init)
                return None
            self.env.statics[item.name] = init if init is not None else zero_value(t)
            return None
        if item.init is not None:
            init = self.consts.constant(item.init, t, f"the initializer of '{item.name}'")
        param = Parameter(
            item.name,
            t,
            item.semantic,
            self._annotations(item.annotations),
            tuple(float(v) for v in init.value) if init is not None else None,
            item.span,
            *self._bindings(item, t),
        )
        self.effect.parameters[item.name] = param
        self.env.parameters[item.name] = param
        return None

    def _bindings(self, item: ast.GlobalDecl, t: Type) -> tuple[str | None, str | None]:
        """The register and packing offset a declaration asks for, checked against its type."""
        register = packoffset = None
        for binding in item.bindings:
            value = binding.value.lower()
            if binding.kind == "packoffset":
                if not _PACKOFFSET.fullmatch(value):
                    raise EffectError(f"'{binding.value}' is not a packing offset (c<n> or c<n>.x..w)",
                                      binding.span)
                packoffset = value
                continue
            match = _REGISTER.fullmatch(value)
            if match is None:
                raise EffectError(f"'{binding.value}' is not a register: c<n>, i<n> or b<n> for a constant, "
                                  "s<n> for a sampler", binding.span)
            want = "s" if t.is_sampler else {"float": "c", "int": "i", "bool": "b"}[t.base]
            if (match.group(1) == "s") != (want == "s") or (want != "s" and match.group(1) not in "cib"):
                kind = "a sampler" if t.is_sampler else "a constant"
                raise EffectError(f"register '{binding.value}' does not fit {kind} ({t})", binding.span)
            register = value
            if binding.profile is None:
                self._claim_registers(item, t, match.group(1), int(match.group(2)), binding.span)
        return register, packoffset

    def _claim_registers(self, item: ast.GlobalDecl, t: Type, bank: str, first: int, span: Span) -> None:
        """Note the registers a binding covers (a matrix one per column, as D3D9 packs it by default, or per
        row when `row_major`; an array per element) and warn when two parameters share one."""
        element = t.element
        per = 1
        if element.is_matrix:
            per = element.rows if "row_major" in item.storage else element.cols
        count = per * (t.length or 1)
        for k in range(first, first + count):
            other = self._registers.setdefault((bank, k), item.name)
            if other != item.name:
                self.diagnostics.warn(f"register {bank}{k} of '{item.name}' is also bound to '{other}'", span)
                return

    def _texture(self, item: ast.GlobalDecl) -> tuple[TextureDecl, str, Span] | None:
        if item.init is not None:
            raise EffectError(
                'a texture takes its image from an annotation (string ResourceName = "file";)', item.init.span
            )
        annotations = self._annotations(item.annotations)
        decl = TextureDecl(item.name, annotations=annotations, span=item.span)
        by_key = {a.name.lower(): a for a in item.annotations}
        for key in RESOURCE_ANNOTATIONS:
            a = by_key.get(key)
            if a is not None and isinstance(a.value, str):
                decl.resource = a.value  # as written: the scene searches for it (effect folder, -I, cwd)
                break
        for key in ("width", "height"):
            a = by_key.get(key)
            if a is None:
                continue
            if not isinstance(a.value, int) or isinstance(a.value, bool) or a.value <= 0:
                raise EffectError(f"texture {key} must be a positive whole number", a.value_span)
            setattr(decl, key, a.value)
        self.effect.textures[item.name] = decl
        self.env.textures.add(item.name)
        function = by_key.get("function")
        if function is None:
            return None
        if not isinstance(function.value, str):
            raise EffectError(
                "the 'function' annotation names a function: string function = \"Fn\";", function.value_span
            )
        return decl, function.value, function.value_span

    def _sampler(self, item: ast.GlobalDecl) -> None:
        if item.init is None:
            decl = SamplerDecl(item.name, span=item.span)
        elif isinstance(item.init, ast.SamplerBlock):
            decl = self._sampler_block(item.name, item.init)
            decl.span = item.span
        else:
            raise EffectError("a sampler is initialized with sampler_state { ... }", item.init.span)
        decl.register, _packoffset = self._bindings(item, SAMPLER2D)
        self.effect.samplers[item.name] = decl
        self.env.samplers.add(item.name)

    def _sampler_block(self, name: str, block: ast.SamplerBlock) -> SamplerDecl:
        decl = SamplerDecl(name, span=block.span)
        for sa in block.states:
            d = S.lookup_state(sa.name)
            if d is None or (d.scope != S.SAMPLER_STATE and d.name != "Texture"):
                what = "unknown sampler state" if d is None else "not a sampler state:"
                allowed = [s.name for s in S.STATES.values() if s.scope == S.SAMPLER_STATE] + ["Texture"]
                raise EffectError(f"{what} '{sa.name}'" + suggest(sa.name, allowed), sa.span)
            if sa.index is not None:
                raise EffectError("a state inside sampler_state takes no index", sa.index_span or sa.span)
            value = self.resolver.resolve(d, sa.value)
            if d.name == "Texture":
                decl.texture = value.name if isinstance(value, ParamRef) else None
            decl.states[d.name] = StateValue(value, sa.value.span)
        return decl

    def _inline_sampler(self, block: ast.SamplerBlock) -> SamplerDecl:
        return self._sampler_block(self._inline_name, block)

    # ------------------------------------------------------------ programs

    def _program(self, stage: str, fn: ast.FunctionDef, args: list[ast.Expr], span: Span) -> Program:
        builder = ProgramBuilder(stage, fn.name, span, self.env.global_names())
        HlslLowerer(self.env, self.diagnostics, builder).compile_entry(fn, args, span)
        program = builder.program
        if stage == FRAGMENT:
            # A pixel shader often takes the vertex output struct, POSITION included; only what it reads
            # is an input (and POSITION cannot be read).
            used = referenced_vars(program.body)
            program.inputs = [v for v in program.inputs if id(v) in used]
            for v in program.inputs:
                if v.semantic == "POSITION0":
                    raise EffectError(
                        f"pixel shader '{fn.name}' reads POSITION, which a pixel shader cannot read",
                        v.span or fn.span,
                    )
        outputs = {v.semantic: v for v in program.outputs}
        if stage == VERTEX:
            if "POSITION0" not in outputs:
                raise EffectError(f"vertex shader '{fn.name}' does not output POSITION", fn.span)
        else:
            kind = "pixel shader" if stage == FRAGMENT else "texture shader"
            for v in program.outputs:
                if v.semantic != "COLOR0":
                    raise EffectError(
                        f"a {kind} writes only COLOR0, but '{fn.name}' outputs {v.semantic}",
                        v.span or fn.span,
                    )
                if v.type != FLOAT4:
                    raise EffectError(
                        f"the COLOR0 output of {kind} '{fn.name}' must be float4, not {v.type}",
                        v.span or fn.span,
                    )
            if "COLOR0" not in outputs:
                raise EffectError(f"{kind} '{fn.name}' does not output COLOR", fn.span)
        if stage == TEXTURE:
            for v in program.inputs:
                if v.semantic not in TEXTURE_SHADER_INPUTS:
                    raise EffectError(
                        f"a texture shader takes POSITION (uv) and PSIZE (texel size), not {v.semantic}",
                        v.span or fn.span,
                    )
        return program

    def _compile(self, state: str, sv: ast.SVCompile) -> Program:
        profile = sv.profile.lower()
        if profile not in VERTEX_PROFILES + PIXEL_PROFILES:
            raise EffectError(
                f"unknown shader profile '{sv.profile}'" + suggest(profile, VERTEX_PROFILES + PIXEL_PROFILES),
                sv.profile_span,
            )
        stage = VERTEX if profile.startswith("vs_") else FRAGMENT
        want = VERTEX if state == "VertexShader" else FRAGMENT
        if stage != want:
            prefix = "vs_" if want == VERTEX else "ps_"
            raise EffectError(f"{state} needs a {prefix}* profile, got '{sv.profile}'", sv.profile_span)
        fn = self.env.functions.get(sv.entry)
        if fn is None:
            raise EffectError(
                f"unknown function '{sv.entry}' in compile" + suggest(sv.entry, self.env.functions),
                sv.entry_span,
            )
        program = self._program(stage, fn, sv.args, sv.span)
        program.profile = profile
        return program

    def _assemble(self, state: str, block: ast.AsmBlock) -> AsmShader:
        """A shader written in D3D9 assembly (`asm { ... }`), checked now and lowered per pass (front/asm)."""
        body = block.body_span

        def locate(line: int, col: int, length: int) -> Span:
            return Span(body.source, body.line + line - 1, body.col + col - 1 if line == 1 else col, length)

        stage = VERTEX if state == "VertexShader" else FRAGMENT
        name = f"asm_{'vs' if stage == VERTEX else 'ps'}_{block.span.line}"
        return assemble_block(block.text, locate, block.span, stage, name)

    def _state_index(self, expr: ast.Expr) -> int:
        """The index of a shader array in a state: a constant, or a parameter read from its initializer."""
        if isinstance(expr, ast.Name) and expr.name in self.effect.parameters:
            param = self.effect.parameters[expr.name]
            if param.value is None or param.type.size != 1:
                raise EffectError(f"'{expr.name}' indexes a shader array, so it needs a scalar initializer "
                                  "(the index is read when the effect is loaded)", expr.span)
            value: tuple[float, ...] = param.value
        else:
            value = self._state_constant(expr)
        if len(value) != 1 or value[0] != int(value[0]):
            raise EffectError("a shader array index must be a whole number", expr.span)
        return int(value[0])

    def _state_constant(self, expr: ast.Expr) -> tuple[float, ...]:
        value = self.consts.value(expr, Scope(), None)
        if not isinstance(value, Const):
            raise EffectError("a state value must be a constant", expr.span)
        return tuple(float(v) for v in value.value)

    # ------------------------------------------------------------ techniques

    def _technique(self, tech: ast.TechniqueDef, index: int) -> Technique:
        """One technique; an error inside it (a pass's states or the shaders it compiles) makes it invalid,
        as D3DX's ValidateTechnique does, instead of failing the file."""
        name = tech.name if tech.name is not None else f"technique{index}"
        technique = Technique(name, span=tech.span)
        try:
            technique.annotations = self._annotations(tech.annotations)
            for i, p in enumerate(tech.passes):
                technique.passes.append(self._pass(p, i, name))
        except EffectError as err:
            technique.error = err
        return technique

    def _pass(self, p: ast.PassDef, index: int, technique: str) -> Pass:
        name = p.name if p.name is not None else f"pass{index}"
        pass_ = Pass(name, annotations=self._annotations(p.annotations), span=p.span)
        for sa in p.states:
            d = S.lookup_state(sa.name)
            if d is None:
                raise EffectError(f"unknown state '{sa.name}'" + suggest(sa.name, S.state_names()), sa.span)
            key_index: int | None = None
            if d.indexed:
                key_index = sa.index if sa.index is not None else 0
                if not 0 <= key_index <= d.max_index:
                    raise EffectError(
                        f"index {key_index} is out of range for {d.name} (0..{d.max_index})",
                        sa.index_span or sa.span,
                    )
            elif sa.index is not None:
                raise EffectError(f"{d.name} takes no index", sa.index_span or sa.span)
            self._inline_name = f"{technique}_{name}_sampler{key_index or 0}"
            value = self.resolver.resolve(d, sa.value)
            pass_.states[(d.name, key_index)] = StateValue(value, sa.value.span)
        vs = pass_.state("VertexShader")
        if vs is not None and isinstance(vs.value, Program):
            pass_.vertex = vs.value
        ps = pass_.state("PixelShader")
        if ps is not None and isinstance(ps.value, Program):
            pass_.fragment = ps.value
        return pass_


def _where(span: Span) -> str:
    return f"{span.path}:{span.line}:{span.col}"


def lower_effect(tree: ast.EffectFile, source: Source, diagnostics: Diagnostics | None = None) -> Effect:
    """The IR Effect of a parsed file; every user mistake is an EffectError at its token."""
    return EffectLowerer(tree, source, diagnostics or Diagnostics()).run()
