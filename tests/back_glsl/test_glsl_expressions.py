"""How each IR expression node prints as GLSL (key lines, snapshot style)."""

from __future__ import annotations

import math

import pytest
from glsl_kit import call, const, input_, printed, ref, sampler, uniform

from ffpipe.diagnostics import FfpipeError
from ffpipe.ir.nodes import (
    INTRINSICS,
    Binary,
    Const,
    Construct,
    Convert,
    Index,
    Sample,
    Select,
    Swizzle,
    Unary,
)
from ffpipe.ir.types import BOOL, FLOAT, FLOAT2, FLOAT3, FLOAT4, FLOAT4X4, INT, Type, mat, vec

S = uniform("s", FLOAT)
T = uniform("t", FLOAT)
V3 = uniform("v3", FLOAT3)
W3 = uniform("w3", FLOAT3)
V4 = uniform("v4", FLOAT4)
M4 = uniform("M", FLOAT4X4)
N4 = uniform("N", FLOAT4X4)
M43 = uniform("M43", mat(4, 3))
B = uniform("b", BOOL)
BV3 = uniform("bv3", Type("bool", (3,)))
I = uniform("i", INT)
IV3 = uniform("iv3", Type("int", (3,)))
ALL = [S, T, V3, W3, V4, M4, N4, M43, B, BV3, I, IV3]


def p(expr) -> str:
    return printed(expr, uniforms=ALL)


# -- Const


@pytest.mark.parametrize(("const_", "text"), [
    (Const(FLOAT, (0.25,)), "0.25"),
    (Const(FLOAT, (-1.5,)), "-1.5"),  # at statement level; parenthesised as an operand
    (Const(FLOAT, (0.1,)), "0.1"),  # the shortest text that reads back as float32(0.1)
    (Const(FLOAT, (3.0,)), "3.0"),
    (Const(FLOAT, (1e-10,)), "1.0e-10"),
    (Const(FLOAT, (math.inf,)), "uintBitsToFloat(0x7f800000u)"),
    (Const(FLOAT3, (1.0, 2.0, 0.5)), "vec3(1.0, 2.0, 0.5)"),
    (Const(FLOAT4, (0.0, 0.0, 0.0, 0.0)), "vec4(0.0)"),
    (Const(Type("int", (2,)), (1.0, -2.0)), "ivec2(1, (-2))"),
    (Const(BOOL, (1.0,)), "true"),
    (Const(mat(2, 2), (1.0, 2.0, 3.0, 4.0)), "mat2(1.0, 2.0, 3.0, 4.0)"),  # HLSL rows = GLSL columns
    (Const(mat(2, 3), (1.0, 2.0, 3.0, 4.0, 5.0, 6.0)), "mat2x3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0)"),
])
def test_constants_print_as_glsl_literals(const_, text):
    assert p(const_) == text


def test_negative_operands_keep_their_parentheses():
    assert p(Binary("-", ref(S), Const(FLOAT, (-1.5,)), FLOAT)) == "u_s - (-1.5)"
    assert p(Binary("*", Unary("-", ref(S), FLOAT), ref(T), FLOAT)) == "(-u_s) * u_t"


def test_float_literals_read_back_as_the_same_float32():
    import numpy as np

    from ffpipe.back.glsl.expressions import float_literal

    for value in (1 / 3, 0.7, 123456.789, 1e-7, 3.4e38, 255.0 / 256.0):
        text = float_literal(value).strip("()")
        assert np.float32(float(text)) == np.float32(value), text


# -- Ref, Swizzle, Index


def test_references_use_role_prefixed_names():
    tc = input_("TEXCOORD0", FLOAT2)
    assert printed(ref(tc), inputs=[tc]) == "v_TEXCOORD0"
    assert p(ref(V3)) == "u_v3"


def test_swizzle_of_a_vector_uses_xyzw():
    assert p(Swizzle(ref(V4), (2, 1, 0), FLOAT3)) == "u_v4.zyx"


def test_swizzle_of_a_scalar_becomes_a_constructor():
    # GLSL 3.30 cannot swizzle a scalar: s.xxx is vec3(s)
    assert p(Swizzle(ref(S), (0, 0, 0), FLOAT3)) == "vec3(u_s)"
    assert p(Swizzle(ref(S), (0,), FLOAT)) == "u_s"


def test_index_of_a_matrix_is_its_hlsl_row_as_a_glsl_column():
    assert p(Index(ref(M4), 2, FLOAT4)) == "u_M[2]"
    assert p(Index(Index(ref(M4), 2, FLOAT4), 3, FLOAT)) == "u_M[2].w"


def test_index_of_a_vector_is_a_component():
    assert p(Index(ref(V3), 1, FLOAT)) == "u_v3.y"


# -- Unary, Binary


