"""Shared fixtures for end-to-end tests: the shipped effects."""

from __future__ import annotations

import pytest

from ffpipe.resources import effects_dir


@pytest.fixture
def velvet_path():
    return effects_dir() / "velvet.fx"


# The shipped effects (a `.scene.yaml` next to them is a scene file, not an effect).
EFFECT_FILES = sorted(p.name for p in effects_dir().iterdir()
                      if p.suffix in (".fx", ".yaml") and not p.name.endswith(".scene.yaml"))
SCENE_FILES = sorted(p.name for p in effects_dir().glob("*.scene.yaml"))
