"""The bounded evaluator: the bound of each IR operation, worked by hand from its inputs' bounds.

Notation: x +- e is a value with bound e; ULP = 2**-23. Each operation's rounding allowance is the table
bounds.ROUNDING (e.g. '+' adds 2 ULP of |result| and 2 ULP of |a| + |b|, '*' adds 2 ULP of |result|).
"""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe.back.numpy import evaluate
from ffpipe.back.numpy.bounds import NO_LABEL, Bounded, compile_bounded, evaluate_bounded
from ffpipe.diagnostics import Source, Span
from ffpipe.ir import nodes as ir
from ffpipe.ir.types import BOOL, FLOAT, FLOAT2, FLOAT3, FLOAT4, Type

ULP = 2.0 ** -23
SOURCE = Source("t.fx", "line1\nline2\nline3\n")


def bounded(values, errors, src=7):
    v = np.asarray(values, np.float32)
    return Bounded(v, np.asarray(errors, np.float32), np.full(v.shape, src, np.int32),
                   np.full(v.shape, NO_LABEL, np.int32), np.ones(v.shape, np.float32))


def run(make_value, inputs: dict[str, tuple[Type, Bounded]], out_type=FLOAT, comment="stage 1: ColorOp = X",
        extra=()):
    """Evaluate `o = make_value(refs...)` in a one-statement program; returns (output, labels, plain value)."""
    vars_ = {sem: ir.Var(sem.lower(), t, ir.INPUT, sem) for sem, (t, _) in inputs.items()}
    out = ir.Var("o", out_type, ir.OUTPUT, "COLOR0")
    body = [ir.Comment(comment), *extra,
            ir.Assign(out, make_value(*(ir.Ref(v) for v in vars_.values())), span=Span(SOURCE, 2, 1))]
    prog = ir.Program(ir.FRAGMENT, "p", inputs=list(vars_.values()), outputs=[out], body=body)
    compiled = compile_bounded(prog)
    res = evaluate_bounded(compiled, {sem: b for sem, (_, b) in inputs.items()}, {})
    plain = evaluate(prog, {sem: b.v for sem, (_, b) in inputs.items()}, {})
    return res.outputs["COLOR0"], compiled.labels.texts, plain.outputs["COLOR0"]


def k(t, *values):
    return ir.Const(t, tuple(float(x) for x in values))


def call(name, *args, t=FLOAT):
    return ir.Call(name, tuple(args), t)


def test_times_four_multiplies_the_bound_by_four_and_names_the_multiplier():
    # 0.1 +- 0.01, times 4: 0.4 +- 0.04, plus 2 ULP of 0.4 for the product's rounding.
    out, labels, plain = run(lambda x: ir.Binary("*", x, k(FLOAT, 4), FLOAT),
                             {"TEXCOORD0": (FLOAT, bounded([0.1], [0.01]))})
    assert out.v.tolist() == plain.tolist()  # the value is the reference, bit for bit
    assert out.e[0] == pytest.approx(0.04 + 2 * ULP * 0.4, rel=1e-6)
    assert out.src[0] == 7  # the error came in with the input
    assert labels[out.amp[0]] == "stage 1: ColorOp = X (t.fx:2)"
    assert out.gain[0] == pytest.approx(4.0, rel=1e-5)


def test_saturate_cuts_the_bound():
    # 0.3 +- 0.06, times 4 = 1.2 +- 0.24; saturate: the upper side stays 1, the lower 0.96: bound 0.04.
    # 0.1 +- 0.01 the same way: 0.4 +- 0.04 is not clamped at all.
    out, _, _ = run(lambda x: call("saturate", ir.Binary("*", x, k(FLOAT, 4), FLOAT)),
                    {"TEXCOORD0": (FLOAT, bounded([0.3, 0.1, 0.5], [0.06, 0.01, 0.0]))})
    assert out.v.tolist() == pytest.approx([1.0, 0.4, 1.0])
    assert out.e[0] == pytest.approx(0.04, abs=1e-6)
    assert out.e[1] == pytest.approx(0.04, abs=1e-6)
    assert out.e[2] == 0.0  # 2.0 exactly, clamped to 1: the rounding allowance is clamped away too


