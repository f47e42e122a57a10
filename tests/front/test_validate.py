"""ffpipe.ir.validate: well-formed IR passes; each kind of inconsistency is rejected with a clear message."""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import EffectError, Source, Span
from ffpipe.ir import nodes as ir
from ffpipe.ir.types import BOOL, FLOAT, FLOAT2, FLOAT3, FLOAT4, INT, SAMPLER2D, array, mat
from ffpipe.ir.validate import validate_pass, validate_program

from .conftest import parse


def fragment(*body: ir.Stmt, inputs=(), locals_=(), samplers=()) -> ir.Program:
    out = ir.Var("color", FLOAT4, ir.OUTPUT, "COLOR0")
    p = ir.Program(
        "fragment", "t", inputs=list(inputs), outputs=[out], samplers=list(samplers), locals=list(locals_)
    )
    p.body = list(body) if body else [ir.Assign(out, ir.Const(FLOAT4, (0, 0, 0, 1)))]
    return p


def out_of(p: ir.Program) -> ir.Var:
    return p.outputs[0]


def test_a_well_formed_program_passes():
    uv = ir.Var("uv", FLOAT2, ir.INPUT, "TEXCOORD0")
    s = ir.Var("s", SAMPLER2D, ir.SAMPLER)
    t = ir.Var("t", FLOAT4, ir.LOCAL)
    p = fragment(inputs=[uv], samplers=[s], locals_=[t])
    p.body = [
        ir.Assign(t, ir.Sample(s, ir.Ref(uv))),
        ir.Assign(t, ir.Binary("*", ir.Ref(t), ir.Const(FLOAT, (2.0,)), FLOAT4)),
        ir.Assign(t, ir.Swizzle(ir.Ref(uv), (1,), FLOAT), mask=(3,)),
        ir.If(
            ir.Binary("<", ir.Swizzle(ir.Ref(t), (0,), FLOAT), ir.Const(FLOAT, (0.5,)), BOOL),
            [ir.Discard(ir.TRUE)],
        ),
        ir.Assign(out_of(p), ir.Call("saturate", (ir.Ref(t),), FLOAT4)),
    ]
    validate_program(p)


def bad(p: ir.Program, message: str) -> None:
    with pytest.raises(EffectError, match=message):
        validate_program(p)


def test_undeclared_variable():
    ghost = ir.Var("ghost", FLOAT4, ir.LOCAL)
    p = fragment()
    p.body = [ir.Assign(out_of(p), ir.Ref(ghost))]
    bad(p, "variable 'ghost' is not declared")


def test_assign_shape_must_match_target():
    p = fragment()
    p.body = [ir.Assign(out_of(p), ir.Const(FLOAT3, (1, 2, 3)))]
    bad(p, r"'color' \(float4\) is assigned a float3")


def test_assign_shape_must_match_mask():
    p = fragment()
    p.body = [ir.Assign(out_of(p), ir.Const(FLOAT3, (1, 2, 3)), mask=(0, 1))]
    bad(p, r"'color' \(float2\) is assigned a float3")


def test_binary_operands_must_agree():
    p = fragment()
    p.body = [
        ir.Assign(out_of(p), ir.Binary("+", ir.Const(FLOAT4, (0,) * 4), ir.Const(FLOAT3, (0,) * 3), FLOAT4))
    ]
    bad(p, "shapes differ")


def test_expression_type_must_be_what_it_computes():
    p = fragment()
    p.body = [ir.Assign(out_of(p), ir.Call("dot", (ir.Const(FLOAT4, (0,) * 4),) * 2, FLOAT4))]
    bad(p, "Call claims type float4 but computes float")


