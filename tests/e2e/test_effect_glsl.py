"""Every shipped effect: GLSL snapshots (reviewed as diffs) and glslangValidator on both targets.

Set FFPIPE_UPDATE_SNAPSHOTS=1 to rewrite the snapshots after an intended change, then review `git diff`.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

import pytest

from ffpipe import api
from ffpipe.load import load
from ffpipe.resources import effects_dir
from tests.environment import require_glslang

from .conftest import EFFECT_FILES

SNAPSHOTS = Path(__file__).parent / "snapshots"
UPDATE = os.environ.get("FFPIPE_UPDATE_SNAPSHOTS") == "1"


@pytest.mark.parametrize("target", api.TARGETS)
@pytest.mark.parametrize("name", EFFECT_FILES)
def test_emitted_glsl_matches_the_snapshot(name, target, tmp_path):
    paths = api.compile_effect(load(effects_dir() / name), tmp_path, target=target)
    assert paths
    for path in paths:
        snapshot = SNAPSHOTS / target / path.name
        if UPDATE:
            snapshot.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(path, snapshot)
        assert snapshot.is_file(), f"no snapshot {snapshot}; run with FFPIPE_UPDATE_SNAPSHOTS=1 and review"
        assert path.read_text() == snapshot.read_text(), f"{path.name} differs from its snapshot"


@pytest.mark.parametrize("target", api.TARGETS)
@pytest.mark.parametrize("name", EFFECT_FILES)
def test_emitted_glsl_passes_glslang(name, target, tmp_path):
    from ffpipe.back.glsl import glslang_validate

    require_glslang()
    for path in api.compile_effect(load(effects_dir() / name), tmp_path, target=target):
        stage = "vert" if path.suffix == ".vert" else "frag"
        log = glslang_validate(path.read_text(), stage)
        assert log is None, f"{path.name}:\n{log}"
