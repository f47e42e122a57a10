"""Flow control of vs_2_0 .. vs_3_0 and ps_2_x / ps_3_0: static branches and loops are decided or unrolled
from their constants, dynamic ones become IR ifs (and a break flag), subroutines are inlined."""

from __future__ import annotations

import numpy as np
from asm_kit import lower, run, vs

from ffpipe.diagnostics import Diagnostics
from ffpipe.ir.nodes import VERTEX, If

HEAD = "dcl_position v0\ndcl_texcoord0 v1\nmov oPos, v0\n"
ONES = "def c0, 0, 0, 0, 0\ndef c1, 1, 1, 1, 1\ndef c2, 2, 2, 2, 2\n"


def two(text: str, profile: str = "vs_2_x", v1=((0.5, 0, 0, 0), (2.5, 0, 0, 0))) -> np.ndarray:
    """oT0 of `text` for two vertices whose v1 differ."""
    result = run(f"{profile}\n{HEAD}{text}\n", VERTEX, inputs={"TEXCOORD0": np.array(v1, dtype=np.float32)},
                 count=len(v1))
    return result.outputs["TEXCOORD0"]


def test_rep_repeats_its_body_i_x_times():
    assert vs(ONES + "defi i0, 3, 0, 0, 0\nmov r0, c0\nrep i0\nadd r0, r0, c1\nendrep").tolist() == [3] * 4


def test_loop_counts_al_from_i_y_in_steps_of_i_z():
    # aL = 1, 3, 5: c1 + c3 + c5 = 1 + 3 + 5, and with c[aL + 1]: 2 + 4 + 6
    consts = "".join(f"def c{k}, {k}, {k}, {k}, {k}\n" for k in range(7)) + "defi i0, 3, 1, 2, 0\n"
    assert vs(consts + "mov r0, c0\nloop aL, i0\nadd r0, r0, c[aL]\nendloop").tolist() == [9] * 4
    assert vs(consts + "mov r0, c0\nloop aL, i0\nadd r0, r0, c[aL + 1]\nendloop").tolist() == [12] * 4


def test_static_if_takes_the_branch_its_boolean_constant_names():
    for value, want in (("true", 1), ("false", 2)):
        program = ONES + f"defb b0, {value}\nif b0\nmov r0, c1\nelse\nmov r0, c2\nendif"
        assert vs(program).tolist() == [want] * 4
        assert not any(isinstance(s, If) for s in lower(
            f"vs_2_0\n{HEAD}{program}\nmov oT0, r0\n", VERTEX)[0].body)


def test_if_comparison_branches_per_vertex():
    got = two(ONES + "if_gt v1.x, c1.x\nmov r0, c2\nelse\nmov r0, c1\nendif\nmov oT0, r0")
    assert got[:, 0].tolist() == [1, 2]  # 0.5 > 1 is false, 2.5 > 1 is true


def test_break_comparison_leaves_the_loop_per_vertex():
    # r0.x counts 1, 2, 3, ... and the loop ends once r0.x >= v1.x: at 1 for v1.x = 0.5, at 3 for 2.5
    text = ONES + "defi i0, 10, 0, 0, 0\nmov r0, c0\nrep i0\nadd r0, r0, c1\nbreak_ge r0.x, v1.x\nendrep\nmov oT0, r0"
    assert two(text)[:, 0].tolist() == [1, 3]


def test_unconditional_break_stops_the_unrolling():
    text = ONES + "defi i0, 10, 0, 0, 0\nmov r0, c0\nrep i0\nadd r0, r0, c1\nbreak\nendrep"
    assert vs(text, "vs_2_x").tolist() == [1] * 4


def test_break_under_a_dynamic_if_guards_the_rest_of_the_loop():
    text = ONES + ("defi i0, 4, 0, 0, 0\nmov r0, c0\nrep i0\nif_ge r0.x, v1.x\nbreak\nendif\nadd r0, r0, c1\n"
                   "endrep\nmov oT0, r0")
    assert two(text)[:, 0].tolist() == [1, 3]  # stops once r0.x >= v1.x before adding


def test_setp_and_predicated_writes():
    # p0 = v1 > 0 per component for v1 = (0.5, -2, 3, 4); (p0) writes only where p0 holds
    body = ONES + "setp_gt p0, v1, c0\nmov r0, c0\n(p0) mov r0, c1\n(!p0.x) mov r0.y, c2"
    assert vs(body, "vs_2_x", v1=(0.5, -2, 3, 4)).tolist() == [1, 0, 1, 1]
    body = ONES + "setp_gt p0, v1, c0\nmov r0, c0\n(!p0) mov r0, c2"
    assert vs(body, "vs_2_x", v1=(0.5, -2, 3, 4)).tolist() == [0, 2, 0, 0]


def test_if_and_breakp_on_the_predicate():
    text = ONES + "setp_gt p0, v1, c1\nmov r0, c0\nif p0.x\nmov r0, c2\nendif\nmov oT0, r0"
    assert two(text)[:, 0].tolist() == [0, 2]
    text = ONES + ("defi i0, 10, 0, 0, 0\nmov r0, c0\nrep i0\nadd r0, r0, c1\nsetp_ge p0, r0, v1.x\nbreakp p0.x\n"
                   "endrep\nmov oT0, r0")
    assert two(text)[:, 0].tolist() == [1, 3]


def test_call_inlines_the_subroutine():
    text = f"vs_2_0\n{HEAD}{ONES}mov r0, c0\ncall l0\ncall l0\nmov oT0, r0\nret\nlabel l0\nadd r0, r0, c1\nret\n"
    result = run(text, VERTEX, inputs={"TEXCOORD0": (0, 0, 0, 0)})
    assert result.outputs["TEXCOORD0"][0].tolist() == [2] * 4


def test_callnz_on_a_boolean_constant():
    for value, want in (("true", 1), ("false", 0)):
        text = (f"vs_2_0\n{HEAD}{ONES}defb b3, {value}\nmov r0, c0\ncallnz l1, b3\nmov oT0, r0\nret\n"
                "label l1\nmov r0, c1\nret\n")
        assert run(text, VERTEX, inputs={"TEXCOORD0": (0, 0, 0, 0)}).outputs["TEXCOORD0"][0].tolist() == [want] * 4


def test_loop_constants_from_pass_states():
    text = f"vs_2_0\n{HEAD}{ONES}mov r0, c0\nrep i2\nadd r0, r0, c1\nendrep\nmov oT0, r0\n"
    result = run(text, VERTEX, inputs={"TEXCOORD0": (0, 0, 0, 0)}, states={"VertexShaderConstantI[2]": (4, 0, 0, 0)})
    assert result.outputs["TEXCOORD0"][0].tolist() == [4] * 4


def test_an_unset_loop_count_reads_zero_with_a_warning():
    diags = Diagnostics()
    text = f"vs_2_0\n{HEAD}{ONES}mov r0, c1\nrep i0\nadd r0, r0, c1\nendrep\nmov oT0, r0\n"
    result = run(text, VERTEX, inputs={"TEXCOORD0": (0, 0, 0, 0)}, diagnostics=diags)
    assert result.outputs["TEXCOORD0"][0].tolist() == [1] * 4
    assert any("i0 is read but neither defi nor VertexShaderConstantI[0] sets it" in w for w in diags.warnings)
