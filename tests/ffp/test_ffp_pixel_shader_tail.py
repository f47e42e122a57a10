"""Fog and the alpha test after a compiled pixel shader: D3D9 applies the alpha test after any pixel shader
and vertex fog after ps_1_x / ps_2_x ones, so they are appended to a copy of the shader's program."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
from ffp_kit import b255, hlsl_vertex, lower, make_pass, run_fragment

from ffpipe.back.glsl import emit_pass, glslang_validate
from ffpipe.diagnostics import Diagnostics
from ffpipe.ffp import lower_pass
from ffpipe.ir.nodes import FRAGMENT, INPUT, OUTPUT, Assign, Discard, Program, Ref, Var
from ffpipe.ir.types import FLOAT2, FLOAT4
from ffpipe.load import load_text
from ffpipe.raster import InterpBackend
from ffpipe.scene.frame_builder import build_frame

D = b255(18, 230, 88, 89)


def passthrough_ps() -> Program:
    """COLOR0 = the interpolated diffuse colour."""
    c = Var("c", FLOAT4, INPUT, "COLOR0")
    o = Var("o", FLOAT4, OUTPUT, "COLOR0")
    return Program(FRAGMENT, "ps", inputs=[c], outputs=[o], body=[Assign(o, Ref(c))])


FOG = {"FogEnable": True, "FogColor": (0.2, 0.4, 0.6, 1.0)}  # bytes 51, 102, 153


def test_fog_blends_the_shader_colour_towards_the_fog_colour() -> None:
    # f = 0.25: 0.25*18 + 0.75*51 = 42.75, 0.25*230 + 0.75*102 = 134, 0.25*88 + 0.75*153 = 136.75; alpha kept.
    effect, p, _ = lower({"PixelShader": passthrough_ps(), **FOG})
    out, killed = run_fragment(effect, p, {}, {"COLOR0": D, "FOG0": np.array([0.25], np.float32)})
    assert tuple(out[0]) == (43, 134, 137, 89)
    assert killed is None or not killed.any()


ALPHAS = np.array([99, 100, 101, 100.4, 100.6], np.float32) / np.float32(255)


def test_alpha_test_discards_after_the_shader() -> None:
    # AlphaFunc GREATER, AlphaRef 100 on round(alpha * 255) = 99, 100, 101, 100, 101: keep only 101.
    colors = np.tile(D, (5, 1))
    colors[:, 3] = ALPHAS
    effect, p, _ = lower({"PixelShader": passthrough_ps(), "AlphaTestEnable": True, "AlphaFunc": "GREATER",
                          "AlphaRef": 100})
    _, killed = run_fragment(effect, p, {}, {"COLOR0": colors})
    assert killed is not None and killed.tolist() == [True, True, False, True, False]


def test_the_compiled_program_is_copied_and_a_pass_without_fog_or_test_keeps_it() -> None:
    ps = passthrough_ps()
    body, inputs, uniforms = list(ps.body), list(ps.inputs), list(ps.uniforms)
    effect, p1 = make_pass({"PixelShader": ps, **FOG, "AlphaTestEnable": True, "AlphaFunc": "LESS"})
    _, p2 = make_pass({"PixelShader": ps}, effect=effect)
    for p in (p1, p2):
        lower_pass(effect, p, Diagnostics())
    assert (ps.body, ps.inputs, ps.uniforms) == (body, inputs, uniforms)
    assert p1.fragment is not ps and p2.fragment is ps
    assert any(isinstance(s, Discard) for s in p1.fragment.body)
    assert {u.name for u in p1.fragment.uniforms} == {"ffp_fogcolor", "ffp_alpharef"}


@pytest.mark.parametrize("with_state", [True, False])
def test_lowering_twice_appends_once(with_state: bool) -> None:
    ps = passthrough_ps()
    effect, p = make_pass({"PixelShader": ps, **FOG} if with_state else FOG)
    if not with_state:
        p.fragment = ps  # a pass built by hand, without the PixelShader state
    lower_pass(effect, p, Diagnostics())
    n = len(p.fragment.body), len(p.fragment.inputs)
    lower_pass(effect, p, Diagnostics())
    assert (len(p.fragment.body), len(p.fragment.inputs)) == n
    assert ps.body == [ps.body[0]] and len(ps.inputs) == 1


def test_fog_without_a_fog0_output_warns_and_leaves_the_colour() -> None:
    vs = hlsl_vertex({"POSITION0": FLOAT4, "COLOR0": FLOAT4, "TEXCOORD0": FLOAT2})
    effect, p, diags = lower({"PixelShader": passthrough_ps(), **FOG}, vertex=vs)
    out, _ = run_fragment(effect, p, {}, {"COLOR0": D})
    assert tuple(out[0]) == (18, 230, 88, 89)
    assert any("FOG0" in w for w in diags.warnings)


EFFECT = """
float4x4 WVP : WORLDVIEWPROJECTION;
struct VO { float4 p : POSITION; float4 c : COLOR0; float f : FOG; };
VO vs(float4 p : POSITION) { VO o; o.p = mul(p, WVP); o.c = float4(1, 0, 0, 0.5); o.f = 0.5; return o; }
float4 ps(float4 c : COLOR0) : COLOR { return c; }
technique Ps2 { pass P { VertexShader = compile vs_2_0 vs(); PixelShader = compile ps_2_0 ps();
    FogEnable = TRUE; AlphaTestEnable = TRUE; AlphaFunc = Greater; AlphaRef = 10; } }
