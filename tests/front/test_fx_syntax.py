"""fx_2_0 syntax D3DX accepts: registers, arrays, shader variables and arrays, loops, switch.

Values are checked by running the lowered programs in the NumPy evaluator; every expected number is worked
by hand in the test.
"""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe.back.numpy import evaluate
from ffpipe.ir import nodes as ir
from ffpipe.ir.types import FLOAT4, INT, array, mat
from ffpipe.ir.validate import validate_program

from .conftest import error, parse

ONE_VERTEX = {"POSITION0": np.array([[0.25, 0.5, 0.0, 1.0]], np.float32)}


def effect_with(globals_: str, body: str, technique: str | None = None) -> str:
    """A vertex shader `vs` returning POSITION and writing COLOR0 = `c`, after `globals_`."""
    return (
        f"{globals_}\n"
        "float4 vs(float4 p : POSITION, out float4 c : COLOR0) : POSITION\n{\n"
        f"    c = 0;\n{body}\n    return p;\n}}\n"
        + (technique or "technique T { pass P { VertexShader = compile vs_2_0 vs(); } }\n")
    )


def uniforms_of(effect, program: ir.Program, sets: dict | None = None) -> dict:
    out = {}
    for u in program.uniforms:
        value = (sets or {}).get(u.name, effect.parameters[u.name].value)
        out[u.name] = np.asarray(value, np.float32).reshape(u.type.value_shape)
    return out


def color(text: str, sets: dict | None = None, inputs: dict | None = None, technique: int = 0) -> list[float]:
    """COLOR0 of the first pass's vertex program for one vertex (or for each given input row)."""
    effect = parse(text)
    program = effect.techniques[technique].passes[0].vertex
    validate_program(program)
    result = evaluate(program, inputs or ONE_VERTEX, uniforms_of(effect, program, sets))
    out = result.outputs["COLOR0"]
    return out[0].tolist() if out.shape[0] == 1 else out.tolist()


# ---------------------------------------------------------------- registers and qualifiers


def test_register_and_packoffset_are_recorded():
    effect = parse(effect_with(
        "float4x4 WVP : WORLDVIEWPROJECTION : register(c0);\n"
        "float4 Tint : register(vs, c4) = 1;\n"
        "float Gain : packoffset(c5.y) = 2;\n"
        "bool Flag : register(b1) = true;\n"
        "sampler S : register(s2);\n",
        "    c = Tint * Gain;"))
    assert effect.parameters["WVP"].register == "c0" and effect.parameters["WVP"].semantic == "WORLDVIEWPROJECTION"
    assert effect.parameters["Tint"].register == "c4"
    assert effect.parameters["Gain"].packoffset == "c5.y" and effect.parameters["Gain"].register is None
    assert effect.parameters["Flag"].register == "b1"
    assert effect.samplers["S"].register == "s2"


@pytest.mark.parametrize(("decl", "bad", "message"), [
    ("float4 T : register(q3);", "q3", "'q3' is not a register"),
    ("sampler S : register(c0);", "c0", "register 'c0' does not fit a sampler"),
    ("float4 T : register(s1);", "s1", "register 's1' does not fit a constant (float4)"),
    ("float T : packoffset(x1);", "x1", "'x1' is not a packing offset"),
])
def test_a_bad_register_is_located(decl, bad, message):
    text = effect_with(decl, "")
    rendered = error(text)
    col = decl.index(bad) + 1
    assert rendered.startswith(f"t.fx:1:{col}: error: ")
    assert message in rendered.splitlines()[0], rendered


def test_qualifiers_and_type_spellings():
    text = effect_with(
        "shared float4 A = {1, 2, 3, 4};\n"
        "static const half B = 0.5;\n"
        "row_major float4x4 M = {1,0,0,0, 0,2,0,0, 0,0,3,0, 0,0,0,1};\n"
        "column_major matrix<float, 4, 3> N;\n"
        "uniform vector<float, 3> V = {1, 1, 1};\n"
        "uint U = 3;\n",
        "    row_major float2x2 L = {1, 2, 3, 4};\n"
        "    c = mul(A, M) * B + float4(V, U) + L[1].y;")
    effect = parse(text)
    assert effect.parameters["N"].type == mat(4, 3)
    # mul(A, M) = (1*1, 2*2, 3*3, 4*1) = (1, 4, 9, 4); * 0.5 = (0.5, 2, 4.5, 2); + (1, 1, 1, 3) + L[1].y = 4
    assert color(text) == [5.5, 7.0, 9.5, 9.0]


