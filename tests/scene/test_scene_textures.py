"""Texture images: Pillow loading (row 0 = top), texture-shader baking at texel centres, sampler binding."""

import sys
import types

import numpy as np
import pytest
from PIL import Image

import ffpipe.back.numpy as numpy_backend
from ffpipe.diagnostics import Diagnostics, EffectError, Source, UsageError
from ffpipe.ir.module import Effect, Pass, SamplerBinding, SamplerState, TextureDecl
from ffpipe.ir.nodes import INPUT, OUTPUT, Assign, Binary, Const, Construct, Program, Ref, Var
from ffpipe.ir.types import FLOAT2, FLOAT4
from ffpipe.scene import textures
from ffpipe.scene.textures import bake_texture, load_texture_image, resolve_textures


@pytest.fixture(autouse=True)
def _fresh_cache():
    textures.clear_texture_cache()
    yield
    textures.clear_texture_cache()


def _uv_program():
    """COLOR0 = float4(uv, texelSize * 64): a texture shader whose output shows its inputs."""
    uv = Var("uv", FLOAT2, INPUT, "POSITION0")
    ts = Var("ts", FLOAT2, INPUT, "PSIZE0")
    out = Var("c", FLOAT4, OUTPUT, "COLOR0")
    scaled = Binary("*", Ref(ts), Const(FLOAT2, (64.0, 64.0)), FLOAT2)
    body = [Assign(out, Construct(FLOAT4, (Ref(uv), scaled)))]
    return Program("texture", "Fn", inputs=[uv, ts], outputs=[out], body=body)


def _fake_evaluate(calls):
    """Stands in for the NumPy evaluator: COLOR0 = (u, v, 64/W, 64/H) from the inputs it is given."""
    def evaluate(program, inputs, uniforms, samplers=None, count=None):
        calls.append(count)
        uv, ts = inputs["POSITION0"], np.broadcast_to(inputs["PSIZE0"], inputs["POSITION0"].shape)
        return types.SimpleNamespace(outputs={"COLOR0": np.concatenate([uv, ts * 64], axis=1)}, killed=None)
    return evaluate


def test_png_loads_as_rgba8_with_row_zero_on_top(tmp_path):
    rgb = np.zeros((2, 3, 3), dtype=np.uint8)
    rgb[0, 0] = (255, 0, 0)  # top-left red
    rgb[1, 2] = (0, 0, 255)  # bottom-right blue
    Image.fromarray(rgb, "RGB").save(tmp_path / "t.png")
    img = load_texture_image(tmp_path / "t.png")
    level = img.levels[0]
    assert level.shape == (2, 3, 4) and level.dtype == np.uint8
    np.testing.assert_array_equal(level[0, 0], [255, 0, 0, 255])
    np.testing.assert_array_equal(level[1, 2], [0, 0, 255, 255])
    assert img.width == 3 and img.height == 2 and len(img.levels) == 1


def test_missing_or_unreadable_image_is_a_usage_error_naming_it(tmp_path):
    with pytest.raises(UsageError, match="nope.png"):
        load_texture_image(tmp_path / "nope.png")
    (tmp_path / "junk.png").write_bytes(b"not a png")
    with pytest.raises(UsageError, match="junk.png"):
        load_texture_image(tmp_path / "junk.png")


def test_bake_evaluates_at_texel_centres_top_row_first(monkeypatch):
    calls = []
    monkeypatch.setattr(numpy_backend, "evaluate", _fake_evaluate(calls))
    img = bake_texture(TextureDecl("T", function=_uv_program(), width=4, height=2))
    level = img.levels[0]
    assert level.shape == (2, 4, 4) and calls == [8]
    # texel (row j, column i): u = (i + 0.5) / 4, v = (j + 0.5) / 2, stored as round(x * 255).
    np.testing.assert_array_equal(level[0, :, 0], [round(0.125 * 255), round(0.375 * 255),
                                                   round(0.625 * 255), round(0.875 * 255)])
    np.testing.assert_array_equal(level[:, 0, 1], [round(0.25 * 255), round(0.75 * 255)])
    # PSIZE = (1/4, 1/2), times 64 = 16 and 32: clamped to 1 -> 255.
    assert np.all(level[..., 2:] == 255)


def test_bake_clamps_and_rounds(monkeypatch):
    def evaluate(program, inputs, uniforms, samplers=None, count=None):
        c = np.array([[-0.5, 0.5 / 255, 1.5 / 255, 2.0]], dtype=np.float32)
        return types.SimpleNamespace(outputs={"COLOR0": np.repeat(c, count, axis=0)}, killed=None)
    monkeypatch.setattr(numpy_backend, "evaluate", evaluate)
    level = bake_texture(TextureDecl("T", function=_uv_program(), width=1, height=1)).levels[0]
    np.testing.assert_array_equal(level[0, 0], [0, 0, 2, 255])  # 0.5 and 1.5 round half to even