def test_sum_adds_bounds_and_the_fused_multiply_allowance():
    # (1 +- 0.5) + (2 +- 0.25) = 3 +- 0.75, plus 2 ULP of |3| and 2 ULP of |1| + |2| = 12 ULP.
    out, _, _ = run(lambda a, b: ir.Binary("+", a, b, FLOAT),
                    {"TEXCOORD0": (FLOAT, bounded([1.0], [0.5])), "TEXCOORD1": (FLOAT, bounded([2.0], [0.25], 9))})
    assert out.e[0] == pytest.approx(0.75 + 12 * ULP, rel=1e-6)
    assert out.src[0] == 7  # the larger of the two contributions (0.5 against 0.25)


def test_quotient_bound_at_the_corners():
    # (1 +- 0.1) / (2 +- 0.1): corners 1.1/1.9 = 0.578947 and 0.9/2.1 = 0.428571 around 0.5; the larger
    # distance is 0.078947, plus 4 ULP of 0.5 for a reciprocal-based division.
    out, _, _ = run(lambda a, b: ir.Binary("/", a, b, FLOAT),
                    {"TEXCOORD0": (FLOAT, bounded([1.0], [0.1])), "TEXCOORD1": (FLOAT, bounded([2.0], [0.1]))})
    assert out.e[0] == pytest.approx(1.1 / 1.9 - 0.5 + 4 * ULP * 0.5, rel=1e-5)


def test_comparison_near_its_threshold_is_ambiguous_and_select_covers_both_sides():
    # 0.5 +- 0.01 < 0.505 can go either way; 0.5 +- 0.01 < 0.52 cannot.
    cond = lambda x, t: ir.Binary("<", x, k(FLOAT, t), BOOL)  # noqa: E731
    near, _, _ = run(lambda x: cond(x, 0.505), {"TEXCOORD0": (FLOAT, bounded([0.5], [0.01]))}, BOOL)
    far, _, _ = run(lambda x: cond(x, 0.52), {"TEXCOORD0": (FLOAT, bounded([0.5], [0.01]))}, BOOL)
    assert (bool(near.v[0]), near.e[0]) == (True, 1.0)
    assert (bool(far.v[0]), far.e[0]) == (True, 0.0)
    # x < 0.505 ? 1 : 0 is 1, and may be 0: bound |0 - 1| = 1, credited to the selecting statement.
    out, labels, _ = run(lambda x: ir.Select(cond(x, 0.505), k(FLOAT, 1), k(FLOAT, 0)),
                         {"TEXCOORD0": (FLOAT, bounded([0.5], [0.01]))})
    assert (out.v[0], out.e[0]) == (1.0, 1.0)
    assert labels[out.src[0]] == "stage 1: ColorOp = X (t.fx:2)"


def test_floor_and_frac_on_a_step():
    # floor(2.999 +- 0.01): 2 or 3, bound 1. frac(0.999 +- 0.01) may wrap to 0.009: the bound is the period, 1.
    fl, _, _ = run(lambda x: call("floor", x), {"TEXCOORD0": (FLOAT, bounded([2.999, 2.5], [0.01, 0.01]))})
    assert fl.e.tolist() == [1.0, 0.0]
    fr, _, _ = run(lambda x: call("frac", x), {"TEXCOORD0": (FLOAT, bounded([0.999, 0.5], [0.01, 0.01]))})
    assert fr.e[0] == pytest.approx(1.0 + 2 * ULP * 0.999, rel=1e-6)
    assert fr.e[1] == pytest.approx(0.01 + 2 * ULP * 0.5, rel=1e-5)  # slope 1, plus 2 ULP of |x|


def test_min_max_clamp_and_lerp():
    # max(0.2 +- 0.1, 0.25): corners max(0.1, 0.25) = 0.25 and max(0.3, 0.25) = 0.3: bound 0.05.
    mx, _, _ = run(lambda x: call("max", x, k(FLOAT, 0.25)), {"TEXCOORD0": (FLOAT, bounded([0.2], [0.1]))})
    assert mx.e[0] == pytest.approx(0.05, abs=1e-7)
    # lerp(0, 1, 0.25 +- 0.01) = 0.25 +- 0.01 (slope b - a = 1), plus 2 ULP of 0.25 and of 0 + 1 + 0.25.
    lp, _, _ = run(lambda t: call("lerp", k(FLOAT, 0), k(FLOAT, 1), t), {"TEXCOORD0": (FLOAT, bounded([0.25], [0.01]))})
    assert lp.e[0] == pytest.approx(0.01 + 2 * ULP * (0.25 + 1.25), rel=1e-5)


