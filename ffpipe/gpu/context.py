"""The one headless GL context of the process: created on first use through EGL (Mesa llvmpipe on CI)."""

from __future__ import annotations

from typing import Any

from ..diagnostics import EnvironmentUnavailable
from .gl import GL

_HINT = "`--backend interp` renders with the NumPy reference renderer and needs no GL"
_context: Any = None
_gl: GL | None = None


def get_context() -> Any:
    """The moderngl context (created once per process; never before worker processes fork)."""
    global _context
    if _context is None:
        try:
            import moderngl
        except ImportError as e:
            raise EnvironmentUnavailable(f"moderngl cannot be imported: {e}", notes=[_HINT]) from None
        try:
            _context = moderngl.create_context(standalone=True, backend="egl")
        except Exception as e:  # moderngl/glcontext raise bare Exceptions for missing EGL or drivers
            raise EnvironmentUnavailable(f"cannot create a headless OpenGL context through EGL: {e}",
                                         notes=[_HINT]) from None
        if _context.version_code < 330:
            version = _context.version_code
            _context = None
            raise EnvironmentUnavailable(f"OpenGL {version // 100}.{version % 100 // 10} is too old "
                                         "(3.3 needed)", notes=[_HINT])
    return _context


def get_gl() -> GL:
    """Raw GL entry points for the context (which must exist first)."""
    global _gl
    get_context()
    if _gl is None:
        _gl = GL()
    return _gl