# ---------------------------------------------------------------- arrays


def test_uniform_array_indexed_by_constants_loop_counters_and_run_time_values():
    text = effect_with(
        "float4 C[3] : register(c10) = { {1, 0, 0, 0}, float4(0, 10, 0, 0), {0, 0, 100, 0} };\n"
        "int Which = 1;\n",
        "    for (int i = 0; i < 3; i++) c += C[i] * (i + 1);\n"
        "    c.w = C[Which].y + C[p.x * 8].z;")
    effect = parse(text)
    assert effect.parameters["C"].type == array(FLOAT4, 3) and effect.parameters["C"].register == "c10"
    assert effect.parameters["C"].value == (1, 0, 0, 0, 0, 10, 0, 0, 0, 0, 100, 0)
    # sum of C[i] * (i + 1) = (1, 20, 300, 0); w = C[1].y + C[int(0.25 * 8) = 2].z = 10 + 100
    assert color(text) == [1.0, 20.0, 300.0, 110.0]
    # --set style values: Which = 7 reads the last element (the index is clamped), C[2].y = 5
    values = {"Which": 7, "C": np.arange(12, dtype=np.float32)}
    assert color(text, values)[3] == 9.0 + 10.0  # C[2].y + C[2].z = 9 + 10


def test_a_constant_index_out_of_range_is_an_error_at_the_index():
    text = effect_with("float4 C[3];", "    c = C[3];")
    assert "t.fx:5:11: error: index 3 is out of range for float4[3] (0..2)" in error(text)


def test_static_const_arrays_fold_or_become_a_local_table():
    text = effect_with(
        "static const float W[4] = { 0.5, 0.25, 0.125, 0.0625 };\n",
        "    c.x = W[1] + W[3];\n"      # folded: 0.25 + 0.0625
        "    c.y = W[p.y * 4];")        # run time: W[int(0.5 * 4) = 2]
    program = parse(text).techniques[0].passes[0].vertex
    assert any(v.type == array(program.locals[0].type.element, 4) for v in program.locals if v.type.is_array)
    assert color(text)[:2] == [0.3125, 0.125]


def test_local_arrays_take_initializer_lists_and_run_time_writes():
    text = effect_with(
        "",
        "    float2 t[3] = { 1, 2, {3, 4}, float2(5, 6) };\n"
        "    int k = p.x * 8;\n"                # int(0.25 * 8) = 2
        "    t[k].y = 40;\n"                    # t[2] = (5, 40)
        "    t[0] += t[1];\n"                   # t[0] = (1 + 3, 2 + 4)
        "    float2 u[3] = t;\n"                # a copy
        "    c = float4(u[0], u[2]);")
    assert color(text) == [4.0, 6.0, 5.0, 40.0]


def test_array_fields_of_an_entry_struct_take_consecutive_semantics():
    text = (
        "struct VOUT { float4 pos : POSITION; float2 uv[2] : TEXCOORD3; };\n"
        "VOUT vs(float4 p : POSITION) { VOUT o; o.pos = p; o.uv[0] = p.xy; o.uv[1] = p.yx * 2; return o; }\n"
        "struct PIN { float2 uv[2] : TEXCOORD3; };\n"
        "float4 ps(PIN i) : COLOR { return float4(i.uv[0] + i.uv[1], 0, 1); }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 vs(); PixelShader = compile ps_2_0 ps(); } }\n")
    pass_ = parse(text).techniques[0].passes[0]
    out = evaluate(pass_.vertex, ONE_VERTEX, {}).outputs
    assert out["TEXCOORD3"].tolist() == [[0.25, 0.5]] and out["TEXCOORD4"].tolist() == [[1.0, 0.5]]
    assert sorted(v.semantic for v in pass_.fragment.inputs) == ["TEXCOORD3", "TEXCOORD4"]
    frag = evaluate(pass_.fragment, {"TEXCOORD3": out["TEXCOORD3"], "TEXCOORD4": out["TEXCOORD4"]}, {})
    assert frag.outputs["COLOR0"].tolist() == [[1.25, 1.0, 0.0, 1.0]]


