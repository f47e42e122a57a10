"""Assembly in effect files: inline `asm { ... }` and named shader objects, errors located in the file, the
shipped assembly effects, and the command line's exit code 2 for a mistake in a block."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from ffpipe.back.numpy import evaluate
from ffpipe.diagnostics import Diagnostics, EffectError
from ffpipe.ffp.pixel.after_pixel import fog_applies
from ffpipe.ir.module import ParamRef
from ffpipe.load import load, load_text
from ffpipe.resources import effects_dir

SHIPPED = ["asm_lighting.fx", "asm_modulate.fx", "asm_water.fx", "asm_refract.fx", "asm_lights.fx"]

EFFECT = """float4 Tint = float4(0.5, 0.25, 1.0, 1.0);
PixelShader Tinted = asm
{
    ps_2_0
    mul oC0, c0, c1
};
technique T
{
    pass P0
    {
        PixelShaderConstant[0] = <Tint>;
        PixelShaderConstant[1] = {0.5, 0.5, 0.5, 1.0};
        VertexShader = asm { vs_1_1  dcl_position v0  mov oPos, v0 };
        PixelShader = (Tinted);
    }
}
"""


def uniforms_of(effect, pass_, program, **given):
    out = {}
    for var in program.uniforms:
        value = given.get(var.name, pass_.constants.get(var.name))
        if isinstance(value, ParamRef) or value is None:
            value = effect.parameters[var.name].value
        out[var.name] = np.asarray(value, dtype=np.float32).reshape(var.type.value_shape)
    return out


def test_inline_and_named_assembly_shaders_run():
    effect = load_text(EFFECT, "t.fx")
    pass_ = effect.techniques[0].passes[0]
    fragment = pass_.fragment
    got = evaluate(fragment, {}, uniforms_of(effect, pass_, fragment)).outputs["COLOR0"][0]
    assert got.tolist() == [0.25, 0.125, 0.5, 1.0]  # Tint * (0.5, 0.5, 0.5, 1)
    position = evaluate(pass_.vertex, {"POSITION0": (0.5, -0.5, 0.25, 1.0)}, {}).outputs["POSITION0"][0]
    assert position.tolist() == [0.5, -0.5, 0.25, 1.0]


def test_an_error_in_a_block_is_located_in_the_effect_file():
    text = EFFECT.replace("    mul oC0, c0, c1", "    mull oC0, c0, c1")
    with pytest.raises(EffectError) as info:
        load_text(text, "t.fx").require_valid_techniques()
    head, source, caret = info.value.render().splitlines()[:3]
    assert head == "t.fx:5:5: error: unknown instruction 'mull' (did you mean 'mul'?)"
    assert source.strip() == "mull oC0, c0, c1"
    assert caret == "    " + "    ^~~~"


def test_an_error_on_the_first_line_of_an_inline_block_is_located_by_column():
    text = EFFECT.replace("mov oPos, v0", "mov oPos, v99")
    with pytest.raises(EffectError) as info:
        load_text(text, "t.fx").require_valid_techniques()
    line = text.splitlines()[12]
    assert info.value.render().splitlines()[0].startswith(f"t.fx:13:{line.index('v99') + 1}: error: 'v99' is not valid")


def test_a_block_in_another_language_is_named_at_the_block():
    text = EFFECT.replace("ps_2_0\n    mul oC0, c0, c1", "!!ARBfp1.0\n    MOV result.color, fragment.color;\n    END")
    with pytest.raises(EffectError) as info:
        load_text(text, "t.fx").require_valid_techniques()
    assert info.value.render().splitlines()[0] == (
        "t.fx:2:22: error: not D3D9 shader assembly: this block holds an ARB assembly program; ffpipe reads "
        "vs_*/ps_* assembly in asm { ... }")


def test_shader_constants_do_not_warn_under_assembly_but_do_under_hlsl():
    diags = Diagnostics()
    load_text(EFFECT, "t.fx", diagnostics=diags)
    assert not [w for w in diags.warnings if "ShaderConstant" in w]
    hlsl = EFFECT.replace("PixelShader = (Tinted);", "PixelShader = compile ps_2_0 Solid();").replace(
        "technique T", "float4 Solid() : COLOR { return Tint; }\ntechnique T")
    diags = Diagnostics()
    load_text(hlsl, "t.fx", diagnostics=diags)
    assert any("PixelShaderConstant[0] is not emulated by ffpipe" in w for w in diags.warnings)


def test_fog_is_not_applied_after_a_ps_3_0_assembly_shader():
    text = EFFECT.replace("ps_2_0", "ps_3_0")
    assert not fog_applies(load_text(text, "t.fx").techniques[0].passes[0].fragment)
    assert fog_applies(load_text(EFFECT, "t.fx").techniques[0].passes[0].fragment)


def test_the_hand_written_lighting_matches_the_formula():
    # One vertex at the origin with normal (0, 0, -1), identity matrices, the eye at (0, 0, -5):
    # N.L = 0.64 (L = (-0.48, 0.6, -0.64)); V = (0, 0, -1), H = (L + V) / |L + V| = (-0.48, 0.6, -1.64) / sqrt(3.28),
    # N.H = 1.64 / sqrt(3.28); diffuse = 0.64 * (0.8, 0.45, 0.2, 0) + (0.1, 0.08, 0.12, 1),
    # specular = (N.H ^ 24) * (0.9, 0.9, 0.8, 1).
    effect = load(effects_dir() / "asm_lighting.fx")
    pass_ = effect.techniques[0].passes[0]
    eye = {"EyePosition": (0.0, 0.0, -5.0, 1.0), "WorldViewProj": np.eye(4), "World": np.eye(4)}
    out = evaluate(pass_.vertex, {"POSITION0": (0, 0, 0, 1), "NORMAL0": (0, 0, -1, 0)},
                   uniforms_of(effect, pass_, pass_.vertex, **eye)).outputs
    spec = (1.64 / math.sqrt(3.28)) ** 24
    np.testing.assert_allclose(out["COLOR0"][0], (0.64 * 0.8 + 0.1, 0.64 * 0.45 + 0.08, 0.64 * 0.2 + 0.12, 1.0),
                               rtol=1e-6)
    np.testing.assert_allclose(out["COLOR1"][0], (spec * 0.9, spec * 0.9, spec * 0.8, spec), rtol=1e-5)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_assembly_effects_load_without_warnings(name):
    diags = Diagnostics()
    load(effects_dir() / name, diagnostics=diags)
    assert diags.warnings == []


def test_the_command_line_exits_2_with_the_located_error(tmp_path):
    bad = tmp_path / "bad.fx"
    bad.write_text(EFFECT.replace("mul oC0, c0, c1", "mul oC0, c0"))
    proc = subprocess.run([sys.executable, "-m", "ffpipe.cli", "compile", str(bad), "-o", str(tmp_path)],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    lines = proc.stderr.splitlines()
    # The technique is reported invalid with the located error, and then there is no valid technique.
    k = next(i for i, line in enumerate(lines) if line.endswith(f"{bad}:5:5: error: 'mul' takes 3 operands, got 2"))
    assert lines[k + 1].strip() == "mul oC0, c0"
    assert lines[k + 2] == "        ^~~"
    assert any("the effect has no valid technique" in line for line in lines)
    assert "Traceback" not in proc.stderr