def test_unary_operators():
    assert p(Unary("-", ref(V3), FLOAT3)) == "-u_v3"
    assert p(Unary("!", ref(B), BOOL)) == "!u_b"
    assert p(Unary("!", ref(BV3), BV3.type)) == "not(u_bv3)"


def test_arithmetic_broadcasts_a_scalar_operand():
    assert p(Binary("+", ref(V3), ref(W3), FLOAT3)) == "u_v3 + u_w3"
    assert p(Binary("*", ref(V3), const(2.0), FLOAT3)) == "u_v3 * 2.0"
    assert p(Binary("/", const(1.0), ref(V3), FLOAT3)) == "1.0 / u_v3"


def test_nested_arithmetic_is_parenthesised():
    inner = Binary("+", ref(S), ref(T), FLOAT)
    assert p(Binary("*", inner, Binary("-", ref(S), ref(T), FLOAT), FLOAT)) == "(u_s + u_t) * (u_s - u_t)"


def test_matrix_times_matrix_operator_is_per_component():
    # HLSL `*` on matrices multiplies components; GLSL `*` would be the matrix product
    assert p(Binary("*", ref(M4), ref(N4), FLOAT4X4)) == "matrixCompMult(u_M, u_N)"


def test_scalar_comparisons_use_operators_and_vector_ones_use_functions():
    bool3 = Type("bool", (3,))
    assert p(Binary("<", ref(S), const(1.0), BOOL)) == "u_s < 1.0"
    assert p(Binary("<", ref(V3), const(1.0), bool3)) == "lessThan(u_v3, vec3(1.0))"
    assert p(Binary(">=", ref(V3), ref(W3), bool3)) == "greaterThanEqual(u_v3, u_w3)"
    assert p(Binary("==", ref(V3), ref(W3), bool3)) == "equal(u_v3, u_w3)"
    assert p(Binary("!=", ref(IV3), ref(I), bool3)) == "notEqual(u_iv3, ivec3(u_i))"


def test_vector_logic_uses_a_declared_helper():
    bool3 = Type("bool", (3,))
    assert p(Binary("&&", ref(B), ref(B), BOOL)) == "u_b && u_b"
    assert p(Binary("||", ref(BV3), ref(BV3), bool3)) == "ffpipe_or(u_bv3, u_bv3)"


# -- Call


def test_every_intrinsic_has_a_glsl_spelling():
    f3 = ref(V3)
    args = {
        "mul": (ref(V4), ref(M4)), "dot": (f3, f3), "cross": (f3, f3), "distance": (f3, f3),
        "max": (f3, f3), "min": (f3, f3), "clamp": (f3, f3, f3), "lerp": (f3, f3, f3), "pow": (f3, f3),
        "reflect": (f3, f3), "step": (f3, f3), "smoothstep": (f3, f3, f3), "fmod": (f3, f3),
        "transpose": (ref(M4),), "any": (ref(BV3),), "all": (ref(BV3),), "atan2": (f3, f3),
    }
    results = {"mul": FLOAT4, "dot": FLOAT, "length": FLOAT, "distance": FLOAT, "transpose": FLOAT4X4,
               "any": BOOL, "all": BOOL}
    expected_name = {"mul": "u_M * u_v4", "saturate": "clamp(", "lerp": "mix(", "rsqrt": "inversesqrt(",
                     "frac": "fract(", "fmod": "ffpipe_fmod(", "transpose": "transpose(", "atan2": "atan(",
                     "ddx": "dFdx(", "ddy": "-dFdy("}  # HLSL ddy runs down the screen, GL's dFdy up
    for func in INTRINSICS:
        text = p(call(func, results.get(func, FLOAT3), *args.get(func, (f3,))))
        assert text.startswith(expected_name.get(func, func + "(")), (func, text)


@pytest.mark.parametrize(("a", "b", "result", "text"), [
    (V4, M4, FLOAT4, "u_M * u_v4"),  # mul(v, M): row vector times M
    (M4, V4, FLOAT4, "u_v4 * u_M"),  # mul(M, v): M times a column vector
    (M4, N4, FLOAT4X4, "u_N * u_M"),  # mul(A, B) = B * A on the transposed layout
    (V4, M43, FLOAT3, "u_M43 * u_v4"),
    (V3, W3, FLOAT, "dot(u_v3, u_w3)"),
    (S, V3, FLOAT3, "u_s * u_v3"),
])
def test_mul_follows_the_matrix_layout_convention(a, b, result, text):
    assert p(call("mul", result, ref(a), ref(b))) == text


def test_saturate_clamps_to_the_unit_interval():
    assert p(call("saturate", FLOAT3, ref(V3))) == "clamp(u_v3, 0.0, 1.0)"


