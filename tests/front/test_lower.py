"""Lowering to IR, checked by inspecting the programs: types, semantics, masks, inlining, conversions."""

from __future__ import annotations

import os

import pytest

from ffpipe.diagnostics import Diagnostics, EffectError
from ffpipe.ir import nodes as ir
from ffpipe.ir.types import BOOL, FLOAT, FLOAT3, FLOAT4, Type, mat, vec
from ffpipe.ir.validate import validate_program

from . import irtext
from .conftest import parse, vertex_effect


def compiled(text: str, stage: str = "vertex") -> ir.Program:
    """The validated vertex (or fragment) program of the first pass of `text`."""
    program = getattr(parse(text).techniques[0].passes[0], stage)
    validate_program(program)
    return program


def vertex(body: str, **kw) -> ir.Program:
    return compiled(vertex_effect(body, **kw))


def returned(program: ir.Program, semantic: str = "POSITION0") -> ir.Expr:
    """The value of the last assignment to an output."""
    out = program.output(semantic)
    assigns = [s for s in program.body if isinstance(s, ir.Assign) and s.target is out]
    return assigns[-1].value


def walk(stmts):
    for s in stmts:
        yield s
        if isinstance(s, ir.If):
            yield from walk(s.then_body)
            yield from walk(s.else_body)


# ---------------------------------------------------------------- parameters


def test_parameter_initializers_are_constant_floats():
    effect = parse(
        "#define HALF 0.5\n"
        "float a = -2;\n"
        "float3 b = {1, 0, -1};\n"
        "float4 c = float4(1, 2, 3, 4) * HALF + 1;\n"
        "float2 d = 3;\n"
        "float4x4 m = {1,2,3,4, 5,6,7,8, 9,10,11,12, 13,14,15,16};\n"
        "bool e = true;\n"
        "int f = 0x10;\n"
        "float4 g = float4(float2(1, 2), -(1 + 2) / 2.0, 1.5e1);\n"
        "float h = 7 / 2;\n"  # int / int divides as integers, as in HLSL
        "float none;\n"
    )
    values = {name: p.value for name, p in effect.parameters.items()}
    assert values == {
        "a": (-2.0,),
        "b": (1.0, 0.0, -1.0),
        "c": (1.5, 2.0, 2.5, 3.0),
        "d": (3.0, 3.0),
        "m": tuple(float(i) for i in range(1, 17)),
        "e": (1.0,),
        "f": (16.0,),
        "g": (1.0, 2.0, -1.5, 15.0),
        "h": (3.0,),
        "none": None,
    }
    assert effect.parameters["m"].type == mat(4, 4)


def test_parameter_semantics_annotations_and_storage_classes():
    effect = parse(
        'shared uniform float4x4 W : World < string UIName = "World"; int Min = -1; float Step = 0.25; '
        "bool Hidden = TRUE; >;\n"
        "const float3 C : CameraPosition;\n"
        'string Description = "not a parameter";\n'
    )
    w = effect.parameters["W"]
    assert w.semantic == "World"
    assert w.annotations == {"UIName": "World", "Min": -1, "Step": 0.25, "Hidden": True}
    assert effect.parameters["C"].semantic == "CameraPosition"
    assert "Description" not in effect.parameters


def test_static_constants_are_folded_into_programs_and_are_no_parameters():
    effect = parse(vertex_effect("    return p * SCALE;", extra="static const float SCALE = 2.5;\n"))
    assert "SCALE" not in effect.parameters
    value = returned(effect.techniques[0].passes[0].vertex)
    assert isinstance(value, ir.Binary) and isinstance(value.right, ir.Const) and value.right.value == (2.5,)


def test_texture_resource_is_kept_as_written_for_the_scene_to_find():
    effect = parse(
        'texture A < string ResourceName = "img/a.png"; >;\n'
        'texture B < string name = "b.png"; >;\n'
        'texture C < string File = "../c.png"; >;\n'
        "texture D;\n",
        path=os.path.join("effects", "demo", "x.fx"),
    )
    t = effect.textures
    assert (t["A"].resource, t["B"].resource, t["C"].resource) == ("img/a.png", "b.png", "../c.png")
    assert t["D"].resource is None and t["D"].function is None