@pytest.mark.parametrize(("decl", "message"), [
    ("sampler S[2];", "arrays of samplers are not supported"),
    ("float4 C[0];", "an array size must be a constant whole number of at least 1"),
    ("struct A { float x; }; float q(A a[2]) { return 0; }", "arrays of A are not supported"),
])
def test_arrays_that_are_refused_say_so(decl, message):
    call = "    A a[2]; c.x = q(a);" if "struct" in decl else ""
    assert message in error(effect_with(decl, call)).splitlines()[0]


# ---------------------------------------------------------------- shader variables


SHADERS = (
    "float4 one(float4 p : POSITION, out float4 c : COLOR0, uniform float k, uniform bool b) : POSITION\n"
    "{ c = float4(k, b ? 1 : 0, 0, 1); return p; }\n"
    "int CurNumBones = 1;\n"
    "VertexShader vsArray[3] = { compile vs_1_1 one(0.25, false), compile vs_2_0 one(0.5, true),\n"
    "                            compile vs_2_0 one(0.75, true) };\n"
    "VertexShader single = compile vs_1_1 one(1, true);\n"
    "PixelShader none_needed = compile ps_2_0 pink();\n"
)


@pytest.mark.parametrize(("state", "expected"), [
    ("VertexShader = (vsArray[CurNumBones]);", [0.5, 1.0, 0.0, 1.0]),   # the initializer, 1
    ("VertexShader = <vsArray[2]>;", [0.75, 1.0, 0.0, 1.0]),
    ("VertexShader = vsArray[1 - 1];", [0.25, 0.0, 0.0, 1.0]),
    ("VertexShader = <single>;", [1.0, 1.0, 0.0, 1.0]),
    ("VertexShader = (single);", [1.0, 1.0, 0.0, 1.0]),
    ("VertexShader = compile vs_1_1 one(1, true);", [1.0, 1.0, 0.0, 1.0]),
])
def test_shader_variables_arrays_and_compile_arguments(state, expected):
    text = SHADERS.replace("PixelShader none_needed = compile ps_2_0 pink();\n", "") + \
        f"technique T {{ pass P {{ {state} PixelShader = 0; }} }}\n"
    effect = parse(text)
    pass_ = effect.techniques[0].passes[0]
    assert pass_.fragment is None and pass_.state("PixelShader").value is None  # 0 is NULL
    assert evaluate(pass_.vertex, ONE_VERTEX, {}).outputs["COLOR0"].tolist() == [expected]


def test_a_shader_used_twice_is_compiled_once_and_unused_ones_never():
    # `pink` does not exist: the pixel shader variable is never used, so it is never compiled.
    text = SHADERS + "technique A { pass P { VertexShader = <single>; } pass Q { VertexShader = <single>; } }\n"
    a, b = parse(text).techniques[0].passes
    assert a.vertex is b.vertex


@pytest.mark.parametrize(("state", "at", "message"), [
    ("VertexShader = (vsArray[3]);", "3", "index 3 is out of range for shader array 'vsArray' (0..2)"),
    ("VertexShader = (vsArray);", "vsArray", "'vsArray' is an array of 3 shaders; pick one"),
    ("PixelShader = <single>;", "single", "'single' is a VertexShader; PixelShader needs a PixelShader"),
    ("VertexShader = <singel>;", "singel", "unknown shader 'singel' (did you mean 'single'?)"),
    ("VertexShader = 1;", "1", "VertexShader takes compile <profile> <function>(...), asm { ... }"),
    ("PixelShader = asm { ps_1_1 tex t4 mov r0, t0 };", "t4", "'t4' is not valid in ps_1_1, which has t0..t3"),
])
def test_bad_shader_values_are_located(state, at, message):
    text = SHADERS + f"technique T {{ pass P {{ {state} }} }}\n"
    rendered = error(text)
    line = text.count("\n", 0, text.index("technique T")) + 1
    col = text.splitlines()[line - 1].index(at) + 1
    head = rendered.splitlines()[0]
    assert head.startswith(f"t.fx:{line}:{col}: error: ") and message in head, rendered


