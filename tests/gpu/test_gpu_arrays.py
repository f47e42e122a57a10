"""Uniform arrays through the GPU: upload (the driver may drop unread trailing elements), run-time indices
clamped, an array of matrices keeping the matrix convention; the interpreter gives the same bytes."""

from __future__ import annotations

import numpy as np
from gpu_kit import byte, fragment_input, fragment_program, frame, geometry, make_pass, quad, uniform

from ffpipe.ir.nodes import ArrayIndex, Binary, Call, Const, Construct, Convert, Index, Ref, Swizzle
from ffpipe.ir.types import FLOAT, FLOAT2, FLOAT3, FLOAT4, INT, array, mat
from ffpipe.raster import InterpBackend

# C[k] = (0.2k, 0.3, 0.8 - 0.2k, 1); M[1] translates by (0.1, 0.2, 0); M[0] and M[2] would add 0.5 or more.
C_VALUE = np.array([[0.2 * k, 0.3, 0.8 - 0.2 * k, 1.0] for k in range(4)], np.float32)
M_VALUE = np.zeros((3, 4, 3), np.float32)
M_VALUE[0, 3] = (0.5, 0.5, 0.5)
M_VALUE[1, 3] = (0.1, 0.2, 0.0)
M_VALUE[2, 3] = (0.6, 0.6, 0.6)


def array_frame():
    c, m = uniform("C", array(FLOAT4, 4)), uniform("M", array(mat(4, 3), 3))
    uv = fragment_input("TEXCOORD0", FLOAT2)
    # index = int(u * 6) - 1 over six pixels: -1, 0, 1, 2, 3, 4, read as C[0], C[0], C[1], C[2], C[3], C[3]
    k = Binary("-", Convert(Binary("*", Index(Ref(uv), 0, FLOAT), Const(FLOAT, (6.0,)), FLOAT), INT),
               Const(INT, (1.0,)), INT)
    shift = Call("mul", (Const(FLOAT4, (0.0, 0.0, 0.0, 1.0)), ArrayIndex(m, Const(INT, (1.0,)))), FLOAT3)
    color = Binary("+", ArrayIndex(c, k), Construct(FLOAT4, (shift, Const(FLOAT, (0.0,)))), FLOAT4)
    p = make_pass(fragment_program(color, inputs=[uv], uniforms=[c, m]), {"TEXCOORD0": FLOAT2})
    geom = geometry(quad(uv=((0.0, 0.0), (1.0, 1.0))))
    return frame(p, (6, 1), geom, uniforms={"C": C_VALUE, "M": M_VALUE})


def expected() -> np.ndarray:
    rows = [C_VALUE[k] + (0.1, 0.2, 0.0, 0.0) for k in (0, 0, 1, 2, 3, 3)]
    return np.array([[[byte(x) for x in row] for row in rows]], np.uint8)


def test_uniform_arrays_upload_and_index_on_the_gpu(gpu):
    got = gpu.render(array_frame())
    assert np.abs(got.astype(int) - expected()).max() <= 1, got


def test_the_interpreter_reads_the_same_elements():
    got = InterpBackend().render(array_frame())
    assert np.abs(got.astype(int) - expected()).max() <= 1, got


def test_swizzled_row_of_a_matrix_element():
    # M[1][3].xy is (0.1, 0.2): the element's row 3, as HLSL indexes a float4x3 row
    m = uniform("M", array(mat(4, 3), 3))
    row = Swizzle(Index(ArrayIndex(m, Const(INT, (1.0,))), 3, FLOAT3), (0, 1), FLOAT2)
    p = make_pass(fragment_program(Construct(FLOAT4, (row, Const(FLOAT2, (0.0, 1.0)))), uniforms=[m]))
    got = InterpBackend().render(frame(p, (1, 1), uniforms={"M": M_VALUE}))
    assert got[0, 0].tolist() == [byte(0.1), byte(0.2), 0, 255]