def test_texture_shader_becomes_a_texture_program():
    effect = parse(
        "float4 Fn(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR\n"
        "{ return float4(uv, texelSize); }\n"
        'texture T < string function = "Fn"; int width = 64; int height = 32; >;\n'
    )
    decl = effect.textures["T"]
    assert (decl.width, decl.height) == (64, 32)
    program = decl.function
    validate_program(program)
    assert program.stage == "texture"
    assert [(v.semantic, v.type) for v in program.inputs] == [("POSITION0", vec(2)), ("PSIZE0", vec(2))]
    assert [(v.semantic, v.type) for v in program.outputs] == [("COLOR0", FLOAT4)]


# ---------------------------------------------------------------- entry signatures


def test_plain_and_out_parameters_are_inputs_and_outputs():
    text = (
        "void f(float4 pos : POSITION, float3 n : NORMAL, out float4 oPos : POSITION, "
        "out float2 uv : TEXCOORD3) { oPos = pos; uv = n.xy; }\n"
        "technique T { pass P { VertexShader = compile vs_1_1 f(); } }"
    )
    program = compiled(text)
    assert [(v.semantic, v.type) for v in program.inputs] == [("POSITION0", FLOAT4), ("NORMAL0", FLOAT3)]
    assert [(v.semantic, v.type) for v in program.outputs] == [("POSITION0", FLOAT4), ("TEXCOORD3", vec(2))]


def test_struct_inputs_and_outputs_are_flattened_per_field():
    text = (
        "struct I { float4 p : POSITION; float4 c : Color; };\n"
        "struct O { float4 p : POSITION; float4 d : COLOR0; float4 s : specular; };\n"
        "O f(I i) { O o; o.p = i.p; o.d = i.c; o.s = 0; return o; }\n"
        "technique T { pass P { VertexShader = compile vs_1_1 f(); } }"
    )
    program = compiled(text)
    assert [v.semantic for v in program.inputs] == ["POSITION0", "COLOR0"]
    assert [v.semantic for v in program.outputs] == ["POSITION0", "COLOR0", "COLOR1"]


def test_uniform_entry_parameters_bind_the_compile_arguments():
    text = (
        "float4 K = {1, 2, 3, 4};\n"
        "float4 f(float4 p : POSITION, uniform float s, uniform float4 k) : POSITION { return p * s + k; }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 f(3, K); } }"
    )
    program = compiled(text)
    assert irtext.program(program).splitlines()[-1] == "out_position = ((p * 3) + K)"
    assert [u.name for u in program.uniforms] == ["K"]


def test_pixel_shader_outputs_color0_and_reads_its_semantics():
    text = (
        "sampler S;\n"
        "float4 ps(float2 uv : TEXCOORD1, float4 c : COLOR) : COLOR { return tex2D(S, uv) * c; }\n"
        "technique T { pass P { PixelShader = compile ps_2_0 ps(); } }"
    )
    program = compiled(text, "fragment")
    assert program.stage == "fragment"
    assert [v.semantic for v in program.inputs] == ["TEXCOORD1", "COLOR0"]
    assert [(v.semantic, v.type) for v in program.outputs] == [("COLOR0", FLOAT4)]
    assert [(s.name, s.kind) for s in program.samplers] == [("S", "sampler")]


# ---------------------------------------------------------------- statements


def test_swizzled_lvalues_produce_masked_assigns():
    program = vertex("    float4 t = p;\n    t.xyz = p.zyx;\n    t.w = 1;\n    t.ga = t.rr;\n    return t;")
    masked = [(s.target.name, s.mask) for s in program.body if isinstance(s, ir.Assign) and s.mask]
    assert masked == [("t", (0, 1, 2)), ("t", (3,)), ("t", (1, 3))]