def test_asm_blocks_are_captured_with_their_text_and_position():
    from ffpipe.diagnostics import Source
    from ffpipe.front.fx import ast
    from ffpipe.front.fx.parser import parse_source

    text = "PixelShader ps = asm\n{\n    ps_1_1\n    tex t0\n};\ntechnique T { pass P { PixelShader = <ps>; } }\n"
    tree = parse_source(Source("t.fx", text))
    decl = tree.items[0]
    assert isinstance(decl.init, ast.AsmBlock)
    assert decl.init.text == "\n    ps_1_1\n    tex t0\n"
    assert (decl.init.span.line, decl.init.span.col) == (1, 18)
    assert (decl.init.body_span.line, decl.init.body_span.col) == (2, 2)


# ---------------------------------------------------------------- loops and switch


def test_while_do_while_break_and_continue_unroll_to_known_values():
    text = effect_with("", (
        "    float acc = 0;\n"
        "    int i = 0;\n"
        "    [loop] while (i < 4) { acc += i; i++; }\n"                    # 0 + 1 + 2 + 3 = 6
        "    int j = 0;\n"
        "    do { acc += 10; j += 2; } while (j < 5);\n"                  # j = 2, 4, 6: three times, 36
        "    [unroll(10)] for (int k = 0; k < 10; k++) {\n"
        "        if (k == 3) break;\n"
        "        if (k == 1) continue;\n"
        "        acc += 100;\n"                                            # k = 0 and 2: 236
        "    }\n"
        "    c.x = acc;"))
    assert color(text)[0] == 236.0


def test_a_run_time_break_guards_the_rest_of_the_loop():
    text = effect_with("", (
        "    for (int k = 0; k < 4; k++) {\n"
        "        if (p.x > k * 0.25) continue;\n"     # skipped while x > 0.25 k
        "        c.x += 1;\n"
        "        if (p.y < k) break;\n"
        "        c.y += 1;\n"
        "    }"))
    rows = {"POSITION0": np.array([[0.3, 5.0, 0, 1], [0.6, 1.5, 0, 1], [0.0, -1.0, 0, 1]], np.float32)}
    got = color(text, inputs=rows)
    # x = 0.3: k = 0, 1 continue (0.3 > 0, 0.3 > 0.25); k = 2, 3 count x; y = 5 never breaks: x = 2, y = 2
    # x = 0.6: k = 0..2 continue (0.6 > 0.5); k = 3 counts x, then 1.5 < 3 breaks: x = 1, y = 0
    # x = 0.0: k = 0 counts x (0 > 0 is false), -1 < 0 breaks: x = 1, y = 0
    assert [row[:2] for row in got] == [[2.0, 2.0], [1.0, 0.0], [1.0, 0.0]]


@pytest.mark.parametrize(("mode", "expected"), [(1, 1.0), (2, 5.0), (3, 3.0), (7, 9.0), (-1, 9.0)])
def test_switch_with_fallthrough_and_default(mode, expected):
    text = effect_with("int Mode = 2;", (
        "    float s = 0;\n"
        "    switch (Mode) {\n"
        "    case 1: s = 1; break;\n"
        "    case 2: s = 2;\n"                 # falls through into case 3: 2 + 3 = 5
        "    case 3: s += 3; break;\n"
        "    default: s = 9;\n"
        "    }\n"
        "    c.x = s;"))
    assert color(text, {"Mode": mode})[0] == expected


def test_a_constant_switch_lowers_only_the_case_taken():
    text = effect_with("", (
        "    switch (2) { case 1: c.x = 1; break; case 2: case 4: c.x = 2; break; default: c.x = 3; }"))
    program = parse(text).techniques[0].passes[0].vertex
    assert not any(isinstance(s, ir.If) for s in program.body)
    assert color(text)[0] == 2.0


