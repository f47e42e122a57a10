"""GPU back end: the emitted GLSL drawn by moderngl on a headless EGL context (llvmpipe on CI).

moderngl is imported only when a context is first needed, so ffpipe imports (and `--backend interp`
works) on machines without GL.
"""

from .backend import GpuBackend
from .context import get_context

__all__ = ["GpuBackend", "get_context"]
