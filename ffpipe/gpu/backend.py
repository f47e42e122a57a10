"""The GPU back end: draw a Frame with the emitted GLSL on a headless moderngl context."""

from __future__ import annotations

import time
from collections import OrderedDict
from dataclasses import replace
from typing import Any

import numpy as np

from ..back.glsl import GlslPass, conventions, emit_pass
from ..back.glsl.emit import Shading
from ..diagnostics import FfpipeError
from ..ffp.states import ENUMS
from ..frame import LINES, POINTS, TRIANGLES, DrawPass, Frame, TextureImage, half_pixel_offset
from ..ir.module import Pass, SamplerState
from . import gl as gl_enums
from . import render_state, textures
from .context import get_context, get_gl
from .mesh import MeshBuffers
from .programs import ProgramCache
from .samplers import SamplerCache

TARGET = "glsl330"
_MODES = {TRIANGLES: 0x0004, LINES: 0x0001, POINTS: 0x0000}  # GL_TRIANGLES, GL_LINES, GL_POINTS
_GLSL_CACHE_SIZE = 256
_CLAMP = ENUMS["TADDRESS"]["CLAMP"]
_UNBOUND_STATE = SamplerState()  # point, wrap: the 1x1 black texel whatever the coordinate


class _Runtime:
    """Per-context objects that outlive a frame: programs, samplers, framebuffers, the unbound texture."""

    def __init__(self) -> None:
        self.ctx = get_context()
        self.gl = get_gl()
        self.programs = ProgramCache(self.ctx)
        self.samplers = SamplerCache(self.ctx, self.gl)
        self.unbound = textures.unbound_texture(self.ctx, self.gl)
        self.unbound_cube = textures.unbound_cube(self.ctx, self.gl)
        self.unbound_volume = textures.unbound_volume(self.ctx, self.gl)
        # moderngl turns seamless cube filtering on; D3D9 filters each face on its own, as the interpreter does.
        self.gl.glDisable(gl_enums.TEXTURE_CUBE_MAP_SEAMLESS)
        self._framebuffers: dict[tuple[int, int], Any] = {}
        self._glsl: OrderedDict[tuple, tuple[Any, Any, GlslPass]] = OrderedDict()

    def glsl_for(self, pass_: Pass, primitive: str = TRIANGLES) -> GlslPass:
        """The pass's GLSL, emitted once per (vertex, fragment) program pair and `Shading` (the primitive kind
        and the flat/sprite states the declarations depend on): lowered programs are not changed after
        lowering. The key holds the emitter too, so a replaced `emit_pass` (tests do) emits afresh."""
        key = (emit_pass, pass_.name, id(pass_.vertex), id(pass_.fragment), Shading.of(pass_, primitive))
        hit = self._glsl.get(key)
        if hit is not None and hit[0] is pass_.vertex and hit[1] is pass_.fragment:
            self._glsl.move_to_end(key)
            return hit[2]
        glsl = emit_pass(pass_, TARGET, primitive)
        self._glsl[key] = (pass_.vertex, pass_.fragment, glsl)  # holding the programs keeps their ids unique
        if len(self._glsl) > _GLSL_CACHE_SIZE:
            self._glsl.popitem(last=False)
        return glsl

    def framebuffer(self, size: tuple[int, int]) -> Any:
        fbo = self._framebuffers.get(size)
        if fbo is None:
            ctx = self.ctx
            fbo = ctx.framebuffer(color_attachments=[ctx.renderbuffer(size, 4)],
                                  depth_attachment=ctx.depth_renderbuffer(size))
            self._framebuffers[size] = fbo
        return fbo


_runtime: _Runtime | None = None


def runtime() -> _Runtime:
    global _runtime
    if _runtime is None:
        with get_context():  # the runtime's objects belong to our context, whatever else is current
            _runtime = _Runtime()
    return _runtime


