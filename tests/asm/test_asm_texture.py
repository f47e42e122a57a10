"""Texture instructions of ps_1_1 .. ps_3_0. Stage textures are functions of the coordinate: `echo` gives
back (u, v, 0, 1), so each test reads the address a texture read used; the expected addresses are worked
by hand from the D3D9 definitions."""

from __future__ import annotations

import numpy as np
import pytest
from asm_kit import echo, lower, ps, run, texel

from ffpipe.ffp.states import ENUMS
from ffpipe.ir.nodes import Sample

# A bump texel: du = (255 r - 128) / 127 = 63/127, dv = (64 - 128) / 127 = -64/127; blue 0.5 for texbeml.
BUMP = texel(191 / 255, 64 / 255, 0.5, 1.0)
BUMP_STATES = {"BumpEnvMat00[1]": 0.5, "BumpEnvMat01[1]": 0.1, "BumpEnvMat10[1]": -0.2, "BumpEnvMat11[1]": 0.25}
# u' = u + M00 du + M10 dv = 0.25 + (0.5 * 63 + 0.2 * 64) / 127; v' = v + M01 du + M11 dv = 0.5 + (6.3 - 16) / 127
BUMPED = (0.25 + 44.3 / 127, 0.5 - 9.7 / 127)
GREY = texel(0.2, 0.4, 0.6, 0.8)


def close(got, want) -> None:
    np.testing.assert_allclose(np.asarray(got, dtype=np.float64), np.asarray(want, dtype=np.float64),
                               rtol=1e-5, atol=1e-6)


def test_tex_samples_stage_n_at_texture_coordinate_set_n():
    got = ps("tex t0\nmov r0, t0", inputs={"TEXCOORD0": (0.25, 0.75, 0, 1)}, samplers={0: echo})
    close(got, (0.25, 0.75, 0, 1))


@pytest.mark.parametrize(("flags", "want"), [
    ("Count3 | Projected", (0.5, 0.25)),  # divided by z = 2: (1/2, 0.5/2)
    ("Projected", (0.25, 0.125)),  # no count: by the last component, w = 4
])
def test_tex_divides_by_the_component_a_projected_stage_names(flags, want):
    value = sum(ENUMS["TTFF"][word.strip().upper()] for word in flags.split("|"))
    got = ps("tex t0\nmov r0, t0", inputs={"TEXCOORD0": (1, 0.5, 2, 4)}, samplers={0: echo},
             states={"TextureTransformFlags[0]": value})
    close(got, (*want, 0, 1))


def test_texcoord_is_the_saturated_coordinate_with_w_one():
    close(ps("texcoord t0\nmov r0, t0", inputs={"TEXCOORD0": (1.5, -0.5, 0.25, 9)}), (1, 0, 0.25, 1))


def test_texkill_discards_where_a_coordinate_xyz_is_negative():
    text = "ps_1_1\ntexkill t0\nmov r0, v0\n"
    coords = np.array([(0.5, 0.5, 0.5, 1), (0.5, -0.1, 0.5, 1), (0.5, 0.5, 0.5, -1)], dtype=np.float32)
    result = run(text, inputs={"TEXCOORD0": coords}, count=3)
    assert result.killed.tolist() == [False, True, False]  # w is not tested in ps_1_x


def test_texbem_offsets_the_coordinate_by_the_bump_texel_times_the_stage_matrix():
    got = ps("tex t0\ntexbem t1, t0\nmov r0, t1", inputs={"TEXCOORD1": (0.25, 0.5, 0, 1)},
             samplers={0: BUMP, 1: echo}, states=BUMP_STATES)
    close(got, (*BUMPED, 0, 1))


def test_texbeml_scales_the_texel_by_the_bump_luminance():
    # L = sat(blue * BumpEnvLScale + BumpEnvLOffset) = sat(0.5 * 0.5 + 0.25) = 0.5
    states = {**BUMP_STATES, "BumpEnvLScale[1]": 0.5, "BumpEnvLOffset[1]": 0.25}
    got = ps("tex t0\ntexbeml t1, t0\nmov r0, t1", inputs={"TEXCOORD1": (0.25, 0.5, 0, 1)},
             samplers={0: BUMP, 1: echo}, states=states)
    close(got, (BUMPED[0] * 0.5, BUMPED[1] * 0.5, 0, 0.5))


@pytest.mark.parametrize(("op", "profile", "want"), [
    ("texreg2ar", "ps_1_1", (0.8, 0.2)),  # (alpha, red)
    ("texreg2gb", "ps_1_1", (0.4, 0.6)),  # (green, blue)
    ("texreg2rgb", "ps_1_2", (0.2, 0.4)),  # (red, green); a 2D texture reads the first two
])
def test_texreg2_reads_at_components_of_another_texel(op, profile, want):
    close(ps(f"tex t0\n{op} t1, t0\nmov r0, t1", profile, samplers={0: GREY, 1: echo}), (*want, 0, 1))


# Rows of the texm matrices: t0 = (0.2, 0.4, 0.6); dot(TEXCOORD1.xyz, t0) = 0.1 + 0.2 + 0.3 = 0.6,
# dot(TEXCOORD2.xyz, t0) = 0.2 + 0.6 = 0.8, dot(TEXCOORD3.xyz, t0) = 0.2.
ROWS = {"TEXCOORD1": (0.5, 0.5, 0.5, 0), "TEXCOORD2": (0, 0.5, 1, 0), "TEXCOORD3": (1, 0, 0, 1)}


