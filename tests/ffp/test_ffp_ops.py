"""Every texture operation's formula, as ColorOp and as AlphaOp, pinned to hand-worked bytes.

One stage-0 setup throughout: ARG1 = TEXTURE (T), ARG2 = DIFFUSE (D), ARG0 = TFACTOR (F), in bytes
    T = (73, 159, 24, 34)   D = (18, 230, 88, 89)   F = (159, 45, 122, 138)
so that swapping ARG1 and ARG2 (or using ARG0 in the wrong role) changes a byte for every asymmetric op.
The arithmetic in the comments is in byte units (x/255 is the colour value); the result byte is the value
rounded, after the store's clamp to [0, 255]. The inputs were chosen so no result lies near a rounding tie.
"""

from __future__ import annotations

import numpy as np
import pytest
from ffp_kit import b255, fragment_bytes

from ffpipe.ir.module import ParamRef

T = b255(73, 159, 24, 34)
D = b255(18, 230, 88, 89)
F = b255(159, 45, 122, 138)


def op_states(group: str, op: str) -> dict[str, object]:
    other = "Alpha" if group == "Color" else "Color"
    return {
        "Texture[0]": ParamRef("T0"),
        f"{group}Op[0]": op,
        f"{group}Arg0[0]": "TFACTOR",
        f"{group}Arg1[0]": "TEXTURE",
        f"{group}Arg2[0]": "DIFFUSE",
        f"{other}Op[0]": "SELECTARG1",
        f"{other}Arg1[0]": "TEXTURE",
        "TextureFactor": tuple(float(v) for v in F),
    }


def run(states: dict[str, object], texel: np.ndarray = T, diffuse: np.ndarray = D) -> tuple[int, ...]:
    return tuple(int(v) for v in fragment_bytes(states, {0: texel}, {"COLOR0": diffuse}))


COLOR_CASES = [
    # SELECTARG1: a1 = T.rgb
    ("SELECTARG1", (73, 159, 24)),
    # SELECTARG2: a2 = D.rgb
    ("SELECTARG2", (18, 230, 88)),
    # MODULATE: a1*a2/255 = 73*18/255 = 5.15, 159*230/255 = 143.41, 24*88/255 = 8.28
    ("MODULATE", (5, 143, 8)),
    # MODULATE2X: 2*a1*a2/255 = 10.31, 286.82 -> 255, 16.56
    ("MODULATE2X", (10, 255, 17)),
    # MODULATE4X: 4*a1*a2/255 = 20.61, 573.65 -> 255, 33.13
    ("MODULATE4X", (21, 255, 33)),
    # ADD: a1+a2 = 91, 389 -> 255, 112
    ("ADD", (91, 255, 112)),
    # ADDSIGNED: a1+a2-127.5 = -36.5 -> 0, 261.5 -> 255, -15.5 -> 0
    ("ADDSIGNED", (0, 255, 0)),
    # ADDSIGNED2X: 2*(a1+a2-127.5) = -73 -> 0, 523 -> 255, -31 -> 0
    ("ADDSIGNED2X", (0, 255, 0)),
    # SUBTRACT: a1-a2 = 55, -71 -> 0, -64 -> 0   (swapped roles would give 0, 71, 64)
    ("SUBTRACT", (55, 0, 0)),
    # ADDSMOOTH: a1 + a2*(255-a1)/255 = 73+18*182/255 = 85.85, 159+230*96/255 = 245.59, 24+88*231/255 = 103.72
    ("ADDSMOOTH", (86, 246, 104)),
    # BLENDDIFFUSEALPHA (D.a = 89): (a1*89 + a2*166)/255 = 37.20, 205.20, 65.66
    ("BLENDDIFFUSEALPHA", (37, 205, 66)),
    # BLENDTEXTUREALPHA (T.a = 34): (a1*34 + a2*221)/255 = 25.33, 220.53, 79.47
    ("BLENDTEXTUREALPHA", (25, 221, 79)),
    # BLENDFACTORALPHA (F.a = 138): (a1*138 + a2*117)/255 = 47.77, 191.58, 53.36
    ("BLENDFACTORALPHA", (48, 192, 53)),
    # BLENDTEXTUREALPHAPM: a1 + a2*(255-34)/255 = 73+15.6 = 88.60, 159+199.33 -> 255, 24+76.27 = 100.27
    ("BLENDTEXTUREALPHAPM", (89, 255, 100)),
    # PREMODULATE: a1 (the next stage, absent here, would be modulated)
    ("PREMODULATE", (73, 159, 24)),
    # MODULATEALPHA_ADDCOLOR: a1 + a1.a*a2/255, a1.a = 34: 73+2.40 = 75.40, 159+30.67 = 189.67, 24+11.73 = 35.73
    ("MODULATEALPHA_ADDCOLOR", (75, 190, 36)),
    # MODULATECOLOR_ADDALPHA: a1*a2/255 + a1.a: 5.15+34 = 39.15, 143.41+34 = 177.41, 8.28+34 = 42.28
    ("MODULATECOLOR_ADDALPHA", (39, 177, 42)),
    # MODULATEINVALPHA_ADDCOLOR: (255-a1.a)*a2/255 + a1: 15.60+73 = 88.60, 199.33+159 -> 255, 76.27+24 = 100.27
    ("MODULATEINVALPHA_ADDCOLOR", (89, 255, 100)),
    # MODULATEINVCOLOR_ADDALPHA: (255-a1)*a2/255 + a1.a: 182*18/255+34 = 46.85, 96*230/255+34 = 120.59,
    #   231*88/255+34 = 113.72
    ("MODULATEINVCOLOR_ADDALPHA", (47, 121, 114)),
    # MULTIPLYADD: a0 + a1*a2/255 = 159+5.15 = 164.15, 45+143.41 = 188.41, 122+8.28 = 130.28
    ("MULTIPLYADD", (164, 188, 130)),
    # LERP: (a0*a1 + (255-a0)*a2)/255 = (159*73+96*18)/255 = 52.29, (45*159+210*230)/255 = 217.47,
    #   (122*24+133*88)/255 = 57.38
    ("LERP", (52, 217, 57)),
]


