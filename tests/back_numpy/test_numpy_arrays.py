"""The NumPy evaluator on arrays: constant and per-invocation indices, clamping, element writes."""

from __future__ import annotations

import numpy as np

from ffpipe.back.numpy import evaluate
from ffpipe.ir import nodes as ir
from ffpipe.ir.types import FLOAT, FLOAT2, FLOAT3, FLOAT4, INT, array, mat

C = ir.Var("C", array(FLOAT4, 3), ir.UNIFORM)
# C[k] = (k, 10k, 100k, 1)
C_VALUE = np.array([[k, 10 * k, 100 * k, 1] for k in range(3)], np.float32)


def program(body, out, inputs=(), uniforms=(), locals_=()) -> ir.Program:
    return ir.Program(ir.FRAGMENT, "t", list(inputs), [out], list(uniforms), [], list(locals_), body)


def int_input() -> ir.Var:
    return ir.Var("k", INT, ir.INPUT, "TEXCOORD0")


def test_constant_index_reads_one_element_for_everybody():
    out = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    p = program([ir.Assign(out, ir.ArrayIndex(C, ir.Const(INT, (2.0,))))], out, uniforms=[C])
    got = evaluate(p, {}, {"C": C_VALUE}, count=2).outputs["COLOR0"]
    assert got.tolist() == [[2, 20, 200, 1]] * 2


def test_run_time_index_per_invocation_is_clamped():
    k = int_input()
    out = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    p = program([ir.Assign(out, ir.ArrayIndex(C, ir.Ref(k)))], out, inputs=[k], uniforms=[C])
    # indices 1, 0, 5, -2 read elements 1, 0, 2 (5 clamped to the last), 0 (-2 clamped to the first)
    got = evaluate(p, {"TEXCOORD0": np.array([1, 0, 5, -2], np.int32)}, {"C": C_VALUE}).outputs["COLOR0"]
    assert got.tolist() == [[1, 10, 100, 1], [0, 0, 0, 1], [2, 20, 200, 1], [0, 0, 0, 1]]


def test_an_array_of_matrices_multiplies_by_the_indexed_element():
    bones = ir.Var("Bones", array(mat(4, 3), 2), ir.UNIFORM)
    k = int_input()
    out = ir.Var("o", FLOAT3, ir.OUTPUT, "COLOR0")
    v = ir.Const(FLOAT4, (1.0, 2.0, 3.0, 1.0))
    p = program([ir.Assign(out, ir.Call("mul", (v, ir.ArrayIndex(bones, ir.Ref(k))), FLOAT3))], out,
                inputs=[k], uniforms=[bones])
    identity = np.vstack([np.eye(3), np.zeros((1, 3))])  # rows x, y, z, then translation 0
    shifted = np.vstack([2 * np.eye(3), [[10, 20, 30]]])  # scale 2, translate (10, 20, 30)
    values = np.stack([identity, shifted]).astype(np.float32)
    got = evaluate(p, {"TEXCOORD0": np.array([0, 1], np.int32)}, {"Bones": values}).outputs["COLOR0"]
    # row vector (1, 2, 3, 1) times each: (1, 2, 3) and (2*1 + 10, 2*2 + 20, 2*3 + 30) = (12, 24, 36)
    assert got.tolist() == [[1, 2, 3], [12, 24, 36]]


def test_element_writes_are_per_invocation_and_respect_branches_and_masks():
    k = int_input()
    a = ir.Var("a", array(FLOAT, 3), ir.LOCAL)
    out = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    elems = [ir.ArrayIndex(a, ir.Const(INT, (float(i),))) for i in range(3)]
    positive = ir.Binary(">", ir.Ref(k), ir.Const(INT, (0.0,)), ir.BOOL)
    body = [
        ir.Assign(a, ir.Const(FLOAT, (7.0,)), index=ir.Const(INT, (1.0,))),  # a = (0, 7, 0) everywhere
        ir.If(positive, [ir.Assign(a, ir.Const(FLOAT, (5.0,)), index=ir.Ref(k))]),  # only where k > 0
        ir.Assign(out, ir.Construct(FLOAT4, (*elems, ir.Const(FLOAT, (1.0,))))),
    ]
    p = program(body, out, inputs=[k], locals_=[a])
    got = evaluate(p, {"TEXCOORD0": np.array([0, 2, 9, -1], np.int32)}, {}).outputs["COLOR0"]
    # k = 0 and k = -1 skip the write; k = 2 writes a[2]; k = 9 is clamped and writes a[2] too
    assert got.tolist() == [[0, 7, 0, 1], [0, 7, 5, 1], [0, 7, 5, 1], [0, 7, 0, 1]]


def test_masked_element_write_keeps_the_other_components():
    a = ir.Var("a", array(FLOAT4, 2), ir.LOCAL)
    out = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    one = ir.Const(INT, (1.0,))
    body = [
        ir.Assign(a, ir.Const(FLOAT4, (1.0, 2.0, 3.0, 4.0)), index=one),
        ir.Assign(a, ir.Const(FLOAT2, (8.0, 9.0)), mask=(2, 0), index=one),
        ir.Assign(out, ir.ArrayIndex(a, one)),
    ]
    got = evaluate(program(body, out, locals_=[a]), {}, {}, count=1).outputs["COLOR0"]
    # .zx = (8, 9): z = 8, x = 9
    assert got.tolist() == [[9, 2, 8, 4]]