def test_texm3x2_reads_at_two_dot_products():
    got = ps("tex t0\ntexm3x2pad t1, t0\ntexm3x2tex t2, t0\nmov r0, t2", inputs=ROWS,
             samplers={0: GREY, 2: echo})
    close(got, (0.6, 0.8, 0, 1))


def test_texm3x3tex_reads_at_the_first_two_of_three_dot_products():
    got = ps("tex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\ntexm3x3tex t3, t0\nmov r0, t3", inputs=ROWS,
             samplers={0: GREY, 3: echo})
    close(got, (0.6, 0.8, 0, 1))


def test_texm3x3_of_ps_1_2_gives_the_three_dot_products():
    got = ps("tex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\ntexm3x3 t3, t0\nmov r0, t3", "ps_1_2", inputs=ROWS,
             samplers={0: GREY})
    close(got, (0.6, 0.8, 0.2, 1))


# N = (0.6, 0.8, 0.2), E = (0, 0, 1): R = 2 N (N.E) / (N.N) - E = N * 0.4 / 1.04 - E, so R.xy = (3/13, 4/13).
def test_texm3x3spec_reads_at_the_eye_vector_reflected_about_the_normal():
    got = ps("def c0, 0, 0, 1, 0\ntex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\ntexm3x3spec t3, t0, c0\nmov r0, t3",
             inputs=ROWS, samplers={0: GREY, 3: echo})
    close(got, (3 / 13, 4 / 13, 0, 1))


def test_texm3x3vspec_takes_the_eye_vector_from_the_coordinates_w():
    rows = {"TEXCOORD1": (0.5, 0.5, 0.5, 0), "TEXCOORD2": (0, 0.5, 1, 0), "TEXCOORD3": (1, 0, 0, 1)}  # E = (0, 0, 1)
    got = ps("tex t0\ntexm3x3pad t1, t0\ntexm3x3pad t2, t0\ntexm3x3vspec t3, t0\nmov r0, t3", inputs=rows,
             samplers={0: GREY, 3: echo})
    close(got, (3 / 13, 4 / 13, 0, 1))


def test_texdp3_and_texdp3tex_of_ps_1_2():
    close(ps("tex t0\ntexdp3 t1, t0\nmov r0, t1", "ps_1_2", inputs=ROWS, samplers={0: GREY}), (0.6,) * 4)
    close(ps("tex t0\ntexdp3tex t1, t0\nmov r0, t1", "ps_1_2", inputs=ROWS, samplers={0: GREY, 1: echo}),
          (0.6, 0, 0, 1))


def test_ps_1_4_phases_a_dependent_read():
    # phase 1: r0 = TEXCOORD0.xyz, r1 = stage 1 (0.5, 0.5, 0.5, 1); phase 2: r2 = stage 2 at r0.xy
    text = "texcrd r0.rgb, t0\ntexld r1, t1\nphase\ntexld r2, r0\nmul r0, r1, r2"
    got = ps(text, "ps_1_4", inputs={"TEXCOORD0": (0.25, 0.75, 0.5, 1)},
             samplers={1: texel(0.5, 0.5, 0.5, 1), 2: echo})
    close(got, (0.125, 0.375, 0, 1))


def test_ps_1_4_divide_modifiers():
    # texcrd ..._dz: (x/z, y/z, 1) = (0.25/0.5, 0.5/0.5, 1); r0.w keeps its 0
    close(ps("texcrd r0.rgb, t0_dz", "ps_1_4", inputs={"TEXCOORD0": (0.25, 0.5, 0.5, 2)}), (0.5, 1, 1, 0))
    # texld ..._dw reads at (x/w, y/w) = (0.5/2, 1/2)
    close(ps("texld r0, t0_dw", "ps_1_4", inputs={"TEXCOORD0": (0.5, 1, 0, 2)}, samplers={0: echo}),
          (0.25, 0.5, 0, 1))


PS20 = "dcl t0\ndcl_2d s0\n{op} r0, t0, s0\nmov oC0, r0"


@pytest.mark.parametrize(("op", "mode", "want"), [
    ("texld", "plain", (0.5, 1)),
    ("texldp", "proj", (0.25, 0.5)),  # (x/w, y/w)
    ("texldb", "bias", (0.5, 1)),
])
def test_ps_2_0_texture_reads(op, mode, want):
    text = PS20.format(op=op)
    program, _, _ = lower(f"ps_2_0\n{text}\n")
    (sample,) = [s.value for s in program.body if isinstance(getattr(s, "value", None), Sample)]
    assert sample.mode == mode
    close(ps(text, "ps_2_0", inputs={"TEXCOORD0": (0.5, 1, 0, 2)}, samplers={0: echo}), (*want, 0, 1))


def test_ps_2_0_texkill_tests_all_four_components():
    text = "ps_2_0\ndcl t0\ntexkill t0\nmov oC0, t0\n"
    coords = np.array([(0.5, 0.5, 0.5, 1), (0.5, 0.5, 0.5, -1)], dtype=np.float32)
    assert run(text, inputs={"TEXCOORD0": coords}, count=2).killed.tolist() == [False, True]
