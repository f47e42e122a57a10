"""Shared fixtures for end-to-end tests: the shipped effects and a GL-availability probe."""

from __future__ import annotations

import functools
import os

import pytest

from ffpipe.resources import effects_dir


@functools.cache
def gl_unavailable_reason() -> str | None:
    """None when the GPU back end has its headless EGL context, else why not (its own context: no second one)."""
    from ffpipe import api
    from ffpipe.diagnostics import EnvironmentUnavailable

    try:
        api.backend("gpu").renderer  # noqa: B018 - asking for the renderer creates the context
    except EnvironmentUnavailable as err:
        return err.message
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


EFFECT_FILES = sorted(p.name for p in effects_dir().iterdir() if p.suffix in (".fx", ".yaml"))
