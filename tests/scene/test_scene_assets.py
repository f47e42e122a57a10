"""Where texture images come from: the search order, the placeholder, `--texture N=FILE`, `--bind`, and cube
or volume files on 2D samplers."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from ffpipe.diagnostics import Diagnostics, EffectError, UsageError
from ffpipe.load import load, load_text
from ffpipe.scene.bind import UniformBinder, check_binds
from ffpipe.scene.camera import SceneMatrices
from ffpipe.scene.semantics import SceneContext
from ffpipe.scene.textures import find_image, image_source, placeholder_texels, resolve_textures, sampler_indices
from tests import dds_kit as K

STAGE_FX = """texture Base < string ResourceName = "{name}"; >;
technique T {{ pass P {{ Texture[0] = <Base>; ColorOp[0] = SelectArg1; ColorArg1[0] = Texture; }} }}
"""


def _png(path, rgba):
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.new("RGBA", (2, 2), rgba).save(path)


def _first_texel(effect, diag=None):
    pass_ = effect.techniques[0].passes[0]
    return resolve_textures(effect, pass_, {}, diagnostics=diag)["ffp_stage0"].image.levels[0][0, 0].tolist()


def test_search_order_is_effect_folder_then_include_folders_then_current_folder(tmp_path, monkeypatch):
    fx, inc, cwd = tmp_path / "fx", tmp_path / "inc", tmp_path / "cwd"
    for i, folder in enumerate((fx, inc, cwd)):
        _png(folder / "base.png", (10 * (i + 1), 0, 0, 255))
    (fx / "e.fx").write_text(STAGE_FX.format(name="base.png"))
    monkeypatch.chdir(cwd)
    effect = load(fx / "e.fx", include_dirs=[inc])
    assert _first_texel(effect) == [10, 0, 0, 255]
    (fx / "base.png").unlink()
    assert _first_texel(effect) == [20, 0, 0, 255]
    (inc / "base.png").unlink()
    assert _first_texel(effect) == [30, 0, 0, 255]
    (cwd / "base.png").unlink()
    source = image_source(effect, "Base")
    assert (source.kind, source.name, source.searched) == ("missing", "base.png", [fx, inc, cwd])


def test_windows_separators_and_letter_case_are_forgiven(tmp_path):
    _png(tmp_path / "tex" / "brick.png", (1, 2, 3, 255))
    (tmp_path / "e.fx").write_text(STAGE_FX.format(name="Tex\\\\Brick.PNG"))
    effect = load(tmp_path / "e.fx")
    assert effect.textures["Base"].resource == "Tex\\Brick.PNG"
    assert find_image("Tex\\Brick.PNG", effect)[0] == tmp_path / "tex" / "brick.png"


def test_a_relative_effect_path_is_not_joined_twice(tmp_path):
    """`ffpipe render work/wide.fx` used to look for work/work/wide.png."""
    _png(tmp_path / "work" / "wide.png", (0, 200, 0, 255))
    (tmp_path / "work" / "wide.fx").write_text(STAGE_FX.format(name="wide.png"))
    proc = subprocess.run([sys.executable, "-m", "ffpipe.cli", "render", "work/wide.fx", "--backend", "interp",
                           "--mesh", "quad", "--size", "4x4", "--strict", "-o", "o.png"],
                          cwd=tmp_path, capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert np.asarray(Image.open(tmp_path / "o.png"))[1, 1].tolist() == [0, 200, 0, 255]


def test_placeholder_texels():
    texels = placeholder_texels()
    assert texels.shape == (8, 8, 4) and texels.dtype == np.uint8
    assert texels[0, 0].tolist() == [255, 255, 255, 255]  # top-left white
    assert texels[0, 7].tolist() == [0, 255, 0, 255]  # top-right green
    assert texels[0, 2].tolist() == [255, 0, 255, 255]  # row + column even: magenta
    assert texels[1, 2].tolist() == [0, 0, 0, 255]  # odd: black
    assert texels[7, 0].tolist() == [0, 0, 0, 255] and texels[7, 7].tolist() == [255, 0, 255, 255]


def test_a_missing_image_file_reads_the_placeholder_with_a_warning(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "fx").mkdir()
    (tmp_path / "fx" / "e.fx").write_text(STAGE_FX.format(name="gone.dds"))
    effect = load(tmp_path / "fx" / "e.fx")
    diag = Diagnostics()
    assert _first_texel(effect, diag) == [255, 255, 255, 255]
    assert diag.warnings[0].splitlines()[0] == (
        f"{tmp_path / 'fx' / 'e.fx'}:1:9: warning: texture 'Base' has no image: its image 'gone.dds' is not in "
        f"{tmp_path / 'fx'}, {tmp_path}; it reads ffpipe's placeholder (an 8x8 magenta and black checker, white "
        "texel at the top-left, green at the top-right); bind an image with --texture Base=FILE")
    with pytest.raises(EffectError, match="an error under --strict"):
        _first_texel(effect, Diagnostics(strict=True))


def test_texture_by_sampler_index(tmp_path):
    _png(tmp_path / "one.png", (7, 7, 7, 255))
    effect = load_text(STAGE_FX.format(name=""), "e.fx")
    pass_ = effect.techniques[0].passes[0]
    bound = resolve_textures(effect, pass_, {"0": str(tmp_path / "one.png")})
    assert bound["ffp_stage0"].image.levels[0][0, 0].tolist() == [7, 7, 7, 255]


PS_FX = """
sampler A = sampler_state { MinFilter = Point; };
sampler B = sampler_state { MinFilter = Point; };
sampler C = sampler_state { MinFilter = Point; };
float4 PS(float2 uv : TEXCOORD0) : COLOR {{ return tex2D(C, uv) + tex2D(B, uv) + tex2D(A, uv); }}
technique T {{ pass P {{ {states} PixelShader = compile ps_2_0 PS(); }} }}
""".replace("{{", "{").replace("}}", "}")


def test_sampler_indices_of_a_pixel_shader():
    # Declaration order A, B, C gives 0, 1, 2 ...
    effect = load_text(PS_FX.replace("{states}", ""), "e.fx")
    assert sampler_indices(effect, effect.techniques[0].passes[0]) == {"A": 0, "B": 1, "C": 2}
    # ... unless the pass places one with Sampler[n]: the others take the lowest free indices in order.
    effect = load_text(PS_FX.replace("{states}", "Sampler[0] = (C);"), "e.fx")
    assert sampler_indices(effect, effect.techniques[0].passes[0]) == {"C": 0, "A": 1, "B": 2}


def test_texture_index_out_of_range_is_a_usage_error():
    from ffpipe.scene.textures import check_texture_overrides

    with pytest.raises(UsageError, match="--texture 16: sampler indices are 0..15"):
        check_texture_overrides(load_text(STAGE_FX.format(name=""), "e.fx"), {"16": "x.png"})


def test_bind_gives_a_parameter_a_semantic():
    effect = load_text("float4x4 M;\nfloat4 VS(float4 p : POSITION) : POSITION { return mul(p, M); }\n"
                       "technique T { pass P { VertexShader = compile vs_2_0 VS(); } }\n", "e.fx")
    m = SceneMatrices(world=np.diag([2, 3, 4, 1]).astype(np.float32))
    binder = UniformBinder(effect, SceneContext(m), binds=check_binds(effect, {"M": "WorldViewProjection"}))
    # View and projection are identities: WORLDVIEWPROJECTION is the world matrix.
    np.testing.assert_array_equal(binder.parameter("M"), np.diag([2, 3, 4, 1]))
    with pytest.raises(UsageError, match="parameter 'M' .* has no value"):
        UniformBinder(effect, SceneContext(m)).parameter("M")
    with pytest.raises(UsageError, match="--bind N: the effect has no parameter 'N'"):
        check_binds(effect, {"N": "WORLD"})
    with pytest.raises(UsageError, match="'WORLDVEIW' is not a semantic ffpipe binds \\(did you mean 'WORLDVIEW'"):
        check_binds(effect, {"M": "WORLDVEIW"})


def test_a_cube_map_on_a_2d_sampler_reads_its_first_face_with_a_warning(tmp_path):
    faces = b"".join(K.texels32(0xFF000000 | (10 * f)) for f in range(6))
    (tmp_path / "env.dds").write_bytes(K.dds(1, 1, faces, fmt=K.A8R8G8B8, caps2=K.CUBE_ALL_FACES))
    (tmp_path / "e.fx").write_text(STAGE_FX.format(name="env.dds"))
    effect = load(tmp_path / "e.fx")
    diag = Diagnostics()
    assert _first_texel(effect, diag) == [0, 0, 0, 255]  # face +X: blue byte 0
    assert "texture 'Base' is a cube map; 2D sampler 'ffp_stage0' reads its face +X" in diag.warnings[0]