@pytest.mark.parametrize(("body", "at", "message"), [
    ("    int i = 0;\n    while (i < p.x) i++;", "< p.x",
     "the condition of a while loop must be known when the shader is compiled"),
    ("    float i = 0;\n    do { if (p.x > 0) i += 1; } while (i < 3);", "< 3",
     "the condition of a do-while loop must be known"),
    ("    break;", "break", "'break' outside a loop or switch"),
    ("    switch (1) { case 1: continue; }", "continue", "'continue' outside a loop"),
    ("    int i = 0;\n    while (i < 1000) i++;", "while", "the loop runs more than 256 times"),
    ("    switch (p.x) { case 0.5: c = 1; }", "0.5", "a case label must be a constant whole number"),
    ("    switch (1) { case 1: case 1 : c = 1; }", "1 : c", "case 1 appears twice in the switch"),
])
def test_loops_and_switches_that_cannot_be_unrolled_are_located(body, at, message):
    text = effect_with("", body)
    lines = text.splitlines()
    line = next(n for n, t in enumerate(lines, 1) if at in t and n > 3)
    col = lines[line - 1].index(at) + 1
    head = error(text).splitlines()[0]
    assert head.startswith(f"t.fx:{line}:{col}: error: ") and message in head, head


def test_int_array_index_type():
    # An index of any scalar type is converted to int, as HLSL converts it (truncation toward zero).
    program = parse(effect_with("float4 C[2];", "    c = C[true] + C[1.9];")).techniques[0].passes[0].vertex
    sums = [s.value for s in program.body if isinstance(s, ir.Assign) and isinstance(s.value, ir.Binary)]
    indices = [e.index for e in (sums[0].left, sums[0].right)]
    assert [(i.type, i.value) for i in indices] == [(INT, (1.0,)), (INT, (1.0,))]


def test_arrays_pass_to_functions_shared_or_copied():
    text = effect_with(
        "float4 C[2] = { {1, 2, 3, 4}, {5, 6, 7, 8} };\n"
        "float4 pick(float4 a[2], int i) { return a[i]; }\n"
        "float4 bump(float4 a[2]) { a[0] += 10; return a[0]; }\n"
        "void fill(out float2 t[2]) { t[0] = 1; t[1] = 2; }\n",
        "    float2 t[2];\n    fill(t);\n"
        "    c = pick(C, 1) + bump(C) + float4(t[0], t[1]);")
    # C[1] + (C[0] + 10) + (1, 1, 2, 2) = (5 + 11 + 1, 6 + 12 + 1, 7 + 13 + 2, 8 + 14 + 2)
    assert color(text) == [17.0, 19.0, 22.0, 24.0]


# ---------------------------------------------------------------- intrinsics of shader models 2 and 3


@pytest.mark.parametrize(("expr", "expected"), [
    ("degrees(3.14159265)", 180.0),
    ("radians(90)", 1.5707963),
    ("log10(1000)", 3.0),
    ("round(2.5) + round(-2.5) * 10", 3.0 - 20.0),          # halves round up: 3 and -2
    ("trunc(-2.75) + trunc(2.75) * 10", -2.0 + 20.0),
    ("ldexp(1.5, 3)", 12.0),                                 # 1.5 * 2^3
    ("atan2(1, -1)", 2.3561945),                             # 3 pi / 4
    ("acos(0.5) + asin(0.5)", 1.5707963),                    # pi/3 + pi/6
    ("atan(1)", 0.7853982),
    ("sinh(1) + cosh(1) - exp(1)", 0.0),                     # sinh + cosh = e
    ("tanh(0.5)", 0.46211716),
    ("determinant(float3x3(2, 0, 0, 1, 3, 0, 5, 7, 4))", 24.0),  # lower triangular: 2 * 3 * 4
    ("determinant(float2x2(1, 2, 3, 4))", -2.0),                 # 1 * 4 - 2 * 3
    ("determinant(float4x4(1,0,0,0, 0,2,0,0, 0,0,3,0, 9,9,9,4))", 24.0),
])
def test_scalar_intrinsics_by_their_definitions(expr, expected):
    got = color(effect_with("", f"    c.x = {expr};"))[0]
    assert got == pytest.approx(expected, abs=2e-5)


