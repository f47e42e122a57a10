"""Statements: masked assignment, if/else, discard, comments, #line provenance, locals at the top of main."""

from __future__ import annotations

import pytest
from glsl_kit import const, fragment, local, output, passthrough_vertex, ref, uniform, vertex

from ffpipe.back.glsl import emit_program
from ffpipe.diagnostics import NOWHERE, FfpipeError, Source, Span
from ffpipe.ir.nodes import TRUE, Assign, Binary, Comment, Discard, If
from ffpipe.ir.types import BOOL, FLOAT, FLOAT3, FLOAT4

SRC = Source("demo.fx", "\n" * 30)


def body_lines(program) -> list[str]:
    source = emit_program(program).source
    main = source.split("void main()\n{\n", 1)[1]
    return [line.rstrip() for line in main.splitlines()]


def test_masked_assignment_names_the_written_components():
    v = local("v", FLOAT4)
    lines = body_lines(fragment([Assign(v, const(1.0, 2.0), mask=(0, 2))], locals_=[v]))
    assert "    l_v.xz = vec2(1.0, 2.0);" in lines


def test_if_else_blocks_are_indented():
    s, v = uniform("s", FLOAT), local("v", FLOAT)
    cond = Binary(">", ref(s), const(0.5), BOOL)
    lines = body_lines(fragment([If(cond, [Assign(v, const(1.0))], [Assign(v, const(2.0))])],
                                uniforms=[s], locals_=[v]))
    start = lines.index("    if (u_s > 0.5) {")
    assert lines[start:start + 5] == ["    if (u_s > 0.5) {", "        l_v = 1.0;", "    } else {",
                                      "        l_v = 2.0;", "    }"]


def test_if_without_else_has_no_else_branch():
    s, v = uniform("s", BOOL), local("v", FLOAT)
    lines = body_lines(fragment([If(ref(s), [Assign(v, const(1.0))])], uniforms=[s], locals_=[v]))
    assert "    } else {" not in lines


def test_discard_is_conditional_or_unconditional():
    s = uniform("s", FLOAT)
    body = [Discard(Binary("<", ref(s), const(0.5), BOOL)), Discard(TRUE)]
    lines = body_lines(fragment(body, uniforms=[s]))
    assert "    if (u_s < 0.5) discard;" in lines
    assert "    discard;" in lines


def test_discard_in_a_vertex_program_is_an_error():
    with pytest.raises(FfpipeError, match="discard"):
        emit_program(vertex([Discard(TRUE)], [output("POSITION0", FLOAT4)]))


def test_comments_become_line_comments():
    lines = body_lines(fragment([Comment("stage 0: ColorOp = MODULATE4X\nstage 1: DISABLE")]))
    assert "    // stage 0: ColorOp = MODULATE4X" in lines
    assert "    // stage 1: DISABLE" in lines


def test_line_directives_point_back_to_the_effect_only_when_the_line_changes():
    v = local("v", FLOAT)
    body = [Assign(v, const(1.0), span=Span(SRC, 12, 5)), Assign(v, const(2.0), span=Span(SRC, 12, 9)),
            Assign(v, const(3.0), span=Span(SRC, 14, 5)), Assign(v, const(4.0)),
            Assign(v, const(5.0), span=NOWHERE)]
    lines = body_lines(fragment(body, locals_=[v]))
    directives = [line for line in lines if line.startswith("#line")]
    assert directives == ["#line 12", "#line 14"]
    assert lines[lines.index("#line 12") + 1] == "    l_v = 1.0;"
    assert lines[lines.index("#line 12") + 2] == "    l_v = 2.0;"
    assert lines[lines.index("#line 14") + 1] == "    l_v = 3.0;"


def test_locals_are_declared_and_zeroed_at_the_top_of_main():
    a, b = local("a", FLOAT3), local("b", BOOL)
    body = [Comment("first statement"), Assign(a, const(1.0, 2.0, 3.0))]
    lines = body_lines(fragment(body, locals_=[a, b]))
    first_statement = lines.index("    // first statement")
    assert lines.index("    vec3 l_a = vec3(0.0);") < first_statement
    assert lines.index("    bool l_b = false;") < first_statement
    assert lines.index("    f_COLOR0 = vec4(0.0);") < first_statement


def test_two_locals_with_one_name_stay_two_variables():
    first, second = local("t", FLOAT), local("t", FLOAT)
    color = output("COLOR0", FLOAT4, "color")
    from ffpipe.ir.nodes import Construct

    body = [Assign(first, const(1.0)), Assign(second, const(2.0)),
            Assign(color, Construct(FLOAT4, (ref(first), ref(second), const(0.0), const(1.0))))]
    lines = body_lines(fragment(body, color, locals_=[first, second]))
    assert "    l_t = 1.0;" in lines
    assert "    l_t_1 = 2.0;" in lines
    assert "    f_COLOR0 = vec4(l_t, l_t_1, 0.0, 1.0);" in lines


def test_hlsl_names_that_are_glsl_keywords_are_safe():
    names = [local(n, FLOAT) for n in ("texture", "input", "mix", "gl_Position", "a__b")]
    lines = body_lines(fragment([Assign(v, const(1.0)) for v in names], locals_=names))
    for glsl in ("l_texture", "l_input", "l_mix", "l_gl_Position", "l_a_b"):
        assert f"    {glsl} = 1.0;" in lines


def test_the_vertex_shader_ends_with_the_clip_space_conversion():
    lines = body_lines(passthrough_vertex({"POSITION0": FLOAT4}))
    tail = [line for line in lines if line.strip()][-4:]
    assert tail == ["    gl_Position = o_POSITION0;",
                    "    gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;",
                    "    gl_Position.xy += u_half_pixel * gl_Position.w;",
                    "}"]
