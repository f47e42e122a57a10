"""Typed render state and sampler bindings from pass states."""

from __future__ import annotations

import pytest
from ffp_kit import SOURCE, lower, make_pass

from ffpipe.back.glsl import emit_pass
from ffpipe.diagnostics import Diagnostics, EffectError, Span
from ffpipe.ffp import lower_pass
from ffpipe.ir.module import Effect, Parameter, ParamRef, RenderState, SamplerDecl, SamplerState, StateValue
from ffpipe.ir.nodes import FRAGMENT, SAMPLER, Program, Var
from ffpipe.ir.types import FLOAT, SAMPLER2D


def test_render_state_defaults() -> None:
    # The D3D9 defaults (d3d9types.h numbers): CullMode CCW (3), ZEnable TRUE, ZWriteEnable TRUE,
    # ZFunc LESSEQUAL (4), no blending, SrcBlend ONE (2), DestBlend ZERO (1), BlendOp ADD (1),
    # BlendFactor 0xFFFFFFFF, ColorWriteEnable RED | GREEN | BLUE | ALPHA.
    _, p, _ = lower({})
    assert p.render == RenderState(cull_mode=3, z_enable=True, z_write=True, z_func=4, alpha_blend=False,
                                   src_blend=2, dest_blend=1, blend_op=1, blend_factor=(1.0, 1.0, 1.0, 1.0),
                                   color_write=0xF)