@pytest.mark.parametrize(("op", "rgb"), COLOR_CASES, ids=[c[0] for c in COLOR_CASES])
def test_color_op_formula(op: str, rgb: tuple[int, int, int]) -> None:
    # Alpha comes from AlphaOp = SELECTARG1(TEXTURE): T.a = 34.
    assert run(op_states("Color", op)) == (*rgb, 34)


def test_dotproduct3_color_op_writes_the_dot_into_alpha_too() -> None:
    # (T-127.5) = (-54.5, 31.5, -103.5), (D-127.5) = (-109.5, 102.5, -39.5); dot = 5967.75+3228.75+4088.25
    # = 13284.75 (in byte^2); 4*dot/255^2 = 0.8172 -> 208.39 -> 208, in rgb and (whatever the AlphaOp) alpha.
    assert run(op_states("Color", "DOTPRODUCT3")) == (208, 208, 208, 208)


ALPHA_CASES = [
    # With alphas a1 = T.a = 34, a2 = D.a = 89, a0 = F.a = 138.
    ("SELECTARG1", 34),
    ("SELECTARG2", 89),
    # MODULATE: 34*89/255 = 11.87
    ("MODULATE", 12),
    # MODULATE2X: 23.73
    ("MODULATE2X", 24),
    # MODULATE4X: 47.47
    ("MODULATE4X", 47),
    # ADD: 34+89 = 123
    ("ADD", 123),
    # ADDSIGNED: 123-127.5 < 0
    ("ADDSIGNED", 0),
    ("ADDSIGNED2X", 0),
    # SUBTRACT: 34-89 < 0 (swapped: 55)
    ("SUBTRACT", 0),
    # ADDSMOOTH: 34 + 89*221/255 = 111.13
    ("ADDSMOOTH", 111),
    # BLENDDIFFUSEALPHA: (34*89 + 89*166)/255 = 69.80
    ("BLENDDIFFUSEALPHA", 70),
    # BLENDTEXTUREALPHA: (34*34 + 89*221)/255 = 81.67
    ("BLENDTEXTUREALPHA", 82),
    # BLENDFACTORALPHA: (34*138 + 89*117)/255 = 59.24
    ("BLENDFACTORALPHA", 59),
    # BLENDTEXTUREALPHAPM: 34 + 89*221/255 = 111.13
    ("BLENDTEXTUREALPHAPM", 111),
    ("PREMODULATE", 34),
    # The colour-only ops read .a of every operand: MODULATEALPHA_ADDCOLOR: 34 + 34*89/255 = 45.87
    ("MODULATEALPHA_ADDCOLOR", 46),
    # MODULATECOLOR_ADDALPHA: 34*89/255 + 34 = 45.87
    ("MODULATECOLOR_ADDALPHA", 46),
    # MODULATEINVALPHA_ADDCOLOR: (255-34)*89/255 + 34 = 111.13
    ("MODULATEINVALPHA_ADDCOLOR", 111),
    # MODULATEINVCOLOR_ADDALPHA: (255-34)*89/255 + 34 = 111.13
    ("MODULATEINVCOLOR_ADDALPHA", 111),
    # DOTPRODUCT3 as AlphaOp, on the alphas: 4*(34-127.5)*(89-127.5)/255^2 = 0.2214 -> 56.47
    ("DOTPRODUCT3", 56),
    # MULTIPLYADD: 138 + 11.87 = 149.87
    ("MULTIPLYADD", 150),
    # LERP: (138*34 + 117*89)/255 = 59.24   (swapped ARG1/ARG2: 63.76)
    ("LERP", 59),
    # DISABLE on an active stage and BUMPENVMAP as an AlphaOp pass alpha through: CURRENT.a = D.a = 89.
    ("DISABLE", 89),
    ("BUMPENVMAP", 89),
]


