from __future__ import annotations

import pytest

from tests.environment import missing


@pytest.fixture(scope="module")
def gl():
    """A moderngl context on llvmpipe, for tests that draw with trivial GL programs of their own."""
    moderngl = pytest.importorskip("moderngl")
    try:
        ctx = moderngl.create_context(standalone=True, backend="egl")
    except Exception as e:  # no EGL / no Mesa on this machine
        missing(f"no EGL context: {type(e).__name__}: {e}", f"CI must have llvmpipe through EGL: {e}")
    renderer = ctx.info.get("GL_RENDERER", "")
    if "llvmpipe" not in renderer:
        ctx.release()
        pytest.skip(f"the exact coverage rule is llvmpipe's; this context is {renderer!r}")
    yield ctx
    ctx.release()
