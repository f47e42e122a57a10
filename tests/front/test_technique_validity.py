"""One invalid technique does not sink the file (D3DX's ValidateTechnique): the technique keeps its located
error, the others load; errors outside techniques still fail the file."""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import Diagnostics, EffectError
from ffpipe.load import load_text, report_invalid_techniques
from ffpipe.scene.frame_builder import pick_technique

HEADER = (
    "float4x4 WVP : WORLDVIEWPROJECTION;\n"
    "float4 VS(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n"
    "float4 Broken(float4 p : POSITION) : POSITION { return Missing(p); }\n"
)
FALLBACK = "technique Fallback { pass P { VertexShader = compile vs_2_0 VS(); } }\n"


def _load(text: str, diag: Diagnostics | None = None):
    return load_text(text, "t.fx", diagnostics=diag or Diagnostics())


def test_unknown_function_in_compile_invalidates_only_its_technique():
    effect = _load(HEADER + "technique Best { pass P { VertexShader = compile vs_2_0 VSX(); } }\n" + FALLBACK)
    best, fallback = effect.techniques
    assert best.error.render() == (
        "t.fx:4:57: error: unknown function 'VSX' in compile (did you mean 'VS'?)\n"
        "    technique Best { pass P { VertexShader = compile vs_2_0 VSX(); } }\n"
        "                                                            ^~~"
    )
    assert not best.valid and fallback.valid
    # The valid technique is fully lowered: fixed-function pixel program, validated.
    assert fallback.passes[0].vertex.name == "VS" and fallback.passes[0].fragment is not None
    assert pick_technique(effect, None) is fallback


def test_an_error_inside_a_compiled_shader_invalidates_the_technique_that_compiles_it():
    effect = _load(HEADER + "technique Best { pass P { VertexShader = compile vs_2_0 Broken(); } }\n" + FALLBACK)
    assert effect.techniques[0].error.render().splitlines()[0].startswith("t.fx:3:56: error: ")
    assert "'Missing'" in effect.techniques[0].error.message
    assert effect.techniques[1].valid


def test_a_function_no_pass_compiles_is_never_lowered():
    # Broken() calls an undefined function, but nothing compiles it.
    assert all(t.valid for t in _load(HEADER + FALLBACK).techniques)


def test_a_bad_state_value_in_the_second_pass_invalidates_the_technique():
    effect = _load(HEADER + "technique Two { pass A { CullMode = None; } pass B { CullMode = Sideways; } }\n"
                   + FALLBACK)
    assert effect.techniques[0].error.message == (
        "'Sideways' is not a valid value for CullMode; expected one of NONE, CW, CCW")


def test_a_fixed_function_lowering_error_invalidates_the_technique():
    # ResultArg is checked when the stages are lowered (ffp), not by the front end.
    effect = _load(HEADER + "technique Temp { pass P { ResultArg[0] = Diffuse; } }\n" + FALLBACK)
    assert effect.techniques[0].error.render().splitlines()[0] == (
        "t.fx:4:42: error: ResultArg[0] must be Current or Temp")
    assert effect.techniques[1].valid


def test_errors_outside_techniques_still_fail_the_file():
    with pytest.raises(EffectError, match="cannot"):
        _load("float3 V = float4x4(1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1);\n" + FALLBACK)


def test_naming_an_invalid_technique_raises_its_error_and_the_others_are_reported():
    text = HEADER + "technique Best { pass P { VertexShader = compile vs_2_0 VSX(); } }\n" + FALLBACK
    effect = _load(text)
    with pytest.raises(EffectError) as info:
        pick_technique(effect, "Best")
    assert info.value is effect.techniques[0].error
    diag = Diagnostics()
    report_invalid_techniques(effect, diag, named="Best")
    assert diag.warnings == []
    report_invalid_techniques(effect, diag)
    assert diag.warnings == ["t.fx: warning: technique 'Best' is invalid: " + effect.techniques[0].error.render()]


def test_strict_loading_raises_the_first_invalid_technique():
    text = HEADER + "technique Best { pass P { VertexShader = compile vs_2_0 VSX(); } }\n" + FALLBACK
    with pytest.raises(EffectError, match="unknown function 'VSX'"):
        _load(text, Diagnostics(strict=True))


def test_no_valid_technique_is_an_error_that_lists_each():
    effect = _load(HEADER + "technique Best { pass P { VertexShader = compile vs_2_0 VSX(); } }\n")
    with pytest.raises(EffectError) as info:
        pick_technique(effect, None)
    assert info.value.render() == (
        "t.fx: error: the effect has no valid technique\n"
        "note: technique 'Best' is invalid: t.fx:4:57: error: unknown function 'VSX' in compile "
        "(did you mean 'VS'?)"
    )
