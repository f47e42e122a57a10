"""Technique/pass syntax and every form a state value takes, resolved with the ffp/states.py tables."""

from __future__ import annotations

import pytest

from ffpipe.ir.module import ParamRef, SamplerDecl
from ffpipe.ir.nodes import Program

from .conftest import parse

GLOBALS = """
float4 Tint = {0.25, 0.5, 0.75, 1.0};
float4x4 Xf;
texture Tex < string ResourceName = "a.png"; >;
texture Other;
sampler2D Samp = sampler_state { Texture = <Tex>; MinFilter = Linear; };
float4 vs(float4 p : POSITION) : POSITION { return p; }
float4 ps() : COLOR { return Tint; }
"""


def states_of(body: str, globals_: str = GLOBALS) -> dict:
    effect = parse(globals_ + "technique T { pass P {\n" + body + "\n} }\n").require_valid_techniques()
    return {k: v.value for k, v in effect.techniques[0].passes[0].states.items()}


@pytest.mark.parametrize(
    "text, key, value",
    [
        ("CullMode = None;", ("CullMode", None), 1),
        ("cullmode = cw;", ("CullMode", None), 2),
        ("CULLMODE = CCW;", ("CullMode", None), 3),
        ("AlphaOP[0] = SelectArg2;", ("AlphaOp", 0), 3),
        ("COLOROP [ 1 ] = modulate2x;", ("ColorOp", 1), 5),
        ("ColorOp[0] = D3DTOP_MODULATE4X;", ("ColorOp", 0), 6),
        ("ColorOp[0] = 6;", ("ColorOp", 0), 6),
        ("ColorArg2[0] = Texture | AlphaReplicate;", ("ColorArg2", 0), 0x22),
        ("ColorArg1[2] = Current|Complement|AlphaReplicate;", ("ColorArg1", 2), 0x31),
        ("ColorWriteEnable = Red | Green | Blue;", ("ColorWriteEnable", None), 7),
        ("TexCoordIndex[1] = CameraSpacePosition | 1;", ("TexCoordIndex", 1), 0x20001),
        ("ZWriteEnable = false;", ("ZWriteEnable", None), False),
        ("Lighting = TRUE;", ("Lighting", None), True),
        ("SpecularEnable = 1;", ("SpecularEnable", None), True),
        ("AlphaRef = 0x80;", ("AlphaRef", None), 128),
        ("FogStart = -1.5;", ("FogStart", None), -1.5),
        ("FogEnd = 20;", ("FogEnd", None), 20.0),
        ("BumpEnvMat00[1] = .5f;", ("BumpEnvMat00", 1), 0.5),
        ("MinFilter[3] = Anisotropic;", ("MinFilter", 3), 3),
        ("AddressU[0] = Mirror;", ("AddressU", 0), 2),
        # A stage state written without an index is stage 0.
        ("MagFilter = Linear;", ("MagFilter", 0), 2),
        # The fixed-function vertex states: D3DLIGHTTYPE, D3DMATERIALCOLORSOURCE, D3DVERTEXBLENDFLAGS and
        # D3DFVF numbers from d3d9types.h (XYZ 0x2 | NORMAL 0x10 | TEX1 0x100 = 0x112).
        ("LightType[0] = Directional;", ("LightType", 0), 3),
        ("LightType[7] = SPOT;", ("LightType", 7), 2),
        ("LightEnable[12] = TRUE;", ("LightEnable", 12), True),
        ("LightRange[0] = 100;", ("LightRange", 0), 100.0),
        ("DiffuseMaterialSource = Color2;", ("DiffuseMaterialSource", None), 2),
        ("VertexBlend = 2Weights;", ("VertexBlend", None), 2),
        ("FVF = XYZ | NORMAL | TEX1;", ("FVF", None), 0x112),
        ("FVF = D3DFVF_XYZRHW | D3DFVF_DIFFUSE;", ("FVF", None), 0x44),
        ("ClipPlaneEnable = ClipPlane0 | ClipPlane2;", ("ClipPlaneEnable", None), 5),
        ("Wrap0 = U | V;", ("Wrap0", None), 3),
        ("StencilFunc = Equal;", ("StencilFunc", None), 3),
        ("PointSize_Max = 32;", ("PointSize_Max", None), 32.0),
    ],
)
def test_state_value_names_numbers_and_flags(text, key, value):
    assert states_of(text)[key] == value


def test_d3dcolor_is_rgba_in_zero_to_one():
    # 0xAARRGGBB = dd 33 66 99 -> (0x33, 0x66, 0x99, 0xdd) / 255
    assert states_of("TextureFactor = 0xdd336699;")[("TextureFactor", None)] == (
        0x33 / 255,
        0x66 / 255,
        0x99 / 255,
        0xDD / 255,
    )


