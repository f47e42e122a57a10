"""Shared fixtures for end-to-end tests: the shipped effects."""

from __future__ import annotations

import pytest

from ffpipe.resources import effects_dir


@pytest.fixture
def velvet_path():
    return effects_dir() / "velvet.fx"


EFFECT_FILES = sorted(p.name for p in effects_dir().iterdir() if p.suffix in (".fx", ".yaml"))
