"""What the GLSL says for points, point sprites and flat shading, and that glslangValidator accepts it."""

from __future__ import annotations

import dataclasses

import pytest
from glsl_kit import fragment, input_, output, passthrough_vertex, ref, simple_pass

from ffpipe.back.glsl import TARGETS, emit_pass, glslang_validate
from ffpipe.diagnostics import UsageError
from ffpipe.ir.module import Pass, RenderState
from ffpipe.ir.nodes import Assign
from ffpipe.ir.types import FLOAT, FLOAT2, FLOAT4
from tests.environment import require_glslang


def colour_and_uv_pass(render: RenderState, psize: bool = False) -> Pass:
    """COLOR0 and TEXCOORD0 (float2) into the colour: (c.r, c.g, u, v); the vertex program may write PSIZE."""
    c, uv = input_("COLOR0", FLOAT4), input_("TEXCOORD0", FLOAT2)
    color = output("COLOR0", FLOAT4, "color")
    body = [Assign(color, ref(c)), Assign(color, ref(uv), mask=(2, 3))]
    varyings = {"COLOR0": FLOAT4, "TEXCOORD0": FLOAT2, **({"PSIZE0": FLOAT} if psize else {})}
    p = simple_pass(fragment(body, color, inputs=[c, uv]), varyings)
    return dataclasses.replace(p, render=render)


def lines_with(source: str, text: str) -> list[str]:
    """Declarations (and the point size) that mention `text`."""
    return [line.strip() for line in source.splitlines() if text in line and " = v_" not in line]


def test_triangles_and_lines_write_no_point_size():
    p = colour_and_uv_pass(RenderState(), psize=True)
    for primitive in ("triangles", "lines"):
        glsl = emit_pass(p, primitive=primitive)
        assert "gl_PointSize" not in glsl.vertex and glsl.point_size is None


def test_points_take_the_render_state_size_clamped():
    glsl = emit_pass(colour_and_uv_pass(RenderState()), primitive="points")
    assert lines_with(glsl.vertex, "gl_PointSize") == [
        "gl_PointSize = clamp(u_point_size.x, u_point_size.y, u_point_size.z);"]
    assert "uniform vec3 u_point_size;" in glsl.vertex and glsl.point_size == "u_point_size"


def test_point_filled_triangles_size_their_points_and_wireframes_do_not():
    assert "gl_PointSize" in emit_pass(colour_and_uv_pass(RenderState(fill_mode=1))).vertex
    assert "gl_PointSize" not in emit_pass(colour_and_uv_pass(RenderState(fill_mode=2))).vertex
    assert "gl_PointSize" not in emit_pass(colour_and_uv_pass(RenderState(fill_mode=1)), primitive="lines").vertex


def test_points_take_the_vertex_programs_psize_clamped():
    glsl = emit_pass(colour_and_uv_pass(RenderState(), psize=True), primitive="points")
    assert lines_with(glsl.vertex, "gl_PointSize") == [
        "gl_PointSize = clamp(v_PSIZE0, u_point_size.y, u_point_size.z);"]


def test_flat_shading_makes_the_colours_flat_on_both_sides_and_nothing_else():
    glsl = emit_pass(colour_and_uv_pass(RenderState(flat_shading=True)))
    assert lines_with(glsl.vertex, "v_COLOR0;") == ["flat out vec4 v_COLOR0;  // COLOR0"]
    assert lines_with(glsl.fragment, "v_COLOR0;") == ["flat in vec4 v_COLOR0;  // COLOR0"]
    assert lines_with(glsl.fragment, "v_TEXCOORD0;") == ["in vec2 v_TEXCOORD0;  // TEXCOORD0"]
    smooth = emit_pass(colour_and_uv_pass(RenderState()))
    assert lines_with(smooth.fragment, "v_COLOR0;") == ["in vec4 v_COLOR0;  // COLOR0"]


def test_point_sprites_read_gl_point_coord_for_texture_coordinates_only_when_drawing_points():
    p = colour_and_uv_pass(RenderState(point_sprite=True))
    sprite = emit_pass(p, primitive="points").fragment
    assert "vec4(gl_PointCoord, 0.0, 1.0).xy" in sprite
    assert "in vec2 v_TEXCOORD0" not in sprite and "in vec4 v_COLOR0;" in sprite
    assert "gl_PointCoord" not in emit_pass(p, primitive="triangles").fragment
    assert "gl_PointCoord" not in emit_pass(colour_and_uv_pass(RenderState()), primitive="points").fragment


def test_an_unknown_primitive_kind_is_a_usage_error():
    with pytest.raises(UsageError, match="unknown primitive kind 'quads'"):
        emit_pass(colour_and_uv_pass(RenderState()), primitive="quads")


@pytest.mark.parametrize("target", list(TARGETS))
@pytest.mark.parametrize(("render", "primitive", "psize"), [
    (RenderState(flat_shading=True), "triangles", False), (RenderState(flat_shading=True), "lines", False),
    (RenderState(point_sprite=True, flat_shading=True), "points", True),
    (RenderState(point_sprite=True), "points", False)])
def test_point_and_flat_shaders_compile_under_glslang(target, render, primitive, psize):
    require_glslang()
    glsl = emit_pass(colour_and_uv_pass(render, psize), target, primitive)
    assert glslang_validate(glsl.vertex, "vertex") is None, glsl.vertex
    assert glslang_validate(glsl.fragment, "fragment") is None, glsl.fragment


def test_a_vector_psize_sizes_the_point_by_its_first_component():
    p = colour_and_uv_pass(RenderState())
    p.vertex = passthrough_vertex({"POSITION0": FLOAT4, "COLOR0": FLOAT4, "TEXCOORD0": FLOAT2, "PSIZE0": FLOAT2})
    glsl = emit_pass(p, primitive="points")
    assert lines_with(glsl.vertex, "gl_PointSize") == [
        "gl_PointSize = clamp(v_PSIZE0.x, u_point_size.y, u_point_size.z);"]