def test_struct_field_swizzle_lvalue_masks_the_field_variable():
    text = (
        "struct O { float4 p : POSITION; float2 uv : TEXCOORD0; };\n"
        "O f(float4 p : POSITION) { O o; o.p = p; o.uv.x = p.z; o.uv.y = 1; return o; }\n"
        "technique T { pass P { VertexShader = compile vs_1_1 f(); } }"
    )
    program = compiled(text)
    masked = [(s.target.name, s.mask) for s in program.body if isinstance(s, ir.Assign) and s.mask]
    assert masked == [("o_uv", (0,)), ("o_uv", (1,))]


def test_compound_assignment_reads_the_target():
    program = vertex(
        "    float4 t = p;\n    t.xy += 2;\n    t *= t.w;\n    t -= 1;\n    t /= 4;\n    return t;"
    )
    lines = irtext.program(program).splitlines()
    assert lines[1:5] == ["t.xy = (t.xy + 2)", "t = (t * t.w)", "t = (t - 1)", "t = (t / 4)"]


def test_several_declarations_per_line_with_and_without_initializer():
    program = vertex("    float a = 1, b, c = a + 2;\n    return p * c;")
    # a is known to be 1 where c is declared, so c = 1 + 2 folds to 3
    assert irtext.program(program).splitlines()[:3] == ["a = 1", "b = 0", "c = 3"]


def test_user_functions_are_inlined():
    program = vertex(
        "    return scale(p, 2) + scale(p, 3);",
        extra="float4 scale(float4 v, float k) { float4 r = v * k; return r; }\n",
    )
    assert not [
        s
        for s in walk(program.body)
        if isinstance(s, ir.Assign) and isinstance(s.value, ir.Call) and s.value.func == "scale"
    ]
    text = irtext.program(program)
    assert text.splitlines() == [
        "scale_r = (p * 2)",
        "scale_result = scale_r",
        "scale_r_1 = (p * 3)",
        "scale_result_1 = scale_r_1",
        "out_position = (scale_result + scale_result_1)",
    ]


def test_out_parameters_of_inlined_functions_copy_back():
    program = vertex(
        "    float k;\n    split(p, k);\n    return p * k;",
        extra="void split(float4 v, out float w) { w = v.w; }\n",
    )
    assert irtext.program(program).splitlines() == [
        "k = 0",
        "split_w = p.w",
        "k = split_w",
        "out_position = (p * k)",
    ]


def test_early_return_becomes_structured_code():
    program = vertex("    if (p.x > 0)\n        return p;\n    float4 q = -p;\n    return q;")
    assert irtext.program(program).splitlines() == [
        "f_returned = 0b",
        "if (p.x > 0)",
        "  out_position = p",
        "  f_returned = 1b",
        "if (!f_returned)",
        "  q = (-p)",
        "  out_position = q",
        "  f_returned = 1b",
    ]


def test_if_else_branches():
    program = vertex("    float4 q;\n    if (p.x < 1) q = p; else { q = 2 * p; }\n    return q;")
    stmt = next(s for s in program.body if isinstance(s, ir.If))
    assert stmt.cond.type == BOOL
    assert irtext.stmts(stmt.then_body) == ["q = p"] and irtext.stmts(stmt.else_body) == ["q = (2 * p)"]


def test_writing_an_input_parameter_copies_it_first():
    program = vertex("    p.w = 1;\n    return p;")
    assert irtext.program(program).splitlines() == ["p_1 = p", "p_1.w = 1", "out_position = p_1"]


# ---------------------------------------------------------------- expressions


def test_matrix_casts_produce_convert():
    program = vertex(
        "    float3 n = mul(p.xyz, (float3x3)WVP);\n    float4x3 m = (float4x3)WVP;\n"
        "    return float4(n + mul(p, m), 1);"
    )
    converts = [s.value for s in program.body if isinstance(s, ir.Assign) and s.target.name == "m"]
    assert isinstance(converts[0], ir.Convert) and converts[0].type == mat(4, 3)
    n = next(s.value for s in program.body if isinstance(s, ir.Assign) and s.target.name == "n")
    assert isinstance(n, ir.Call) and n.func == "mul"
    assert isinstance(n.args[1], ir.Convert) and n.args[1].type == mat(3, 3)


