"""The strict check: glslangValidator accepts what the back end writes, for both targets."""

from __future__ import annotations

import pytest
from glsl_kit import every_node_pass

from ffpipe.back.glsl import TARGETS, emit_pass, glslang_validate
from ffpipe.back.glsl import glslang as glslang_module
from ffpipe.diagnostics import EnvironmentUnavailable, UsageError
from tests.environment import require_glslang


@pytest.mark.parametrize("target", list(TARGETS))
def test_every_node_kind_compiles_under_glslang(target):
    require_glslang()
    glsl = emit_pass(every_node_pass(), target)
    assert glslang_validate(glsl.vertex, "vertex") is None
    assert glslang_validate(glsl.fragment, "fragment") is None


def test_glslang_rejects_a_broken_shader_with_its_log():
    require_glslang()
    log = glslang_validate("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(x); }\n", "fragment")
    assert log is not None and "'x' : undeclared identifier" in log


def test_glslang_checks_the_stage_by_its_suffix():
    require_glslang()
    vertex_only = "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n"
    assert glslang_validate(vertex_only, "vert") is None
    assert glslang_validate(vertex_only, "fragment") is not None  # gl_Position is not a fragment output


def test_glslang_is_stricter_than_needed_for_integer_mix():
    # mix(ivec, ivec, bvec) is GLSL 4.50; in 3.30 it needs an extension, which is why per-component
    # integer selects go through the ffpipe_select helper.
    require_glslang()
    src = ("#version 330 core\nout vec4 c;\nvoid main() { ivec3 i = ivec3(1);\n"
           "c = vec4(mix(ivec3(0), i, bvec3(true)), 1.0); }\n")
    assert glslang_validate(src, "fragment") is not None


def test_texture2D_is_rejected_by_the_es_target():
    require_glslang()
    src = ("#version 300 es\nprecision highp float;\nuniform sampler2D s;\nout vec4 c;\n"
           "void main() { c = texture2D(s, vec2(0.0)); }\n")
    assert glslang_validate(src, "fragment") is not None


def test_a_missing_tool_raises_environment_unavailable(monkeypatch):
    monkeypatch.setattr(glslang_module.shutil, "which", lambda _name: None)
    with pytest.raises(EnvironmentUnavailable, match="glslangValidator"):
        glslang_validate("#version 330 core\nvoid main() {}\n", "vertex")


def test_an_unknown_stage_is_a_usage_error():
    with pytest.raises(UsageError):
        glslang_validate("", "geometry")
