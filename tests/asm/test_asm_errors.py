"""Every refused construct of shader assembly is a located error: file:line:col at the instruction or
operand, the source line and a caret under it."""

from __future__ import annotations

import pytest
from asm_kit import error

from ffpipe.ir.nodes import FRAGMENT, VERTEX


def located(message: str, text: str, needle: str) -> str:
    """Check that `message` points at `needle` in `text` (`v0#2`: its third occurrence); return the message."""
    needle, _, occurrence = needle.partition("#")
    head, source, caret = message.splitlines()[:3]
    lines = text.splitlines()
    hits = [(n, line.index(needle)) for n, line in enumerate(lines, 1) if needle in line]
    line, col = hits[int(occurrence or 0)]
    assert head.startswith(f"t.fx:{line}:{col + 1}: error: "), head
    assert source.strip() == lines[line - 1].strip()
    assert caret.strip().startswith("^")
    assert len(caret) - len(caret.lstrip()) - 4 == col
    return head.split(": error: ", 1)[1]


@pytest.mark.parametrize(("text", "stage", "needle", "message"), [
    ("ps_1_1\ntex t0\nmull r0, t0, v0\n", FRAGMENT, "mull", "unknown instruction 'mull' (did you mean 'mul'?)"),
    ("ps_1_1\nmul r0, t0\n", FRAGMENT, "mul", "'mul' takes 3 operands, got 2"),
    ("ps_1_1\ntex t4\n", FRAGMENT, "t4", "'t4' is not valid in ps_1_1, which has t0..t3"),
    ("ps_1_1\ndef c0, 1, 1, 1, 1\nmov r0.xy, c0\n", FRAGMENT, "xy",
     "write mask '.xy' is not allowed in ps_1_1 (.rgba, .rgb or .a)"),
    ("vs_1_1\ndcl_position v0\nmov oPos.yx, v0\n", VERTEX, "yx",
     "write mask '.yx' must name components in order, each once"),
    ("vs_1_1\ndcl_position v0\nm4x3 r0.xyzw, v0, c0\nmov oPos, v0\n", VERTEX, "xyzw",
     "write mask '.xyzw' is not allowed for 'm4x3' (at most .xyz)"),
    ("ps_1_1\ntexld r0, t0\n", FRAGMENT, "texld",
     "'texld' is not an instruction of ps_1_1 (it is in ps_1_4, ps_2_0, ps_2_x, ps_3_0)"),
    ("vs_1_1\ndcl_position v0\nmov oC0, v0\n", VERTEX, "oC0", "vs_1_1 has no colour output oC ('oC0')"),
    ("ps_2_0\ndcl t0\nmov oC0, -t0_bx2\n", FRAGMENT, "t0_bx2", "'_bx2' is not a source modifier of ps_2_0"),
    ("ps_1_1\nmul_x3 r0, v0, v0\n", FRAGMENT, "mul_x3", "'_x3' is not a modifier of ps_1_1 ('mul_x3')"),
    ("vs_2_0\ndcl_position v0\nmul_x2 r0, v0, v0\nmov oPos, r0\n", VERTEX, "mul_x2",
     "'_x2' is not an instruction modifier of vs_2_0 ('mul_x2')"),
    ("vs_2_0\ndcl_position v0\nmov oPos, v0\nif b0\nmov r0, v0\n", VERTEX, "if", "'if' is never closed"),
    ("vs_2_0\ndcl_position v0\nmov oPos, v0\nendrep\n", VERTEX, "endrep", "'endrep' without a matching 'rep'"),
    ("ps_2_0\ndcl t0\ntexld r0, t0, s0\nmov oC0, r0\n", FRAGMENT, "texld",
     "s0 is sampled but not declared (dcl_2d s0)"),
    ("ps_2_0\ndcl_cube s0\n", FRAGMENT, "dcl_cube", "dcl_cube: ffpipe samples 2D textures only"),
    ("ps_2_0\ndcl t0\nmov oDepth, t0\n", FRAGMENT, "oDepth", "oDepth: writing depth is not supported"),
    ("ps_2_x\ndcl t0\ndsx r0, t0\n", FRAGMENT, "dsx", "'dsx': derivative instructions (dsx, dsy) are not supported"),
    ("vs_1_1\ndcl_position v0\nmov oPos, v0\nmov r0, c[a0.y]\n", VERTEX, "a0",
     "a register address is a0.x or aL, not 'a0.y'"),
    ("vs_1_1\ndcl_position v0\nmov r0 v0\nmov oPos, r0\n", VERTEX, "v0#1", "expected ',' before 'v0'"),
    ("vs_1_1\ndcl_position v0\nmov oPos, v0\nmov r0 v0\n", VERTEX, "v0#2", "expected ',' before 'v0'"),
    ("vs_1_1\ndcl_position v0\nmov oPos, v0\n+mov oD0, v0\n", VERTEX, "mov#1",
     "'+' pairs two arithmetic instructions of ps_1_x"),
    ("ps_1_1\nmov r0, v0\nr0 -v0\n", FRAGMENT, "r0#1",
     "'r0' is a register, not an instruction (is a ',' missing before it?)"),
    ("ps_1_4\ntexld r0, t0\nphase\ntexld r1, r0\nphase\n", FRAGMENT, "phase#1", "ps_1_4 has one phase instruction"),
    ("ps_1_1\nmov r0, v0 $ r1\n", FRAGMENT, "$", "unexpected character '$' in shader assembly"),
    ("vs_2_0\ndcl_position v0\nmov oPos, v0\nmov oD0, v1\n", VERTEX, "v1",
     "v1 is read but not declared (dcl_position v1, ...)"),
    ("vs_2_0\ndcl_position v0\nmov oD0, v0\n", VERTEX, "vs_2_0", "this vertex shader never writes its position"),
    ("vs_2_0\ndcl_position v0\ndefb b0, true\nmov oPos, v0\ncall l0\nret\nlabel l0\nif b0\nret\nendif\nret\n", VERTEX,
     "ret#1", "'ret' inside if, rep or loop is not supported"),
    ("vs_1_1\ndcl_position v0\ndcl_2d s0\nmov oPos, v0\n", VERTEX, "s0", "vs_1_1 has no sampler register ('s0')"),
    ("ps_1_1\ntex t0\ntexm3x2tex t1, t0\n", FRAGMENT, "texm3x2tex",
     "'texm3x2tex' needs 1 texm pad instruction(s) right before it"),
])
def test_refused_construct_is_located(text, stage, needle, message):
    got = located(error(text, stage), text, needle)
    if message.startswith("this vertex shader"):  # reported at the block, which this kit puts at 1:1
        assert got.startswith(message)
        return
    assert got.startswith(message), got


def test_a_block_that_ends_inside_an_instruction_is_located_at_its_end():
    assert error("ps_1_1\nmov r0, \n").startswith("t.fx:2:9: error: the shader assembly ends early after 'r0'; "
                                                 "expected ")


def test_the_stage_must_match_the_state():
    text = "ps_1_1\nmov r0, v0\n"
    assert located(error(text, VERTEX), text, "ps_1_1") == "VertexShader needs a vs_* program, got ps_1_1"


@pytest.mark.parametrize(("text", "dialect"), [
    ("!!ARBvp1.0\nMOV result.position, vertex.position;\nEND\n", "an ARB assembly program"),
    ("#version 330\nvoid main() {}\n", "GLSL"),
])
def test_another_dialect_is_not_d3d9_assembly(text, dialect):
    message = error(text)
    assert message.startswith(f"t.fx:1:1: error: not D3D9 shader assembly: this block holds {dialect}")


def test_a_block_without_a_version_is_refused():
    text = "mov r0, v0\n"
    assert located(error(text), text, "mov").startswith("not D3D9 shader assembly: an asm block starts with its "
                                                         "version")
