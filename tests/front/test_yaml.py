"""The YAML front end: same IR as the .fx form, errors located in the YAML file."""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import EffectError
from ffpipe.front import parse_file, parse_text
from ffpipe.front.yaml_front import parse_yaml
from ffpipe.ir.module import ParamRef

YAML = """\
# a YAML effect
code: |
  float4x4 WVP : WORLDVIEWPROJECTION;
  texture Tex < string ResourceName = "t.png"; >;
  float4 vs(float4 p : POSITION) : POSITION { return mul(p, WVP); }
techniques:
  Main:
    - name: P0
      states:
        VertexShader: compile vs_2_0 vs()
        PixelShader: NULL
        Texture[0]: <Tex>
        ColorOp[0]: Modulate4X
        ColorArg2[0]: Texture | AlphaReplicate
        TextureFactor: 0xdd333333
        Constant[1]: [0.5, 0.25, 0, 1]
        CullMode: "None"
  Other:
    - states:
        ColorOp[0]: SelectArg1
"""

FX = """\
float4x4 WVP : WORLDVIEWPROJECTION;
texture Tex < string ResourceName = "t.png"; >;
float4 vs(float4 p : POSITION) : POSITION { return mul(p, WVP); }
technique Main { pass P0 {
    VertexShader = compile vs_2_0 vs(); PixelShader = NULL; Texture[0] = <Tex>; ColorOp[0] = Modulate4X;
    ColorArg2[0] = Texture | AlphaReplicate; TextureFactor = 0xdd333333; Constant[1] = {0.5, 0.25, 0, 1};
    CullMode = None; } }
technique Other { pass { ColorOp[0] = SelectArg1; } }
"""


def plain_states(effect):
    return [
        {
            (k, v.value if not isinstance(v.value, ParamRef) else v.value.name)
            for k, v in p.states.items()
            if k != ("VertexShader", None)
        }
        for t in effect.techniques
        for p in t.passes
    ]


def test_yaml_effect_gives_the_same_states_as_the_fx_form():
    from_yaml = parse_yaml(YAML, "e.yaml")
    from_fx = parse_text(FX, "e.fx")
    assert [t.name for t in from_yaml.techniques] == ["Main", "Other"]
    assert plain_states(from_yaml) == plain_states(from_fx)
    # Both forms share the lowering, so check a few values against D3D9's numbers too.
    states = {k: v.value for k, v in from_yaml.techniques[0].passes[0].states.items()}
    assert states[("ColorOp", 0)] == 6  # D3DTOP_MODULATE4X
    assert states[("ColorArg2", 0)] == 0x22  # D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE
    assert states[("TextureFactor", None)] == (0x33 / 255, 0x33 / 255, 0x33 / 255, 0xDD / 255)
    assert states[("Constant", 1)] == (0.5, 0.25, 0.0, 1.0)
    assert states[("CullMode", None)] == 1  # D3DCULL_NONE
    vs = from_yaml.techniques[0].passes[0].vertex
    assert [v.semantic for v in vs.outputs] == ["POSITION0"]
    assert list(from_yaml.parameters) == ["WVP"]


def test_parse_file_dispatches_on_the_extension(tmp_path):
    path = tmp_path / "e.yaml"
    path.write_text(YAML)
    effect = parse_file(str(path))
    assert effect.textures["Tex"].resource == "t.png"  # as written; the scene looks next to the file first


def error(text: str) -> str:
    with pytest.raises(EffectError) as info:
        parse_yaml(text, "e.yaml").require_valid_techniques()
    return info.value.render()


def test_bad_state_value_points_into_the_yaml():
    text = YAML.replace("ColorOp[0]: SelectArg1", "ColorOp[0]: SelectArg")
    assert (
        error(text)
        .splitlines()[0]
        .startswith("e.yaml:20:21: error: 'SelectArg' is not a valid value for ColorOp;")
    )
    assert error(text).splitlines()[1:] == [
        "            ColorOp[0]: SelectArg",
        "                        ^~~~~~~~~",
    ]


def test_syntax_error_in_code_points_into_the_yaml():
    assert error("code: |\n  float4 x = 1\n  float y;\n") == (
        "e.yaml:2:15: error: expected ';' after '1'\n      float4 x = 1\n                  ^"
    )


def test_unknown_state_in_yaml():
    text = YAML.replace("CullMode:", "CulMode:")
    assert (
        error(text).splitlines()[0]
        == "e.yaml:17:9: error: unknown state 'CulMode' (did you mean 'CullMode'?)"
    )


def test_index_out_of_range_points_at_the_index():
    text = YAML.replace("ColorOp[0]: Modulate4X", "ColorOp[9]: Modulate4X")
    assert error(text).splitlines()[0] == "e.yaml:13:17: error: index 9 is out of range for ColorOp (0..7)"


def test_unknown_top_level_key():
    assert error("code: |\n  float a;\ntechnique:\n  T: []\n").splitlines()[0] == (
        "e.yaml:3:1: error: unknown key 'technique' (did you mean 'techniques'?)"
    )


def test_invalid_yaml_is_located():
    assert (
        error("code: |\n  float a;\ntechniques: [\n")
        .splitlines()[0]
        .startswith("e.yaml:4:1: error: invalid YAML")
    )


def test_yaml_tags_are_never_constructed():
    # Under an unsafe loader this tag would run a command; composing with SafeLoader builds no objects, so
    # the tag is inert and 'code' is simply not HLSL text.
    text = "code: !!python/object/apply:os.system ['true']\n"
    assert error(text).splitlines()[0] == "e.yaml:1:7: error: 'code' must be a block of HLSL text (code: |)"


def test_yaml_list_values_may_be_negative():
    yaml_text = YAML.replace("Constant[1]: [0.5, 0.25, 0, 1]",
                             "BumpEnvMat00[1]: [-0.5]\n        Constant[1]: [-0.5, +0.25, 0, 1]")
    fx_text = FX.replace("Constant[1] = {0.5, 0.25, 0, 1};",
                         "BumpEnvMat00[1] = {-0.5}; Constant[1] = {-0.5, 0.25, 0, 1};")
    assert plain_states(parse_yaml(yaml_text, "e.yaml")) == plain_states(parse_text(fx_text, "e.fx"))
    states = parse_yaml(yaml_text, "e.yaml").techniques[0].passes[0].states
    assert states[("Constant", 1)].value[:2] == (-0.5, 0.25)
