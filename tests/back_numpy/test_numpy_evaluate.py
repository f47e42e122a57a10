"""The NumPy evaluator on every node kind and intrinsic, against numbers worked by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ffpipe.back.numpy import evaluate
from ffpipe.diagnostics import UsageError
from ffpipe.ir import nodes as ir
from ffpipe.ir.types import BOOL, FLOAT, FLOAT2, FLOAT3, FLOAT4, FLOAT4X4, INT, Type, mat

F33 = mat(3, 3)


def const(t: Type, *values: float) -> ir.Const:
    return ir.Const(t, tuple(float(v) for v in values))


def f(*values: float) -> ir.Const:
    t = FLOAT if len(values) == 1 else Type("float", (len(values),))
    return const(t, *values)


def run(expr: ir.Expr, inputs: dict | None = None, uniforms: dict | None = None, count: int | None = None):
    """Evaluate one expression as the sole output of a program; inputs are (semantic, var, array) entries."""
    out = ir.Var("o", expr.type, ir.OUTPUT, "COLOR0")
    prog = ir.Program(ir.FRAGMENT, "t", inputs=[v for v, _ in (inputs or {}).values()], outputs=[out],
                      uniforms=list((uniforms or {}).keys()), body=[ir.Assign(out, expr)])
    res = evaluate(prog, {s: a for s, (_, a) in (inputs or {}).items()},
                   {v.name: a for v, a in (uniforms or {}).items()}, count=count)
    return res.outputs["COLOR0"]


def call(name: str, t: Type, *args: ir.Expr) -> ir.Call:
    return ir.Call(name, tuple(args), t)


# ----------------------------------------------------------------- matrices


def test_mul_row_vector_matches_hand_multiplied_matrix():
    m = np.arange(1, 17, dtype=np.float32).reshape(4, 4)  # M[row][col] = 4*row + col + 1
    v = (1.0, 2.0, 3.0, 4.0)
    # sum_i v[i] * M[i][j] by hand: column j: 1*(1+j) + 2*(5+j) + 3*(9+j) + 4*(13+j) = 90 + 10j
    expected = [90.0, 100.0, 110.0, 120.0]
    mv = ir.Var("M", FLOAT4X4, ir.UNIFORM)
    got = run(call("mul", FLOAT4, f(*v), ir.Ref(mv)), uniforms={mv: m})
    assert got.tolist() == [expected]


def test_mul_matrix_times_column_vector_uses_rows():
    m = np.arange(1, 17, dtype=np.float32).reshape(4, 4)
    # row i dotted with (1,2,3,4): (4i+1)*1 + (4i+2)*2 + (4i+3)*3 + (4i+4)*4 = 40i + 30
    mv = ir.Var("M", FLOAT4X4, ir.UNIFORM)
    got = run(call("mul", FLOAT4, ir.Ref(mv), f(1, 2, 3, 4)), uniforms={mv: m})
    assert got.tolist() == [[30.0, 70.0, 110.0, 150.0]]


def test_mul_per_invocation_vectors_with_uniform_matrix():
    pos = ir.Var("p", FLOAT4, ir.INPUT, "POSITION0")
    mv = ir.Var("M", FLOAT4X4, ir.UNIFORM)
    translate = np.eye(4, dtype=np.float32)
    translate[3, :3] = (10, 20, 30)  # D3DX: translation in row 3
    pts = np.array([[1, 2, 3, 1], [0, 0, 0, 1]], dtype=np.float32)
    got = run(call("mul", FLOAT4, ir.Ref(pos), ir.Ref(mv)), {"POSITION0": (pos, pts)}, {mv: translate})
    assert got.tolist() == [[11, 22, 33, 1], [10, 20, 30, 1]]


def test_mul_matrix_matrix_and_transpose():
    a = np.array([[1, 2], [3, 4]], dtype=np.float32)
    b = np.array([[5, 6], [7, 8]], dtype=np.float32)
    av, bv = ir.Var("A", mat(2, 2), ir.UNIFORM), ir.Var("B", mat(2, 2), ir.UNIFORM)
    got = run(call("mul", mat(2, 2), ir.Ref(av), ir.Ref(bv)), uniforms={av: a, bv: b})
    assert got.tolist() == [[[19, 22], [43, 50]]]  # [1*5+2*7, 1*6+2*8], [3*5+4*7, 3*6+4*8]
    got = run(call("transpose", mat(2, 2), ir.Ref(av)), uniforms={av: a})
    assert got.tolist() == [[[1, 3], [2, 4]]]


def test_index_reads_matrix_row_and_vector_component():
    mv = ir.Var("M", FLOAT4X4, ir.UNIFORM)
    m = np.arange(16, dtype=np.float32).reshape(4, 4)
    assert run(ir.Index(ir.Ref(mv), 2, FLOAT4), uniforms={mv: m}).tolist() == [[8, 9, 10, 11]]
    assert run(ir.Index(f(5, 6, 7), 1, FLOAT)).tolist() == [6.0]


def test_convert_takes_upper_left_block_prefix_and_splat():
    mv = ir.Var("M", FLOAT4X4, ir.UNIFORM)
    m = np.arange(16, dtype=np.float32).reshape(4, 4)
    got = run(ir.Convert(ir.Ref(mv), F33), uniforms={mv: m})
    assert got.tolist() == [[[0, 1, 2], [4, 5, 6], [8, 9, 10]]]
    assert run(ir.Convert(f(1, 2, 3, 4), FLOAT2)).tolist() == [[1, 2]]
    assert run(ir.Convert(f(2.5), FLOAT3)).tolist() == [[2.5, 2.5, 2.5]]
    assert run(ir.Convert(f(1, 2, 3, 4), FLOAT)).tolist() == [1.0]


def test_convert_float_to_int_truncates_toward_zero_and_bool_to_float():
    got = run(ir.Convert(f(-1.7, 1.7, -0.2, 2.0), Type("int", (4,))))
    assert got.dtype == np.int32 and got.tolist() == [[-1, 1, 0, 2]]
    got = run(ir.Convert(const(Type("bool", (2,)), 1, 0), FLOAT2))
    assert got.dtype == np.float32 and got.tolist() == [[1.0, 0.0]]


def test_construct_flattens_components_row_major():
    got = run(ir.Construct(FLOAT4, (f(1, 2), f(3), f(4))))
    assert got.tolist() == [[1, 2, 3, 4]]
    got = run(ir.Construct(mat(2, 2), (f(1, 2, 3), f(4))))
    assert got.tolist() == [[[1, 2], [3, 4]]]


def test_construct_mixes_shared_and_per_invocation_values():
    x = ir.Var("x", FLOAT, ir.INPUT, "TEXCOORD0")
    got = run(ir.Construct(FLOAT3, (ir.Ref(x), f(9, 8))), {"TEXCOORD0": (x, np.array([1, 2], np.float32))})
    assert got.tolist() == [[1, 9, 8], [2, 9, 8]]


# ----------------------------------------------------------------- element-wise


def test_swizzle_reorders_and_replicates():
    assert run(ir.Swizzle(f(1, 2, 3, 4), (3, 0, 0), FLOAT3)).tolist() == [[4, 1, 1]]
    assert run(ir.Swizzle(f(7), (0, 0, 0, 0), FLOAT4)).tolist() == [[7, 7, 7, 7]]
    assert run(ir.Swizzle(f(1, 2, 3), (2,), FLOAT)).tolist() == [3.0]


def test_binary_broadcasts_scalar_against_vector_per_component():
    x = ir.Var("x", FLOAT, ir.INPUT, "TEXCOORD0")
    xs = np.array([1, 2, 3], np.float32)  # three invocations: must not broadcast against the batch axis
    got = run(ir.Binary("*", f(1, 10), ir.Ref(x), FLOAT2), {"TEXCOORD0": (x, xs)})
    assert got.tolist() == [[1, 10], [2, 20], [3, 30]]
    got = run(ir.Binary("-", ir.Ref(x), f(1, 2, 3), FLOAT3), {"TEXCOORD0": (x, xs)})
    assert got.tolist() == [[0, -1, -2], [1, 0, -1], [2, 1, 0]]


def test_comparisons_and_logic_give_bool():
    got = run(ir.Binary("<", f(1, 5), f(3, 3), Type("bool", (2,))))
    assert got.tolist() == [[True, False]]
    got = run(ir.Binary("&&", const(BOOL, 1), ir.Unary("!", const(BOOL, 0), BOOL), BOOL))
    assert got.tolist() == [True]
    assert run(ir.Binary("==", f(2), f(2), BOOL)).tolist() == [True]


def test_int_division_truncates():
    got = run(ir.Binary("/", const(Type("int", (2,)), 7, -7), const(INT, 2), Type("int", (2,))))
    assert got.tolist() == [[3, -3]]


def test_unary_negation():
    assert run(ir.Unary("-", f(1, -2), FLOAT2)).tolist() == [[-1, 2]]


def test_select_per_component():
    cond = const(Type("bool", (3,)), 1, 0, 1)
    assert run(ir.Select(cond, f(1, 2, 3), f(7, 8, 9))).tolist() == [[1, 8, 3]]
    assert run(ir.Select(const(BOOL, 0), f(1, 2), f(7, 8))).tolist() == [[7, 8]]


INTRINSIC_CASES = [
    ("acos", FLOAT2, (f(1, 0.5),), [[0, math.pi / 3]]),
    ("asin", FLOAT2, (f(0, 0.5),), [[0, math.pi / 6]]),
    ("atan", FLOAT, (f(1),), [math.pi / 4]),
    ("atan2", FLOAT2, (f(1, -1), f(-1, 0)), [[3 * math.pi / 4, -math.pi / 2]]),  # atan2(y, x)
    ("sinh", FLOAT, (f(1),), [(math.e - 1 / math.e) / 2]),
    ("cosh", FLOAT, (f(1),), [(math.e + 1 / math.e) / 2]),
    ("tanh", FLOAT, (f(1),), [(math.e - 1 / math.e) / (math.e + 1 / math.e)]),
    ("trunc", FLOAT3, (f(-2.75, 2.75, -0.5),), [[-2, 2, 0]]),
    ("dot", FLOAT, (f(1, 2, 3), f(4, 5, 6)), [32.0]),
    ("cross", FLOAT3, (f(1, 0, 0), f(0, 1, 0)), [[0, 0, 1]]),
    ("normalize", FLOAT3, (f(3, 0, 4),), [[0.6, 0, 0.8]]),
    ("length", FLOAT, (f(3, 4),), [5.0]),
    ("distance", FLOAT, (f(1, 1), f(4, 5)), [5.0]),
    ("max", FLOAT3, (f(1, 5, 3), f(2)), [[2, 5, 3]]),
    ("min", FLOAT3, (f(1, 5, 3), f(2)), [[1, 2, 2]]),
    ("clamp", FLOAT3, (f(-1, 0.5, 2), f(0), f(1)), [[0, 0.5, 1]]),
    ("saturate", FLOAT4, (f(-0.5, 0.25, 1.5, 1),), [[0, 0.25, 1, 1]]),
    ("lerp", FLOAT2, (f(0, 10), f(4, 20), f(0.25)), [[1, 12.5]]),
    ("pow", FLOAT2, (f(2, 9), f(3, 0.5)), [[8, 3]]),
    ("exp", FLOAT, (f(1),), [math.e]),
    ("exp2", FLOAT, (f(3),), [8.0]),
    ("log", FLOAT, (f(math.e**2),), [2.0]),
    ("log2", FLOAT, (f(32),), [5.0]),
    ("sqrt", FLOAT, (f(16),), [4.0]),
    ("rsqrt", FLOAT, (f(16),), [0.25]),
    ("abs", FLOAT2, (f(-3, 2),), [[3, 2]]),
    # i - 2*dot(n,i)*n with i=(1,-1,0), n=(0,1,0): dot = -1, so (1,-1,0) + 2*(0,1,0) = (1,1,0)
    ("reflect", FLOAT3, (f(1, -1, 0), f(0, 1, 0)), [[1, 1, 0]]),
    ("sin", FLOAT, (f(math.pi / 2),), [1.0]),
    ("cos", FLOAT, (f(0),), [1.0]),
    ("tan", FLOAT, (f(math.pi / 4),), [1.0]),
    ("frac", FLOAT2, (f(1.25, -1.25),), [[0.25, 0.75]]),  # x - floor(x): -1.25 - (-2)
    ("floor", FLOAT2, (f(1.5, -1.5),), [[1, -2]]),
    ("ceil", FLOAT2, (f(1.5, -1.5),), [[2, -1]]),
    ("step", FLOAT3, (f(0.5), f(0.2, 0.5, 0.9)), [[0, 1, 1]]),  # x >= a
    # t = (x-0)/(2-0) = 0.25: 3t^2 - 2t^3 = 0.1875 - 0.03125
    ("smoothstep", FLOAT, (f(0), f(2), f(0.5)), [0.15625]),
    ("smoothstep", FLOAT2, (f(0), f(1), f(-1, 3)), [[0, 1]]),
    ("sign", FLOAT3, (f(-2, 0, 3),), [[-1, 0, 1]]),
    ("fmod", FLOAT2, (f(5.5, -5.5), f(2)), [[1.5, -1.5]]),  # sign of x
    ("any", BOOL, (f(0, 0, 1),), [True]),
    ("any", BOOL, (f(0, 0, 0),), [False]),
    ("all", BOOL, (f(1, 2, 0),), [False]),
    ("all", BOOL, (f(1, 2, 3),), [True]),
    ("mul", FLOAT2, (f(3), f(1, 2)), [[3, 6]]),
    ("mul", FLOAT, (f(1, 2), f(3, 4)), [11.0]),
]


@pytest.mark.parametrize("name,t,args,expected", INTRINSIC_CASES,
                         ids=[f"{c[0]}-{i}" for i, c in enumerate(INTRINSIC_CASES)])
def test_intrinsic_values(name, t, args, expected):
    got = run(call(name, t, *args))
    np.testing.assert_allclose(got.astype(np.float64), np.array(expected, dtype=np.float64), rtol=1e-6,
                               atol=1e-6)
    assert got.shape == np.array(expected).shape


def test_every_intrinsic_has_an_implementation():
    from ffpipe.back.numpy.intrinsics import INTRINSIC_IMPLS

    assert set(ir.INTRINSICS) - set(ir.DERIVATIVES) <= set(INTRINSIC_IMPLS)  # ddx/ddy need the quads
    tested = {c[0] for c in INTRINSIC_CASES} | {"transpose", *ir.DERIVATIVES}  # tests/front/test_fx_syntax.py
    assert set(ir.INTRINSICS) <= tested


def test_arithmetic_stays_float32():
    # 1/3 in float32 differs from float64; a float64 evaluation would not round-trip
    got = run(ir.Binary("/", f(1), f(3), FLOAT))
    assert got.dtype == np.float32 and got[0] == np.float32(1) / np.float32(3)


# ----------------------------------------------------------------- statements


def program(body, inputs=(), outputs=(), locals_=()):
    return ir.Program(ir.FRAGMENT, "t", inputs=list(inputs), outputs=list(outputs), locals=list(locals_),
                      body=body)


def test_masked_assign_writes_only_named_components():
    o = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    body = [ir.Assign(o, f(1, 2, 3, 4)), ir.Assign(o, f(9, 8), mask=(2, 0)), ir.Assign(o, f(7), mask=(3,))]
    res = evaluate(program(body, outputs=[o]), {}, {}, count=2)
    assert res.outputs["COLOR0"].tolist() == [[8, 2, 9, 7]] * 2


def test_masked_assign_does_not_alias_copied_variable():
    a = ir.Var("a", FLOAT2, ir.LOCAL)
    o1, o2 = ir.Var("o1", FLOAT2, ir.OUTPUT, "COLOR0"), ir.Var("o2", FLOAT2, ir.OUTPUT, "COLOR1")
    x = ir.Var("x", FLOAT2, ir.INPUT, "TEXCOORD0")
    body = [ir.Assign(a, ir.Ref(x)), ir.Assign(o1, ir.Ref(a)), ir.Assign(a, f(5), mask=(0,)),
            ir.Assign(o2, ir.Ref(a))]
    xs = np.array([[1, 2], [3, 4]], np.float32)
    res = evaluate(program(body, [x], [o1, o2], [a]), {"TEXCOORD0": xs}, {})
    assert res.outputs["COLOR0"].tolist() == [[1, 2], [3, 4]]
    assert res.outputs["COLOR1"].tolist() == [[5, 2], [5, 4]]


def test_if_else_runs_both_branches_under_masks():
    x = ir.Var("x", FLOAT, ir.INPUT, "TEXCOORD0")
    o = ir.Var("o", FLOAT2, ir.OUTPUT, "COLOR0")
    cond = ir.Binary(">", ir.Ref(x), f(0.5), BOOL)
    body = [ir.Assign(o, f(-1, -1)),
            ir.If(cond, [ir.Assign(o, f(1), mask=(0,))],
                  [ir.Assign(o, ir.Construct(FLOAT2, (ir.Ref(x), f(2))))])]
    res = evaluate(program(body, [x], [o]), {"TEXCOORD0": np.array([0.0, 1.0, 0.25], np.float32)}, {})
    assert res.outputs["COLOR0"].tolist() == [[0, 2], [1, -1], [0.25, 2]]


def test_nested_if_combines_masks():
    x = ir.Var("x", FLOAT, ir.INPUT, "TEXCOORD0")
    o = ir.Var("o", FLOAT, ir.OUTPUT, "COLOR0")
    gt = lambda v: ir.Binary(">", ir.Ref(x), f(v), BOOL)  # noqa: E731
    inner = ir.If(gt(2), [ir.Assign(o, f(3))], [ir.Assign(o, f(2))])
    body = [ir.If(gt(1), [inner], [ir.Assign(o, f(1))])]
    res = evaluate(program(body, [x], [o]), {"TEXCOORD0": np.array([0, 1.5, 5, 2], np.float32)}, {})
    assert res.outputs["COLOR0"].tolist() == [1, 2, 3, 2]


def test_uniform_branch_takes_one_side():
    o = ir.Var("o", FLOAT, ir.OUTPUT, "COLOR0")
    u = ir.Var("flag", BOOL, ir.UNIFORM)
    p = ir.Program(ir.FRAGMENT, "t", outputs=[o], uniforms=[u],
                   body=[ir.If(ir.Ref(u), [ir.Assign(o, f(1))], [ir.Assign(o, f(2))])])
    assert evaluate(p, {}, {"flag": np.array(True)}, count=3).outputs["COLOR0"].tolist() == [1, 1, 1]
    assert evaluate(p, {}, {"flag": np.array(False)}, count=3).outputs["COLOR0"].tolist() == [2, 2, 2]


def test_discard_marks_killed_only_where_condition_and_mask_hold():
    x = ir.Var("x", FLOAT, ir.INPUT, "TEXCOORD0")
    o = ir.Var("o", FLOAT, ir.OUTPUT, "COLOR0")
    body = [ir.Comment("alpha test"), ir.Assign(o, ir.Ref(x)),
            ir.Discard(ir.Binary("<", ir.Ref(x), f(0.1), BOOL)),
            ir.If(ir.Binary(">", ir.Ref(x), f(0.5), BOOL),
                  [ir.Discard(ir.Binary(">", ir.Ref(x), f(0.8), BOOL))])]
    res = evaluate(program(body, [x], [o]), {"TEXCOORD0": np.array([0.0, 0.3, 0.6, 0.9], np.float32)}, {})
    assert res.killed.tolist() == [True, False, False, True]


def test_no_discard_statement_means_killed_is_none():
    o = ir.Var("o", FLOAT, ir.OUTPUT, "COLOR0")
    assert evaluate(program([ir.Assign(o, f(1))], outputs=[o]), {}, {}).killed is None


def test_unwritten_outputs_are_zeros_of_full_count():
    o = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    res = evaluate(program([], outputs=[o]), {}, {}, count=3)
    assert res.outputs["COLOR0"].shape == (3, 4) and not res.outputs["COLOR0"].any()


def test_short_attribute_is_padded_like_a_vertex_fetch():
    p = ir.Var("p", FLOAT4, ir.INPUT, "POSITION0")
    got = run(ir.Ref(p), {"POSITION0": (p, np.array([[1, 2, 3]], np.float32))})
    assert got.tolist() == [[1, 2, 3, 1]]


def test_sample_calls_the_sampler_with_coords_and_mode():
    s = ir.Var("s0", Type("sampler"), ir.SAMPLER)
    uv = ir.Var("uv", FLOAT2, ir.INPUT, "TEXCOORD0")
    o = ir.Var("o", FLOAT4, ir.OUTPUT, "COLOR0")
    seen = []

    def sampler(coord, mode):
        seen.append((coord.copy(), mode))
        return np.concatenate([coord, np.ones_like(coord)], axis=1)

    p = ir.Program(ir.FRAGMENT, "t", inputs=[uv], outputs=[o], samplers=[s],
                   body=[ir.Assign(o, ir.Sample(s, ir.Ref(uv)))])
    coords = np.array([[0.1, 0.2], [0.3, 0.4]], np.float32)
    res = evaluate(p, {"TEXCOORD0": coords}, {}, {"s0": sampler})
    assert seen[0][1] == "plain" and seen[0][0].tolist() == coords.tolist()
    expected = np.array([[0.1, 0.2, 1, 1], [0.3, 0.4, 1, 1]], np.float32)
    np.testing.assert_array_equal(res.outputs["COLOR0"], expected)


def test_missing_uniform_is_a_usage_error_naming_it():
    o = ir.Var("o", FLOAT, ir.OUTPUT, "COLOR0")
    u = ir.Var("Gloss", FLOAT, ir.UNIFORM)
    p = ir.Program(ir.FRAGMENT, "t", outputs=[o], uniforms=[u], body=[ir.Assign(o, ir.Ref(u))])
    with pytest.raises(UsageError, match="Gloss"):
        evaluate(p, {}, {})
