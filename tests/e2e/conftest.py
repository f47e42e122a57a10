"""Shared fixtures for end-to-end tests: the shipped effects and a GL-availability probe."""

from __future__ import annotations

import functools
import os

import pytest

from ffpipe.resources import effects_dir


@functools.cache
def gl_unavailable_reason() -> str | None:
    """None when a headless EGL context can be made, else why not."""
    try:
        import moderngl

        ctx = moderngl.create_context(standalone=True, backend="egl")
        ctx.release()
    except Exception as err:  # any failure to get a context means no GPU back end here
        return f"no EGL/GL context: {err}"
    return None


def require_gl() -> None:
    reason = gl_unavailable_reason()
    if reason:
        if os.environ.get("CI") == "true":
            pytest.fail(f"CI must have llvmpipe through EGL: {reason}")
        pytest.skip(reason)


@pytest.fixture
def velvet_path():
    return effects_dir() / "velvet.fx"


EFFECT_FILES = sorted(p.name for p in effects_dir().glob("*.fx"))
