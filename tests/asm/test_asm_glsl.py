"""The GLSL of assembly constructs the shipped effects do not use (relative addressing, dynamic branches,
the break flag, predication, texkill, projected and biased reads) passes glslangValidator on both targets,
and the GPU renders the same image as the interpreter for a dynamic loop with a break."""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe import api
from ffpipe.load import load_text
from tests.environment import require_gl, require_glslang

VS_HEAD = "float4x4 WVP : WorldViewProjection;\n"
CASES = {
    "relative": ("vs_2_0\ndcl_position v0\ndcl_texcoord0 v1\ndef c8, 1.6, 0, 0, 0\nm4x4 oPos, v0, c0\n"
                 "mova a0.x, c8.x\nmov oD0, c[a0.x + 4]\n", "ps_2_0\ndcl v0\nmov oC0, v0\n"),
    "break": ("vs_2_x\ndcl_position v0\ndef c8, 0, 0, 0, 0\ndef c9, 0.125, 0.125, 0.125, 0.125\n"
              "defi i0, 8, 0, 0, 0\nm4x4 oPos, v0, c0\nmov r0, c8\nrep i0\nadd r0, r0, c9\n"
              "break_ge r0.x, v0.x\nendrep\nmov oD0, r0\n", "ps_2_0\ndcl v0\nmov oC0, v0\n"),
    "predicate": ("vs_2_x\ndcl_position v0\ndef c8, 0, 0, 0, 0\ndef c9, 1, 1, 1, 1\nm4x4 oPos, v0, c0\n"
                  "setp_gt p0, v0, c8\nmov r0, c8\n(p0) mov r0, c9\nif p0.y\nmov r0.w, c9.w\nendif\nmov oD0, r0\n",
                  "ps_2_0\ndcl v0\nmov oC0, v0\n"),
    "textures": ("vs_1_1\ndcl_position v0\ndcl_texcoord0 v1\nm4x4 oPos, v0, c0\nmov oT0, v1\n",
                 "ps_2_0\ndcl t0\ndcl_2d s0\ntexkill t0\ntexldp r0, t0, s0\ntexldb r1, t0, s0\nlrp r0, t0.x, r0, r1\n"
                 "mov oC0, r0\n"),
    "ps_1_x": ("vs_1_1\ndcl_position v0\ndcl_texcoord0 v1\nm4x4 oPos, v0, c0\nmov oT0, v1\nmov oT1, v1\nmov oT2, v1\n",
               "ps_1_3\ntex t0\ntexm3x2pad t1, t0_bx2\ntexm3x2tex t2, t0_bx2\ncnd r0, r0.a, t2, 1-t0\n"
               "+mul_x2_sat r0.a, t0, c0\n"),
}


def effect(vs: str, ps: str) -> str:
    return (VS_HEAD + "texture T < string function = \"Gen\"; int width = 8; int height = 8; >;\n"
            "float4 Gen(float2 uv : POSITION, float2 ts : PSIZE) : COLOR { return float4(uv, 0.5, 1); }\n"
            "technique X { pass P {\n VertexShaderConstant4[0] = <WVP>;\n"
            " VertexShaderConstant[4] = {0.1, 0.2, 0.3, 1, 0.4, 0.5, 0.6, 1, 0.7, 0.8, 0.9, 1};\n"
            " Texture[0] = <T>; Texture[1] = <T>; Texture[2] = <T>;\n"
            f" VertexShader = asm {{ {vs} }};\n PixelShader = asm {{ {ps} }};\n}} }}\n")


@pytest.mark.parametrize("target", api.TARGETS)
@pytest.mark.parametrize("case", list(CASES))
def test_assembly_glsl_passes_glslang(case, target, tmp_path):
    from ffpipe.back.glsl import glslang_validate

    require_glslang()
    for path in api.compile_effect(load_text(effect(*CASES[case]), "t.fx"), tmp_path, target=target):
        log = glslang_validate(path.read_text(), "vert" if path.suffix == ".vert" else "frag")
        assert log is None, f"{path.name}:\n{log}"


@pytest.mark.parametrize("case", ["relative", "break", "predicate"])
def test_dynamic_flow_renders_the_same_on_both_back_ends(case):
    require_gl()
    (result,) = api.verify(load_text(effect(*CASES[case]), "t.fx"), api.RenderOptions(size=(64, 64)))
    assert result.comparison.verdict == "pass", result.comparison.reasons
    assert np.asarray(result.gpu)[..., :3].max() > 0  # something was drawn
