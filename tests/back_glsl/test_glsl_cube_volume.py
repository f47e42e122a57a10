"""Cube map and volume reads in GLSL: samplerCube and sampler3D uniforms (sampler3D highp under GLSL ES,
which gives it no default precision) and the four read modes, in both stages and both targets."""

from __future__ import annotations

import pytest

from ffpipe.back.glsl import TARGETS, emit_pass, glslang_validate
from ffpipe.front import parse_text
from tests.environment import require_glslang

EFFECT = """
sampler{kind} Tex;
float4 vs(float4 p : POSITION, out float4 t : TEXCOORD0) : POSITION {{ t = tex{kind}lod(Tex, p); return p; }}
float4 ps(float4 r : TEXCOORD0) : COLOR
{{
    return tex{kind}(Tex, r.xyz) + tex{kind}proj(Tex, r) + tex{kind}bias(Tex, r) + tex{kind}lod(Tex, r);
}}
technique T {{ pass P {{ VertexShader = compile vs_3_0 vs(); PixelShader = compile ps_3_0 ps(); }} }}
"""


@pytest.mark.parametrize("target", list(TARGETS))
@pytest.mark.parametrize(("kind", "glsl_type"), [("CUBE", "samplerCube"), ("3D", "sampler3D")])
def test_cube_and_volume_reads_compile_under_glslang(target, kind, glsl_type):
    require_glslang()
    effect = parse_text(EFFECT.format(kind=kind), "tex.fx")
    assert effect.techniques[0].error is None
    glsl = emit_pass(effect.techniques[0].passes[0], target)
    assert glslang_validate(glsl.vertex, "vertex") is None, glsl.vertex
    assert glslang_validate(glsl.fragment, "fragment") is None, glsl.fragment
    precision = "highp " if target == "glsl300es" and kind == "3D" else ""
    assert f"uniform {precision}{glsl_type} s_Tex;" in glsl.fragment
    # a vertex shader has no derivatives: its read takes the level in w
    assert "textureLod(s_Tex, " in glsl.vertex and "texture(s_Tex" not in glsl.vertex, glsl.vertex
    # GLSL has no projective cube read: both divide by w themselves
    for call in ("texture(s_Tex, v_TEXCOORD0.xyz)", "texture(s_Tex, v_TEXCOORD0.xyz / v_TEXCOORD0.w)",
                 "texture(s_Tex, v_TEXCOORD0.xyz, v_TEXCOORD0.w)", "textureLod(s_Tex, v_TEXCOORD0.xyz, v_TEXCOORD0.w)"):
        assert call in glsl.fragment, glsl.fragment
