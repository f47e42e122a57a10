"""emit_pass: the interface maps the runtime binds by, stage linking, targets and errors."""

from __future__ import annotations

import pytest
from glsl_kit import (
    const,
    every_node_pass,
    fragment,
    input_,
    output,
    passthrough_vertex,
    ref,
    sampler,
    simple_pass,
    uniform,
    vertex,
)

from ffpipe.back.glsl import emit_pass, emit_program
from ffpipe.diagnostics import FfpipeError, UsageError
from ffpipe.ir.module import Pass
from ffpipe.ir.nodes import Assign, Binary, Construct, Sample
from ffpipe.ir.types import FLOAT, FLOAT2, FLOAT3, FLOAT4, FLOAT4X4


def test_interface_maps_name_uniforms_samplers_attributes_and_varyings():
    glsl = emit_pass(every_node_pass())
    assert {name: var.name for name, var in glsl.uniforms.items()} == {
        "u_WorldViewProj": "WorldViewProj", "u_World": "World", "u_M43": "M43",
        "u_ffp_alpha_ref": "ffp_alpha_ref", "u_flag": "flag"}
    assert glsl.samplers == {"s_heights": "heights", "s_stage0": "stage0"}
    assert glsl.attributes == {"POSITION0": "a_POSITION0", "NORMAL0": "a_NORMAL0", "TEXCOORD0": "a_TEXCOORD0"}
    assert glsl.varyings == {"TEXCOORD0": "v_TEXCOORD0", "COLOR0": "v_COLOR0", "TEXCOORD1": "v_TEXCOORD1"}
    assert glsl.half_pixel == "u_half_pixel"


def test_only_attributes_the_vertex_program_reads_are_inputs():
    pos, unused = input_("POSITION0", FLOAT4), input_("NORMAL0", FLOAT3)
    out = output("POSITION0", FLOAT4)
    vs = vertex([Assign(out, ref(pos))], [out], inputs=[pos, unused])
    glsl = emit_pass(Pass("P", vertex=vs, fragment=fragment([])))
    assert glsl.attributes == {"POSITION0": "a_POSITION0"}
    assert "a_NORMAL0" not in glsl.vertex


def test_a_uniform_shared_by_both_programs_is_declared_once_per_stage_under_one_name():
    wvp_v, wvp_f = uniform("Tint", FLOAT4), uniform("Tint", FLOAT4)
    pos, out = input_("POSITION0", FLOAT4), output("POSITION0", FLOAT4)
    vs = vertex([Assign(out, Binary("*", ref(pos), ref(wvp_v), FLOAT4))], [out], inputs=[pos],
                uniforms=[wvp_v])
    color = output("COLOR0", FLOAT4, "color")
    fs = fragment([Assign(color, ref(wvp_f))], color, uniforms=[wvp_f])
    glsl = emit_pass(Pass("P", vertex=vs, fragment=fs))
    assert list(glsl.uniforms) == ["u_Tint"]
    assert "uniform vec4 u_Tint;" in glsl.vertex and "uniform vec4 u_Tint;" in glsl.fragment


def test_a_uniform_with_two_types_is_an_error():
    a, b = uniform("X", FLOAT4), uniform("X", FLOAT3)
    pos, out = input_("POSITION0", FLOAT4), output("POSITION0", FLOAT4)
    vs = vertex([Assign(out, ref(a))], [out], inputs=[pos], uniforms=[a])
    color = output("COLOR0", FLOAT4, "color")
    fs = fragment([Assign(color, Construct(FLOAT4, (ref(b), const(1.0))))], color, uniforms=[b])
    with pytest.raises(FfpipeError, match="'X' is float4 in one program and float3"):
        emit_pass(Pass("P", vertex=vs, fragment=fs))


def test_a_parameter_named_like_the_half_pixel_uniform_gets_another_name():
    hp = uniform("half_pixel", FLOAT4)
    color = output("COLOR0", FLOAT4, "color")
    glsl = emit_pass(simple_pass(fragment([Assign(color, ref(hp))], color, uniforms=[hp])))
    assert list(glsl.uniforms) == ["u_half_pixel_1"]
    assert "uniform vec2 u_half_pixel;" in glsl.vertex


def test_a_fragment_input_wider_than_the_vertex_output_reads_zero_zero_one():
    uv = input_("TEXCOORD0", FLOAT4)
    color = output("COLOR0", FLOAT4, "color")
    fs = fragment([Assign(color, ref(uv))], color, inputs=[uv])
    glsl = emit_pass(simple_pass(fs, {"TEXCOORD0": FLOAT2}))
    assert "in vec2 v_TEXCOORD0;" in glsl.fragment
    assert "vec4 i_TEXCOORD0 = vec4(v_TEXCOORD0.x, v_TEXCOORD0.y, 0.0, 1.0);" in glsl.fragment


