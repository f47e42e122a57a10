"""The founding effect through the scene layer: its lookup texture baked by the NumPy evaluator matches the
texture shader's formula worked in float64, and a frame binds every uniform it reads."""

import numpy as np
import pytest

from ffpipe.resources import effects_dir
from ffpipe.scene import textures
from ffpipe.scene.frame_builder import build_frame
from ffpipe.scene.meshes import make_mesh, scene_for


@pytest.fixture(scope="module")
def velvet():
    from ffpipe.load import load

    return load(effects_dir() / "velvet.fx")


def test_velvet_lookup_bakes_to_the_formula(velvet):
    textures.clear_texture_cache()
    level = textures.bake_texture(velvet.textures["VelvetLookup"]).levels[0]
    assert level.shape == (256, 256, 4)
    u = (np.arange(256) + 0.5) / 256
    uu, vv = np.meshgrid(u, u)  # column i -> u, row j -> v (row 0 on top)
    dark, light = np.array([0.16, 0.18, 0.24]), np.array([0.78, 0.82, 0.92])
    ramp = dark + (light - dark) * uu[..., None]
    alpha = 0.25 + 0.75 * np.clip(1 - 32 * np.abs(uu - vv), 0, 1)
    expected = np.rint(np.clip(np.concatenate([ramp, alpha[..., None]], axis=2), 0, 1) * 255)
    diff = np.abs(level.astype(int) - expected.astype(int))
    assert diff.max() <= 1  # float32 evaluation may land on the other side of a .5
    assert (diff == 0).mean() > 0.99


def test_velvet_frame_binds_scene_semantics_and_the_lookup(velvet):
    frame = build_frame(velvet, "SteelVelvet", "torus", (64, 48))
    scene = scene_for("torus", make_mesh("torus"), (64, 48))
    (draw,) = frame.draws[0].passes
    u = draw.uniforms
    np.testing.assert_allclose(u["WorldViewProj"], scene.world @ scene.view @ scene.projection, rtol=1e-5,
                               atol=1e-6)
    np.testing.assert_allclose(u["World"], scene.world)
    np.testing.assert_allclose(u["WorldIT"], scene.world, atol=1e-6)  # a rotation: its own inverse transpose
    np.testing.assert_allclose(u["EyePos"], scene.eye, atol=1e-6)
    np.testing.assert_allclose(u["LightDir"], [1, 0, -1])
    (bound,) = draw.samplers.values()
    assert bound.image is not None and bound.image.width == 256 and len(bound.image.levels) == 1