def test_sin_has_slope_one():
    # |d sin / dx| <= 1: sin(1 +- 0.01) has bound 0.01, plus 2**-20 of |x| and 2**-20 absolute.
    out, _, _ = run(lambda x: call("sin", x), {"TEXCOORD0": (FLOAT, bounded([1.0], [0.01]))})
    assert out.e[0] == pytest.approx(0.01 + 2 * 2.0 ** -20, rel=1e-5)


def test_dot_and_normalize():
    # dot((1, 2, 3) +- (0.1, 0, 0), (4, 5, 6)) = 32 +- 0.1 * 4, plus 2 ULP * 3 terms * (4 + 10 + 18).
    a = bounded([[1, 2, 3]], [[0.1, 0, 0]])
    out, _, _ = run(lambda x: call("dot", x, k(FLOAT3, 4, 5, 6)), {"TEXCOORD0": (FLOAT3, a)})
    assert out.v[0] == 32.0
    assert out.e[0] == pytest.approx(0.4 + 6 * ULP * 32, rel=1e-6)
    # normalize((3, 4) +- (0.1, 0.1)): |e| = 0.141421, |v| = 5: each component within 2 |e| / (5 - |e|)
    # = 0.282843 / 4.858579 = 0.0582151, plus 4 ULP of the component.
    n, _, _ = run(lambda x: call("normalize", x, t=FLOAT2), {"TEXCOORD0": (FLOAT2, bounded([[3, 4]], [[0.1, 0.1]]))},
                  FLOAT2)
    assert n.v[0].tolist() == pytest.approx([0.6, 0.8])
    assert n.e[0].tolist() == pytest.approx([0.0582151 + 4 * ULP * 0.6, 0.0582151 + 4 * ULP * 0.8], rel=1e-5)


def test_swizzle_and_construct_carry_bounds_per_component():
    x = bounded([[0.1, 0.2]], [[0.01, 0.02]])
    out, _, _ = run(lambda v: ir.Construct(FLOAT4, (ir.Swizzle(v, (1, 0), FLOAT2), k(FLOAT2, 0, 1))),
                    {"TEXCOORD0": (FLOAT2, x)}, FLOAT4)
    assert out.e[0].tolist() == pytest.approx([0.02, 0.01, 0.0, 0.0])
    assert out.src[0].tolist() == [7, 7, NO_LABEL, NO_LABEL]


def test_if_on_an_ambiguous_condition_covers_both_branches():
    # if (x < 0.505) o = 0.25; else o = 0.75; with x = 0.5 +- 0.01: o = 0.25, and may be 0.75: bound 0.5.
    x = ir.Var("x", FLOAT, ir.INPUT, "TEXCOORD0")
    o = ir.Var("o", FLOAT, ir.OUTPUT, "COLOR0")
    body = [ir.If(ir.Binary("<", ir.Ref(x), k(FLOAT, 0.505), BOOL), [ir.Assign(o, k(FLOAT, 0.25))],
                  [ir.Assign(o, k(FLOAT, 0.75))])]
    prog = ir.Program(ir.FRAGMENT, "p", inputs=[x], outputs=[o], body=body)
    res = evaluate_bounded(compile_bounded(prog), {"TEXCOORD0": bounded([0.5, 0.5, 0.6], [0.01, 0.0, 0.01])}, {})
    assert res.outputs["COLOR0"].v.tolist() == [0.25, 0.25, 0.75]
    assert res.outputs["COLOR0"].e.tolist() == [0.5, 0.0, 0.0]


def test_discard_on_its_threshold_is_ambiguous():
    x = ir.Var("x", FLOAT, ir.INPUT, "TEXCOORD0")
    o = ir.Var("o", FLOAT, ir.OUTPUT, "COLOR0")
    prog = ir.Program(ir.FRAGMENT, "p", inputs=[x], outputs=[o],
                      body=[ir.Discard(ir.Binary("<", ir.Ref(x), k(FLOAT, 0.5), BOOL))])
    res = evaluate_bounded(compile_bounded(prog), {"TEXCOORD0": bounded([0.495, 0.3, 0.7], [0.01, 0.01, 0.01])}, {})
    assert res.killed.tolist() == [True, True, False]
    assert res.kill_ambiguous.tolist() == [True, False, False]