def test_the_typed_states_own_defaults_agree_with_the_state_table() -> None:
    # RenderState() and SamplerState() (ir/module.py) are built by hand in places (tests, conform); their
    # field defaults must be the ones lowering an empty pass derives from ffp/states.py.
    _, p, _ = lower({"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "TEXTURE"})
    assert p.render == RenderState()
    assert p.samplers["ffp_stage0"].state == SamplerState()


def test_render_states_convert_to_typed_fields() -> None:
    _, p, _ = lower({"CullMode": "NONE", "ZEnable": "FALSE", "ZWriteEnable": False, "ZFunc": "LESS",
                     "AlphaBlendEnable": True, "SrcBlend": "SRCALPHA", "DestBlend": "INVSRCALPHA",
                     "BlendOp": "REVSUBTRACT", "BlendFactor": (0.5, 0.25, 1.0, 0.0),
                     "ColorWriteEnable": "RED | ALPHA"})
    assert p.render == RenderState(cull_mode=1, z_enable=False, z_write=False, z_func=2, alpha_blend=True,
                                   src_blend=5, dest_blend=6, blend_op=3, blend_factor=(0.5, 0.25, 1.0, 0.0),
                                   color_write=9)


def test_render_state_naming_a_parameter_reads_its_initializer() -> None:
    effect = Effect(SOURCE)
    effect.parameters["Cull"] = Parameter("Cull", FLOAT, value=(2.0,))
    effect, p = make_pass({"CullMode": ParamRef("Cull")}, effect=effect)
    lower_pass(effect, p, Diagnostics())
    assert p.render.cull_mode == 2


def test_render_state_naming_an_unknown_parameter_is_an_error() -> None:
    with pytest.raises(EffectError, match="not a parameter"):
        lower({"CullMode": ParamRef("Nope", Span(SOURCE, 1, 1))})


def test_texture_and_pass_level_sampler_states_bind_a_stage() -> None:
    _, p, _ = lower({"Texture[0]": ParamRef("T2"), "MinFilter[0]": "LINEAR", "MagFilter[0]": "LINEAR",
                     "MipFilter[0]": "NONE", "AddressU[0]": "CLAMP", "AddressV[0]": "MIRROR",
                     "BorderColor[0]": (0.0, 0.5, 1.0, 1.0), "ColorOp[0]": "SELECTARG1"})
    b = p.samplers["ffp_stage0"]
    assert b.texture == "T2"
    assert b.state == SamplerState(min_filter=2, mag_filter=2, mip_filter=0, address_u=3, address_v=2,
                                   border_color=(0.0, 0.5, 1.0, 1.0))


def effect_with_sampler() -> Effect:
    effect = Effect(SOURCE)
    effect.samplers["S"] = SamplerDecl("S", texture="T3", states={
        "MinFilter": StateValue(2), "AddressU": StateValue(2), "MaxAnisotropy": StateValue(4)})
    return effect


def test_sampler_object_binds_a_stage_and_pass_states_override_it() -> None:
    effect, p = make_pass({"Sampler[0]": ParamRef("S"), "AddressU[0]": "CLAMP", "ColorOp[0]": "SELECTARG1"},
                          effect=effect_with_sampler())
    lower_pass(effect, p, Diagnostics())
    b = p.samplers["ffp_stage0"]
    assert b.texture == "T3"
    assert (b.state.min_filter, b.state.address_u, b.state.max_anisotropy) == (2, 3, 4)


def test_texture_state_overrides_the_sampler_objects_texture() -> None:
    effect, p = make_pass({"Sampler[0]": ParamRef("S"), "Texture[0]": ParamRef("T1"),
                           "ColorOp[0]": "SELECTARG1"}, effect=effect_with_sampler())
    lower_pass(effect, p, Diagnostics())
    assert p.samplers["ffp_stage0"].texture == "T1"


def test_unknown_texture_is_an_error_with_a_suggestion() -> None:
    with pytest.raises(EffectError, match="did you mean 'T1'"):
        lower({"Texture[0]": ParamRef("T11", Span(SOURCE, 1, 1))}, textures=2)


def test_only_stages_that_sample_get_a_binding() -> None:
    # Stage 0 selects DIFFUSE in colour and alpha: its texture is never read.
    _, p, _ = lower({"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "DIFFUSE",
                     "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "DIFFUSE"})
    assert p.samplers == {} and p.fragment.samplers == []


def test_compiled_pixel_shader_samplers_bind_by_name() -> None:
    effect = effect_with_sampler()
    effect.samplers["Other"] = SamplerDecl("Other", texture="T0")
    ps = Program(FRAGMENT, "ps", samplers=[Var("S", SAMPLER2D, SAMPLER), Var("Other", SAMPLER2D, SAMPLER)])
    effect, p = make_pass({"PixelShader": ps, "Sampler[1]": ParamRef("S"), "MinFilter[1]": "POINT"},
                          effect=effect)
    lower_pass(effect, p, Diagnostics())
    assert p.fragment is ps
    assert p.samplers["S"].texture == "T3"
    assert p.samplers["S"].state.min_filter == 1       # MinFilter[1] overrides S's LINEAR
    assert p.samplers["S"].state.address_u == 2
    assert p.samplers["Other"].texture == "T0"
    assert p.samplers["Other"].state == SamplerState()


@pytest.mark.parametrize("vertex", ["hlsl", None])  # a compiled vertex shader, the fixed-function one
def test_lowering_twice_gives_the_same_pass(vertex: str | None) -> None:
    effect, p = make_pass({"Texture[0]": ParamRef("T0"), "ColorOp[0]": "MODULATE4X",
                           "ColorArg2[0]": "TEXTURE | ALPHAREPLICATE", "TextureFactor": (1.0, 0.0, 0.0, 1.0)},
                          vertex=vertex)

    def lowered() -> tuple:
        lower_pass(effect, p, Diagnostics())
        glsl = emit_pass(p)  # the programs in full, not just their lengths
        return glsl.vertex, glsl.fragment, dict(p.constants), dict(p.samplers), p.render

    assert lowered() == lowered()
    assert p.fragment.name == "ffp_fragment"


def test_filter_none_samples_nearest_like_the_gpu() -> None:
    # TEXF_NONE (0) is not a valid min/mag filter; GPUs filter it as POINT (1), so the typed state says POINT.
    _, p, diags = lower({"Texture[0]": ParamRef("T0"), "MinFilter[0]": "NONE", "MagFilter[0]": "NONE",
                         "ColorOp[0]": "SELECTARG1"})
    state = p.samplers["ffp_stage0"].state
    assert (state.min_filter, state.mag_filter) == (1, 1)
    assert not any("Filter" in w for w in diags.warnings)


@pytest.mark.parametrize("value", ["ANISOTROPIC", "PYRAMIDALQUAD", "GAUSSIANQUAD"])
def test_unsupported_filters_fall_back_to_bilinear_with_a_warning_at_the_state(value: str) -> None:
    _, p, diags = lower({"Texture[0]": ParamRef("T0"), "MinFilter[0]": value, "MagFilter[0]": value,
                         "ColorOp[0]": "SELECTARG1"})
    state = p.samplers["ffp_stage0"].state
    assert (state.min_filter, state.mag_filter) == (2, 2)  # LINEAR
    # MinFilter[0] is line 3 and MagFilter[0] line 4 in ffp_kit's numbering.
    assert any(w.startswith(f"test.fx:3:1: warning: MinFilter = {value} is not emulated") and "bilinear" in w
               for w in diags.warnings)
    assert any(w.startswith(f"test.fx:4:1: warning: MagFilter = {value} is not emulated") for w in diags.warnings)


def test_filter_fallback_applies_inside_a_sampler_state_bound_by_a_pixel_shader() -> None:
    effect = Effect(SOURCE)
    effect.samplers["S"] = SamplerDecl("S", texture="T0", states={
        "MinFilter": StateValue(3, Span(SOURCE, 1, 7)), "MagFilter": StateValue(0)})
    ps = Program(FRAGMENT, "ps", samplers=[Var("S", SAMPLER2D, SAMPLER)])
    effect, p = make_pass({"PixelShader": ps}, effect=effect)
    diags = Diagnostics()
    lower_pass(effect, p, diags)
    assert (p.samplers["S"].state.min_filter, p.samplers["S"].state.mag_filter) == (2, 1)
    assert any(w.startswith("test.fx:1:7: warning: MinFilter = ANISOTROPIC") for w in diags.warnings)


def test_the_documented_state_list_is_the_table():
    # docs/effect-format.md carries the generated list of every state; regenerate it with
    # `python -c "from ffpipe.ffp.state_list import state_list_markdown as m; print(m())"` when states change.
    from pathlib import Path

    from ffpipe.ffp.state_list import state_list_markdown

    doc = (Path(__file__).parents[2] / "docs" / "effect-format.md").read_text()
    assert state_list_markdown() in doc


def test_fill_mode_reaches_the_rasterizer_state():
    from ffpipe.ffp.states import ENUMS

    for name in ("POINT", "WIREFRAME", "SOLID"):
        _, p, diags = lower({"FillMode": name})
        assert p.render.fill_mode == ENUMS["FILL"][name]  # D3DFILL_POINT 1, WIREFRAME 2, SOLID 3
        assert not any("FillMode" in w for w in diags.warnings)
    with pytest.raises(EffectError, match="FillMode = 7 is not a fill mode"):
        lower({"FillMode": 7})