@pytest.mark.parametrize(("op", "alpha"), ALPHA_CASES, ids=[c[0] for c in ALPHA_CASES])
def test_alpha_op_formula(op: str, alpha: int) -> None:
    # Colour comes from ColorOp = SELECTARG1(TEXTURE): T.rgb.
    assert run(op_states("Alpha", op)) == (73, 159, 24, alpha)


# ADDSIGNED on inputs off the byte grid (on it, a1+a2-127.5 always ends in .5, a rounding tie):
# T = (0.62, 0.41, 0.33, 0.47), D = (0.11, 0.30, 0.44, 0.35)
T_OFF = np.array([0.62, 0.41, 0.33, 0.47], np.float32)
D_OFF = np.array([0.11, 0.30, 0.44, 0.35], np.float32)


def test_addsigned_inside_the_range() -> None:
    # a1+a2-0.5 = 0.23, 0.21, 0.27 | 0.32 -> *255 = 58.65, 53.55, 68.85 | 81.6
    states = {**op_states("Color", "ADDSIGNED"), "AlphaOp[0]": "ADDSIGNED", "AlphaArg2[0]": "DIFFUSE"}
    assert run(states, T_OFF, D_OFF) == (59, 54, 69, 82)


def test_addsigned2x_inside_the_range() -> None:
    # 2*(a1+a2-0.5) = 0.46, 0.42, 0.54 | 0.64 -> *255 = 117.3, 107.1, 137.7 | 163.2
    states = {**op_states("Color", "ADDSIGNED2X"), "AlphaOp[0]": "ADDSIGNED2X", "AlphaArg2[0]": "DIFFUSE"}
    assert run(states, T_OFF, D_OFF) == (117, 107, 138, 163)


def test_blendcurrentalpha_blends_by_the_alpha_of_current() -> None:
    # Stage 0 puts C = (T.rgb, 255 - T.a) = (73, 159, 24, 221) in CURRENT; stage 1 (no texture) blends
    # ARG1 = TFACTOR F.rgb with ARG2 = DIFFUSE D.rgb by CURRENT.a = 221 (not D.a 89, T.a 34 or F.a 138):
    # (F*221 + D*34)/255 = (35139+612)/255 = 140.20, (9945+7820)/255 = 69.67, (26962+2992)/255 = 117.47.
    # Alpha: stage 1 AlphaOp = SELECTARG1(CURRENT) = 221.
    states = {
        "Texture[0]": ParamRef("T0"), "TextureFactor": tuple(float(v) for v in F),
        "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "TEXTURE",
        "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "TEXTURE | COMPLEMENT",
        "ColorOp[1]": "BLENDCURRENTALPHA", "ColorArg1[1]": "TFACTOR", "ColorArg2[1]": "DIFFUSE",
        "AlphaOp[1]": "SELECTARG1", "AlphaArg1[1]": "CURRENT",
    }
    assert run(states) == (140, 70, 117, 221)


# Saturation between stages: stage 1 maps CURRENT through 0.5*x + 0.25 (LERP with ARG0 = Constant = 0.5,
# ARG1 = Current, ARG2 = Constant | Complement = 0.5), so a stage-0 result outside [0, 1] would show:
# in bytes, out = 0.5*x + 63.75 with x the stage-0 byte value after its clamp.
PROBE = {
    "ColorOp[1]": "LERP", "ColorArg0[1]": "CONSTANT", "ColorArg1[1]": "CURRENT",
    "ColorArg2[1]": "CONSTANT | COMPLEMENT",
    "AlphaOp[1]": "LERP", "AlphaArg0[1]": "CONSTANT", "AlphaArg1[1]": "CURRENT",
    "AlphaArg2[1]": "CONSTANT | COMPLEMENT",
    "Constant[1]": (0.5, 0.5, 0.5, 0.5),
}

