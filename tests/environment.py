"""What some tests need from the machine (a GL context, glslangValidator): without it they skip, except on
CI (CI=true), where a missing tool or context is a failure rather than a silently weaker run."""

from __future__ import annotations

import functools
import os
import shutil
from typing import NoReturn

import pytest


def missing(reason: str, ci_message: str) -> NoReturn:
    """Skip the running test for `reason`; on CI fail it with `ci_message` instead."""
    if os.environ.get("CI") == "true":
        pytest.fail(ci_message)
    pytest.skip(reason)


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
    """The GPU back end's context (llvmpipe through EGL), or a skip (a failure on CI)."""
    reason = gl_unavailable_reason()
    if reason:
        missing(reason, f"CI must have llvmpipe through EGL: {reason}")


def require_glslang() -> str:
    """The path of glslangValidator, or a skip (a failure on CI)."""
    tool = shutil.which("glslangValidator")
    if tool is None:
        missing("glslangValidator not installed (Debian package glslang-tools)",
                "glslangValidator is required in CI (Debian package glslang-tools)")
    return tool


def require_chromium() -> str:
    """The path of a headless-capable chromium, or a skip (a failure on CI)."""
    tool = shutil.which("chromium") or shutil.which("chromium-browser")
    if tool is None:
        missing("chromium not installed (Debian package chromium)",
                "chromium is required in CI to check the verify report page (Debian package chromium)")
    return tool