def test_vector_intrinsics_by_their_definitions():
    text = effect_with("", (
        "    float s, co;\n"
        "    sincos(0.5236, s, co);\n"                       # 30 degrees: (0.5, 0.866)
        "    float ip;\n"
        "    float fr = modf(-2.75, ip);\n"                   # ip = -2, fr = -0.75
        "    float4 l = lit(0.6, 0.5, 2);\n"                  # (1, 0.6, 0.25, 1)
        "    float4 dark = lit(-0.1, 0.5, 2);\n"              # n.l < 0: (1, 0, 0, 1)
        "    c = float4(s, co, ip + fr * 10, l.y + l.z * 10 + dark.y + dark.z);"))
    assert color(text) == pytest.approx([0.5, 0.866, -2.0 - 7.5, 0.6 + 2.5], abs=1e-4)


def test_geometric_intrinsics_by_their_definitions():
    text = effect_with("", (
        # refract straight through (eta 1) keeps the direction; total internal reflection gives 0:
        # i = (0.6, -0.8, 0), n = (0, 1, 0): dot = -0.8, k = 1 - 4 (1 - 0.64) = -0.44 < 0 for eta = 2
        "    float3 i = float3(0.6, -0.8, 0), n = float3(0, 1, 0);\n"
        "    float3 same = refract(i, n, 1.0);\n"
        "    float3 none = refract(i, n, 2.0);\n"
        # faceforward flips n when i and ng point the same way: -n * sign(dot(i, ng)) = -n * sign(-0.8) = n
        "    float3 f = faceforward(n, i, n);\n"
        "    float4 d = dst(float4(9, 2, 3, 9), float4(9, 5, 9, 7));\n"   # (1, 2 * 5, 3, 7)
        "    int4 b = D3DCOLORtoUBYTE4(float4(1, 0.5, 0, 0.2));\n"        # (0, 127, 255, 51) from .zyxw * 255.002
        "    c = float4(same.x + same.y * 10, dot(none, 1) + f.y, d.y + d.z * 100 + d.w * 1000, "
        "b.x + b.y + b.z * 1000 + b.w * 100000);"))
    got = color(text)
    # same = (0.6, -0.8, 0): 0.6 - 8; none = 0 and f = (0, 1, 0): 1; d: 10 + 300 + 7000
    assert got[:3] == pytest.approx([0.6 - 8.0, 1.0, 7310.0], abs=1e-4)
    assert got[3] == 0 + 127 + 255_000 + 5_100_000  # 0.5 * 255.001953 = 127.5 truncates to 127


def test_derivatives_are_taken_per_quad_row_and_column():
    # One 2x2 quad: corner c is pixel (c % 2, c // 2) in GL window space, y up. f = x + 10 y (GL y).
    text = ("float4 ps(float2 f : TEXCOORD0) : COLOR { return float4(ddx(f.x), ddy(f.x), fwidth(f.x), 1); }\n"
            "technique T { pass P { PixelShader = compile ps_2_0 ps(); } }\n")
    program = parse(text).techniques[0].passes[0].fragment
    f = np.array([[0.0, 0], [1.0, 0], [10.0, 0], [11.0, 0]], np.float32)
    out = evaluate(program, {"TEXCOORD0": f}, {}, quads=True).outputs["COLOR0"]
    # ddx = right - left = 1 in both rows; ddy runs down the screen (D3D9), against GL's y: 0 - 10 = -10
    assert out[:, :3].tolist() == [[1.0, -10.0, 11.0]] * 4
    assert evaluate(program, {"TEXCOORD0": f}, {}).outputs["COLOR0"][:, :3].tolist() == [[0.0, 0.0, 0.0]] * 4


@pytest.mark.parametrize(("call", "message"), [
    ("texCUBEgrad(S, p.xyz, p.xyz, p.xyz)", "'texCUBEgrad': sampling with explicit gradients is not supported"),
    ("tex3Dgrad(S, p.xyz, p.xyz, p.xyz)", "'tex3Dgrad': sampling with explicit gradients is not supported"),
    ("tex2Dgrad(S, p.xy, p.xy, p.xy)", "'tex2Dgrad': sampling with explicit gradients is not supported"),
    ("isnan(p)", "'isnan': isnan is not supported"),
    ("ddx(p)", "'ddx' is only available in a pixel shader"),
    ("fwidth(p)", "'fwidth' is only available in a pixel shader"),
])
def test_refused_intrinsics_are_named_at_the_call(call, message):
    text = effect_with("sampler S;", f"    c = {call};")
    head = error(text).splitlines()[0]
    line = text.splitlines().index(f"    c = {call};") + 1
    assert head.startswith(f"t.fx:{line}:9: error: {message}"), head