def test_float4_constructor_where_a_colour_is_expected_converts_by_channel():
    assert states_of("BlendFactor = float4(1, 0.5, 0, 0.25);")[("BlendFactor", None)] == (1.0, 0.5, 0.0, 0.25)


def test_braced_list_values():
    values = states_of(
        "Constant[0] = {0.1, 0.2, 0.3, 0.4}; TextureTransform[0] = {1,0,0,0, 0,2,0,0, 0,0,3,0, 0,0,0,4};"
    )
    assert values[("Constant", 0)] == (0.1, 0.2, 0.3, 0.4)
    assert values[("TextureTransform", 0)] == (1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4)


@pytest.mark.parametrize("form", ["<Tint>", "(Tint)", "Tint"])
def test_parameter_reference_forms(form):
    value = states_of(f"TextureFactor = {form};")[("TextureFactor", None)]
    assert isinstance(value, ParamRef) and value.name == "Tint"


def test_a_state_value_name_wins_over_a_parameter_reference_only_when_it_is_a_value():
    # 'Tint' is no CullMode value, so it is the parameter.
    assert states_of("CullMode = Tint;")[("CullMode", None)].name == "Tint"


@pytest.mark.parametrize("form", ["<Tex>", "(Tex)", "Tex"])
def test_texture_binding_forms(form):
    value = states_of(f"Texture[1] = {form};")[("Texture", 1)]
    assert isinstance(value, ParamRef) and value.name == "Tex"


def test_null_values_for_objects():
    values = states_of("Texture[0] = NULL; PixelShader = Null; VertexShader = null; Sampler[2] = NULL;")
    assert values[("Texture", 0)] is None
    assert values[("PixelShader", None)] is None
    assert values[("VertexShader", None)] is None
    assert values[("Sampler", 2)] is None


def test_sampler_binding_by_name_and_inline_sampler_state():
    values = states_of(
        "Sampler[0] = (Samp); Sampler[1] = sampler_state { Texture = <Other>; AddressU = Clamp; };"
    )
    assert isinstance(values[("Sampler", 0)], ParamRef) and values[("Sampler", 0)].name == "Samp"
    inline = values[("Sampler", 1)]
    assert isinstance(inline, SamplerDecl)
    assert inline.texture == "Other"
    assert inline.states["AddressU"].value == 3


def test_compile_values_build_programs_of_the_right_stage():
    values = states_of("VertexShader = compile vs_1_1 vs(); PixelShader = COMPILE ps_2_0 ps();")
    vs, ps = values[("VertexShader", None)], values[("PixelShader", None)]
    assert isinstance(vs, Program) and vs.stage == "vertex"
    assert isinstance(ps, Program) and ps.stage == "fragment"


def test_pass_keeps_vertex_and_fragment_programs():
    effect = parse(
        GLOBALS + "technique T { pass P { VertexShader = compile vs_3_0 vs(); "
        "PixelShader = compile ps_3_0 ps(); } }"
    )
    p = effect.techniques[0].passes[0]
    assert p.vertex is p.states[("VertexShader", None)].value
    assert p.fragment is p.states[("PixelShader", None)].value


def test_pixel_shader_null_leaves_no_fragment_program():
    effect = parse(
        GLOBALS + "technique T { pass P { VertexShader = compile vs_2_0 vs(); PixelShader = NULL; } }"
    )
    p = effect.techniques[0].passes[0]
    assert p.vertex is not None and p.fragment is None


def test_last_assignment_to_a_state_wins():
    values = states_of("CullMode = None; ColorOp[0] = Add; cullmode = CW; COLOROP[0] = Subtract;")
    assert values[("CullMode", None)] == 2
    assert values[("ColorOp", 0)] == 10


def test_state_value_span_points_at_the_value():
    effect = parse(GLOBALS + "technique T { pass P {\n   CullMode = None;\n} }\n")
    span = effect.techniques[0].passes[0].states[("CullMode", None)].span
    assert (span.line, span.col) == (GLOBALS.count("\n") + 2, 15)


def test_keywords_are_case_insensitive():
    text = GLOBALS + (
        'TECHNIQUE Upper < string Name = "x"; > { PASS p0 { VertexShader = COMPILE vs_2_0 vs(); '
        "PixelShader = NULL; } }\n"
        "Technique Mixed { Pass { } }\n"
    )
    effect = parse(text)
    assert [t.name for t in effect.techniques] == ["Upper", "Mixed"]
    assert effect.techniques[0].annotations == {"Name": "x"}
    assert effect.techniques[0].passes[0].name == "p0"
    assert effect.techniques[1].passes[0].name == "pass0"


def test_unnamed_technique_and_several_passes():
    effect = parse("technique { pass { CullMode = None; } pass second { CullMode = CW; } }")
    t = effect.techniques[0]
    assert t.name == "technique0"
    assert [p.name for p in t.passes] == ["pass0", "second"]
    assert t.passes[1].states[("CullMode", None)].value == 2