def test_scalar_cast_takes_the_first_component():
    program = vertex("    float s = (float)p;\n    return s;")
    s = program.body[0].value
    assert isinstance(s, ir.Index) and s.index == 0 and s.type == FLOAT


@pytest.mark.parametrize(
    "expr, result",
    [
        ("mul(p, WVP)", vec(4)),  # row vector times matrix
        ("mul(WVP, p)", vec(4)),  # matrix times column vector
        ("mul(p.xyz, (float3x4)WVP)", vec(4)),  # float3 * float3x4
        ("mul((float4x3)WVP, p.xyz)", vec(4)),  # float4x3 * float3
        ("mul(p, (float4x3)WVP)", vec(3)),
        ("mul((float2x4)WVP, (float4x3)WVP)", mat(2, 3)),
        ("mul(WVP, WVP)", mat(4, 4)),
    ],
)
def test_mul_overloads(expr, result):
    program = vertex(f"    {result} r = {expr};\n    return p;")
    r = program.body[0].value
    assert isinstance(r, ir.Call) and r.func == "mul" and r.type == result


def test_mul_by_a_scalar_is_a_product_and_of_two_vectors_a_dot():
    program = vertex("    float4 a = mul(2, p);\n    float b = mul(p, p);\n    return a * b;")
    a, b = program.body[0].value, program.body[1].value
    assert isinstance(a, ir.Binary) and a.op == "*" and a.type == FLOAT4
    assert isinstance(b, ir.Call) and b.func == "dot" and b.type == FLOAT


def test_matrix_row_index_is_an_index_node():
    program = vertex("    float4 r = WVP[3];\n    return r;")
    r = program.body[0].value
    assert isinstance(r, ir.Index) and r.index == 3 and r.type == FLOAT4


def test_swizzles_with_repeats_and_rgba():
    program = vertex(
        "    float4 a = p.xxyy;\n    float3 b = p.bgr;\n    float4 c = p.x.xxxx;\n    return a + b.xxyz + c;"
    )
    values = {s.target.name: s.value for s in program.body if isinstance(s, ir.Assign)}
    assert values["a"].comps == (0, 0, 1, 1)
    assert values["b"].comps == (2, 1, 0)
    assert values["c"].comps == (0, 0, 0, 0)  # swizzle of a swizzle folds into one


def test_constructors_and_scalar_broadcast():
    program = vertex(
        "    float3 one = 1;\n    float4 q = float4(p.xy, 0, 1);\n    float4x4 m = float4x4(p, p, p, p);\n"
        "    float3x3 i = float3x3(1,0,0, 0,1,0, 0,0,1);\n    return q + one.x + m[0] + i[0].x;"
    )
    values = {s.target.name: s.value for s in program.body if isinstance(s, ir.Assign)}
    assert isinstance(values["one"], ir.Const) and values["one"].value == (1.0, 1.0, 1.0)
    assert isinstance(values["q"], ir.Construct) and values["q"].type == FLOAT4
    assert values["m"].type == mat(4, 4)
    assert isinstance(values["i"], ir.Const) and values["i"].value == (1, 0, 0, 0, 1, 0, 0, 0, 1)


def test_int_literals_become_float_constants_in_float_arithmetic():
    program = vertex("    return p * 2 + 1;")
    value = returned(program)
    assert value.right.type == FLOAT and isinstance(value.right, ir.Const)
    assert value.left.right.type == FLOAT and value.left.right.value == (2.0,)


def test_vector_truncation_warns():
    diags = Diagnostics()
    effect = parse(vertex_effect("    float3 v = p;\n    return float4(v, 1);"), diags)
    assert effect.techniques[0].passes[0].vertex is not None
    assert diags.warnings == [
        "t.fx:4:16: warning: implicit truncation of float4 to float3 (the initializer of 'v')\n"
        "        float3 v = p;\n"
        "                   ^"
    ]