technique Ps3 { pass P { VertexShader = compile vs_3_0 vs(); PixelShader =
    compile ps_3_0 ps(); FogEnable = TRUE; AlphaTestEnable = TRUE; AlphaFunc = Less; AlphaRef = 200; } }
"""


def test_fog_follows_ps_2_0_but_not_ps_3_0_and_the_alpha_test_follows_both() -> None:
    effect = load_text(EFFECT, "tail.fx")
    ps2, ps3 = (t.passes[0].fragment for t in effect.techniques)
    assert ps2.input("FOG0") is not None and ps3.input("FOG0") is None
    assert {u.name for u in ps2.uniforms} == {"ffp_fogcolor", "ffp_alpharef"}
    assert {u.name for u in ps3.uniforms} == {"ffp_alpharef"}
    for p in (t.passes[0] for t in effect.techniques):
        assert any(isinstance(s, Discard) for s in p.fragment.body)


@pytest.mark.skipif(shutil.which("glslangValidator") is None, reason="glslangValidator not installed")
def test_extended_pixel_shader_compiles_under_glslang() -> None:
    effect = load_text(EFFECT, "tail.fx")
    glsl = emit_pass(effect.techniques[0].passes[0])
    assert "discard" in glsl.fragment
    assert glslang_validate(glsl.fragment, "fragment") is None


RENDERED = """
float4x4 WVP : WORLDVIEWPROJECTION;
struct VO { float4 p : POSITION; float f : FOG; };
VO vs(float4 p : POSITION) { VO o; o.p = mul(p, WVP); o.f = 0.25; return o; }
float4 ps() : COLOR { return float4(1, 0.2, 0, 0.6); }
technique T { pass P { VertexShader = compile vs_2_0 vs(); PixelShader = compile ps_2_0 ps();
    FogEnable = TRUE; FogColor = 0xFF0000FF; AlphaTestEnable = TRUE; AlphaFunc = Greater; AlphaRef = %d; } }
"""


@pytest.mark.parametrize(("alpha_ref", "pixel"), [
    # rgb = 0.25 * (1, 0.2, 0) + 0.75 * (0, 0, 1) = (0.25, 0.05, 0.75) -> (63.75, 12.75, 191.25) -> (64, 13, 191);
    # alpha 0.6 -> 153 > 10 is kept.
    (10, (64, 13, 191, 153)),
    # 153 > 200 fails: the pixel is discarded and the clear colour (0, 0, 0, 255) stays.
    (200, (0, 0, 0, 255)),
])
def test_interpreter_renders_fog_and_alpha_test_after_the_shader(alpha_ref: int, pixel) -> None:
    effect = load_text(RENDERED % alpha_ref, "tail.fx")
    image = InterpBackend().render(build_frame(effect, None, "quad", (4, 4)))
    assert tuple(int(c) for c in image[1, 2]) == pixel