def test_tex1d_reads_the_middle_row():
    text = ("sampler S;\nfloat4 ps(float4 t : TEXCOORD0) : COLOR { return tex1D(S, t.x) + tex1Dproj(S, t); }\n"
            "technique T { pass P { PixelShader = compile ps_2_0 ps(); } }\n")
    program = parse(text).techniques[0].passes[0].fragment
    seen = []

    def sampler(coord, mode):
        seen.append((mode, coord[0].tolist()))
        return np.zeros((coord.shape[0], 4), np.float32)

    evaluate(program, {"TEXCOORD0": np.array([[0.25, 9, 9, 2.0]], np.float32)}, {}, {"S": sampler})
    # tex1D(u) is (u, 0.5); tex1Dproj (u, _, _, w) is (u, 0.5 w, 0, w), which divides to (u / w, 0.5)
    assert seen == [("plain", [0.25, 0.5]), ("proj", [0.25, 1.0, 0.0, 2.0])]


def test_remainder_keeps_the_sign_of_the_dividend():
    text = effect_with("int N = 7;", (
        "    int k = 0;\n"
        "    for (int i = 0; i < 6; i++) { if (i % 2 == 1) continue; k += i; }\n"   # 0 + 2 + 4
        "    float f = p.x * 22;\n"                                                 # 5.5
        "    f %= 2;\n"                                                             # fmod(5.5, 2) = 1.5
        "    c = float4(k, f, N % 4, -N % 4);"))                                    # 7 % 4 = 3, -7 % 4 = -3
    assert color(text) == [6.0, 1.5, 3.0, -3.0]
    assert color(effect_with("", "    c.x = -5.5 % 2;"))[0] == -1.5  # folded: fmod(-5.5, 2)


def test_static_globals_may_be_computed_and_written():
    text = effect_with(
        "static const float3 L = normalize(float3(0, 3, 4));\n"   # (0, 0.6, 0.8), computed in the program
        "static float Count = 1;\n"                               # written by the shader: its own copy
        "static const float K = 2;\n"
        "void bump() { Count += K; }\n",
        "    bump();\n    bump();\n"                               # 1 + 2 + 2
        "    c = float4(L, Count);")
    assert color(text) == pytest.approx([0.0, 0.6, 0.8, 5.0])
    assert "cannot assign to constant 'K'" in error(effect_with("static const float K = 2;", "    K = 3;"))


