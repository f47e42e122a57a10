"""`verify` end to end on llvmpipe: every shipped effect passes, and deliberately broken renders fail."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from ffpipe import api
from ffpipe.load import load
from ffpipe.resources import effects_dir
from tests.environment import require_gl

from .conftest import EFFECT_FILES, SCENE_FILES


@pytest.mark.parametrize("name", EFFECT_FILES)
def test_every_shipped_effect_verifies_at_256(name):
    require_gl()
    results = api.verify(load(effects_dir() / name), api.RenderOptions(size=(256, 256)))
    assert results
    for r in results:
        c = r.comparison
        assert c.verdict == "pass", (r.technique, c.reasons)
        assert c.coverage_mismatch["pixels"] == 0
        assert max(c.max_abs_diff.values()) <= 4


@pytest.mark.parametrize("name", SCENE_FILES)
def test_every_shipped_scene_verifies_at_256(name):
    from ffpipe.scene.model import Scene

    require_gl()
    scene = Scene.load(effects_dir() / name)
    scene.size = (256, 256)
    (r,) = api.verify(None, api.RenderOptions(scene=scene))
    assert r.comparison.verdict == "pass", r.comparison.reasons
    assert r.comparison.coverage_mismatch["pixels"] == 0
    assert r.meta["scene"].endswith(name) and r.meta["effect"] is None


def test_velvet_verifies_at_512_with_exact_coverage():
    require_gl()
    r = api.verify(load(effects_dir() / "velvet.fx"),
                   api.RenderOptions(technique="SteelVelvet", size=(512, 512)))[0]
    assert r.comparison.verdict == "pass"
    assert r.comparison.coverage_mismatch["pixels"] == 0
    assert max(r.comparison.max_abs_diff.values()) <= 4
    assert "llvmpipe" in r.meta["renderer"]


def test_verify_fails_when_the_glsl_drops_the_x4_of_modulate4x(monkeypatch):
    require_gl()
    import ffpipe.gpu.backend as gpu_backend

    real_emit = gpu_backend.emit_pass

    def emit_without_x4(pass_, target, *primitive):
        glsl = real_emit(pass_, target, *primitive)
        assert "4.0 * (" in glsl.fragment
        return dataclasses.replace(glsl, fragment=glsl.fragment.replace("4.0 * (", "("))

    monkeypatch.setattr(gpu_backend, "emit_pass", emit_without_x4)
    r = api.verify(load(effects_dir() / "velvet.fx"),
                   api.RenderOptions(technique="SteelVelvet", size=(128, 128)))[0]
    c = r.comparison
    assert c.verdict == "fail"
    assert c.over_interior > 1000
    # The failing pixels are exactly where a channel of the GPU image differs by more than its bound.
    diff = np.abs(r.gpu.astype(int) - r.interp.astype(int))
    assert np.array_equal(c.over, np.any(diff > c.bound, axis=-1))
    # Without the x4, colour is a quarter of the interpreter's wherever nothing saturates.
    lit = (r.interp[..., 0] > 40) & (r.interp[..., 0] < 200) & c.coverage_gpu
    ratio = r.gpu[..., 0][lit].astype(float) / r.interp[..., 0][lit]
    assert np.median(ratio) == pytest.approx(0.25, abs=0.03)


def test_verify_fails_when_the_interpreter_image_is_altered(monkeypatch):
    require_gl()
    import ffpipe.raster.bounded as bounded

    real_render = bounded.render_bounded

    def altered(frame):
        result = real_render(frame)
        result.image[60:64, 60:64, 1] ^= 0x40  # a 4x4 block in the middle of the sphere, 64 LSB off
        return result

    monkeypatch.setattr(bounded, "render_bounded", altered)
    r = api.verify(load(effects_dir() / "velvet.fx"),
                   api.RenderOptions(technique="ColorOnly", size=(128, 128), mesh="sphere"))[0]
    assert r.comparison.verdict == "fail"
    assert np.argwhere(r.comparison.over).tolist() == [[y, x] for y in range(60, 64) for x in range(60, 64)]


def test_gl_pixel_centres_cost_no_exact_coverage_either():
    # The D3D9 half-pixel move is an option; without it the back ends still agree exactly.
    require_gl()
    for mesh in ("torus", "quad"):
        r = api.verify(load(effects_dir() / "velvet.fx"),
                       api.RenderOptions(technique="SteelVelvet", size=(200, 120), mesh=mesh, pixel_center="gl"))[0]
        assert r.comparison.verdict == "pass", (mesh, r.comparison.reasons)
        assert r.comparison.coverage_mismatch["pixels"] == 0
        assert r.meta["pixel_center"] == "gl"
