"""States ffpipe accepts without emulating them warn at their span (errors under --strict), unless the value
is one with which ignoring the state renders what D3D9 renders; every other state changes the lowering."""

from __future__ import annotations

import pytest
from ffp_kit import SOURCE, lower, make_pass

from ffpipe.diagnostics import Diagnostics, EffectError, Span
from ffpipe.ffp import lower_pass
from ffpipe.ffp.states import STATES
from ffpipe.ir.module import Effect, Parameter, ParamRef, SamplerDecl, StateValue
from ffpipe.ir.nodes import FRAGMENT, SAMPLER, Program, Var
from ffpipe.ir.types import FLOAT, SAMPLER2D

BASE = {"Texture[0]": ParamRef("T0")}


def warnings_for(states: dict[str, object], vertex: object = None, **kw) -> list[str]:
    _, _, diags = lower({**BASE, **states}, vertex=vertex, **kw)
    return diags.warnings


@pytest.mark.parametrize(("state", "value", "harmless"), [
    ("SeparateAlphaBlendEnable", True, False),
    ("StencilEnable", True, False),
    ("DitherEnable", True, False),
    ("MultiSampleAntialias", True, False),
    ("SRGBTexture[0]", True, False),
    ("MaxAnisotropy[0]", 8, 1),
])
def test_ignored_state_warns_at_its_span_unless_harmless(state: str, value: object, harmless: object) -> None:
    # BASE is line 2 of ffp_kit's numbering, so the state under test is on line 3.
    [w] = [w for w in warnings_for({state: value}) if "not emulated" in w]
    assert w.startswith(f"test.fx:3:1: warning: {state} is not emulated by ffpipe; ignored")
    with pytest.raises(EffectError, match=rf"{state.replace('[', '.').replace(']', '.')} is not emulated"):
        warnings_for({state: value}, strict=True)
    if harmless is not None:
        assert not any("not emulated" in w for w in warnings_for({state: harmless}))


@pytest.mark.parametrize(("state", "value"), [("SrcBlendAlpha", "SRCALPHA"), ("DestBlendAlpha", "INVSRCALPHA"),
                                             ("BlendOpAlpha", "MAX")])
def test_separate_alpha_blend_states_warn_only_when_separate_alpha_blending_is_on(state: str, value: str) -> None:
    # D3D9 reads them only while SeparateAlphaBlendEnable is TRUE; otherwise ignoring them is exact.
    assert not any("not emulated" in w for w in warnings_for({state: value}))
    assert not any("not emulated" in w for w in warnings_for({"SeparateAlphaBlendEnable": False, state: value}))
    warned = [w for w in warnings_for({"SeparateAlphaBlendEnable": True, state: value}) if "not emulated" in w]
    assert [w.split(": warning: ")[1].split(" is ")[0] for w in warned] == ["SeparateAlphaBlendEnable", state]


def test_flat_shading_and_the_point_states_reach_the_render_state() -> None:
    _, p, diags = lower({**BASE, "ShadeMode": "FLAT", "PointSize": 4.0, "PointSize_Min": 2.0,
                         "PointSize_Max": 8.0, "PointSpriteEnable": True}, vertex=None)
    r = p.render
    assert (r.flat_shading, r.point_size, r.point_size_min, r.point_size_max, r.point_sprite) == \
        (True, 4.0, 2.0, 8.0, True)
    assert not any("not emulated" in w for w in diags.warnings)
    # D3D9 drivers shade PHONG as GOURAUD.
    _, p, _ = lower({**BASE, "ShadeMode": "PHONG"}, vertex=None)
    assert not p.render.flat_shading


def test_states_left_at_their_defaults_do_not_warn() -> None:
    assert warnings_for({}) == []


def test_fixed_vertex_only_states_do_not_warn_under_a_vertex_shader() -> None:
    # D3D9 reads Lighting and ColorVertex only in the fixed-function vertex stage.
    assert not any("not emulated" in w for w in warnings_for({"ColorVertex": False, "Lighting": True},
                                                             vertex="hlsl"))
    assert any("StencilEnable is not emulated" in w for w in warnings_for({"StencilEnable": True}, vertex="hlsl"))


def test_ignored_state_naming_a_parameter_reads_its_initializer() -> None:
    effect = Effect(SOURCE)
    effect.parameters["On"] = Parameter("On", FLOAT, value=(1.0,))
    effect.parameters["Off"] = Parameter("Off", FLOAT, value=(0.0,))
    effect.parameters["Unknown"] = Parameter("Unknown", FLOAT)
    for name, warns in (("On", True), ("Off", False), ("Unknown", True)):
        effect, p = make_pass({**BASE, "StencilEnable": ParamRef(name)}, vertex=None, effect=effect)
        diags = Diagnostics()
        lower_pass(effect, p, diags)
        assert any("StencilEnable is not emulated" in w for w in diags.warnings) == warns, name