def test_cube_and_volume_reads_type_check():
    text = (
        "textureCUBE Env < string ResourceName = \"sky.dds\"; >;\n"
        "samplerCUBE EnvSampler = sampler_state { Texture = <Env>; };\n"
        "sampler1D Ramp; sampler3D Vol; sampler Any;\n"
        "float4 reflect_ps(float3 r : TEXCOORD0) : COLOR { return texCUBE(EnvSampler, r); }\n"
        "float4 plain_ps(float3 r : TEXCOORD0) : COLOR { return tex1D(Ramp, r.x); }\n"
        "float4 volume_ps(float3 r : TEXCOORD0) : COLOR { return tex3D(Vol, r); }\n"
        "technique Reflective { pass P { PixelShader = compile ps_2_0 reflect_ps(); } }\n"
        "technique Volume { pass P { PixelShader = compile ps_2_0 volume_ps(); } }\n"
        "technique Fallback { pass P { PixelShader = compile ps_2_0 plain_ps(); } }\n")
    effect = parse(text)
    reflective, volume, fallback = effect.techniques
    assert reflective.error is None and fallback.error is None and volume.error is None
    (read,) = [s for s in reflective.passes[0].fragment.samplers]
    assert (read.name, str(read.type)) == ("EnvSampler", "samplerCUBE")
    assert str(volume.passes[0].fragment.samplers[0].type) == "sampler3D"
    # tex3D takes (u, v, w), tex3Dproj/bias/lod a float4; a volume read of a 2D sampler is an error
    wrong = parse(text.replace("tex3D(Vol, r)", "tex3D(Vol, r.xy)")).techniques[1].error
    assert wrong.render().startswith("t.fx:6:68: error: the coordinate of 'tex3D' must be float3, got float2")
    wrong = parse(text.replace("tex3D(Vol, r)", "tex3Dproj(Vol, r)")).techniques[1].error
    assert "the coordinate of 'tex3Dproj' must be float4, got float3" in wrong.render()
    wrong = parse(text.replace("tex3D(Vol, r)", "tex3D(EnvSampler, r)")).techniques[1].error
    assert wrong.render().startswith("t.fx:6:63: error: 'tex3D' reads a sampler3D, but 'EnvSampler' is a samplerCUBE")
    wrong = parse(text.replace("tex3D(Vol, r)", "tex2D(Vol, r.xy)")).techniques[1].error
    assert wrong.render().startswith("t.fx:6:63: error: 'tex2D' reads a sampler2D, but 'Vol' is a sampler3D")
    # an untyped `sampler` read by tex3D is a volume sampler
    untyped = parse(text.replace("tex3D(Vol, r)", "tex3Dlod(Any, r.xyzz)")).techniques[1]
    assert untyped.error is None and str(untyped.passes[0].fragment.samplers[0].type) == "sampler3D"
    # a 2D read of a cube sampler, and a cube read of a 2D one, are errors at the sampler argument
    wrong = parse(text.replace("texCUBE(EnvSampler, r)", "tex2D(EnvSampler, r.xy)")).techniques[0].error
    assert wrong.render().startswith("t.fx:4:64: error: 'tex2D' reads a sampler2D, but 'EnvSampler' is a samplerCUBE")
    wrong = parse(text.replace("texCUBE(EnvSampler, r)", "texCUBE(Ramp, r)")).techniques[0].error
    assert wrong.render().startswith("t.fx:4:66: error: 'texCUBE' reads a samplerCUBE, but 'Ramp' is a sampler2D")
    # texCUBEproj/bias/lod take a float4; an untyped `sampler` read by texCUBE is a cube sampler
    wrong = parse(text.replace("texCUBE(EnvSampler, r)", "texCUBElod(EnvSampler, r)")).techniques[0].error
    assert "the coordinate of 'texCUBElod' must be float4, got float3" in wrong.render()
    untyped = parse(text.replace("texCUBE(EnvSampler, r)", "texCUBEbias(Any, r.xyzz)")).techniques[0]
    assert untyped.error is None and str(untyped.passes[0].fragment.samplers[0].type) == "samplerCUBE"
    assert [s.name for s in fallback.passes[0].fragment.samplers] == ["Ramp"]


def test_two_parameters_on_one_register_warn():
    from ffpipe.diagnostics import Diagnostics

    diagnostics = Diagnostics()
    parse(effect_with(
        "float4x3 M : register(c4);\n"          # column-major by default: three registers, c4..c6
        "row_major float4x3 R : register(c10);\n"  # one per row: c10..c13
        "float4 A : register(c7);\n"            # free
        "float4 B : register(c6);\n"            # M's last column
        "float4 C[2] : register(c13);\n",       # c13..c14: R's last row
        ""), diagnostics)
    heads = [w.splitlines()[0] for w in diagnostics.warnings]
    assert heads == ["t.fx:4:21: warning: register c6 of 'B' is also bound to 'M'",
                     "t.fx:5:24: warning: register c13 of 'C' is also bound to 'R'"]


def test_run_time_component_and_row_indices_select_and_clamp():
    text = effect_with("float4x4 M = {1,2,3,4, 5,6,7,8, 9,10,11,12, 13,14,15,16};", (
        "    float4 v = float4(10, 20, 30, 40);\n"
        "    int k = p.x * 8;\n"                         # int(0.25 * 8) = 2
        "    c = float4(v[k], v[k + 5], v[-k], M[k + 1].y);"))   # 30, v[7] -> 40, v[-2] -> 10, M[3].y = 14
    assert color(text) == [30.0, 40.0, 10.0, 14.0]