def test_a_fragment_input_the_vertex_does_not_write_is_a_constant():
    spec = input_("COLOR1", FLOAT4)
    color = output("COLOR0", FLOAT4, "color")
    glsl = emit_pass(simple_pass(fragment([Assign(color, ref(spec))], color, inputs=[spec])))
    assert "COLOR1" not in glsl.varyings
    assert "vec4 i_COLOR1 = vec4(0.0, 0.0, 0.0, 1.0);  // not written by the vertex program" in glsl.fragment


def test_varyings_keep_one_name_on_both_sides():
    uv = input_("TEXCOORD3", FLOAT2)
    color = output("COLOR0", FLOAT4, "color")
    fs = fragment([Assign(color, Construct(FLOAT4, (ref(uv), const(0.0, 1.0))))], color, inputs=[uv])
    glsl = emit_pass(simple_pass(fs, {"TEXCOORD3": FLOAT2}))
    assert "out vec2 v_TEXCOORD3;" in glsl.vertex and "in vec2 v_TEXCOORD3;" in glsl.fragment


@pytest.mark.parametrize(("target", "first", "precision"), [
    ("glsl330", "#version 330 core", False),
    ("glsl300es", "#version 300 es", True),
])
def test_targets_set_the_version_and_precision(target, first, precision):
    glsl = emit_pass(every_node_pass(), target)
    for source in (glsl.vertex, glsl.fragment):
        assert source.splitlines()[0] == first
        assert ("precision highp float;" in source) is precision


def test_an_unknown_target_is_a_usage_error():
    with pytest.raises(UsageError, match="glsl330"):
        emit_pass(every_node_pass(), "hlsl")


def test_a_pass_without_a_fragment_program_is_an_error():
    with pytest.raises(FfpipeError, match="lower_pass"):
        emit_pass(Pass("P0", vertex=passthrough_vertex({"POSITION0": FLOAT4})))


def test_a_vertex_program_without_position_is_an_error():
    uv = output("TEXCOORD0", FLOAT2)
    with pytest.raises(FfpipeError, match="POSITION"):
        emit_program(vertex([Assign(uv, const(0.0, 0.0))], [uv]))


def test_a_sampler_in_the_vertex_program_is_declared_there():
    tex, pos, out = sampler("hm"), input_("POSITION0", FLOAT4), output("POSITION0", FLOAT4)
    vs = vertex([Assign(out, Sample(tex, ref(pos), "lod"))], [out], inputs=[pos], samplers=[tex])
    glsl = emit_pass(Pass("P", vertex=vs, fragment=fragment([])))
    assert glsl.samplers == {"s_hm": "hm"}
    assert "uniform sampler2D s_hm;" in glsl.vertex


def test_matrix_uniform_declarations_follow_the_layout_convention():
    from ffpipe.ir.types import mat

    m43, m4 = uniform("M43", mat(4, 3)), uniform("M4", FLOAT4X4)
    pos, out = input_("POSITION0", FLOAT4), output("POSITION0", FLOAT4)
    from ffpipe.ir.nodes import Call

    body = [Assign(out, Construct(FLOAT4, (Call("mul", (ref(pos), ref(m43)), FLOAT3), const(1.0)))),
            Assign(out, Call("mul", (ref(out), ref(m4)), FLOAT4))]
    source = emit_program(vertex(body, [out], inputs=[pos], uniforms=[m43, m4])).source
    assert "uniform mat4x3 u_M43;" in source  # float4x3: 4 HLSL rows -> 4 GLSL columns of 3
    assert "uniform mat4 u_M4;" in source


def test_a_texture_program_is_not_emitted():
    from ffpipe.ir.nodes import TEXTURE, Program

    with pytest.raises(UsageError, match="texture"):
        emit_program(Program(TEXTURE, "Fn"))


def test_a_float_scalar_input_of_the_vertex_is_declared_float():
    fog = input_("FOG0", FLOAT)
    pos, out = input_("POSITION0", FLOAT4), output("POSITION0", FLOAT4)
    body = [Assign(out, Binary("*", ref(pos), ref(fog), FLOAT4))]
    source = emit_program(vertex(body, [out], inputs=[pos, fog])).source
    assert "in float a_FOG0;" in source


def test_the_header_names_the_effect_file_without_its_folder():
    from ffpipe.diagnostics import Source, Span

    fs = fragment([])
    fs.span = Span(Source("/somewhere/on/this/machine/velvet.fx", "x\n" * 70), 65, 1)
    source = emit_program(fs).source
    assert "// from velvet.fx:65" in source
    assert "/somewhere" not in source