def test_bake_with_the_numpy_evaluator():
    level = bake_texture(TextureDecl("T", function=_uv_program(), width=4, height=2)).levels[0]
    assert level[1, 3, 0] == round(0.875 * 255) and level[1, 3, 1] == round(0.75 * 255)


def test_bake_builds_mips_only_when_asked(monkeypatch):
    fake = types.ModuleType("ffpipe.raster.sampler")
    fake.build_mips = lambda level0: [level0, level0[::2, ::2]]
    monkeypatch.setitem(sys.modules, "ffpipe.raster.sampler", fake)
    monkeypatch.setattr(numpy_backend, "evaluate", _fake_evaluate([]))
    decl = TextureDecl("T", function=_uv_program(), width=4, height=4)
    assert len(bake_texture(decl).levels) == 1
    assert [lv.shape for lv in bake_texture(decl, mips=True).levels] == [(4, 4, 4), (2, 2, 4)]


def _effect_with(tmp_path, *decls):
    src = Source(str(tmp_path / "e.fx"), "")
    return Effect(src, textures={d.name: d for d in decls})


def _pass_reading(texture, mip_filter=0):
    return Pass("P0", samplers={"s0": SamplerBinding(texture, SamplerState(mip_filter=mip_filter))})


def test_resource_is_found_next_to_the_effect_and_override_wins(tmp_path):
    Image.new("RGBA", (2, 2), (10, 20, 30, 40)).save(tmp_path / "base.png")
    Image.new("RGBA", (2, 2), (50, 60, 70, 80)).save(tmp_path / "other.png")
    effect = _effect_with(tmp_path, TextureDecl("Base", resource="base.png"))
    bound = resolve_textures(effect, _pass_reading("Base"), {})
    np.testing.assert_array_equal(bound["s0"].image.levels[0][0, 0], [10, 20, 30, 40])
    bound = resolve_textures(effect, _pass_reading("Base"), {"Base": str(tmp_path / "other.png")})
    np.testing.assert_array_equal(bound["s0"].image.levels[0][0, 0], [50, 60, 70, 80])
    assert bound["s0"].state.mip_filter == 0


def test_texture_without_an_image_reads_the_placeholder_and_says_how_to_bind_one(tmp_path):
    effect = _effect_with(tmp_path, TextureDecl("Detail"))
    diag = Diagnostics()
    bound = resolve_textures(effect, _pass_reading("Detail"), {}, diagnostics=diag)
    assert bound["s0"].image.levels[0].shape == (8, 8, 4)
    assert diag.warnings == [
        "ffpipe: warning: texture 'Detail' has no image: it names no file (ResourceName) and no texture shader "
        "(function); it reads ffpipe's placeholder (an 8x8 magenta and black checker, white texel at the "
        "top-left, green at the top-right); bind an image with --texture Detail=FILE"]
    with pytest.raises(EffectError, match="texture 'Detail' has no image.*an error under --strict"):
        resolve_textures(effect, _pass_reading("Detail"), {}, diagnostics=Diagnostics(strict=True))


def test_sampler_without_texture_binds_nothing(tmp_path):
    bound = resolve_textures(_effect_with(tmp_path), _pass_reading(None), {})
    assert bound["s0"].image is None


def test_baked_texture_is_cached_per_effect_and_texture(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setattr(numpy_backend, "evaluate", _fake_evaluate(calls))
    effect = _effect_with(tmp_path, TextureDecl("L", function=_uv_program(), width=2, height=2))
    a = resolve_textures(effect, _pass_reading("L"), {})
    b = resolve_textures(effect, _pass_reading("L"), {})
    assert calls == [4] and a["s0"].image is b["s0"].image


def test_two_effects_with_one_path_and_texture_name_bake_their_own_shaders():
    from ffpipe.load import load_text
    from ffpipe.scene.textures import texture_image

    def effect(value: str):
        return load_text(f"float4 F(float2 uv : POSITION, float2 ts : PSIZE) : COLOR {{ return {value}; }}\n"
                         'texture T < string function = "F"; int width = 2; int height = 2; >;\n', "<same>")

    red = texture_image(effect("float4(1, 0, 0, 1)"), "T", {}, mips=False)
    blue = texture_image(effect("float4(0, 0, 1, 1)"), "T", {}, mips=False)
    assert tuple(red.levels[0][0, 0]) == (255, 0, 0, 255)
    assert tuple(blue.levels[0][0, 0]) == (0, 0, 255, 255)
