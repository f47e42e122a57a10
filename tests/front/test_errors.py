"""Every user mistake is an EffectError located at the offending token: file:line:col, the line, a caret."""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import EffectError
from ffpipe.front import parse_file

from .conftest import error, vertex_effect


def pass_with(states: str) -> str:
    return f"technique T\n{{\n    pass P\n    {{\n{states}\n    }}\n}}\n"


def test_unknown_state_name_suggests_the_nearest():
    assert error(pass_with("        CulMode = None;")) == (
        "t.fx:5:9: error: unknown state 'CulMode' (did you mean 'CullMode'?)\n"
        "            CulMode = None;\n"
        "            ^~~~~~~"
    )


def test_bad_state_value_lists_the_valid_names_and_suggests_one():
    assert error(pass_with("        CullMode = Nonee;")) == (
        "t.fx:5:20: error: 'Nonee' is not a valid value for CullMode; expected one of NONE, CW, CCW "
        "(did you mean 'NONE'?)\n"
        "            CullMode = Nonee;\n"
        "                       ^~~~~"
    )


def test_bad_flag_among_flags_is_located_at_that_flag():
    assert error(pass_with("        ColorArg1[0] = Texture | AlphaReplicat;")).splitlines()[0] == (
        "t.fx:5:34: error: 'AlphaReplicat' is not a valid value for ColorArg1; expected one of DIFFUSE, "
        "CURRENT, TEXTURE, TFACTOR, SPECULAR, TEMP, CONSTANT, COMPLEMENT, ALPHAREPLICATE "
        "(did you mean 'ALPHAREPLICATE'?)"
    )


def test_two_argument_sources_cannot_be_combined():
    assert error(pass_with("        ColorArg1[0] = Texture | Diffuse;")).splitlines()[0] == (
        "t.fx:5:34: error: ColorArg1 combines two sources; "
        "only COMPLEMENT and ALPHAREPLICATE may be added with '|'"
    )


def test_stage_index_out_of_range():
    assert error(pass_with("        ColorOp [ 8 ] = Modulate;")) == (
        "t.fx:5:19: error: index 8 is out of range for ColorOp (0..7)\n"
        "            ColorOp [ 8 ] = Modulate;\n"
        "                      ^"
    )


def test_index_on_a_render_state_is_an_error():
    assert (
        error(pass_with("        CullMode[1] = None;")).splitlines()[0]
        == "t.fx:5:18: error: CullMode takes no index"
    )


def test_undefined_identifier_suggests_a_visible_name():
    text = vertex_effect("    float4 position = p;\n    return positon;")
    assert error(text) == (
        "t.fx:5:12: error: undefined identifier 'positon' (did you mean 'position'?)\n"
        "        return positon;\n"
        "               ^~~~~~~"
    )


def test_type_mismatch_in_an_initializer():
    text = vertex_effect("    float2 a = p.xy;\n    float4 b = a;\n    return b;")
    assert error(text) == (
        "t.fx:5:16: error: cannot convert float2 to float4 (the initializer of 'b')\n"
        "        float4 b = a;\n"
        "                   ^"
    )


def test_wrong_intrinsic_arity():
    text = vertex_effect("    return p * dot(p);")
    assert error(text) == (
        "t.fx:4:16: error: 'dot' takes 2 arguments, got 1\n        return p * dot(p);\n                   ^~~"
    )


def test_wrong_intrinsic_argument_type():
    text = vertex_effect("    return float4(cross(p, WVP), 1);")
    assert error(text).splitlines()[0] == (
        "t.fx:4:28: error: argument 2 of 'cross' must be a scalar or vector, got float4x4"
    )


def test_unknown_function_in_compile_suggests_one():
    text = (
        "float4 mainVS(float4 p : POSITION) : POSITION { return p; }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 mainVs(); } }\n"
    )
    assert error(text) == (
        "t.fx:2:54: error: unknown function 'mainVs' in compile (did you mean 'mainVS'?)\n"
        "    technique T { pass P { VertexShader = compile vs_2_0 mainVs(); } }\n"
        "                                                         ^~~~~~"
    )


def test_pixel_profile_for_a_vertex_shader():
    text = (
        "float4 f(float4 p : POSITION) : POSITION { return p; }\n"
        "technique T { pass P { VertexShader = compile ps_2_0 f(); } }\n"
    )
    assert error(text).splitlines()[0] == "t.fx:2:47: error: VertexShader needs a vs_* profile, got 'ps_2_0'"


def test_missing_semicolon_points_after_the_previous_token():
    assert error("float4 x = 1\nfloat y;\n") == (
        "t.fx:1:13: error: expected ';' after '1'\n    float4 x = 1\n                ^"
    )


def test_unterminated_comment():
    assert error("float x;\n  /* never closed\nfloat y;\n") == (
        "t.fx:2:3: error: unterminated comment: '/*' has no matching '*/'\n      /* never closed\n      ^~"
    )


def test_unclosed_brace_points_at_the_brace():
    text = "technique T\n{\n    pass P\n    {\n        CullMode = None;\n    }\n"
    assert error(text) == ("t.fx:2:1: error: '{' is never closed: the file ends first\n    {\n    ^")


def test_entry_output_without_semantic():
    text = (
        "struct VOUT { float4 pos : POSITION; float2 uv; };\n"
        "VOUT f(float4 p : POSITION) { VOUT o; o.pos = p; o.uv = p.xy; return o; }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 f(); } }\n"
    )
    assert error(text) == (
        "t.fx:1:45: error: field 'uv' of 'VOUT' has no semantic, but is an output of entry 'f'\n"
        "    struct VOUT { float4 pos : POSITION; float2 uv; };\n"
        "                                                ^~"
    )


