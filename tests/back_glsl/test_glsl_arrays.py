"""Arrays in GLSL: uniform and local declarations, element reads and writes with clamped indices."""

from __future__ import annotations

import pytest
from glsl_kit import const, fragment, input_, local, output, passthrough_vertex, printed, ref, uniform, vertex

from ffpipe.back.glsl import TARGETS, emit_pass, emit_program, glslang_validate
from ffpipe.ir.module import Pass
from ffpipe.ir.nodes import ArrayIndex, Assign, Call, Const, Convert, Index, Swizzle
from ffpipe.ir.types import FLOAT, FLOAT2, FLOAT3, FLOAT4, INT, array, mat
from tests.environment import require_glslang

C = uniform("C", array(FLOAT4, 4))
BONES = uniform("Bones", array(mat(4, 3), 3))
I = uniform("i", INT)


def at(var, index) -> ArrayIndex:
    return ArrayIndex(var, Const(INT, (float(index),)) if isinstance(index, int) else index)


def test_uniform_arrays_are_declared_with_their_length_after_the_name():
    color = output("COLOR0", FLOAT4, "color")
    source = emit_program(fragment([Assign(color, at(C, ref(I)))], color, uniforms=[C, I])).source
    assert "uniform vec4 u_C[4];  // C" in source.splitlines()


def test_an_array_of_matrices_keeps_the_matrix_convention_per_element():
    # HLSL float4x3 is GLSL mat4x3 (columns are HLSL rows), so mul(v, Bones[1]) is Bones[1] * v.
    v = uniform("v", FLOAT4)
    source = emit_program(fragment([], uniforms=[BONES, v])).source
    assert "u_Bones" not in source  # declared only when read
    text = printed(Call("mul", (ref(v), at(BONES, 1)), FLOAT3), uniforms=[BONES, v])
    assert text == "u_Bones[1] * u_v"
    probe = local("probe", FLOAT3)
    body = [Assign(probe, Call("mul", (ref(v), at(BONES, 1)), FLOAT3))]
    assert "uniform mat4x3 u_Bones[3];  // Bones" in emit_program(fragment(body, uniforms=[BONES, v],
                                                                            locals_=[probe])).source


@pytest.mark.parametrize(("index", "subscript"), [(2, "[2]"), (7, "[3]"), (-1, "[0]")])
def test_a_constant_index_is_clamped_when_printed(index, subscript):
    assert printed(at(C, index), uniforms=[C]) == "u_C" + subscript


def test_a_run_time_index_is_clamped_in_the_shader():
    uv = input_("TEXCOORD0", FLOAT2)
    index = Convert(Index(ref(uv), 0, FLOAT), INT)
    assert printed(at(C, index), uniforms=[C], inputs=[uv]) == "u_C[clamp(int(v_TEXCOORD0.x), 0, 3)]"
    row = Index(at(BONES, ref(I)), 2, FLOAT3)
    assert printed(row, uniforms=[BONES, I]) == "u_Bones[clamp(u_i, 0, 2)][2]"


def test_local_arrays_start_at_zero_and_take_element_writes():
    a = local("a", array(FLOAT2, 2))
    color = output("COLOR0", FLOAT4, "color")
    body = [
        Assign(a, const(0.25, 0.5), index=Const(INT, (1.0,))),
        Assign(a, const(1.0), mask=(0,), index=ref(I)),
        Assign(color, Swizzle(at(a, ref(I)), (0, 1, 1, 1), FLOAT4)),
    ]
    lines = [line.strip() for line in emit_program(fragment(body, color, uniforms=[I], locals_=[a])).source
             .splitlines()]
    assert "vec2 l_a[2] = vec2[2](vec2(0.0), vec2(0.0));" in lines
    assert "l_a[1] = vec2(0.25, 0.5);" in lines
    assert "l_a[clamp(u_i, 0, 1)].x = 1.0;" in lines
    assert "f_COLOR0 = l_a[clamp(u_i, 0, 1)].xyyy;" in lines


def array_pass() -> Pass:
    """Arrays in both stages: a skinning-style vertex read and a palette lookup in the fragment shader."""
    pos, uv = input_("POSITION0", FLOAT4), input_("TEXCOORD0", FLOAT2)
    o_pos, o_uv = output("POSITION0", FLOAT4), output("TEXCOORD0", FLOAT2)
    bone = Convert(Index(ref(uv), 1, FLOAT), INT)
    skinned = Call("mul", (ref(pos), at(BONES, bone)), FLOAT3)
    vs = vertex([Assign(o_pos, ref(pos)), Assign(o_pos, skinned, mask=(0, 1, 2)), Assign(o_uv, ref(uv))],
                [o_pos, o_uv], inputs=[pos, uv], uniforms=[BONES])
    f_uv = input_("TEXCOORD0", FLOAT2)
    tmp = local("tmp", array(FLOAT4, 3))
    color = output("COLOR0", FLOAT4, "color")
    k = Convert(Index(ref(f_uv), 0, FLOAT), INT)
    fs = fragment([Assign(tmp, at(C, k), index=k), Assign(color, at(tmp, k))], color, inputs=[f_uv],
                  uniforms=[C], locals_=[tmp])
    return Pass("Arrays", vertex=vs, fragment=fs)


@pytest.mark.parametrize("target", list(TARGETS))
def test_array_programs_compile_under_glslang(target):
    require_glslang()
    glsl = emit_pass(array_pass(), target)
    assert glslang_validate(glsl.vertex, "vertex") is None, glsl.vertex
    assert glslang_validate(glsl.fragment, "fragment") is None, glsl.fragment


def test_passthrough_kit_still_links_with_arrays():
    # The array uniform is one interface entry, by the IR name the binder fills.
    color = output("COLOR0", FLOAT4, "color")
    glsl = emit_pass(Pass("P", vertex=passthrough_vertex({"POSITION0": FLOAT4}),
                          fragment=fragment([Assign(color, at(C, 3))], color, uniforms=[C])))
    assert {name: var.name for name, var in glsl.uniforms.items()} == {"u_C": "C"}