def test_static_initializer_is_evaluated_once_and_warns_once():
    diags = Diagnostics()
    parse("static const float3 S = float4(1, 2, 3, 4);\n", diags)
    assert diags.warnings == [
        "t.fx:1:25: warning: implicit truncation of float4 to float3 (the initializer of 'S')\n"
        "    static const float3 S = float4(1, 2, 3, 4);\n"
        "                            ^~~~~~"
    ]


def test_strict_diagnostics_turn_the_truncation_warning_into_an_error():
    with pytest.raises(EffectError, match="implicit truncation of float4 to float3"):
        parse(vertex_effect("    float3 v = p;\n    return float4(v, 1);"),
              Diagnostics(strict=True)).require_valid_techniques()


def test_ternary_comparison_and_logic_types():
    program = vertex(
        "    bool b = p.x > 0 && !(p.y == 1) || p.z != 2;\n    float4 q = b ? p : -p;\n"
        "    float4 r = p < 0.5 ? 0 : 1;\n    return q + r;"
    )
    values = {s.target.name: s.value for s in program.body if isinstance(s, ir.Assign)}
    assert values["b"].type == BOOL and values["b"].op == "||"
    assert isinstance(values["q"], ir.Select) and values["q"].type == FLOAT4
    r = values["r"]
    # int branches, converted to the float4 target; the condition is per component
    assert isinstance(r, ir.Convert) and isinstance(r.operand, ir.Select) and r.type == FLOAT4
    assert r.operand.cond.type == Type("bool", (4,))


@pytest.mark.parametrize(
    "call, mode, coord",
    [
        ("tex2D(S, p.xy)", "plain", vec(2)),
        ("tex2Dproj(S, p)", "proj", vec(4)),
        ("tex2Dbias(S, p)", "bias", vec(4)),
        ("tex2Dlod(S, p)", "lod", vec(4)),
    ],
)
def test_texture_reads_become_sample_nodes(call, mode, coord):
    program = vertex(f"    return {call};", extra="sampler S;\n")
    sample = returned(program)
    assert isinstance(sample, ir.Sample) and sample.mode == mode and sample.coord.type == coord
    assert sample.sampler is program.samplers[0]


@pytest.mark.parametrize(
    "expr, func, result",
    [
        ("dot(p.xyz, p.xyz)", "dot", FLOAT),
        ("cross(p.xyz, p.zyx)", "cross", FLOAT3),
        ("normalize(p)", "normalize", FLOAT4),
        ("length(p)", "length", FLOAT),
        ("distance(p, p)", "distance", FLOAT),
        ("max(p, 0)", "max", FLOAT4),
        ("min(0, p)", "min", FLOAT4),
        ("clamp(p, 0, 1)", "clamp", FLOAT4),
        ("saturate(p)", "saturate", FLOAT4),
        ("lerp(p, p, 0.5)", "lerp", FLOAT4),
        ("pow(p, 2)", "pow", FLOAT4),
        ("exp(p)", "exp", FLOAT4),
        ("log(p)", "log", FLOAT4),
        ("sqrt(p)", "sqrt", FLOAT4),
        ("rsqrt(p)", "rsqrt", FLOAT4),
        ("abs(p)", "abs", FLOAT4),
        ("reflect(p, p)", "reflect", FLOAT4),
        ("sin(p)", "sin", FLOAT4),
        ("cos(p)", "cos", FLOAT4),
        ("frac(p)", "frac", FLOAT4),
        ("floor(p)", "floor", FLOAT4),
        ("step(0.5, p)", "step", FLOAT4),
        ("smoothstep(0, 1, p)", "smoothstep", FLOAT4),
        ("transpose(WVP)", "transpose", mat(4, 4)),
    ],
)
def test_intrinsics_are_typed_calls_with_matching_argument_shapes(expr, func, result):
    program = vertex(f"    {result} r = {expr};\n    return p;")
    call = program.body[0].value
    assert isinstance(call, ir.Call) and call.func == func and call.type == result
    if func not in ("dot", "length", "distance", "transpose", "cross"):
        assert all(a.type == result for a in call.args)  # scalars were broadcast