def test_entry_return_value_without_semantic():
    text = (
        "float4 f(float4 p : POSITION) { return p; }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 f(); } }\n"
    )
    assert error(text).splitlines()[0] == "t.fx:1:8: error: the return value of entry 'f' has no semantic"


def test_redefinition_names_the_first_definition():
    assert error("float a;\nfloat3 a;\n") == (
        "t.fx:2:8: error: redefinition of 'a'\n    float3 a;\n           ^\nnote: first defined at t.fx:1:7"
    )


def test_redefinition_of_a_local():
    text = vertex_effect("    float4 q = p;\n    float q = 1;\n    return q;")
    assert error(text).splitlines()[0] == "t.fx:5:11: error: redefinition of 'q'"


def test_bad_number():
    assert error("float x = 1.2.3;\n") == (
        "t.fx:1:11: error: invalid number '1.2.3'\n    float x = 1.2.3;\n              ^~~~~"
    )


def test_unknown_texture_in_a_texture_state_suggests_one():
    text = "texture Lookup;\n" + pass_with("        Texture[0] = <Lookp>;")
    assert error(text) == (
        "t.fx:6:23: error: unknown texture 'Lookp' (did you mean 'Lookup'?)\n"
        "            Texture[0] = <Lookp>;\n"
        "                          ^~~~~"
    )


def test_unknown_sampler_in_a_sampler_state():
    assert (
        error(pass_with("        Sampler[0] = (S);")).splitlines()[0]
        == "t.fx:5:23: error: unknown sampler 'S'"
    )


def test_enum_state_takes_only_one_value():
    assert error(pass_with("        CullMode = CW | CCW;")).splitlines()[0] == (
        "t.fx:5:25: error: CullMode takes one value; '|' combines only flags"
    )


def test_unexpected_token_names_what_was_expected():
    assert error(pass_with("        CullMode None;")).splitlines()[0] == (
        "t.fx:5:18: error: unexpected 'None'; expected '=' or '['"
    )


def test_unexpected_character():
    assert error("float x = 1 @ 2;\n").splitlines()[0] == "t.fx:1:13: error: unexpected character '@'"


def test_swizzle_past_the_end():
    text = vertex_effect("    float2 a = p.xy;\n    return a.xyzz;", sem=" : POSITION")
    assert error(text).splitlines()[0] == "t.fx:5:14: error: swizzle '.xyzz' reads past the end of float2"


def test_assigning_to_a_uniform():
    text = vertex_effect("    WVP = WVP;\n    return p;")
    assert error(text).splitlines()[0] == "t.fx:4:5: error: cannot assign to uniform parameter 'WVP'"


def test_missing_return_path():
    text = vertex_effect("    if (p.x > 0) return p;")
    assert error(text).splitlines()[0] == "t.fx:2:8: error: 'f' does not return a value on every path"


def test_uniform_entry_parameter_needs_a_compile_argument():
    text = (
        "float4 f(float4 p : POSITION, uniform float k) : POSITION { return p * k; }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 f(); } }\n"
    )
    assert error(text).splitlines()[0] == (
        "t.fx:1:45: error: uniform parameter 'k' of entry 'f' needs a value: compile ... f(value)"
    )


def test_colour_state_rejects_a_float():
    assert error(pass_with("        TextureFactor = 0.5;")).splitlines()[0] == (
        "t.fx:5:25: error: TextureFactor takes a colour as 0xAARRGGBB or float4(r, g, b, a), got '0.5'"
    )


def test_non_constant_parameter_initializer():
    assert error("float a = 1;\nfloat b = a * 2;\n").splitlines()[0] == (
        "t.fx:2:11: error: 'a' is a parameter, not a constant"
    )


def test_initializer_with_the_wrong_count():
    assert error("float3 v = {1, 2};\n").splitlines()[0] == (
        "t.fx:1:13: error: the initializer of 'v' has 2 values; float3 needs 3"
    )


@pytest.mark.parametrize(
    "decl, message",
    [
        ("float4 q = (float4)p.xyz;", "cannot cast float3 to float4"),
        ("float4x4 q = (float4x4)(float3x3)WVP;", "cannot cast float3x3 to float4x4"),
        ("float2x2 q = (float2x2)p;", "cannot cast float4 to float2x2"),
    ],
)
def test_cast_may_only_truncate_or_broadcast(decl, message):
    assert f"error: {message}" in error(vertex_effect(f"    {decl}\n    return p;")).splitlines()[0]


def test_empty_initializer_list_is_an_error():
    # `{}` has no value to broadcast, even for a scalar (it once became a constant of no values).
    assert error("float a = {};\n").splitlines()[0] == (
        "t.fx: error: the initializer of 'a' has 0 values; float needs 1"
    )


def test_texture_shader_function_missing():
    text = 'texture T < string function = "MakeIt"; >;\n'
    assert error(text).splitlines()[0] == "t.fx:1:31: error: texture shader function 'MakeIt' is not defined"


def test_error_in_an_included_file_points_into_that_file(tmp_path):
    (tmp_path / "inc.fxh").write_text("float ok;\nfloat bad = 1.2.3;\n")
    main = tmp_path / "main.fx"
    main.write_text('#include "inc.fxh"\nfloat more;\n')
    with pytest.raises(EffectError) as info:
        parse_file(str(main))
    assert info.value.render() == (
        f"{tmp_path / 'inc.fxh'}:2:13: error: invalid number '1.2.3'\n"
        "    float bad = 1.2.3;\n"
        "                ^~~~~"
    )
