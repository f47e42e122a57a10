"""Constant registers: `def` values and the VertexShaderConstant / PixelShaderConstant states of the pass
(numbers four per register, a vector parameter, a matrix parameter one register per column, an array
parameter element by element), what an earlier pass left on the device, and unset registers reading 0."""

from __future__ import annotations

import numpy as np
from asm_kit import assemble, lower, make_pass, run

from ffpipe.diagnostics import Diagnostics, Source
from ffpipe.ffp.read import PassStates
from ffpipe.ir.module import Effect, ParamRef, StateValue
from ffpipe.ir.nodes import VERTEX
from ffpipe.ir.types import FLOAT3, FLOAT4, FLOAT4X4, array, mat

VS = "vs_1_1\ndcl_position v0\nmov oPos, v0\n{body}\n"
M = tuple(float(v) for v in range(1, 17))  # M[row][col] = 4 row + col + 1


def oT0(body: str, **kwargs) -> list[float]:
    result = run(VS.format(body=body), VERTEX, **kwargs)
    return result.outputs["TEXCOORD0"][0].tolist()


def test_a_number_list_fills_four_components_per_register():
    states = {"VertexShaderConstant[3]": (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)}
    assert oT0("mov oT0, c3", states=states) == [1, 2, 3, 4]
    assert oT0("mov oT0, c4", states=states) == [5, 6, 0, 0]  # the second register, padded with 0


def test_a_matrix_parameter_fills_one_register_per_column():
    # c0 = column 0 of M = (M00, M10, M20, M30) = (1, 5, 9, 13); c2 = column 2 = (3, 7, 11, 15)
    params = {"M": (FLOAT4X4, M)}
    states = {"VertexShaderConstant4[0]": ParamRef("M")}
    assert oT0("mov oT0, c0", states=states, params=params) == [1, 5, 9, 13]
    assert oT0("mov oT0, c2", states=states, params=params) == [3, 7, 11, 15]


def test_m4x4_with_a_matrix_parameter_is_the_row_vector_product():
    # v0 = (1, 0, 2, 1): (v M)_j = M0j + 2 M2j + M3j = (1 + 18 + 13, 2 + 20 + 14, 3 + 22 + 15, 4 + 24 + 16)
    text = "vs_1_1\ndcl_position v0\nm4x4 oPos, v0, c0\n"
    result = run(text, VERTEX, inputs={"POSITION0": (1, 0, 2, 1)}, states={"VertexShaderConstant4[0]": ParamRef("M")},
                 params={"M": (FLOAT4X4, M)})
    assert result.outputs["POSITION0"][0].tolist() == [32, 36, 40, 44]


def test_a_float4x3_parameter_fills_three_registers():
    # 4 rows of 3: column 1 = (M01, M11, M21, M31) = (2, 5, 8, 11) for values 1..12 row by row
    params = {"B": (mat(4, 3), tuple(float(v) for v in range(1, 13)))}
    assert oT0("mov oT0, c1", states={"VertexShaderConstant[0]": ParamRef("B")}, params=params) == [2, 5, 8, 11]


def test_a_vector_parameter_is_padded_with_zero():
    params = {"L": (FLOAT3, (0.5, 0.25, 1.0))}
    assert oT0("mov oT0, c7", states={"VertexShaderConstant[7]": ParamRef("L")}, params=params) == [0.5, 0.25, 1, 0]


def test_an_array_parameter_fills_one_register_per_element():
    params = {"Lights": (array(FLOAT4, 3), tuple(float(v) for v in range(12)))}
    states = {"VertexShaderConstant[16]": ParamRef("Lights")}
    assert oT0("mov oT0, c18", states=states, params=params) == [8, 9, 10, 11]


def test_def_wins_over_the_state():
    states = {"VertexShaderConstant[5]": (9.0, 9.0, 9.0, 9.0)}
    assert oT0("def c5, 1, 2, 3, 4\nmov oT0, c5", states=states) == [1, 2, 3, 4]


def test_pixel_constants_come_from_pixel_shader_constant_states():
    result = run("ps_2_0\nmov oC0, c1\n", states={"PixelShaderConstant[1]": (0.25, 0.5, 0.75, 1.0),
                                                  "VertexShaderConstant[1]": (9.0, 9.0, 9.0, 9.0)})
    assert result.outputs["COLOR0"][0].tolist() == [0.25, 0.5, 0.75, 1]


def test_an_unset_register_reads_zero_with_a_warning():
    diags = Diagnostics()
    assert oT0("mov oT0, c9", diagnostics=diags) == [0, 0, 0, 0]
    assert any("c9 is read but neither a def nor VertexShaderConstant[9] sets it; it reads 0" in w
               for w in diags.warnings)


def test_a_register_set_on_the_device_by_an_earlier_pass_counts():
    class Device:
        def get(self, name, index=None):
            return StateValue((1.0, 2.0, 3.0, 4.0)) if (name, index) == ("VertexShaderConstantF", 2) else None

    shader = assemble(VS.format(body="mov oT0, c2"), VERTEX)
    constants: dict = {}
    program = shader.program_for(PassStates(Effect(Source("t.fx", "")), make_pass(None), Diagnostics(), Device()),
                                 constants)
    assert constants == {"vs_c2": (1.0, 2.0, 3.0, 4.0)}
    assert [u.name for u in program.uniforms] == ["vs_c2"]


def test_relative_addressing_reads_state_fed_registers():
    # a0.x = 2 (mova of 2.2 rounds), c[a0.x + 1] = c3, set by the list from c2 on
    body = "def c0, 2.2, 0, 0, 0\nmova a0.x, c0.x\nmov oT0, c[a0.x + 1]"
    text = "vs_2_0\ndcl_position v0\nmov oPos, v0\n" + body + "\n"
    result = run(text, VERTEX, states={"VertexShaderConstant[2]": (5.0, 5.0, 5.0, 5.0, 7.0, 7.0, 7.0, 7.0)})
    assert result.outputs["TEXCOORD0"][0].tolist() == [7, 7, 7, 7]
    program, _, _ = lower(text, VERTEX, states={"VertexShaderConstant[2]": (5.0,) * 8})
    (array_var,) = [v for v in program.locals if v.type.is_array]
    assert array_var.type.length == 4  # c0 .. c3
    np.testing.assert_array_equal(array_var.type.value_shape, (4, 4))
