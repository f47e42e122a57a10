"""Proof that verify can fail: each injected fault makes a passing effect FAIL (ffpipe verify --self-test)."""

from __future__ import annotations

import pytest

from ffpipe import api
from ffpipe.load import load, load_text
from ffpipe.resources import effects_dir
from ffpipe.verify.mutations import drop_clamp, drop_scale, half_texel_offset, self_test, swap_coordinates
from tests.environment import require_gl

GLSL = "l_cur = vec4(clamp(4.0 * (t.xyz * t.www), 0.0, 1.0), t.w);\nt = texture(s_a, v_T0 * 2.0);"

# Stage 0 adds two 0.8 greys (1.6, clamped to 1); stage 1 subtracts 0.8 again: 0.2, or 0.8 without the clamp.
CLAMPED_CHAIN = """
float4x4 WorldViewProj : WORLDVIEWPROJECTION;
float4 VS(float4 pos : POSITION, out float4 oC : COLOR0) : POSITION
{
    oC = float4(0.8, 0.8, 0.8, 1);
    return mul(pos, WorldViewProj);
}
technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = NULL; TextureFactor = 0xffcccccc;
    ColorOp[0] = Add; ColorArg1[0] = Diffuse; ColorArg2[0] = TFactor;
    ColorOp[1] = Subtract; ColorArg1[1] = Current; ColorArg2[1] = TFactor; } }
"""


def test_glsl_rewrites():
    assert drop_scale(GLSL).startswith("l_cur = vec4(clamp((t.xyz * t.www), 0.0, 1.0), t.w);")
    assert drop_clamp(GLSL).startswith("l_cur = vec4((4.0 * (t.xyz * t.www)), t.w);")
    assert swap_coordinates(GLSL).endswith("t = texture(s_a, (v_T0 * 2.0).yx);")
    assert half_texel_offset(GLSL).endswith("t = texture(s_a, (v_T0 * 2.0) + 0.5 / vec2(textureSize(s_a, 0)));")


def _outcomes(effect, **options):
    clean, faults = self_test(effect, api.RenderOptions(size=(96, 96), **options))
    assert all(r.comparison.verdict == "pass" for r in clean)  # the unmodified programs pass
    return {f.fault: f.outcome for f in faults}


def test_every_fault_is_caught_on_velvet():
    require_gl()
    outcomes = _outcomes(load(effects_dir() / "velvet.fx"), technique="SteelVelvet")
    for fault in ("dropped x4/x2", "swapped argument", "half-texel offset", "wrong address mode", "flipped cull",
                  "interpreter texel offset"):
        assert outcomes[fault] == "caught", (fault, outcomes)
    assert outcomes["missing clamp"] == "invisible"  # the framebuffer clamps the x4 result anyway


def test_missing_clamp_between_stages_is_caught():
    require_gl()
    outcomes = _outcomes(load_text(CLAMPED_CHAIN), mesh="sphere")
    assert outcomes["missing clamp"] == "caught"
    assert outcomes["flipped cull"] == "invisible"  # a constant colour: the back faces look the same


@pytest.mark.parametrize("fault", ["dropped x4/x2", "wrong address mode"])
def test_faults_on_lightmap(fault):
    require_gl()
    outcomes = _outcomes(load(effects_dir() / "lightmap.fx"))
    assert outcomes[fault] in ("caught", "not applicable")
    assert "missed" not in outcomes.values()