class GpuBackend:
    """Renders a Frame into RGBA8 (row 0 = top) through GLSL 3.30 on the process's EGL context."""

    name = "gpu"

    def __init__(self) -> None:
        self.timings: dict[str, float] = {}

    @property
    def renderer(self) -> str:
        """GL_RENDERER of the context, e.g. 'llvmpipe (LLVM 15.0.6, 256 bits)'."""
        rt = runtime()
        with rt.ctx:
            return str(rt.ctx.info["GL_RENDERER"])

    def render(self, frame: Frame) -> np.ndarray:
        rt = runtime()
        with rt.ctx:  # make our context current: another one (a test's, a library's) may have been made since
            return self._render(rt, frame)

    def _render(self, rt: _Runtime, frame: Frame) -> np.ndarray:
        t0 = time.perf_counter()
        width, height = frame.size
        if width <= 0 or height <= 0:
            raise FfpipeError(f"frame size must be positive, not {width}x{height}")
        fbo = rt.framebuffer((width, height))
        render_state.reset_for_clear(fbo)
        fbo.clear(*(float(c) for c in frame.clear_color), depth=1.0)
        half = half_pixel_offset(frame)
        uploaded: dict[int, Any] = {}
        meshes: list[MeshBuffers] = []
        try:
            for call in frame.draws:
                if not np.asarray(call.geometry.indices).size:
                    continue
                mesh = MeshBuffers(rt.ctx, call.geometry)
                meshes.append(mesh)
                for draw in call.passes:
                    self._draw(rt, fbo, mesh, draw, half, uploaded)
            data = fbo.read(components=4, alignment=1)
        finally:
            for texture in uploaded.values():
                texture.release()
            for mesh in meshes:
                mesh.release()
        pixels = np.frombuffer(data, dtype=np.uint8).reshape(height, width, 4)
        self.timings = {"total": time.perf_counter() - t0}
        return conventions.rows_top_first(pixels)

    def _draw(self, rt: _Runtime, fbo: Any, mesh: MeshBuffers, draw: DrawPass,
              half: tuple[np.float32, np.float32], uploaded: dict[int, Any]) -> None:
        glsl = rt.glsl_for(draw.pass_, mesh.geometry.primitive)
        program = rt.programs.get(glsl.vertex, glsl.fragment)
        _set_uniforms(program, glsl, draw, half, fbo.size)
        self._bind_samplers(rt, program, glsl, draw, uploaded)
        render_state.apply(rt.ctx, rt.gl, fbo, draw.pass_.render)
        name = draw.pass_.vertex.name if draw.pass_.vertex else ""
        mesh.vertex_array(program, glsl, name).render(_MODES[mesh.geometry.primitive])

    @staticmethod
    def _bind_samplers(rt: _Runtime, program: Any, glsl: GlslPass, draw: DrawPass,
                       uploaded: dict[int, Any]) -> None:
        for var_name in glsl.samplers.values():
            if var_name not in draw.samplers:
                raise FfpipeError(f"pass '{draw.pass_.name}' binds nothing to sampler '{var_name}'")
            image = draw.samplers[var_name].image
            if image is not None and id(image) not in uploaded:
                # Uploading binds to unit 0, so every upload comes before any unit is assigned.
                uploaded[id(image)] = textures.upload(rt.ctx, rt.gl, _image(image))
        for unit, (glsl_name, var_name) in enumerate(glsl.samplers.items()):
            bound = draw.samplers[var_name]
            member = program.get(glsl_name, None)
            if member is None:
                continue
            member.value = unit
            if bound.image is None:
                kind = next((s.type.base for s in glsl_samplers(draw.pass_) if s.name == var_name), "sampler")
                {"samplerCUBE": rt.unbound_cube, "sampler3D": rt.unbound_volume}.get(kind, rt.unbound).use(unit)
                rt.samplers.get(_UNBOUND_STATE).use(unit)
                continue
            uploaded[id(bound.image)].use(unit)
            rt.samplers.get(face_state(bound.state) if bound.image.kind == "cube" else bound.state).use(unit)


def glsl_samplers(pass_: Pass) -> list:
    return [s for p in (pass_.vertex, pass_.fragment) if p is not None for s in p.samplers]


def face_state(state: SamplerState) -> SamplerState:
    """A cube map's faces are read with CLAMP whatever AddressU/V say (the interpreter does the same)."""
    return replace(state, address_u=_CLAMP, address_v=_CLAMP)


def _image(image: TextureImage) -> TextureImage:
    if not image.levels:
        raise FfpipeError("a bound texture image has no levels")
    return image


def _set_uniforms(program: Any, glsl: GlslPass, draw: DrawPass, half: tuple[np.float32, np.float32],
                  size: tuple[int, int]) -> None:
    for glsl_name, var in glsl.uniforms.items():
        if var.name not in draw.uniforms:
            raise FfpipeError(f"pass '{draw.pass_.name}' has no value for uniform '{var.name}'", var.span)
        member = program.get(glsl_name, None)
        if member is None:  # optimised away by the driver
            continue
        try:
            data = conventions.uniform_data(draw.uniforms[var.name], var.type)
        except FfpipeError as e:
            raise FfpipeError(f"uniform '{var.name}': {e.message}", var.span) from None
        if var.type.is_array:  # the driver keeps the elements up to the last one the shader can read
            data = data[: member.array_length * var.type.element.size]
        member.write(data.tobytes())
    member = program.get(glsl.half_pixel, None)
    if member is not None:
        member.value = (float(half[0]), float(half[1]))
    member = program.get(conventions.VIEWPORT_UNIFORM, None)
    if member is not None:
        member.value = tuple(float(n) for n in size)
    member = program.get(glsl.point_size, None) if glsl.point_size else None
    if member is not None:
        render = draw.pass_.render
        member.value = (float(render.point_size), float(render.point_size_min), float(render.point_size_max))
