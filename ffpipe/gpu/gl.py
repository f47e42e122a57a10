"""The few raw GL entry points moderngl does not wrap (mirror address modes, LOD state, blend colour, the
point-sprite coordinate origin, the point polygon mode, cube map and volume mip levels, seamless cube
filtering), loaded
through eglGetProcAddress so they dispatch to the current EGL context."""

from __future__ import annotations

import ctypes
from functools import cached_property

from ..diagnostics import EnvironmentUnavailable

# Enums used with these entry points (values from the GL registry).
TEXTURE_2D, TEXTURE_3D = 0x0DE1, 0x806F
TEXTURE_CUBE_MAP, TEXTURE_CUBE_MAP_POSITIVE_X = 0x8513, 0x8515  # the six face targets follow +X in D3D9 order
RGBA, UNSIGNED_BYTE = 0x1908, 0x1401
TEXTURE_CUBE_MAP_SEAMLESS = 0x884F
TEXTURE_MAG_FILTER, TEXTURE_MIN_FILTER = 0x2800, 0x2801
TEXTURE_WRAP_S, TEXTURE_WRAP_T, TEXTURE_WRAP_R = 0x2802, 0x2803, 0x8072
TEXTURE_BORDER_COLOR = 0x1004
TEXTURE_MIN_LOD, TEXTURE_MAX_LOD = 0x813A, 0x813B
TEXTURE_BASE_LEVEL, TEXTURE_MAX_LEVEL = 0x813C, 0x813D
TEXTURE_LOD_BIAS = 0x8501
POINT_SPRITE_COORD_ORIGIN, UPPER_LEFT = 0x8CA0, 0x8CA2
FRONT_AND_BACK, POINT, LINE, FILL = 0x0408, 0x1B00, 0x1B01, 0x1B02
NO_ERROR = 0

_u, _i, _f = ctypes.c_uint, ctypes.c_int, ctypes.c_float
_SIGNATURES = {
    "glSamplerParameteri": (None, _u, _u, _i),
    "glSamplerParameterf": (None, _u, _u, _f),
    "glSamplerParameterfv": (None, _u, _u, ctypes.POINTER(_f)),
    "glTexParameteri": (None, _u, _u, _i),
    "glTexSubImage2D": (None, _u, _i, _i, _i, _i, _i, _u, _u, ctypes.c_void_p),
    "glTexSubImage3D": (None, _u, _i, _i, _i, _i, _i, _i, _i, _u, _u, ctypes.c_void_p),
    "glBlendColor": (None, _f, _f, _f, _f),
    "glPointParameteri": (None, _u, _i),
    "glPolygonMode": (None, _u, _u),
    "glGetError": (_u,),
    "glDisable": (None, _u),
}


class GL:
    """Typed ctypes functions, resolved on first use."""

    @cached_property
    def _egl(self) -> ctypes.CDLL:
        for name in ("libEGL.so.1", "libEGL.so"):
            try:
                lib = ctypes.CDLL(name)
            except OSError:
                continue
            lib.eglGetProcAddress.restype = ctypes.c_void_p
            lib.eglGetProcAddress.argtypes = [ctypes.c_char_p]
            return lib
        raise EnvironmentUnavailable("libEGL is not available to load GL entry points")

    def _function(self, name: str):  # noqa: ANN202 - a ctypes function pointer
        address = self._egl.eglGetProcAddress(name.encode())
        if not address:
            raise EnvironmentUnavailable(f"the GL driver does not provide {name}")
        restype, *argtypes = _SIGNATURES[name]
        return ctypes.CFUNCTYPE(restype, *argtypes)(address)

    def __getattr__(self, name: str):  # noqa: ANN204
        if name not in _SIGNATURES:
            raise AttributeError(name)
        fn = self._function(name)
        setattr(self, name, fn)
        return fn

    def sampler_color(self, sampler: int, pname: int, rgba: tuple[float, float, float, float]) -> None:
        self.glSamplerParameterfv(sampler, pname, (_f * 4)(*rgba))