@pytest.mark.parametrize(
    "src, dst",
    [
        (FLOAT3, FLOAT4),  # a vector cannot grow
        (mat(3, 3), mat(4, 3)),  # nor a matrix gain rows
        (FLOAT4, mat(2, 2)),  # a vector is no matrix
    ],
)
def test_convert_only_broadcasts_a_scalar_or_shrinks(src, dst):
    t = ir.Var("t", dst, ir.LOCAL)
    p = fragment(ir.Assign(t, ir.Convert(ir.Const(src, (0,) * src.size), dst)), locals_=[t])
    bad(p, f"Convert from {src} to {dst}")


def test_sample_coordinate_shape():
    s = ir.Var("s", SAMPLER2D, ir.SAMPLER)
    p = fragment(samplers=[s])
    p.body = [ir.Assign(out_of(p), ir.Sample(s, ir.Const(FLOAT3, (0, 0, 0))))]
    bad(p, r"sample \(plain\) coordinate must be float2, got float3")


def test_if_condition_must_be_scalar_bool():
    p = fragment()
    p.body = [ir.If(ir.Const(FLOAT, (1.0,)), [])]
    bad(p, "if condition must be a scalar bool, got float")


def test_mul_shapes():
    p = fragment()
    m = ir.Const(mat(3, 3), (0,) * 9)
    p.body = [ir.Assign(out_of(p), ir.Call("mul", (ir.Const(FLOAT4, (0,) * 4), m), FLOAT4))]
    bad(p, "mul of float4 and float3x3")


def test_inputs_cannot_be_written():
    uv = ir.Var("uv", FLOAT2, ir.INPUT, "TEXCOORD0")
    p = fragment(inputs=[uv])
    p.body = [ir.Assign(uv, ir.Const(FLOAT2, (0, 0))), ir.Assign(out_of(p), ir.Const(FLOAT4, (0,) * 4))]
    bad(p, "assignment to input 'uv'")


def test_vertex_program_needs_position():
    p = ir.Program("vertex", "v", outputs=[ir.Var("o", FLOAT4, ir.OUTPUT, "TEXCOORD0")])
    with pytest.raises(EffectError, match="does not output POSITION0"):
        validate_program(p)


def test_every_front_end_program_validates():
    text = (
        "sampler S; float4x4 M;\n"
        "struct V { float4 p : POSITION; float2 uv : TEXCOORD0; float4 c : COLOR0; };\n"
        "V vs(float4 p : POSITION, float3 n : NORMAL) { V o; o.p = mul(p, M); o.uv = n.xy; "
        "o.c = n.x > 0 ? float4(n, 1) : 0; return o; }\n"
        "float4 ps(float2 uv : TEXCOORD0, float4 c : COLOR0) : COLOR { return tex2D(S, uv) * c; }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 vs(); PixelShader = compile ps_2_0 ps(); } }"
    )
    validate_pass(parse(text).techniques[0].passes[0])


def test_pass_fragment_input_must_be_written_by_the_vertex_program():
    text = (
        "float4 vs(float4 p : POSITION) : POSITION { return p; }\n"
        "float4 ps(float2 uv : TEXCOORD2, float4 c : COLOR0) : COLOR { return c * uv.x; }\n"
        "technique T {\n  pass P { VertexShader = compile vs_2_0 vs(); PixelShader = compile ps_2_0 ps(); } }"
    )
    with pytest.raises(EffectError) as info:
        validate_pass(parse(text).techniques[0].passes[0])
    assert info.value.render() == (
        "t.fx:4:3: error: pass 'P': the pixel shader reads TEXCOORD2, which the vertex shader 'vs' does not "
        "write (it writes POSITION0)\n"
        "      pass P { VertexShader = compile vs_2_0 vs(); PixelShader = compile ps_2_0 ps(); } }\n"
        "      ^~~~"
    )


def test_pass_colour_inputs_have_defaults():
    text = (
        "float4 vs(float4 p : POSITION) : POSITION { return p; }\n"
        "float4 ps(float4 d : COLOR0, float4 s : COLOR1) : COLOR { return d + s; }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 vs(); PixelShader = compile ps_2_0 ps(); } }"
    )
    validate_pass(parse(text).techniques[0].passes[0])


