"""The stage chain: argument modifiers, registers (CURRENT, TEMP, ResultArg), DISABLE, defaults, PREMODULATE,
bump mapping and the unbound-texture / unset-constant rules.

Bytes: T = (73, 159, 24, 34) (stage-0 texture), D = (18, 230, 88, 89) (diffuse), F = (159, 45, 122, 138).
"""

from __future__ import annotations

import numpy as np
import pytest
from ffp_kit import Recorder, b255, fragment_bytes, lower, run_fragment

from ffpipe.diagnostics import EffectError
from ffpipe.ir.module import ParamRef

T = b255(73, 159, 24, 34)
D = b255(18, 230, 88, 89)
F = b255(159, 45, 122, 138)
TEX0 = {"Texture[0]": ParamRef("T0")}
TFACTOR = {"TextureFactor": tuple(float(v) for v in F)}


def run(states: dict[str, object], textures: dict | None = None, **inputs) -> tuple[int, ...]:
    ins = {"COLOR0": D, **inputs}
    return tuple(int(v) for v in fragment_bytes(states, textures if textures is not None else {0: T}, ins))


# -- modifiers -------------------------------------------------------------------------------------------------

@pytest.mark.parametrize(("arg", "rgb"), [
    # COMPLEMENT: 255 - T.rgb
    ("TEXTURE | COMPLEMENT", (182, 96, 231)),
    # ALPHAREPLICATE: T.aaa
    ("TEXTURE | ALPHAREPLICATE", (34, 34, 34)),
    # COMPLEMENT then ALPHAREPLICATE: (1 - T).aaa = 255 - 34
    ("TEXTURE | COMPLEMENT | ALPHAREPLICATE", (221, 221, 221)),
])
def test_color_argument_modifiers(arg: str, rgb: tuple[int, int, int]) -> None:
    assert run({**TEX0, "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": arg}) == (*rgb, 34)


@pytest.mark.parametrize(("arg", "alpha"), [
    ("TEXTURE | COMPLEMENT", 221),        # 255 - 34
    ("TEXTURE | ALPHAREPLICATE", 34),     # replicating alpha into alpha changes nothing
    ("DIFFUSE | COMPLEMENT | ALPHAREPLICATE", 166),  # 255 - 89
])
def test_alpha_argument_modifiers(arg: str, alpha: int) -> None:
    states = {**TEX0, "ColorOp[0]": "SELECTARG1", "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": arg}
    assert run(states) == (73, 159, 24, alpha)


def test_modifiers_apply_before_the_op() -> None:
    # MODULATE(T | COMPLEMENT, D | ALPHAREPLICATE): (255-T.rgb) * 89 / 255 = 182*89/255 = 63.52,
    # 96*89/255 = 33.51, 231*89/255 = 80.62
    states = {**TEX0, "ColorOp[0]": "MODULATE", "ColorArg1[0]": "TEXTURE | COMPLEMENT",
              "ColorArg2[0]": "DIFFUSE | ALPHAREPLICATE"}
    assert run(states) == (64, 34, 81, 34)


# -- registers ---------------------------------------------------------------------------------------------------

def test_stage0_defaults_are_modulate_and_selectarg1_texture() -> None:
    # ColorOp MODULATE(TEXTURE, CURRENT = DIFFUSE): 73*18/255 = 5.15, 159*230/255 = 143.41, 24*88/255 = 8.28;
    # AlphaOp SELECTARG1(TEXTURE) = 34. Stage 1 defaults to DISABLE even with a texture bound.
    states = {**TEX0, "Texture[1]": ParamRef("T1")}
    assert run(states, {0: T, 1: F}) == (5, 143, 8, 34)


