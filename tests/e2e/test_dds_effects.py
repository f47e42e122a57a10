"""The shipped asset effects: DDS textures (dds_wall.fx), a fallback after an invalid first technique
(cube_fallback.fx, whose cube map technique now draws), textures without images (unassigned.fx)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from ffpipe import api
from ffpipe.diagnostics import Diagnostics
from ffpipe.load import load
from ffpipe.resources import effects_dir
from tests import effect_textures
from tests.environment import require_gl


@pytest.mark.parametrize("name", sorted(effect_textures.FILES))
def test_committed_dds_files_are_the_generated_ones(name):
    assert (effects_dir() / name).read_bytes() == effect_textures.FILES[name](), \
        f"effects/{name} differs from tests/effect_textures.py; run python -m tests.effect_textures"


def test_dds_wall_centre_shows_the_decal_texel_as_decoded_by_hand():
    # At pixel (60, 60) of a 128x128 quad, uv = 60/128 and the decal reads uv * 2 - 0.5 = 0.4375: texels 13
    # and 14 of 32, inside the emblem's cream core, a flat DXT5 colour block: (255, 240, 200) stored as 565
    # (31, 60, 25) and widened to (31 << 3 | 31 >> 2, 60 << 2 | 60 >> 4, 25 << 3 | 25 >> 2) = (255, 243, 206).
    # Its alpha is 255, so BLENDTEXTUREALPHA gives the decal colour; alpha comes from the opaque DXT1 bricks.
    diag = Diagnostics()
    effect = load(effects_dir() / "dds_wall.fx", diagnostics=diag)
    image = api.render(effect, api.RenderOptions(mesh="quad", size=(128, 128)), "interp", diagnostics=diag)
    assert image[60, 60].tolist() == [255, 243, 206, 255]
    assert diag.warnings == []


def test_cube_fallback_reflects_the_cube_map_and_keeps_its_fallback():
    effect = load(effects_dir() / "cube_fallback.fx")
    cube, sphere = effect.techniques
    assert cube.valid and sphere.valid
    tech, _ = next(api.select(effect, None, None))
    assert tech is cube
    # At the quad's centre the view ray runs along +z and meets the normal head on, so the reflection is -z:
    # face -Z, yellow (224, 208, 32), times Tint (0.9, 0.92, 1): (201.6, 191.36, 32) -> (202, 191, 32).
    image = api.render(effect, api.RenderOptions(mesh="quad", size=(16, 16)), "interp")
    assert image[8, 8].tolist() == [202, 191, 32, 255]


def test_unassigned_textures_read_the_placeholder_and_strict_refuses(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "ffpipe.cli", "render", str(effects_dir() / "unassigned.fx"),
                           "--backend", "interp", "--size", "16x16", "-o", str(tmp_path / "o.png")],
                          cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    heads = [line for line in proc.stderr.splitlines() if ": warning: " in line]
    assert len(heads) == 2
    assert "texture 'DiffuseMap' has no image: its image 'default_color.dds' is not in" in heads[0]
    assert "texture 'DetailMap' has no image: it names no file" in heads[1]
    strict = subprocess.run([sys.executable, "-m", "ffpipe.cli", "render", str(effects_dir() / "unassigned.fx"),
                             "--backend", "interp", "--size", "16x16", "--strict", "-o", str(tmp_path / "s.png")],
                            cwd=tmp_path, capture_output=True, text=True)
    assert strict.returncode == 2 and "(an error under --strict)" in strict.stderr


@pytest.mark.parametrize("name", ["dds_wall.fx", "cube_fallback.fx", "unassigned.fx", "solid_marble.fx"])
def test_asset_effects_verify(name):
    require_gl()
    effect = load(effects_dir() / name)
    results = api.verify(effect, api.RenderOptions(size=(128, 128)))
    valid = [t for t in effect.techniques if t.valid]
    assert [r.comparison.verdict for r in results] == ["pass"] * len(valid), [r.comparison.reasons for r in results]
    assert np.any(results[0].gpu[..., :3] > 0)