def test_scalar_arguments_widen_where_glsl_has_no_overload():
    assert p(call("pow", FLOAT3, ref(V3), const(2.0))) == "pow(u_v3, vec3(2.0))"
    assert p(call("max", FLOAT3, ref(V3), const(0.0))) == "max(u_v3, 0.0)"  # max(vec3, float) exists
    assert p(call("lerp", FLOAT3, ref(V3), ref(W3), ref(S))) == "mix(u_v3, u_w3, u_s)"
    assert p(call("fmod", FLOAT3, ref(V3), ref(S))) == "ffpipe_fmod(u_v3, vec3(u_s))"


def test_any_and_all_of_numbers_compare_with_zero():
    assert p(call("any", BOOL, ref(V3))) == "any(notEqual(u_v3, vec3(0.0)))"
    assert p(call("all", BOOL, ref(BV3))) == "all(u_bv3)"
    assert p(call("any", BOOL, ref(S))) == "u_s != 0.0"


def test_hlsl_sign_returning_int_is_converted():
    assert p(call("sign", Type("int", (3,)), ref(V3))) == "ivec3(sign(u_v3))"


def test_matrix_arguments_to_per_component_intrinsics_are_rejected():
    with pytest.raises(FfpipeError, match="matrices"):
        p(call("abs", FLOAT4X4, ref(M4)))


# -- Construct, Convert


def test_construct_fills_components_in_order():
    assert p(Construct(FLOAT4, (ref(V3), const(1.0)))) == "vec4(u_v3, 1.0)"
    rows = (ref(V3), ref(W3), ref(V3), ref(W3))
    assert p(Construct(mat(4, 3), rows)) == "mat4x3(u_v3, u_w3, u_v3, u_w3)"


def test_construct_of_a_matrix_from_one_scalar_fills_every_component():
    # GLSL mat2(s) is a diagonal; HLSL fills all four
    assert p(Construct(mat(2, 2), (ref(S),))) == "mat2(u_s, u_s, u_s, u_s)"


@pytest.mark.parametrize(("operand", "to", "text"), [
    (V4, FLOAT3, "u_v4.xyz"),
    (V4, FLOAT, "u_v4.x"),
    (M4, mat(3, 3), "mat3(u_M)"),  # upper-left block
    (M4, mat(4, 3), "mat4x3(u_M)"),
    (I, FLOAT, "float(u_i)"),
    (S, FLOAT3, "vec3(u_s)"),
    (BV3, FLOAT3, "vec3(u_bv3)"),
    (V3, vec(2, "int"), "ivec2(u_v3.xy)"),
    (S, mat(2, 2), "mat2(u_s, u_s, u_s, u_s)"),
])
def test_conversions(operand, to, text):
    assert p(Convert(ref(operand), to)) == text


# -- Select


def test_select_with_a_scalar_condition_is_the_ternary():
    assert p(Select(ref(B), ref(V3), ref(W3))) == "u_b ? u_v3 : u_w3"


def test_select_per_component_of_floats_uses_mix_with_a_bool_vector():
    assert p(Select(ref(BV3), ref(V3), ref(W3))) == "mix(u_w3, u_v3, u_bv3)"


def test_select_per_component_of_ints_uses_a_helper():
    assert p(Select(ref(BV3), ref(IV3), ref(IV3))) == "ffpipe_select(u_bv3, u_iv3, u_iv3)"


# -- Sample


@pytest.mark.parametrize(("mode", "coord", "text"), [
    ("plain", "uv", "texture(s_tex, v_TEXCOORD0)"),
    ("proj", "q", "textureProj(s_tex, u_q)"),
    ("bias", "q", "texture(s_tex, u_q.xy, u_q.w)"),
    ("lod", "q", "textureLod(s_tex, u_q.xy, u_q.w)"),
])
def test_sample_modes(mode, coord, text):
    tex, uv, q = sampler("tex"), input_("TEXCOORD0", FLOAT2), uniform("q", FLOAT4)
    c = ref(uv) if coord == "uv" else ref(q)
    assert printed(Sample(tex, c, mode), inputs=[uv], uniforms=[q], samplers=[tex]) == text


def test_a_vertex_shader_samples_with_an_explicit_level():
    tex, q = sampler("tex"), uniform("q", FLOAT4)
    assert printed(Sample(tex, ref(q), "bias"), uniforms=[q], samplers=[tex], stage="vertex") == \
        "textureLod(s_tex, u_q.xy, u_q.w)"


def test_call_arguments_carry_no_redundant_parentheses():
    total = Binary("+", ref(V3), ref(W3), FLOAT3)
    assert p(call("normalize", FLOAT3, total)) == "normalize(u_v3 + u_w3)"
    assert p(Construct(FLOAT4, (total, const(1.0)))) == "vec4(u_v3 + u_w3, 1.0)"
    assert p(Swizzle(call("mul", FLOAT4, ref(V4), ref(M4)), (0, 1), FLOAT2)) == "(u_M * u_v4).xy"
