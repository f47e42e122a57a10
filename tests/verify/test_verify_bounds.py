"""Derived bounds end to end: a POINT-sampled checker whose texel edges fall on the built-in meshes' seams
passes with its ambiguous pixels counted, and a genuinely wrong texel still fails; the bounded interpreter's
image is the plain interpreter's, byte for byte."""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe import api
from ffpipe.load import load, load_text
from ffpipe.raster import InterpBackend
from ffpipe.raster.bounded import render_bounded
from ffpipe.resources import effects_dir
from ffpipe.verify.compare import compare_images
from tests.environment import require_gl

# An 8x8 checker read with POINT filtering: u = 0.5 and v = 0.5 are texel edges of the even-sized texture.
CHECKER = """
float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float4 Checker(float2 uv : POSITION, float2 texelSize : PSIZE) : COLOR
{
    float2 c = floor(uv * 8.0);
    float k = frac((c.x + c.y) * 0.5) * 2.0;
    return float4(k, k, k, 1.0);
}
texture CheckerTexture < string function = "Checker"; int width = 8; int height = 8; >;
sampler S = sampler_state { Texture = <CheckerTexture>; MinFilter = Point; MagFilter = Point; MipFilter = None; };
void VS(float4 pos : POSITION, float2 uv : TEXCOORD0, out float4 oPos : POSITION, out float2 oUv : TEXCOORD0)
{
    oPos = mul(pos, WorldViewProj);
    oUv = uv;
}
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = NULL; Texture[0] = <CheckerTexture>;
                       Sampler[0] = <S>; ColorOp[0] = SelectArg1; ColorArg1[0] = Texture; } }
"""


@pytest.mark.parametrize("mesh", ["torus", "sphere"])
def test_point_checker_passes_with_ambiguous_pixels_counted_and_a_wrong_texel_fails(mesh):
    require_gl()
    r = api.verify(load_text(CHECKER), api.RenderOptions(mesh=mesh, size=(512, 512)))[0]
    c = r.comparison
    assert c.verdict == "pass", c.reasons
    assert c.ambiguous_accepted > 0  # the GPU took the other texel on some seam pixels ...
    assert any("ambiguous pixel(s) accepted" in reason for reason in c.reasons)
    diff = np.abs(r.gpu.astype(int) - r.interp.astype(int)).max(axis=-1)
    assert np.all(c.ambiguous[diff > 1])  # ... and only there
    # A genuinely wrong texel: a covered pixel that had one admissible texel, shown in the other colour.
    candidates = np.argwhere(c.coverage_gpu & ~c.ambiguous & (c.bound.max(axis=-1) < 8) & ~c.edge)
    y, x = candidates[len(candidates) // 2]
    wrong = r.gpu.copy()
    wrong[y, x, :3] = 255 - wrong[y, x, :3]  # black <-> white
    bad = compare_images(wrong, r.interp, coverage_gpu=c.coverage_gpu, coverage_interp=c.coverage_interp,
                         bound=c.bound, ambiguous=c.ambiguous, exact_coverage=True)
    assert bad.verdict == "fail"
    assert np.argwhere(bad.over).tolist() == [[y, x]]


@pytest.mark.parametrize("name", ["velvet.fx", "water.fx", "glow.fx", "fog.fx"])
def test_bounded_image_is_the_interpreter_image(name):
    effect = load(effects_dir() / name)
    options = api.RenderOptions(size=(96, 80))
    for tech, passes in api.select(effect, None, None):
        frame = api.build(effect, options, tech, passes)
        b = render_bounded(frame)
        assert np.array_equal(b.image, InterpBackend().render(frame))
        covered = np.any(b.image != np.asarray(frame.clear_color) * 255, axis=-1)
        assert b.bound.max() <= 255 and b.bound[covered].min() >= 1  # every drawn pixel: at least the rounding


def test_conformance_cases_pass_with_their_derived_bounds():
    require_gl()
    from ffpipe.conform.cases import single_op_cases
    from tests.verify.conform_bounds import check

    cases = [c for c in single_op_cases() if c.group in ("ColorOp MODULATE4X", "ColorOp SUBTRACT",
                                                          "ColorOp BUMPENVMAP", "AlphaOp LERP")]
    failed, largest = check(cases)
    assert cases and not failed, failed[:5]
    # Exact bytes at texel centres: float rounding only, then the final 1 LSB (MODULATE4X may carry 2).
    assert max(largest) <= 2, largest
