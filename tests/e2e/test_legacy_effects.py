"""The shipped effects written in the style of old game code: macros from legacy_stages.fxh, -D build variants,
CRLF line ends, Windows-1252 and Shift-JIS comments. Every variant compiles for both targets, passes
glslangValidator and verifies; the variants change the pass states they are documented to change.

D3D9 numbers used below (d3d9types.h): D3DTOP DISABLE 1, SELECTARG1 2, MODULATE 4, MODULATE2X 5, ADD 7,
MULTIPLYADD 25; D3DTA CURRENT 1, TEXTURE 2, SPECULAR 4, ALPHAREPLICATE 0x20; D3DBLEND ONE 2, SRCALPHA 5,
INVSRCALPHA 6.
"""

from __future__ import annotations

import pytest

from ffpipe import api
from ffpipe.diagnostics import Diagnostics, EffectError
from ffpipe.load import load
from ffpipe.resources import effects_dir
from tests.environment import require_gl, require_glslang

DISABLE, SELECTARG1, MODULATE, MODULATE2X, ADD, MULTIPLYADD = 1, 2, 4, 5, 7, 25
CURRENT, TEXTURE, SPECULAR, ALPHAREPLICATE = 1, 2, 4, 0x20
ONE, SRCALPHA, INVSRCALPHA = 2, 5, 6

VARIANTS = [
    ("terrain_legacy.fx", {}),
    ("terrain_legacy.fx", {"TERRAIN_DETAIL": "1"}),
    ("terrain_legacy.fx", {"TERRAIN_NO_LIGHTMAP": "1"}),
    ("toon_ramp.fx", {}),
    ("toon_ramp.fx", {"TOON_RIM": "1"}),
    ("toon_ramp.fx", {"TOON_BANDS": "2"}),
    ("decal_blend.fx", {}),
    ("decal_blend.fx", {"DECAL_PASSES": "1"}),
    ("decal_blend.fx", {"DECAL_ADDITIVE": "1"}),
    ("gloss_legacy.fx", {}),
    ("gloss_legacy.fx", {"GLOSS_IN_STAGE": "1"}),
    ("gloss_legacy.fx", {"GLOSS_POWER": "64"}),
    ("gloss_legacy.fx", {"GLOSS_MASKED": "1"}),
]
IDS = [name.split(".")[0] + "".join(f"-{k}" for k in defines) for name, defines in VARIANTS]


def effect(name: str, **defines: str):
    return load(effects_dir() / name, defines=defines, diagnostics=Diagnostics())


def value(pass_, state: str, index: int | None = None):
    assigned = pass_.state(state, index)
    return assigned.value if assigned is not None else None


@pytest.mark.parametrize("target", api.TARGETS)
@pytest.mark.parametrize("name, defines", VARIANTS, ids=IDS)
def test_every_variant_passes_glslang(name, defines, target, tmp_path):
    from ffpipe.back.glsl import glslang_validate

    require_glslang()
    paths = api.compile_effect(effect(name, **defines), tmp_path, target=target)
    assert paths
    for path in paths:
        log = glslang_validate(path.read_text(), "vert" if path.suffix == ".vert" else "frag")
        assert log is None, f"{path.name}:\n{log}"


@pytest.mark.parametrize("name, defines", VARIANTS, ids=IDS)
def test_every_variant_verifies_at_128(name, defines):
    require_gl()
    for r in api.verify(effect(name, **defines), api.RenderOptions(size=(128, 128))):
        assert r.comparison.verdict == "pass", (r.technique, r.comparison.reasons)
        assert r.comparison.coverage_mismatch["pixels"] == 0


def test_terrain_variants_choose_the_stage_chain():
    default = effect("terrain_legacy.fx").techniques[0].passes[0]
    assert [value(default, "ColorOp", s) for s in range(3)] == [MODULATE, MODULATE, DISABLE]
    detail = effect("terrain_legacy.fx", TERRAIN_DETAIL="1").techniques[0].passes[0]
    # Stage 3 passes Current through (LS_PASSTHROUGH) and stage 4 ends the chain.
    assert [value(detail, "ColorOp", s) for s in range(5)] == [MODULATE, MODULATE, MODULATE2X, SELECTARG1, DISABLE]
    assert value(detail, "TexCoordIndex", 2) == 2
    bare = effect("terrain_legacy.fx", TERRAIN_NO_LIGHTMAP="1").techniques[0].passes[0]
    assert [value(bare, "ColorOp", s) for s in range(2)] == [MODULATE, DISABLE]