def test_clip_and_discard_in_a_pixel_shader():
    text = (
        "float4 ps(float4 c : COLOR0) : COLOR { clip(c.a - 0.5); if (c.r > 0.9) discard; return c; }\n"
        "technique T { pass P { PixelShader = compile ps_2_0 ps(); } }"
    )
    program = compiled(text, "fragment")
    assert irtext.program(program).splitlines() == [
        "discard if ((c.w - 0.5) < 0)",
        "if (c.x > 0.9)",
        "  discard if 1b",
        "out_color = c",
    ]


def test_pixel_shader_taking_the_vertex_struct_keeps_only_what_it_reads():
    text = (
        "struct V { float4 pos : POSITION; float2 uv : TEXCOORD0; float4 c : COLOR0; };\n"
        "float4 ps(V IN) : COLOR { return IN.c; }\n"
        "technique T { pass P { PixelShader = compile ps_2_0 ps(); } }"
    )
    program = compiled(text, "fragment")
    assert [v.semantic for v in program.inputs] == ["COLOR0"]


def test_constant_for_loops_are_unrolled():
    program = vertex(
        "    float4 acc = 0;\n    for (int i = 0; i < 3; i++)\n        acc += p * i;\n"
        "    for (int j = 4; j > 0; j -= 2) { acc.x += j; }\n    return acc;"
    )
    assert irtext.program(program).splitlines() == [
        "acc = float4(0,0,0,0)",
        "acc = (float4(0,0,0,0) + (p * 0))",  # acc is still the known zero in the first iteration
        "acc = (acc + (p * 1))",
        "acc = (acc + (p * 2))",
        "acc.x = (acc.x + 4)",
        "acc.x = (acc.x + 2)",
        "out_position = acc",
    ]


def test_a_loop_with_a_non_constant_bound_is_an_error():
    with pytest.raises(EffectError, match="the condition of a for loop must be known when the shader is compiled"):
        parse(
            vertex_effect("    float4 acc = 0;\n    for (int i = 0; i < p.x; i++) acc += p;\n    return acc;")
        ).require_valid_techniques()


def test_increment_statement_outside_a_loop():
    program = vertex("    float4 q = p;\n    q.x++;\n    q--;\n    return q;")
    assert irtext.program(program).splitlines()[1:3] == ["q.x = (q.x + 1)", "q = (q - 1)"]


def test_hlsl_identifiers_are_case_sensitive_but_effect_keywords_are_not():
    effect = parse(
        "float a = 1; float A = 2; float Texture = 3;\nTeChNiQuE t { PaSs p { TEXTURE[0] = NuLl; } }"
    )
    assert {n: p.value for n, p in effect.parameters.items()} == {"a": (1.0,), "A": (2.0,), "Texture": (3.0,)}
    assert effect.techniques[0].passes[0].states[("Texture", 0)].value is None


def test_struct_zero_cast_initialises_every_field():
    text = (
        "struct O { float4 p : POSITION; float2 uv : TEXCOORD0; };\n"
        "O f(float4 p : POSITION) { O o = (O)0; o.p = p; return o; }\n"
        "technique T { pass P { VertexShader = compile vs_1_1 f(); } }"
    )
    program = compiled(text)
    assert irtext.program(program).splitlines() == [
        "o_p = float4(0,0,0,0)",
        "o_uv = float2(0,0)",
        "o_p = p",
        "out_p = o_p",
        "out_uv = o_uv",
    ]


def test_struct_values_pass_through_functions():
    text = (
        "struct L { float3 dir; float3 col; };\n"
        "L make(float3 d) { L l; l.dir = normalize(d); l.col = 1; return l; }\n"
        "float3 light(L l, float3 n) { return l.col * saturate(dot(n, l.dir)); }\n"
        "float4 f(float4 p : POSITION, float3 n : NORMAL) : POSITION\n"
        "{ return float4(light(make(p.xyz), n), 1); }\n"
        "technique T { pass P { VertexShader = compile vs_1_1 f(); } }"
    )
    program = compiled(text)
    assert irtext.program(program).splitlines()[-1] == "out_position = float4(light_result, 1)"
    assert not [v for v in program.locals if v.type.is_sampler]