def sampler_effect() -> Effect:
    effect = Effect(SOURCE)
    effect.samplers["S"] = SamplerDecl("S", texture="T1", states={
        "SRGBTexture": StateValue(True, Span(SOURCE, 1, 3)), "MaxAnisotropy": StateValue(4, Span(SOURCE, 1, 5)),
        "MinFilter": StateValue(2)})
    effect.samplers["Unused"] = SamplerDecl("Unused", texture="T1", states={"SRGBTexture": StateValue(True)})
    return effect


def test_ignored_states_inside_a_bound_sampler_state_warn_at_their_span() -> None:
    ps = Program(FRAGMENT, "ps", samplers=[Var("S", SAMPLER2D, SAMPLER)])
    for states in ({"Sampler[0]": ParamRef("S"), "ColorOp[0]": "SELECTARG1"}, {"PixelShader": ps}):
        effect, p = make_pass(states, vertex=None, effect=sampler_effect())
        diags = Diagnostics()
        lower_pass(effect, p, diags)
        srgb = [w for w in diags.warnings if "SRGBTexture" in w]
        aniso = [w for w in diags.warnings if "MaxAnisotropy" in w]
        assert len(srgb) == 1 and srgb[0].startswith(
            "test.fx:1:3: warning: SRGBTexture (in sampler 'S') is not emulated by ffpipe; ignored")
        assert len(aniso) == 1 and aniso[0].startswith("test.fx:1:5:")
        assert not any("Unused" in w for w in diags.warnings)


# -- every state is either consumed (it changes the lowered pass) or warns -----------------------------------

FOG_LINEAR = {"FogEnable": True, "FogVertexMode": "LINEAR"}
BUMP = {"ColorOp[0]": "BUMPENVMAP", "Texture[1]": ParamRef("T1"), "ColorOp[1]": "SELECTARG1"}
BUMP_LUM = {**BUMP, "ColorOp[0]": "BUMPENVMAPLUMINANCE"}
MATRIX = tuple(float(v) for v in (2, 0, 0, 0, 0, 3, 0, 0, 0.1, 0.2, 1, 0, 0, 0, 0, 1))

