"""Every arithmetic instruction of the vertex and pixel models, evaluated in NumPy against values worked by
hand from the D3D9 instruction definitions. v1 = A = (0.5, -2, 3, 4) and v2 = B = (2, 0.25, -1, 0.5)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from asm_kit import ps, run, vs


def close(got, want) -> None:
    np.testing.assert_allclose(np.asarray(got, dtype=np.float64), np.asarray(want, dtype=np.float64),
                               rtol=1e-6, atol=1e-6)


VS_CASES = [
    ("mov r0, v1", (0.5, -2, 3, 4)),
    ("add r0, v1, v2", (2.5, -1.75, 2, 4.5)),  # A + B
    ("sub r0, v1, v2", (-1.5, -2.25, 4, 3.5)),  # A - B
    ("mul r0, v1, v2", (1, -0.5, -3, 2)),  # A * B
    ("mad r0, v1, v2, v2", (3, -0.25, -4, 2.5)),  # A * B + B
    ("dp3 r0, v1, v2", (-2.5,) * 4),  # 0.5*2 - 2*0.25 - 3*1 = 1 - 0.5 - 3
    ("dp4 r0, v1, v2", (-0.5,) * 4),  # -2.5 + 4*0.5
    ("rcp r0, v2.y", (4,) * 4),  # 1 / 0.25
    ("rcp r0, v1", (2,) * 4),  # no swizzle: the x component, 1 / 0.5
    ("rsq r0, v1.w", (0.5,) * 4),  # 1 / sqrt(4)
    ("rsq r0, v1.y", (1 / math.sqrt(2),) * 4),  # of |-2|
    ("min r0, v1, v2", (0.5, -2, -1, 0.5)),
    ("max r0, v1, v2", (2, 0.25, 3, 4)),
    ("slt r0, v1, v2", (1, 1, 0, 0)),  # 0.5 < 2, -2 < 0.25, not 3 < -1, not 4 < 0.5
    ("sge r0, v1, v2", (0, 0, 1, 1)),
    ("exp r0, v1.z", (8,) * 4),  # 2^3
    ("log r0, v1.w", (2,) * 4),  # log2(4)
    ("log r0, v1.y", (1,) * 4),  # log2(|-2|)
    ("dst r0, v1, v2", (1, -0.5, 3, 0.5)),  # (1, A.y * B.y, A.z, B.w)
    ("def c0, 1.25, -0.25, 2.75, 0\nfrc r0, c0", (0.25, 0.75, 0.75, 0)),  # x - floor(x)
    ("abs r0, v1", (0.5, 2, 3, 4)),
    ("def c0, 3, 0, 4, 10\nnrm r0, c0", (0.6, 0, 0.8, 2)),  # every component / |(3, 0, 4)| = 5
    ("pow r0, v1.w, v2.w", (2,) * 4),  # 4 ^ 0.5
    ("def c0, 2, 0, 0, 0\npow r0, v1.y, c0.x", (4,) * 4),  # |-2| ^ 2
    # (ay bz - az by, az bx - ax bz, ax by - ay bx) = (2 - 0.75, 6 + 0.5, 0.125 + 4); w untouched (r0 was 0)
    ("crs r0.xyz, v1, v2", (1.25, 6.5, 4.125, 0)),
    ("def c0, 0.25, 0, 0, 0\nlrp r0, c0.x, v1, v2", (1.625, -0.3125, 0, 1.375)),  # 0.25 (A - B) + B
    ("def c0, 1.0471975512, 0, 0, 0\ndef c1, 0, 0, 0, 0\ndef c2, 0, 0, 0, 0\nsincos r0.xy, c0.x, c1, c2",
     (0.5, math.sqrt(3) / 2, 0, 0)),  # cos and sin of pi/3
]

MATRIX = "def c0, 1, 0, 0, 0\ndef c1, 0, 2, 0, 0\ndef c2, 1, 1, 1, 1\ndef c3, 0, 0, 0, 1\n"
# Rows: dot4(A, c0) = 0.5, dot4(A, c1) = -4, dot4(A, c2) = 0.5 - 2 + 3 + 4 = 5.5, dot4(A, c3) = 4;
# the dot3 forms: 0.5, -4, 0.5 - 2 + 3 = 1.5, 0.
VS_CASES += [
    (MATRIX + "m4x4 r0, v1, c0", (0.5, -4, 5.5, 4)),
    (MATRIX + "m4x3 r0.xyz, v1, c0", (0.5, -4, 5.5, 0)),
    (MATRIX + "m3x4 r0, v1, c0", (0.5, -4, 1.5, 0)),
    (MATRIX + "m3x3 r0.xyz, v1, c0", (0.5, -4, 1.5, 0)),
    (MATRIX + "m3x2 r0.xy, v1, c0", (0.5, -4, 0, 0)),
    (MATRIX + "m4x3 r0, v1, c0", (0.5, -4, 5.5, 0)),  # without a mask m4x3 writes .xyz
]


@pytest.mark.parametrize(("body", "want"), VS_CASES, ids=[c[0].splitlines()[-1] for c in VS_CASES])
def test_vertex_instruction(body, want):
    close(vs(body), want)


@pytest.mark.parametrize(("body", "want"), [
    # expp (vs_1_1): (2^floor(w), frac(w), 2^w, 1) for w = 2.5
    ("def c0, 0, 0, 0, 2.5\nexpp r0, c0.w", (4, 0.5, 2 ** 2.5, 1)),
    # logp (vs_1_1): (floor(log2 |w|), |w| / 2^floor(log2 |w|), log2 |w|, 1) for w = 10
    ("def c0, 0, 0, 0, 10\nlogp r0, c0.w", (3, 1.25, math.log2(10), 1)),
    # lit: (1, max(x, 0), x > 0 and y > 0 ? y^w : 0, 1)
    ("def c0, 0.5, 0.25, 0, 2\nlit r0, c0", (1, 0.5, 0.0625, 1)),
    ("def c0, -0.5, 0.25, 0, 2\nlit r0, c0", (1, 0, 0, 1)),
    ("def c0, 0.5, -0.25, 0, 2\nlit r0, c0", (1, 0.5, 0, 1)),
    # lit clamps the power to +-127.9961: 0.5^200 would underflow to 0, 0.5^127.9961 is 2^-127.9961
    ("def c0, 1, 0.5, 0, 200\nlit r0, c0", (1, 1, 2.0 ** -127.9961, 1)),
])
def test_vs_1_1_partial_precision_and_lighting(body, want):
    close(vs(body, "vs_1_1"), want)


def test_expp_and_logp_are_full_exp_and_log_after_vs_1_1():
    close(vs("def c0, 0, 0, 0, 2.5\nexpp r0, c0.w"), (2 ** 2.5,) * 4)
    close(vs("def c0, 0, 0, 0, 10\nlogp r0, c0.w"), (math.log2(10),) * 4)


def test_sincos_of_vs_3_0_takes_two_operands():
    text = ("vs_3_0\ndcl_position v0\ndcl_position o0\ndcl_texcoord0 o1\ndef c0, 0, 0, 0, 0\n"
            "mov o0, v0\nmov r0, c0\nsincos r0.xy, c0.x\nmov o1, r0\n")
    from asm_kit import run

    result = run(text, "vertex")
    close(result.outputs["TEXCOORD0"][0], (1, 0, 0, 0))  # cos 0, sin 0


def test_sgn_of_vs_2_x():
    close(vs("sgn r0, v1, r1, r2", "vs_2_x"), (1, -1, 1, 1))


def test_relative_constant_through_mova_rounds_to_nearest():
    # mova rounds 1.6 to 2, so c[a0.x + 1] is c3.
    body = "def c1, 1, 1, 1, 1\ndef c2, 2, 2, 2, 2\ndef c3, 3, 3, 3, 3\ndef c8, 1.6, 0, 0, 0\n" \
           "mova a0.x, c8.x\nmov r0, c[a0.x + 1]"
    close(vs(body), (3, 3, 3, 3))


def test_relative_constant_through_vs_1_1_mov_rounds_to_nearest():
    # vs_1_1 writes a0 with mov, which rounds too: 1.4 -> 1, so c[a0.x + 1] is c2; -0.5 rounds away from
    # zero to -1, so c[a0.x + 3] is c2 as well.
    body = "def c1, 1, 1, 1, 1\ndef c2, 2, 2, 2, 2\ndef c3, 3, 3, 3, 3\ndef c8, 1.4, -0.5, 0, 0\n" \
           "mov a0.x, c8.{comp}\nmov r0, c[a0.x + {offset}]"
    close(vs(body.format(comp="x", offset=1), "vs_1_1"), (2, 2, 2, 2))
    close(vs(body.format(comp="y", offset=3), "vs_1_1"), (2, 2, 2, 2))


def test_swizzles_replicate_and_repeat_the_last_component():
    close(vs("mov r0, v1.x"), (0.5,) * 4)
    close(vs("mov r0, v1.wzyx"), (4, 3, -2, 0.5))
    close(vs("mov r0, v1.bgra"), (3, -2, 0.5, 4))
    close(vs("mov r0, v1.xy"), (0.5, -2, -2, -2))  # .xy is .xyyy
    close(vs("mov r0, -v1"), (-0.5, 2, -3, -4))


def test_write_mask_keeps_the_other_components():
    close(vs("mov r0, v2\nmov r0.yw, v1"), (2, -2, -1, 4))


# ---------------------------------------------------------------- pixel models


@pytest.mark.parametrize(("body", "want"), [
    # cmp: src0 >= 0 ? src1 : src2 per component (0 counts as >= 0)
    ("def c0, 0.5, -0.5, 0, -1\ndef c1, 1, 1, 1, 1\ndef c2, 2, 2, 2, 2\ncmp r0, c0, c1, c2\nmov oC0, r0",
     (1, 2, 1, 2)),
    # dp2add: a.x b.x + a.y b.y + c.w-replicate = 0.5*2 + 0.25*4 + 0.5
    ("def c0, 0.5, 0.25, 9, 9\ndef c1, 2, 4, 9, 9\ndef c2, 0.5, 0, 0, 0\ndp2add r0, c0, c1, c2.x\nmov oC0, r0",
     (2.5,) * 4),
    ("def c0, 0.25, 0, 0, 0\ndef c1, 1, 0, 1, 0\ndef c2, 0, 1, 0, 1\nlrp r0, c0.x, c1, c2\nmov oC0, r0",
     (0.25, 0.75, 0.25, 0.75)),  # 0.25 c1 + 0.75 c2
])
def test_ps_2_0_instruction(body, want):
    close(ps(body, "ps_2_0"), want)


def test_ps_1_x_results_clamp_to_plus_minus_one():
    # 0.8 + 0.8 = 1.6 -> 1; 0.8 - 0.1 = 0.7; -0.8 - 0.8 = -1.6 -> -1
    close(ps("def c0, 0.8, 0.8, -0.8, 0\ndef c1, 0.8, -0.1, -0.8, 0\nadd r0, c0, c1"), (1, 0.7, -1, 0))


def test_ps_1_x_constants_read_within_plus_minus_one():
    close(ps("def c0, 2, -3, 0.5, 1\nmov r0, c0"), (1, -1, 0.5, 1))


@pytest.mark.parametrize(("source", "want"), [
    ("c0_bx2", (0.5, -0.5, 1, -1)),  # 2 (x - 0.5)
    ("c0_bias", (0.25, -0.25, 0.5, -0.5)),  # x - 0.5
    ("1-c0", (0.25, 0.75, 0, 1)),  # 1 - x
    ("-c0", (-0.75, -0.25, -1, 0)),
    ("-c0_bx2", (-0.5, 0.5, -1, 1)),  # the negation applies after _bx2
    ("c0.a", (0, 0, 0, 0)),
    ("c0.b", (1, 1, 1, 1)),
])
def test_ps_1_1_source_modifiers(source, want):
    close(ps(f"def c0, 0.75, 0.25, 1, 0\nmov r0, {source}"), want)


def test_ps_1_4_x2_source_modifier():
    close(ps("def c0, 0.25, -0.25, 0.5, 0\nmov r0, c0_x2", "ps_1_4"), (0.5, -0.5, 1, 0))


# c0 * c1 = (0.25, 0.125, -0.0625, 0.5), then shifted and clamped to [-1, 1].
@pytest.mark.parametrize(("modifier", "want"), [
    ("", (0.25, 0.125, -0.0625, 0.5)),
    ("_x2", (0.5, 0.25, -0.125, 1)),
    ("_x4", (1, 0.5, -0.25, 1)),  # 2 -> 1
    ("_x8", (1, 1, -0.5, 1)),  # 2 and 4 -> 1
    ("_d2", (0.125, 0.0625, -0.03125, 0.25)),
    ("_d4", (0.0625, 0.03125, -0.015625, 0.125)),
    ("_d8", (0.03125, 0.015625, -0.0078125, 0.0625)),
    ("_sat", (0.25, 0.125, 0, 0.5)),
    ("_x2_sat", (0.5, 0.25, 0, 1)),
])
def test_instruction_modifiers(modifier, want):
    close(ps(f"def c0, 0.5, 0.25, -0.125, 1\ndef c1, 0.5, 0.5, 0.5, 0.5\nmul{modifier} r0, c0, c1"), want)


def test_cnd_of_ps_1_1_compares_r0_alpha_with_one_half():
    # r0.a = 0.6 > 0.5 picks c1; r0.a = 0.5 is not greater, so c2
    body = "def c0, 0, 0, 0, {a}\ndef c1, 1, 0, 0, 1\ndef c2, 0, 1, 0, 1\nmov r0, c0\ncnd r0, r0.a, c1, c2"
    close(ps(body.format(a=0.6)), (1, 0, 0, 1))
    close(ps(body.format(a=0.5)), (0, 1, 0, 1))


def test_cnd_of_ps_1_4_compares_each_component():
    body = "def c0, 0.6, 0.5, 0.4, 1\ndef c1, 1, 1, 1, 1\ndef c2, -1, -1, -1, -1\ncnd r0, c0, c1, c2"
    close(ps(body, "ps_1_4"), (1, -1, -1, 1))


def test_co_issued_instructions_read_their_sources_before_either_writes():
    # The alpha instruction reads r0.b as it was before the colour instruction wrote c1 into it.
    body = "def c0, 0, 0, 0.25, 0\ndef c1, 1, 1, 0.75, 1\nmov r0, c0\nmov r0.rgb, c1\n+mov r0.a, r0.b"
    close(ps(body), (1, 1, 0.75, 0.25))


def test_dp3_and_dp4_replicate_their_result():
    body = "def c0, 0.5, 0.5, 0.5, 1\ndef c1, 0.5, 0.25, 0.25, 0.5\ndp3 r0, c0, c1"
    close(ps(body), (0.5,) * 4)  # 0.25 + 0.125 + 0.125
    close(ps(body.replace("dp3", "dp4"), "ps_1_2"), (1,) * 4)  # 0.5 + 0.5


def test_vertex_outputs_by_register():
    # oPos, oD0/oD1, oT0..7, oFog and oPts are POSITION0, COLOR0/1, TEXCOORDn, FOG0 and PSIZE0; a register's
    # unwritten components read (0, 0, 0, 1)
    text = ("vs_1_1\ndcl_position v0\ndef c0, 0.25, 0.5, 0.75, 2\nmov oPos, v0\nmov oD1.xy, c0\n"
            "mov oT7.z, c0\nmov oFog, c0.y\nmov oPts, c0.w\n")
    out = run(text, "vertex", inputs={"POSITION0": (1, 2, 3, 1)}).outputs
    assert out["POSITION0"][0].tolist() == [1, 2, 3, 1]
    assert out["COLOR1"][0].tolist() == [0.25, 0.5, 0, 1]
    assert out["TEXCOORD7"][0].tolist() == [0, 0, 0.75, 1]
    assert out["FOG0"].tolist() == [0.5]
    assert out["PSIZE0"].tolist() == [2]


def test_vs_3_0_outputs_take_their_declared_semantics():
    text = ("vs_3_0\ndcl_position v0\ndcl_position o0\ndcl_texcoord3 o5.xy\ndcl_color1 o2\n"
            "def c0, 0.25, 0.5, 0.75, 1\nmov o0, v0\nmov o5.xy, c0\nmov o2, c0.wzyx\n")
    out = run(text, "vertex", inputs={"POSITION0": (1, 2, 3, 1)}).outputs
    assert sorted(out) == ["COLOR1", "POSITION0", "TEXCOORD3"]
    assert out["TEXCOORD3"][0].tolist() == [0.25, 0.5, 0, 1]
    assert out["COLOR1"][0].tolist() == [1, 0.75, 0.5, 0.25]