def test_error_carries_the_statement_span():
    src = Source("x.fx", "line one\n")
    p = fragment()
    p.body = [ir.Assign(out_of(p), ir.Const(FLOAT3, (1, 2, 3)), span=Span(src, 1, 6, 3))]
    with pytest.raises(EffectError) as info:
        validate_program(p)
    assert info.value.render().startswith("x.fx:1:6: error: invalid IR in fragment program 't'")


# ---- arrays (ir.types.array, ArrayIndex, Assign.index)


def _array_program(*body: ir.Stmt, array: ir.Var, extra=()) -> ir.Program:
    p = fragment(locals_=[v for v in (array, *extra) if v.kind == ir.LOCAL])
    p.uniforms = [v for v in (array, *extra) if v.kind == ir.UNIFORM]
    p.body = list(body)
    return p


def test_array_reads_and_element_writes_validate():
    c = ir.Var("C", array(FLOAT4, 4), ir.UNIFORM)
    a = ir.Var("a", array(FLOAT4, 2), ir.LOCAL)
    i = ir.Var("i", INT, ir.UNIFORM)
    p = _array_program(array=c, extra=[a, i])
    p.body = [
        ir.Assign(a, ir.ArrayIndex(c, ir.Ref(i)), index=ir.Const(INT, (1.0,))),
        ir.Assign(a, ir.Const(FLOAT, (0.5,)), mask=(3,), index=ir.Ref(i)),
        ir.Assign(out_of(p), ir.ArrayIndex(a, ir.Const(INT, (1.0,)))),
    ]
    validate_program(p)


def test_an_array_is_never_read_whole():
    c = ir.Var("C", array(FLOAT4, 4), ir.UNIFORM)
    p = _array_program(array=c)
    p.body = [ir.Assign(out_of(p), ir.Ref(c))]
    bad(p, r"the array 'C' \(float4\[4\]\) is read whole")


def test_an_array_index_is_a_scalar_int():
    c = ir.Var("C", array(FLOAT4, 4), ir.UNIFORM)
    p = _array_program(array=c)
    p.body = [ir.Assign(out_of(p), ir.ArrayIndex(c, ir.Const(FLOAT, (1.0,))))]
    bad(p, "the index of 'C' must be a scalar int, got float")


def test_only_arrays_are_indexed_and_element_written():
    v = ir.Var("v", FLOAT4, ir.UNIFORM)
    p = _array_program(array=v)
    p.body = [ir.Assign(out_of(p), ir.ArrayIndex(v, ir.Const(INT, (0.0,))))]
    bad(p, r"'v' \(float4\) is indexed as an array")
    a = ir.Var("a", array(FLOAT4, 2), ir.LOCAL)
    p = _array_program(array=a)
    p.body = [ir.Assign(out_of(p), ir.Const(FLOAT4, (0, 0, 0, 1)), index=ir.Const(INT, (0.0,)))]
    bad(p, "element assignment to 'color', which is a float4, not an array")
    p.body = [ir.Assign(a, ir.Const(FLOAT4, (0, 0, 0, 1)))]
    bad(p, r"assignment to the whole array 'a' \(float4\[2\]\)")


def test_inputs_and_outputs_are_not_arrays():
    uv = ir.Var("uv", array(FLOAT2, 2), ir.INPUT, "TEXCOORD0")
    bad(fragment(inputs=[uv]), r"input 'uv' is an array \(float2\[2\]\)")


def test_array_types_print_and_count_their_components():
    bones = array(mat(4, 3), 20)
    assert str(bones) == "float4x3[20]" and bones.size == 240 and bones.value_shape == (20, 4, 3)
    assert not (bones.is_matrix or bones.is_vector or bones.is_scalar) and bones.element == mat(4, 3)
    with pytest.raises(ValueError):
        array(bones, 2)
