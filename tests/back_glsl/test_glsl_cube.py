"""Cube map reads in GLSL: samplerCube uniforms and the four read modes, in both stages and both targets."""

from __future__ import annotations

import pytest

from ffpipe.back.glsl import TARGETS, emit_pass, glslang_validate
from ffpipe.front import parse_text
from tests.environment import require_glslang

EFFECT = """
samplerCUBE Env;
float4 vs(float4 p : POSITION, out float4 t : TEXCOORD0) : POSITION { t = texCUBElod(Env, p); return p; }
float4 ps(float4 r : TEXCOORD0) : COLOR
{
    return texCUBE(Env, r.xyz) + texCUBEproj(Env, r) + texCUBEbias(Env, r) + texCUBElod(Env, r);
}
technique T { pass P { VertexShader = compile vs_3_0 vs(); PixelShader = compile ps_3_0 ps(); } }
"""


@pytest.mark.parametrize("target", list(TARGETS))
def test_cube_reads_compile_under_glslang(target):
    require_glslang()
    effect = parse_text(EFFECT, "cube.fx")
    assert effect.techniques[0].error is None
    glsl = emit_pass(effect.techniques[0].passes[0], target)
    assert glslang_validate(glsl.vertex, "vertex") is None, glsl.vertex
    assert glslang_validate(glsl.fragment, "fragment") is None, glsl.fragment
    assert "uniform samplerCube s_Env;" in glsl.fragment
    # a vertex shader has no derivatives: its read takes the level in w
    assert "textureLod(s_Env, " in glsl.vertex and "texture(s_Env" not in glsl.vertex, glsl.vertex
    for call in ("texture(s_Env, v_TEXCOORD0.xyz)", "texture(s_Env, v_TEXCOORD0.xyz / v_TEXCOORD0.w)",
                 "texture(s_Env, v_TEXCOORD0.xyz, v_TEXCOORD0.w)", "textureLod(s_Env, v_TEXCOORD0.xyz, v_TEXCOORD0.w)"):
        assert call in glsl.fragment, glsl.fragment