# state -> (a value that is not the default, the states that make it matter), chosen by hand.
SWEEP: dict[str, tuple[object, dict[str, object]]] = {
    "ZEnable": ("FALSE", {}), "ZWriteEnable": (False, {}), "ZFunc": ("LESS", {}), "CullMode": ("NONE", {}),
    "AlphaBlendEnable": (True, {}), "SrcBlend": ("SRCALPHA", {}), "DestBlend": ("INVSRCALPHA", {}),
    "BlendOp": ("MAX", {}), "SeparateAlphaBlendEnable": (True, {}),
    "SrcBlendAlpha": ("ZERO", {"SeparateAlphaBlendEnable": True}),
    "DestBlendAlpha": ("ONE", {"SeparateAlphaBlendEnable": True}),
    "BlendOpAlpha": ("MIN", {"SeparateAlphaBlendEnable": True}), "BlendFactor": ((0.5, 0.5, 0.5, 0.5), {}),
    "AlphaTestEnable": (True, {"AlphaFunc": "LESS"}), "AlphaFunc": ("LESS", {"AlphaTestEnable": True}),
    "AlphaRef": (7, {"AlphaTestEnable": True, "AlphaFunc": "LESS"}), "ColorWriteEnable": ("RED", {}),
    "FogEnable": (True, {"FogVertexMode": "LINEAR"}), "FogColor": ((0.1, 0.2, 0.3, 1.0), FOG_LINEAR),
    "FogTableMode": ("EXP", {"FogEnable": True}), "FogVertexMode": ("EXP", {"FogEnable": True}),
    "FogStart": (0.25, FOG_LINEAR), "FogEnd": (0.75, FOG_LINEAR),
    "FogDensity": (0.5, {"FogEnable": True, "FogVertexMode": "EXP"}), "RangeFogEnable": (True, FOG_LINEAR),
    "SpecularEnable": (True, {}), "TextureFactor": ((0.5, 0.5, 0.5, 1.0), {"ColorArg2[0]": "TFACTOR"}),
    "Lighting": (True, {}), "FillMode": ("WIREFRAME", {}), "ShadeMode": ("FLAT", {}),
    "DitherEnable": (True, {}), "StencilEnable": (True, {}),
    "NormalizeNormals": (True, {"TexCoordIndex[0]": "CAMERASPACENORMAL"}), "ColorVertex": (False, {}),
    "MultiSampleAntialias": (True, {}),
    "ColorOp[0]": ("ADD", {}), "ColorArg0[0]": ("TFACTOR", {"ColorOp[0]": "MULTIPLYADD"}),
    "ColorArg1[0]": ("DIFFUSE", {}), "ColorArg2[0]": ("TEXTURE", {}), "AlphaOp[0]": ("ADD", {}),
    "AlphaArg0[0]": ("TFACTOR", {"AlphaOp[0]": "MULTIPLYADD"}), "AlphaArg1[0]": ("DIFFUSE", {}),
    "AlphaArg2[0]": ("TEXTURE", {"AlphaOp[0]": "SELECTARG2"}), "ResultArg[0]": ("TEMP", {}),
    "TexCoordIndex[0]": (1, {}), "TextureTransformFlags[0]": ("COUNT2", {}),
    "BumpEnvMat00[0]": (0.5, BUMP), "BumpEnvMat01[0]": (0.5, BUMP), "BumpEnvMat10[0]": (0.5, BUMP),
    "BumpEnvMat11[0]": (0.5, BUMP), "BumpEnvLScale[0]": (0.5, BUMP_LUM), "BumpEnvLOffset[0]": (0.5, BUMP_LUM),
    "Constant[0]": ((0.1, 0.2, 0.3, 0.4), {"ColorArg2[0]": "CONSTANT"}),
    "TextureTransform[0]": (MATRIX, {"TextureTransformFlags[0]": "COUNT2"}),
    "MinFilter[0]": ("LINEAR", {}), "MagFilter[0]": ("LINEAR", {}), "MipFilter[0]": ("POINT", {}),
    "AddressU[0]": ("CLAMP", {}), "AddressV[0]": ("CLAMP", {}), "AddressW[0]": ("CLAMP", {}),
    "BorderColor[0]": ((1.0, 0.0, 0.0, 1.0), {}), "MipMapLodBias[0]": (0.5, {}), "MaxMipLevel[0]": (2, {}),
    "MaxAnisotropy[0]": (4, {}), "SRGBTexture[0]": (True, {}),
}
STENCIL_ON = {"StencilEnable": True}
LIGHT = {"LightEnable[0]": True}
POINT = {**LIGHT, "LightType[0]": "POINT", "LightAttenuation0[0]": 1.0}
SPOT = {**POINT, "LightType[0]": "SPOT", "LightTheta[0]": 0.5, "LightPhi[0]": 1.0}
SPECULAR = {**LIGHT, "SpecularEnable": True}
SCALE = {"PointScaleEnable": True}
TWO_SIDED = {"TwoSidedStencilMode": True}
SWEEP.update({
    "LastPixel": (False, {}), "StencilFail": ("ZERO", STENCIL_ON), "StencilZFail": ("INCR", STENCIL_ON),
    "StencilPass": ("REPLACE", STENCIL_ON), "StencilFunc": ("LESS", STENCIL_ON), "StencilRef": (3, STENCIL_ON),
    "StencilMask": (15, STENCIL_ON), "StencilWriteMask": (15, STENCIL_ON),
    **{f"Wrap{n}": ("U", {}) for n in range(16)},
    "Clipping": (False, {}), "Ambient": ((0.1, 0.1, 0.1, 1.0), {}), "FogVertexMode": ("EXP", {"FogEnable": True}),
    "LocalViewer": (False, SPECULAR), "DiffuseMaterialSource": ("MATERIAL", {}),
    "SpecularMaterialSource": ("MATERIAL", SPECULAR), "AmbientMaterialSource": ("COLOR1", {}),
    "EmissiveMaterialSource": ("COLOR2", {}), "VertexBlend": ("2WEIGHTS", {}), "ClipPlaneEnable": (1, {}),
    "PointSize": (4.0, {}), "PointSize_Min": (2.0, {}), "PointSpriteEnable": (True, {}),
    "PointScaleEnable": (True, {}), "PointScale_A": (0.5, SCALE), "PointScale_B": (0.5, SCALE),
    "PointScale_C": (0.5, SCALE), "MultiSampleMask": (1, {}), "PatchEdgeStyle": ("CONTINUOUS", {}),
    "PointSize_Max": (8.0, {}), "IndexedVertexBlendEnable": (True, {}),
    "TweenFactor": (0.5, {"VertexBlend": "TWEENING"}), "PositionDegree": ("LINEAR", {}),
    "NormalDegree": ("QUADRATIC", {}), "ScissorTestEnable": (True, {}), "SlopeScaleDepthBias": (0.5, {}),
    "AntialiasedLineEnable": (True, {}), "MinTessellationLevel": (2.0, {}), "MaxTessellationLevel": (4.0, {}),
    "AdaptiveTess_X": (0.5, {}), "AdaptiveTess_Y": (0.5, {}), "AdaptiveTess_Z": (0.5, {}),
    "AdaptiveTess_W": (0.5, {}), "EnableAdaptiveTessellation": (True, {}), "TwoSidedStencilMode": (True, {}),
    "CCW_StencilFail": ("ZERO", TWO_SIDED), "CCW_StencilZFail": ("ZERO", TWO_SIDED),
    "CCW_StencilPass": ("ZERO", TWO_SIDED), "CCW_StencilFunc": ("LESS", TWO_SIDED),
    "SRGBWriteEnable": (True, {}), "DepthBias": (0.001, {}), "FVF": ("XYZ", {}), "PatchSegments": (2.0, {}),
    "NPatchMode": (2.0, {}), "ElementIndex[0]": (1, {}), "DMapOffset[0]": (1, {}),
    "LightType[0]": ("POINT", LIGHT), "LightDiffuse[0]": ((0.5, 0.5, 0.5, 1.0), LIGHT),
    "LightSpecular[0]": ((0.5, 0.5, 0.5, 1.0), SPECULAR), "LightAmbient[0]": ((0.5, 0.5, 0.5, 1.0), LIGHT),
    "LightPosition[0]": ((1.0, 2.0, 3.0), POINT), "LightDirection[0]": ((0.0, -1.0, 0.0), LIGHT),
    "LightRange[0]": (10.0, POINT), "LightFalloff[0]": (1.0, SPOT), "LightAttenuation0[0]": (2.0, POINT),
    "LightAttenuation1[0]": (0.5, POINT), "LightAttenuation2[0]": (0.25, POINT), "LightTheta[0]": (0.25, SPOT),
    "LightPhi[0]": (1.5, SPOT), "LightEnable[0]": (True, {}),
    "MaterialDiffuse": ((0.5, 0.5, 0.5, 1.0), {"DiffuseMaterialSource": "MATERIAL"}),
    "MaterialAmbient": ((0.5, 0.5, 0.5, 1.0), {}),
    "MaterialSpecular": ((0.5, 0.5, 0.5, 1.0), {**SPECULAR, "SpecularMaterialSource": "MATERIAL"}),
    "MaterialEmissive": ((0.5, 0.5, 0.5, 1.0), {}), "MaterialPower": (8.0, SPECULAR),
    "WorldTransform[0]": (MATRIX, {}), "ViewTransform": (MATRIX, {}), "ProjectionTransform": (MATRIX, {}),
    "ClipPlane[0]": ((0.0, 1.0, 0.0, 0.0), {"ClipPlaneEnable": 1}),
    **{f"{stage}ShaderConstant{suffix}[0]": ((1.0, 2.0, 3.0, 4.0), {}) for stage in ("Vertex", "Pixel")
       for suffix in ("", "F", "I", "B", "1", "2", "3", "4")},
})
OBJECTS = {"Texture", "Sampler", "VertexShader", "PixelShader"}  # what a pass binds, not a state value
# States no value of which changes a rendering: a debug monitor's token, and the write masks of render
# targets 1..3 (ffpipe draws into one).
NO_EFFECT = {"DebugMonitorToken", "ColorWriteEnable1", "ColorWriteEnable2", "ColorWriteEnable3"}


def test_the_sweep_covers_every_state_ffpipe_knows() -> None:
    assert {k.split("[")[0] for k in SWEEP} | OBJECTS | NO_EFFECT == {d.name for d in STATES.values()}


def fingerprint(states: dict[str, object]) -> tuple[str, list[str]]:
    _, p, diags = lower(states, vertex=None)
    # The fixed vertex stage writes the specular whenever the pixel stage reads it.
    assert p.fragment.input("COLOR1") is None or p.vertex.output("COLOR1") is not None
    return repr((p.render, p.samplers, p.constants, p.vertex, p.fragment)), diags.warnings


@pytest.mark.parametrize("state", list(SWEEP))
def test_every_state_changes_the_lowering_or_warns(state: str) -> None:
    value, context = SWEEP[state]
    before, warned_before = fingerprint({**BASE, **context})
    after, warned_after = fingerprint({**BASE, **context, state: value})
    name = state.split("[")[0]
    assert after != before or any(name in w for w in warned_after if w not in warned_before)