def test_decal_variants_choose_passes_and_blending():
    assert [p.name for p in effect("decal_blend.fx").techniques[0].passes] == ["Wall", "Decal"]
    assert [p.name for p in effect("decal_blend.fx", DECAL_PASSES="1").techniques[0].passes] == ["Wall"]
    blended = effect("decal_blend.fx").techniques[0].passes[1].render
    assert (blended.alpha_blend, blended.src_blend, blended.dest_blend) == (True, SRCALPHA, INVSRCALPHA)
    added = effect("decal_blend.fx", DECAL_ADDITIVE="1").techniques[0].passes[1].render
    assert (added.src_blend, added.dest_blend) == (ONE, ONE)


def test_decal_ui_names_come_from_the_stringizing_macro():
    params = effect("decal_blend.fx").parameters
    assert params["WallTiling"].annotations["UIName"] == "Wall repeats"
    assert params["DecalTint"].annotations["UIName"] == "Decal colour"


def test_gloss_variants_choose_how_the_highlight_is_added():
    default = effect("gloss_legacy.fx").techniques[0].passes[0]
    assert value(default, "SpecularEnable") is True and value(default, "ColorOp", 1) == DISABLE
    staged = effect("gloss_legacy.fx", GLOSS_IN_STAGE="1").techniques[0].passes[0]
    assert value(staged, "SpecularEnable") is None
    assert (value(staged, "ColorOp", 1), value(staged, "ColorArg1", 1), value(staged, "ColorArg2", 1)) == (
        ADD, CURRENT, SPECULAR)
    masked = effect("gloss_legacy.fx", GLOSS_MASKED="1").techniques[0].passes[0]
    assert (value(masked, "ColorOp", 1), value(masked, "ColorArg0", 1), value(masked, "ColorArg2", 1)) == (
        MULTIPLYADD, CURRENT, TEXTURE | ALPHAREPLICATE)


def test_bad_variants_stop_at_their_error_directive():
    with pytest.raises(EffectError) as info:
        effect("gloss_legacy.fx", GLOSS_MASKED="1", GLOSS_IN_STAGE="1")
    assert info.value.render().splitlines()[0].endswith(
        "gloss_legacy.fx:16:1: error: #error GLOSS_MASKED and GLOSS_IN_STAGE cannot be combined: both decide how "
        "the highlight is added")
    with pytest.raises(EffectError) as info:
        effect("toon_ramp.fx", TOON_BANDS="9")
    assert info.value.render().splitlines()[0].endswith(
        "toon_ramp.fx:18:1: error: #error TOON_BANDS must be between 2 and 8")


def test_the_legacy_encodings_warn_once_each_and_the_others_not_at_all():
    def warnings(name):
        diag = Diagnostics()
        load(effects_dir() / name, diagnostics=diag)
        return [w.splitlines()[0] for w in diag.warnings if "not UTF-8" in w]

    not_utf8 = "warning: this file is not UTF-8 (byte 0x{:02X}); bytes that are not UTF-8 are read as Windows-1252"
    # toon_ramp.fx line 5 is '// ' then Shift-JIS 'ト' = 0x83 0x67; terrain line 4 is '// R' then 'é' = 0xE9.
    assert warnings("toon_ramp.fx") == [f"{effects_dir() / 'toon_ramp.fx'}:5:4: {not_utf8.format(0x83)}"]
    assert warnings("terrain_legacy.fx") == [f"{effects_dir() / 'terrain_legacy.fx'}:4:5: {not_utf8.format(0xE9)}"]
    assert warnings("gloss_legacy.fx") == []


def test_the_files_keep_their_line_ends():
    assert b"\r\n" in (effects_dir() / "terrain_legacy.fx").read_bytes()
    assert b"\r\n" in (effects_dir() / "legacy_stages.fxh").read_bytes()
    assert b"\r\n" not in (effects_dir() / "gloss_legacy.fx").read_bytes()