def test_current_on_stage0_reads_diffuse() -> None:
    states = {**TEX0, "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "CURRENT",
              "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "CURRENT"}
    assert run(states) == (18, 230, 88, 89)


def test_temp_starts_at_zero() -> None:
    states = {**TEX0, "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "TEMP",
              "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "TEMP"}
    assert run(states) == (0, 0, 0, 0)


def test_result_temp_leaves_current_unchanged() -> None:
    # Stage 0 writes TEMP = T; CURRENT stays D. Stage 1: colour SUBTRACT(TEMP, CURRENT) = T - D = 55, -71, -64
    # -> (55, 0, 0); alpha ADD(TEMP, CURRENT) = 34 + 89 = 123. (Had stage 0 written CURRENT: (0, 0, 0, 68).)
    states = {**TEX0, "ColorOp[0]": "SELECTARG1", "AlphaOp[0]": "SELECTARG1", "ResultArg[0]": "TEMP",
              "ColorOp[1]": "SUBTRACT", "ColorArg1[1]": "TEMP", "ColorArg2[1]": "CURRENT",
              "AlphaOp[1]": "ADD", "AlphaArg1[1]": "TEMP", "AlphaArg2[1]": "CURRENT"}
    assert run(states) == (55, 0, 0, 123)


def test_temp_on_the_last_stage_writes_current_and_warns() -> None:
    effect, p, diags = lower({**TEX0, "ColorOp[0]": "SELECTARG1", "ResultArg[0]": "TEMP"})
    out, _ = run_fragment(effect, p, {0: T}, {"COLOR0": D})
    assert tuple(out[0]) == (73, 159, 24, 34)
    assert any("last active stage" in w and "Temp" in w for w in diags.warnings)


def test_sum_over_one_is_clamped_before_the_next_stage_reads_it() -> None:
    # Stage 0 ADD(T, D) = 91, 389 -> 255, 112. Stage 1 SUBTRACT(CURRENT, TFACTOR):
    # 91-159 -> 0, 255-45 = 210 (389-45 would store 255), 112-122 -> 0. Stage 1's AlphaOp defaults to
    # DISABLE, which passes stage 0's alpha (T.a = 34) through.
    states = {**TEX0, **TFACTOR, "ColorOp[0]": "ADD", "ColorArg2[0]": "DIFFUSE",
              "ColorOp[1]": "SUBTRACT", "ColorArg1[1]": "CURRENT", "ColorArg2[1]": "TFACTOR"}
    assert run(states) == (0, 210, 0, 34)


def test_disable_ends_the_chain() -> None:
    # Stage 2 would select TFACTOR; stage 1's DISABLE stops the chain after stage 0.
    states = {**TEX0, **TFACTOR, "ColorOp[0]": "SELECTARG1", "ColorOp[1]": "DISABLE",
              "ColorOp[2]": "SELECTARG1", "ColorArg1[2]": "TFACTOR",
              "AlphaOp[2]": "SELECTARG1", "AlphaArg1[2]": "TFACTOR"}
    assert run(states) == (73, 159, 24, 34)
    _, p, _ = lower(states)
    assert "ffp_tfactor" not in p.constants


def test_disable_on_stage0_outputs_diffuse() -> None:
    assert run({**TEX0, "ColorOp[0]": "DISABLE"}) == (18, 230, 88, 89)


# -- PREMODULATE -------------------------------------------------------------------------------------------------

def test_premodulate_multiplies_the_next_stage_current_by_its_texture() -> None:
    # Stage 0 PREMODULATE: CURRENT.rgb = T.rgb. Stage 1 (texture U = (200, 100, 50, 150)) selects CURRENT,
    # which PREMODULATE multiplied by U: 73*200/255 = 57.25, 159*100/255 = 62.35, 24*50/255 = 4.71.
    # Alpha: stage 0 AlphaOp SELECTARG1(T) = 34, not premodulated (its AlphaOp is not PREMODULATE).
    u = b255(200, 100, 50, 150)
    states = {**TEX0, "Texture[1]": ParamRef("T1"), "ColorOp[0]": "PREMODULATE",
              "ColorOp[1]": "SELECTARG1", "ColorArg1[1]": "CURRENT",
              "AlphaOp[1]": "SELECTARG1", "AlphaArg1[1]": "CURRENT"}
    assert run(states, {0: T, 1: u}) == (57, 62, 5, 34)


# -- bump environment mapping ------------------------------------------------------------------------------------

BUMP_TEXEL = b255(192, 64, 128, 255)  # du = (192-128)/127 = 0.503937, dv = (64-128)/127 = -0.503937, L = 128/255
BUMP = {**TEX0, "Texture[1]": ParamRef("T1"), "ColorOp[0]": "BUMPENVMAPLUMINANCE",
        "BumpEnvMat00[0]": 0.2, "BumpEnvMat01[0]": 0.1, "BumpEnvMat10[0]": -0.1, "BumpEnvMat11[0]": 0.3,
        "BumpEnvLScale[0]": 1.5, "BumpEnvLOffset[0]": -0.25,
        "ColorOp[1]": "SELECTARG1", "ColorArg1[1]": "TEXTURE",
        "AlphaOp[1]": "SELECTARG1", "AlphaArg1[1]": "TEXTURE"}


def coord_texel(coord: np.ndarray, mode: str) -> np.ndarray:
    n = coord.shape[0]
    return np.stack([coord[:, 0], coord[:, 1], np.full(n, 0.8), np.full(n, 0.6)], axis=1)


def test_bumpenvmap_perturbs_the_next_stage_coordinate_with_the_bump_matrix() -> None:
    # u' = u + M00*du + M10*dv = 0.25 + 0.2*0.503937 + (-0.1)*(-0.503937) = 0.401181
    # v' = v + M01*du + M11*dv = 0.5 + 0.1*0.503937 + 0.3*(-0.503937) = 0.399213
    # (the transposed matrix would give 0.300394, 0.298425)
    rec = Recorder(coord_texel)
    effect, p, _ = lower({**BUMP, "ColorOp[0]": "BUMPENVMAP"})
    out, _ = run_fragment(effect, p, {0: BUMP_TEXEL, 1: rec},
                          {"COLOR0": D, "TEXCOORD0": [0.9, 0.9], "TEXCOORD1": [0.25, 0.5]})
    coord, mode = rec.calls[0]
    assert mode == "plain"
    np.testing.assert_allclose(coord[0], [0.401181, 0.399213], atol=2e-6)
    # No luminance: texel (0.401181, 0.399213, 0.8, 0.6) -> 102.30, 101.80, 204, 153
    assert tuple(out[0]) == (102, 102, 204, 153)


def test_bumpenvmapluminance_scales_the_next_texel() -> None:
    # lum = sat(L*1.5 - 0.25) = sat(0.501961*1.5 - 0.25) = 0.502941; the next texel
    # (0.401181, 0.399213, 0.8, 0.6) * lum = 0.201770, 0.200781, 0.402353, 0.301765
    # -> 51.45, 51.20, 102.60, 76.95 bytes.
    rec = Recorder(coord_texel)
    effect, p, _ = lower(BUMP)
    out, _ = run_fragment(effect, p, {0: BUMP_TEXEL, 1: rec},
                          {"COLOR0": D, "TEXCOORD0": [0.9, 0.9], "TEXCOORD1": [0.25, 0.5]})
    assert tuple(out[0]) == (51, 51, 103, 77)
    assert p.constants["ffp_bumpenvmat0"] == (0.2, 0.1, -0.1, 0.3)
    assert p.constants["ffp_bumpenvl0"] == (1.5, -0.25)


def test_the_stage_after_a_bump_stage_reads_current_from_before_it() -> None:
    # Stage 0 puts T in CURRENT; stage 1 is the bump stage (no colour change); stage 2 selects CURRENT = T.
    states = {**TEX0, "Texture[1]": ParamRef("T1"), "Texture[2]": ParamRef("T2"),
              "ColorOp[0]": "SELECTARG1", "AlphaOp[0]": "SELECTARG1",
              "ColorOp[1]": "BUMPENVMAP", "AlphaOp[1]": "SELECTARG1", "ResultArg[1]": "TEMP",
              "ColorOp[2]": "SELECTARG1", "ColorArg1[2]": "CURRENT",
              "AlphaOp[2]": "SELECTARG1", "AlphaArg1[2]": "CURRENT"}
    assert run(states, {0: T, 1: BUMP_TEXEL, 2: F}) == (73, 159, 24, 34)


def test_bump_matrix_from_a_parameter_becomes_per_entry_uniforms() -> None:
    _, p, _ = lower({**BUMP, "BumpEnvMat00[0]": ParamRef("M")})
    assert p.constants["ffp_bumpenvmat0_00"] == ParamRef("M")
    assert p.constants["ffp_bumpenvmat0_01"] == (0.1,)


# -- unbound texture, unset constant -----------------------------------------------------------------------------

def test_texture_with_no_binding_acts_as_selectarg1_current_and_warns() -> None:
    # MODULATE(TEXTURE, DIFFUSE) without a texture: SELECTARG1(CURRENT) = D; the default AlphaOp
    # SELECTARG1(TEXTURE) falls back too: D.a.
    effect, p, diags = lower({"ColorOp[0]": "MODULATE", "ColorArg2[0]": "DIFFUSE"})
    out, _ = run_fragment(effect, p, {}, {"COLOR0": D})
    assert tuple(out[0]) == (18, 230, 88, 89)
    assert p.fragment.samplers == [] and p.samplers == {}
    assert any("no texture is bound" in w and "stage 0" in w for w in diags.warnings)


def test_texture_with_no_binding_is_an_error_under_strict() -> None:
    with pytest.raises(EffectError, match="no texture"):
        lower({"ColorOp[0]": "MODULATE"}, strict=True)


def test_constant_read_but_never_set_is_zero_and_warns() -> None:
    states = {"ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "CONSTANT",
              "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "CONSTANT"}
    effect, p, diags = lower(states)
    out, _ = run_fragment(effect, p, {}, {"COLOR0": D})
    assert tuple(out[0]) == (0, 0, 0, 0)
    assert any("Constant" in w and "never sets" in w for w in diags.warnings)


def test_constant_reads_the_stage_constant() -> None:
    states = {"ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "CONSTANT",
              "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "CONSTANT", "Constant[0]": (0.2, 0.4, 0.6, 0.8)}
    effect, p, diags = lower(states)
    out, _ = run_fragment(effect, p, {}, {"COLOR0": D})
    assert tuple(out[0]) == (51, 102, 153, 204)
    assert diags.warnings == []
    assert p.constants["ffp_constant0"] == (0.2, 0.4, 0.6, 0.8)


def test_tfactor_from_a_parameter_stays_a_reference() -> None:
    _, p, _ = lower({"ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "TFACTOR", "TextureFactor": ParamRef("Tint")})
    assert p.constants["ffp_tfactor"] == ParamRef("Tint")


def test_invalid_argument_source_is_an_error_with_the_state_span() -> None:
    with pytest.raises(EffectError, match="ColorArg1") as err:
        lower({"ColorOp[0]": "SELECTARG1", "ColorArg1[0]": 7})
    assert err.value.span is not None and err.value.span.line == 3


def test_premodulate_as_alpha_op_multiplies_the_next_stage_alpha() -> None:
    # Stage 0 AlphaOp PREMODULATE: CURRENT.a = T.a = 34; stage 1 (texture U, U.a = 150) reads CURRENT.a * U.a
    # = 34*150/255 = 20.0; the colour is not premodulated: T.rgb.
    u = b255(200, 100, 50, 150)
    states = {**TEX0, "Texture[1]": ParamRef("T1"), "ColorOp[0]": "SELECTARG1", "AlphaOp[0]": "PREMODULATE",
              "ColorOp[1]": "SELECTARG1", "ColorArg1[1]": "CURRENT",
              "AlphaOp[1]": "SELECTARG1", "AlphaArg1[1]": "CURRENT"}
    assert run(states, {0: T, 1: u}) == (73, 159, 24, 20)


def test_dotproduct3_with_no_texture_falls_back_to_current() -> None:
    # DOTPRODUCT3(TEXTURE, DIFFUSE) with no texture: SELECTARG1(CURRENT) = D, and no dot in alpha either.
    effect, p, diags = lower({"ColorOp[0]": "DOTPRODUCT3", "ColorArg2[0]": "DIFFUSE"})
    out, _ = run_fragment(effect, p, {}, {"COLOR0": D})
    assert tuple(out[0]) == (18, 230, 88, 89)
    assert diags.warnings


def test_texcoord_generation_with_a_vertex_shader_warns() -> None:
    _, _, diags = lower({**TEX0, "ColorOp[0]": "SELECTARG1", "TexCoordIndex[0]": "CAMERASPACENORMAL | 1"})
    assert any("generates coordinates" in w and "TEXCOORD1" in w for w in diags.warnings)