CLAMP_CASES = [
    # With T, D, F as above; stage-0 alpha = T.a = 34 -> 0.5*34 + 63.75 = 80.75 -> 81.
    # MODULATE2X: 10.31, 286.82 -> 255, 16.56 -> 68.90, 191.25, 72.03 (unclamped G: 207)
    ("MODULATE2X", (69, 191, 72)),
    # MODULATE4X: 20.61, 573.65 -> 255, 33.13 -> 74.06, 191.25, 80.31 (unclamped G: 255)
    ("MODULATE4X", (74, 191, 80)),
    # ADD: 91, 389 -> 255, 112 -> 109.25, 191.25, 119.75
    ("ADD", (109, 191, 120)),
    # ADDSIGNED: -36.5 -> 0, 261.5 -> 255, -15.5 -> 0 -> 63.75, 191.25, 63.75 (unclamped: 46, 195, 56)
    ("ADDSIGNED", (64, 191, 64)),
    # ADDSIGNED2X: -73 -> 0, 523 -> 255, -31 -> 0 (unclamped: 27, 255, 48)
    ("ADDSIGNED2X", (64, 191, 64)),
    # SUBTRACT: 55, -71 -> 0, -64 -> 0 -> 91.25, 63.75, 63.75 (unclamped: 91, 28, 32)
    ("SUBTRACT", (91, 64, 64)),
    # BLENDTEXTUREALPHAPM: 88.60, 358.33 -> 255, 100.27 -> 108.05, 191.25, 113.88
    ("BLENDTEXTUREALPHAPM", (108, 191, 114)),
    # MODULATEINVALPHA_ADDCOLOR: same values as BLENDTEXTUREALPHAPM here
    ("MODULATEINVALPHA_ADDCOLOR", (108, 191, 114)),
]


@pytest.mark.parametrize(("op", "rgb"), CLAMP_CASES, ids=[c[0] for c in CLAMP_CASES])
def test_color_op_saturates_before_the_next_stage(op: str, rgb: tuple[int, int, int]) -> None:
    assert run({**op_states("Color", op), **PROBE}) == (*rgb, 81)


# Inputs that push the remaining saturating ops over 1:
# T = (250, 240, 20, 220), D = (240, 250, 200, 40), F = (180, 90, 250, 200).
T_HI = b255(250, 240, 20, 220)
D_HI = b255(240, 250, 200, 40)
F_HI = b255(180, 90, 250, 200)

CLAMP_HI_CASES = [
    # MODULATEALPHA_ADDCOLOR: a1 + 220*a2/255 = 457.06, 455.69, 192.55 -> 255, 255, 192.55 -> 191.25, 191.25, 160.02
    ("MODULATEALPHA_ADDCOLOR", (191, 191, 160)),
    # MODULATECOLOR_ADDALPHA: a1*a2/255 + 220 = 455.29, 455.29, 235.69 -> 191.25, 191.25, 181.59
    ("MODULATECOLOR_ADDALPHA", (191, 191, 182)),
    # MODULATEINVCOLOR_ADDALPHA: (255-a1)*a2/255 + 220 = 224.71, 234.71, 404.31 -> 176.10, 181.10, 191.25
    ("MODULATEINVCOLOR_ADDALPHA", (176, 181, 191)),
    # MULTIPLYADD: a0 + a1*a2/255 = 415.29, 325.29, 265.69 -> all 255 -> 191.25 (unclamped: 255, 226, 197)
    ("MULTIPLYADD", (191, 191, 191)),
]


@pytest.mark.parametrize(("op", "rgb"), CLAMP_HI_CASES, ids=[c[0] for c in CLAMP_HI_CASES])
def test_color_op_saturates_high_values_before_the_next_stage(op: str, rgb: tuple[int, int, int]) -> None:
    states = {**op_states("Color", op), **PROBE, "TextureFactor": tuple(float(v) for v in F_HI)}
    # alpha: T.a = 220 -> 0.5*220 + 63.75 = 173.75 -> 174
    assert run(states, T_HI, D_HI) == (*rgb, 174)


def test_dotproduct3_saturates_before_the_next_stage() -> None:
    # (T-127.5)·(D-127.5) = 122.5*112.5 + 112.5*122.5 + (-107.5)*72.5 = 19768.75; 4*dot/255 = 310.1 -> 255;
    # probe: 0.5*255 + 63.75 = 191.25 in every channel (alpha too: DOTPRODUCT3 writes it). Unclamped: 219.
    states = {**op_states("Color", "DOTPRODUCT3"), **PROBE}
    assert run(states, T_HI, D_HI) == (191, 191, 191, 191)


def test_alpha_op_saturates_before_the_next_stage() -> None:
    # AlphaOp ADD on T.a = 220, D.a = 40: 260 -> 255 -> 191.25 (unclamped 193.75 -> 194).
    # Colour: SELECTARG1(T) = 250, 240, 20 -> 188.75, 183.75, 73.75.
    states = {**op_states("Alpha", "ADD"), **PROBE}
    assert run(states, T_HI, D_HI) == (189, 184, 74, 191)
