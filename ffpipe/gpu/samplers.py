"""GL sampler objects for D3D9 sampler states, configured through raw GL (moderngl's Sampler has no
mirror modes), and cached by state."""

from __future__ import annotations

from dataclasses import astuple
from typing import Any

from ..back.glsl import conventions
from ..diagnostics import FfpipeError
from ..ir.module import SamplerState
from . import gl as glenum
from .gl import GL


class SamplerCache:
    def __init__(self, ctx: Any, gl: GL) -> None:
        self.ctx = ctx
        self.gl = gl
        self._samplers: dict[tuple, Any] = {}

    def get(self, state: SamplerState) -> Any:
        key = astuple(state)
        sampler = self._samplers.get(key)
        if sampler is None:
            sampler = self.ctx.sampler()
            self._configure(sampler._glo, state)
            self._samplers[key] = sampler
        return sampler

    def _configure(self, name: int, s: SamplerState) -> None:
        gl = self.gl
        gl.glGetError()  # drop stale errors so the check below is about this sampler
        minify = conventions.min_filter(s.min_filter, s.mip_filter)
        gl.glSamplerParameteri(name, glenum.TEXTURE_MIN_FILTER, minify)
        gl.glSamplerParameteri(name, glenum.TEXTURE_MAG_FILTER, conventions.mag_filter(s.mag_filter))
        for pname, mode in ((glenum.TEXTURE_WRAP_S, s.address_u), (glenum.TEXTURE_WRAP_T, s.address_v),
                            (glenum.TEXTURE_WRAP_R, s.address_w)):
            gl.glSamplerParameteri(name, pname, conventions.address_mode(mode))
        gl.sampler_color(name, glenum.TEXTURE_BORDER_COLOR, tuple(float(c) for c in s.border_color))
        gl.glSamplerParameterf(name, glenum.TEXTURE_LOD_BIAS, float(s.mip_lod_bias))
        min_lod = conventions.min_lod(s.max_mip_level, s.mip_filter)
        gl.glSamplerParameterf(name, glenum.TEXTURE_MIN_LOD, min_lod)
        gl.glSamplerParameterf(name, glenum.TEXTURE_MAX_LOD, 1000.0)
        error = gl.glGetError()
        if error != glenum.NO_ERROR:
            raise FfpipeError(f"the GL driver rejected sampler state {s} (GL error 0x{error:04X}; "
                              "MIRRORONCE needs OpenGL 4.4)")
