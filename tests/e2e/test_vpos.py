"""VPOS (the D3D9 pixel position, y down) reaches a pixel shader on both back ends."""

from __future__ import annotations

import shutil

import numpy as np
import pytest

from ffpipe import api
from ffpipe.load import load_text
from tests.environment import require_gl

VPOS_FX = """
float4 VS(float4 p : POSITION) : POSITION { return p; }
float4 PS(float2 vpos : VPOS) : COLOR { return float4(vpos.x / 16.0, vpos.y / 8.0, 0.0, 1.0); }
technique T { pass P { VertexShader = compile vs_3_0 VS(); PixelShader = compile ps_3_0 PS(); } }
"""


@pytest.mark.parametrize("backend", api.BACKENDS)
def test_vpos_is_the_integer_pixel_position_from_the_top_left(backend):
    if backend == "gpu":
        require_gl()
    image = api.render(load_text(VPOS_FX, "vpos.fx"), api.RenderOptions(mesh="quad", size=(16, 8)), backend)
    y, x = np.mgrid[0:8, 0:16]
    # pixel (x, y): red = round(x/16 * 255), green = round(y/8 * 255); e.g. (15, 0) -> 239, (0, 7) -> 223
    assert np.array_equal(image[..., 0], np.round(x / 16 * 255).astype(np.uint8))
    assert np.array_equal(image[..., 1], np.round(y / 8 * 255).astype(np.uint8))


def test_vpos_glsl_passes_glslang():
    from ffpipe.back.glsl import emit_pass, glslang_validate

    if shutil.which("glslangValidator") is None:
        pytest.skip("glslangValidator not installed")
    glsl = emit_pass(load_text(VPOS_FX, "vpos.fx").techniques[0].passes[0], "glsl300es")
    assert "gl_FragCoord" in glsl.fragment
    assert glslang_validate(glsl.fragment, "frag") is None


def test_vface_is_not_emulated_so_it_warns_and_strict_refuses_it():
    from ffpipe.diagnostics import Diagnostics, EffectError

    fx = VPOS_FX.replace("float2 vpos : VPOS", "float face : VFACE").replace("vpos.x / 16.0, vpos.y / 8.0", "face, 0.0")
    diag = Diagnostics()
    load_text(fx, "vface.fx", diagnostics=diag)
    assert len(diag.warnings) == 1
    assert diag.warnings[0].startswith("vface.fx:3:")
    assert "VFACE (positive on front faces, negative on back faces) is not emulated by ffpipe" in diag.warnings[0]
    with pytest.raises(EffectError, match="VFACE"):
        load_text(fx, "vface.fx", diagnostics=Diagnostics(strict=True))