def test_pass_annotations():
    effect = parse(
        'technique T { pass P < string Script = "Draw=geometry;"; int Order = -3; float W = 0.5; '
        "bool On = false; > { } }"
    )
    assert effect.techniques[0].passes[0].annotations == {
        "Script": "Draw=geometry;",
        "Order": -3,
        "W": 0.5,
        "On": False,
    }


def test_sampler_declaration_states():
    effect = parse(
        "texture Tex; sampler S = sampler_state { texture = (Tex); MINFILTER = Point; "
        "AddressV = Border; BorderColor = 0x80ff0000; MaxAnisotropy = 4; };"
    )
    s = effect.samplers["S"]
    assert s.texture == "Tex"
    assert s.states["MinFilter"].value == 1
    assert s.states["AddressV"].value == 4
    assert s.states["BorderColor"].value == (1.0, 0.0, 0.0, 0x80 / 255)
    assert s.states["MaxAnisotropy"].value == 4


def test_comments_are_ignored_everywhere():
    values = states_of("// a comment\n CullMode /* inline */ = /* x */ None; // trailing\n/* multi\nline */")
    assert values[("CullMode", None)] == 1


def test_a_global_sampler_state_may_name_a_parameter_declared_before_it():
    from ffpipe.front import parse_text

    effect = parse_text("int Aniso = 4;\ntexture T;\n"
                        "sampler S = sampler_state { Texture = <T>; MaxAnisotropy = <Aniso>; };\n", "s.fx")
    decl = effect.samplers["S"]
    assert decl.texture == "T"
    assert decl.states["MaxAnisotropy"].value.name == "Aniso"


@pytest.mark.parametrize(
    "text, key, value",
    [
        # D3DCOLORVALUEs are not clamped, and take three or four numbers (alpha 1 when three).
        ("LightDiffuse[0] = float4(2, 0.5, 0, 1);", ("LightDiffuse", 0), (2.0, 0.5, 0.0, 1.0)),
        ("MaterialSpecular = {0.5, 0.5, 0.5};", ("MaterialSpecular", None), (0.5, 0.5, 0.5)),
        ("MaterialAmbient = 0xff808080;", ("MaterialAmbient", None), (128 / 255, 128 / 255, 128 / 255, 1.0)),
        ("LightDirection[1] = float3(0, -1, 1);", ("LightDirection", 1), (0.0, -1.0, 1.0)),
        ("ClipPlane[2] = float4(0, 1, 0, -0.5);", ("ClipPlane", 2), (0.0, 1.0, 0.0, -0.5)),
        ("WorldTransform[3] = <Xf>;", ("WorldTransform", 3), ParamRef("Xf")),
        ("ViewTransform = (Xf);", ("ViewTransform", None), ParamRef("Xf")),
        ("VertexShaderConstant4[0] = <Xf>;", ("VertexShaderConstant4", 0), ParamRef("Xf")),
        ("PixelShaderConstantF[2] = {1, 2, 3, 4, 5, 6, 7, 8};", ("PixelShaderConstantF", 2),
         (1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0)),
        ("MaterialPower = 16;", ("MaterialPower", None), 16.0),
    ],
)
def test_fixed_function_vertex_state_values(text, key, value):
    got = states_of(text)[key]
    assert (got.name if isinstance(got, ParamRef) else got) == (value.name if isinstance(value, ParamRef) else value)


def test_every_state_of_the_table_is_known_to_the_front_end_and_typos_are_still_suggested():
    from ffpipe.diagnostics import EffectError
    from ffpipe.ffp import states as S
    from ffpipe.ffp.states import all_states

    value_of_kind = {S.BOOL: "TRUE", S.INT: "1", S.FLOAT: "0.5", S.COLOR: "0xff000000",
                     S.COLORVALUE: "float4(0, 0, 1, 1)", S.VECTOR: "float4(0, 0, 1, 1)", S.MATRIX: "<Xf>",
                     S.CONSTANTS: "float4(1, 2, 3, 4)", S.TEXTURE: "<Tex>", S.SAMPLER: "(Samp)", S.SHADER: "NULL"}
    lines = []
    for d in all_states():
        value = next(iter(S.ENUMS[d.enum])) if d.enum else value_of_kind[d.kind]
        lines.append(f"{d.name.upper()}{'[1]' if d.indexed else ''} = {value};")
    got = states_of("\n".join(lines))
    assert set(got) == {(d.name, 1 if d.indexed else None) for d in all_states()}
    with pytest.raises(EffectError, match=r"unknown state 'LigthType' \(did you mean 'LightType'\?\)"):
        states_of("LigthType[0] = Point;")
    with pytest.raises(EffectError, match=r"'Sphere' is not a valid value for LightType; expected one of POINT, "
                                          r"SPOT, DIRECTIONAL"):
        states_of("LightType[0] = Sphere;")
