"""The demo effect's pixels against values worked by hand from velvet.fx's formulas.

Lookup texture (velvet.fx): texel (i, j) of 256x256 sits at u = (i+0.5)/256, v = (j+0.5)/256;
ramp = dark + (light - dark) * u with dark = (0.16, 0.18, 0.24), light = (0.78, 0.82, 0.92);
alpha = 0.25 + 0.75 * saturate(1 - 32 * |u - v|); stored as round(x * 255).
"""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe import api
from ffpipe.load import load
from tests.environment import require_gl


@pytest.fixture(scope="module")
def velvet():
    from ffpipe.resources import effects_dir

    return load(effects_dir() / "velvet.fx")


def test_lookup_texel_on_the_diagonal(velvet):
    from ffpipe.scene.textures import bake_texture

    texels = bake_texture(velvet.textures["VelvetLookup"]).levels[0]
    # u = v = 128.5/256 = 0.501953: r = 0.16 + 0.62*0.501953 = 0.471211 -> 120.16 -> 120
    # g = 0.18 + 0.64*0.501953 = 0.501250 -> 127.82 -> 128; b = 0.24 + 0.68*0.501953 = 0.581328 -> 148.24 -> 148
    # |u - v| = 0 -> alpha = 1.0 -> 255
    assert tuple(texels[128, 128]) == (120, 128, 148, 255)


def test_lookup_texel_off_the_diagonal_has_the_quarter_baseline(velvet):
    from ffpipe.scene.textures import bake_texture

    texels = bake_texture(velvet.textures["VelvetLookup"]).levels[0]
    # row j = 200 (v = 0.78320), column i = 10 (u = 0.041016): |u - v| > 1/32 -> alpha = 0.25 -> 63.75 -> 64
    # r = 0.16 + 0.62*0.041016 = 0.185430 -> 47.28 -> 47; g = 0.18 + 0.64*0.041016 = 0.206250 -> 52.59 -> 53
    # b = 0.24 + 0.68*0.041016 = 0.267891 -> 68.31 -> 68
    assert tuple(texels[200, 10]) == (47, 53, 68, 64)


def _render(effect, backend, technique, light, size=(64, 64)):
    if backend == "gpu":
        require_gl()
    options = api.RenderOptions(technique=technique, mesh="quad", size=size,
                                sets={"LightDir": light, "EyePos": "0,0,-10"})
    return api.render(effect, options, backend)


@pytest.mark.parametrize("backend", api.BACKENDS)
def test_final_where_n_dot_l_is_zero_is_the_dark_end_of_the_ramp(velvet, backend):
    # The quad faces -z (N = (0,0,-1)); a light along +x gives N.L = 0, so U = 0 on every vertex.
    # With the eye far away on -z, N.H ~ 0.74 (far from the diagonal): alpha = 64/255.
    # Bilinear at u = 0 with CLAMP reads column 0 only: u_tex = 0.5/256 ->
    # rgb = (0.161211, 0.181250, 0.241328) -> (41, 46, 62).
    # MODULATE4X with ALPHAREPLICATE: sat(4 * rgb * a) = 4*(41, 46, 62)*64/255^2 = (0.16141, 0.18110, 0.24409)
    # -> (41.16, 46.18, 62.24) -> (41, 46, 62); alpha = SELECTARG1(TEXTURE) = 64.
    image = _render(velvet, backend, "SteelVelvet", "1,0,0")
    inner = image[8:56, 8:56].reshape(-1, 4).astype(int)
    assert np.all(np.abs(inner - np.array([41, 46, 62, 64])) <= 1), np.unique(inner, axis=0)[:5]


@pytest.mark.parametrize("backend", api.BACKENDS)
def test_color_only_where_n_dot_l_is_one_is_the_bright_end_of_the_ramp(velvet, backend):
    # Light towards the viewer, (0,0,-1): N.L = 1 -> u = 1; bilinear with CLAMP at u = 1 reads column 255:
    # u_tex = 255.5/256 = 0.998047 -> r = 0.16 + 0.62*0.998047 = 0.778789 -> 198.59 -> 199,
    # g = 0.18 + 0.64*0.998047 = 0.818750 -> 208.78 -> 209, b = 0.24 + 0.68*0.998047 = 0.918672 -> 234.26 -> 234.
    image = _render(velvet, backend, "ColorOnly", "0,0,-1")
    inner = image[8:56, 8:56, :3].reshape(-1, 3).astype(int)
    assert np.all(np.abs(inner - np.array([199, 209, 234])) <= 1), np.unique(inner, axis=0)[:5]


@pytest.mark.parametrize("backend", api.BACKENDS)
def test_final_saturates_on_the_highlight_diagonal(velvet, backend):
    # Light and eye both on -z: N.L = 1 and N.H ~ 1, so (u, v) ~ (1, 1) lies on the diagonal: alpha ~ 1 and
    # 4 * ramp(1) * alpha >= 4 * 0.7788 * 0.9 > 1 in every channel -> 255.
    image = _render(velvet, backend, "SteelVelvet", "0,0,-1")
    assert np.all(image[16:48, 16:48, :3] == 255)


def test_alpha_only_replicates_the_lookup_alpha(velvet):
    # N.L = 0 case again: ALPHAREPLICATE puts alpha 64 into every colour channel.
    image = _render(velvet, "interp", "AlphaOnly", "1,0,0")
    assert np.all(np.abs(image[8:56, 8:56, :3].astype(int) - 64) <= 1)
