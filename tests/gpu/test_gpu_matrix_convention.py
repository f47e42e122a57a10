"""The matrix layout convention, checked numerically: HLSL row-major values uploaded unchanged, printed
with mul reversed, must give what NumPy computes from the HLSL definitions."""

from __future__ import annotations

import numpy as np
import pytest
from gpu_kit import const, fragment_program, frame, make_pass, uniform

from ffpipe.ir.nodes import Call, Const, Construct, Convert, Index, Ref, Swizzle
from ffpipe.ir.types import FLOAT2, FLOAT3, FLOAT4, FLOAT4X4, mat

RNG = np.random.default_rng(7)
M = RNG.uniform(0.0, 0.25, (4, 4)).astype(np.float32)  # results of v @ M stay in [0, 1]
A = RNG.uniform(0.0, 0.5, (4, 4)).astype(np.float32)
B = RNG.uniform(0.0, 0.5, (4, 4)).astype(np.float32)
M43 = RNG.uniform(0.0, 0.3, (4, 3)).astype(np.float32)  # float4x3: 4 rows of 3
V = RNG.uniform(0.0, 1.0, 4).astype(np.float32)
VALUES = {"M": M, "A": A, "B": B, "M43": M43, "V": V}

m, a, b, m43, v = (uniform("M", FLOAT4X4), uniform("A", FLOAT4X4), uniform("B", FLOAT4X4),
                   uniform("M43", mat(4, 3)), uniform("V", FLOAT4))
UNIFORMS = [m, a, b, m43, v]


def rgba(expr3_or_4) -> Construct:
    """A float3 result padded with alpha 1, or a float4 unchanged."""
    if expr3_or_4.type == FLOAT4:
        return expr3_or_4
    return Construct(FLOAT4, (expr3_or_4, const(1.0)))


V3 = Swizzle(Ref(v), (0, 1, 2), FLOAT3)
CASES = {
    # name: (IR expression, HLSL meaning in NumPy, the value if the layout were transposed by mistake)
    "mul(v, M)": (Call("mul", (Ref(v), Ref(m)), FLOAT4), V @ M, M @ V),
    "mul(M, v)": (Call("mul", (Ref(m), Ref(v)), FLOAT4), M @ V, V @ M),
    "mul(A, B)[1]": (Index(Call("mul", (Ref(a), Ref(b)), FLOAT4X4), 1, FLOAT4), (A @ B)[1], (B @ A)[1]),
    "M[2]": (Index(Ref(m), 2, FLOAT4), M[2], M[:, 2]),
    "mul(v.xyz, (float3x3)M)": (Call("mul", (V3, Convert(Ref(m), mat(3, 3))), FLOAT3),
                                np.append(V[:3] @ M[:3, :3], 1), np.append(M[:3, :3] @ V[:3], 1)),
    "mul(v, M43)": (Call("mul", (Ref(v), Ref(m43)), FLOAT3), np.append(V @ M43, 1), None),
    "mul(M43, v.xyz)": (Call("mul", (Ref(m43), V3), FLOAT4), M43 @ V[:3], None),
    "transpose(M)[1]": (Index(Call("transpose", (Ref(m),), FLOAT4X4), 1, FLOAT4), M.T[1], M[1]),
    "(float4x3)M [3]": (Index(Convert(Ref(m), mat(4, 3)), 3, FLOAT3), np.append(M[3, :3], 1),
                        np.append(M[:3, 3], 1)),
    "float2x2(0.1, 0.2, 0.3, 0.4)[1]": (
        Index(Construct(mat(2, 2), tuple(const(x) for x in (0.1, 0.2, 0.3, 0.4))), 1, FLOAT2),
        np.array([0.3, 0.4, 0.0, 1.0]), np.array([0.2, 0.4, 0.0, 1.0])),
    "const float2x2 [0]": (Index(Const(mat(2, 2), (0.9, 0.1, 0.5, 0.7)), 0, FLOAT2),
                           np.array([0.9, 0.1, 0.0, 1.0]), np.array([0.9, 0.5, 0.0, 1.0])),
}


def render(gpu, expr) -> np.ndarray:
    if expr.type == FLOAT2:
        expr = Construct(FLOAT4, (expr, const(0.0, 1.0)))
    p = make_pass(fragment_program(rgba(expr), uniforms=UNIFORMS))
    return gpu.render(frame(p, (1, 1), uniforms=VALUES))[0, 0].astype(np.float64)


@pytest.mark.parametrize("name", list(CASES))
def test_hlsl_matrix_semantics_survive_the_translation(gpu, name):
    expr, expected, transposed = CASES[name]
    got = render(gpu, expr)
    expected = np.asarray(expected, np.float64) * 255.0
    assert np.abs(got - expected).max() <= 1.0, (got, expected)
    if transposed is not None:  # the check is able to tell the two layouts apart
        assert np.abs(np.asarray(transposed, np.float64) * 255.0 - expected).max() > 4.0
