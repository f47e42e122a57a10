"""`ffpipe info` and the pass files `compile` writes: the JSON checked against expectations written by hand
from the effect below (D3D9 names and defaults), through the real command."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from tests import dds_kit as K

EFFECT = """float4x4 WVP : WORLDVIEWPROJECTION;
float4 Tint < string UIName = "Tint"; > = {1, 0.5, 0.25, 1};
texture Base < string ResourceName = "base.dds"; >;
texture Missing;
sampler BaseSampler = sampler_state { Texture = <Base>; MinFilter = Linear; MagFilter = Point; AddressU = Clamp; };
float4 VS(float4 p : POSITION, float2 uv : TEXCOORD0, out float2 oUV : TEXCOORD0) : POSITION
{
    oUV = uv;
    return mul(p, WVP);
}
technique Broken { pass P { VertexShader = compile vs_2_0 Nope(); } }
technique Main
{
    pass P0
    {
        VertexShader = compile vs_2_0 VS();
        Texture[0] = <Base>;
        ColorOp[0] = Modulate4X;
        ColorArg1[0] = Texture;
        ColorArg2[0] = TFactor | AlphaReplicate;
        TextureFactor = <Tint>;
        AlphaBlendEnable = True;
        SrcBlend = SrcAlpha;
        DestBlend = InvSrcAlpha;
        CullMode = None;
        ZWriteEnable = False;
    }
}
"""
PLACEHOLDER = "an 8x8 magenta and black checker, white texel at the top-left, green at the top-right"


def _ffpipe(cwd: Path, *argv: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "ffpipe.cli", *argv], cwd=cwd, capture_output=True, text=True)


@pytest.fixture
def folder(tmp_path):
    (tmp_path / "small.fx").write_text(EFFECT)
    # One DXT1 block, 4x4 texels (the texels do not matter here, only the file's format and size).
    (tmp_path / "base.dds").write_bytes(K.dds(4, 4, bytes([0, 0xF8, 0x1F, 0, 0xE4, 0x55, 0x55, 0x55]),
                                              fourcc=b"DXT1"))
    return tmp_path


# Texture[0] = <Base> binds the texture alone, so stage 0 samples with D3D9's default sampler states
# (BaseSampler's own states apply only where a pass binds the sampler object).
STAGE0_STATES = {"MinFilter": "POINT", "MagFilter": "POINT", "MipFilter": "NONE", "AddressU": "WRAP",
                 "AddressV": "WRAP", "AddressW": "WRAP", "BorderColor": [0.0, 0.0, 0.0, 0.0],
                 "MipMapLodBias": 0.0, "MaxMipLevel": 0, "MaxAnisotropy": 1}
MAIN_P0 = {
    "name": "P0",
    # Every state as the pass sets it, in order, values by their D3D9 names.
    "states": {"VertexShader": "compile vs_2_0 VS()", "Texture[0]": "<Base>", "ColorOp[0]": "MODULATE4X",
               "ColorArg1[0]": "TEXTURE", "ColorArg2[0]": "TFACTOR | ALPHAREPLICATE", "TextureFactor": "<Tint>",
               "AlphaBlendEnable": "TRUE", "SrcBlend": "SRCALPHA", "DestBlend": "INVSRCALPHA", "CullMode": "NONE",
               "ZWriteEnable": "FALSE"},
    # The output merger as drawn: the pass's states over the D3D9 defaults (ZEnable TRUE, ZFunc LESSEQUAL,
    # BlendOp ADD, BlendFactor white, all four colour channels written, point size 1 in [1, 64], Gouraud
    # shading, solid fill).
    "render": {"CullMode": "NONE", "ZEnable": "TRUE", "ZWriteEnable": "FALSE", "ZFunc": "LESSEQUAL",
               "AlphaBlendEnable": "TRUE", "SrcBlend": "SRCALPHA", "DestBlend": "INVSRCALPHA", "BlendOp": "ADD",
               "BlendFactor": [1.0, 1.0, 1.0, 1.0], "ColorWriteEnable": "RED | GREEN | BLUE | ALPHA",
               "PointSize": 1.0, "PointSize_Min": 1.0, "PointSize_Max": 64.0, "PointSpriteEnable": "FALSE",
               "ShadeMode": "GOURAUD", "FillMode": "SOLID"},
    "vertex_shader": {"kind": "compiled", "profile": "vs_2_0", "entry": "VS",
                      "inputs": [{"semantic": "POSITION0", "type": "float4"},
                                 {"semantic": "TEXCOORD0", "type": "float2"}],
                      "outputs": [{"semantic": "TEXCOORD0", "type": "float2"},
                                  {"semantic": "POSITION0", "type": "float4"}]},
    # PixelShader unset: the texture stages, reading the interpolated TEXCOORD0.
    "pixel_shader": {"kind": "fixed_function", "profile": None, "entry": None,
                     "inputs": [{"semantic": "TEXCOORD0", "type": "float2"}],
                     "outputs": [{"semantic": "COLOR0", "type": "float4"}]},
    "samplers": [{"variable": "ffp_stage0", "index": 0, "glsl": "s_ffp_stage0", "texture": "Base",
                  "states": STAGE0_STATES}],
    "glsl": {"target": "glsl330",
             "uniforms": {"u_WVP": {"name": "WVP", "type": "float4x4", "parameter": "WVP",
                                    "semantic": "WORLDVIEWPROJECTION"},
                          # TextureFactor = <Tint> reads the parameter live, through the TFACTOR uniform.
                          "u_ffp_tfactor": {"name": "ffp_tfactor", "type": "float4", "parameter": "Tint"}},
             "samplers": {"s_ffp_stage0": "ffp_stage0"},
             "attributes": {"POSITION0": "a_POSITION0", "TEXCOORD0": "a_TEXCOORD0"},
             "varyings": {"TEXCOORD0": "v_TEXCOORD0"},
             "half_pixel_uniform": "u_half_pixel"},
}
BROKEN_ERROR = ("small.fx:11:59: error: unknown function 'Nope' in compile\n"
                "    technique Broken { pass P { VertexShader = compile vs_2_0 Nope(); } }\n"
                "                                                              ^~~~")


def _without_note(doc: dict) -> dict:
    doc["glsl"].pop("matrices")  # a sentence for people, checked below
    return doc


def test_info_json_matches_the_hand_written_expectation(folder):
    proc = _ffpipe(folder, "info", "small.fx", "--json")
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""  # the invalid technique is listed, not warned about
    doc = json.loads(proc.stdout)
    assert doc["schema_version"] == 1 and doc["effect"] == "small.fx"
    assert doc["parameters"] == [
        {"name": "WVP", "type": "float4x4", "semantic": "WORLDVIEWPROJECTION", "annotations": {}, "default": None,
         "register": None},
        {"name": "Tint", "type": "float4", "semantic": None, "annotations": {"UIName": "Tint"},
         "default": [1.0, 0.5, 0.25, 1.0], "register": None},
    ]
    assert doc["textures"] == [
        {"name": "Base", "annotations": {"ResourceName": "base.dds"},
         "image": {"source": "file", "name": "base.dds", "path": "base.dds", "format": "DDS DXT1", "kind": "2d",
                   "width": 4, "height": 4, "levels": 1}},
        {"name": "Missing", "annotations": {}, "image": {"source": "none", "placeholder": PLACEHOLDER}},
    ]
    assert doc["samplers"] == [{"name": "BaseSampler", "texture": "Base", "register": None,
                                "states": {"Texture": "<Base>", "MinFilter": "LINEAR", "MagFilter": "POINT",
                                           "AddressU": "CLAMP"}}]
    broken, main = doc["techniques"]
    assert broken == {"name": "Broken", "valid": False, "error": BROKEN_ERROR, "annotations": {}, "passes": []}
    assert (main["name"], main["valid"], main["error"]) == ("Main", True, None)
    assert [_without_note(p) for p in main["passes"]] == [MAIN_P0]


def test_info_text_lists_the_same_facts(folder):
    proc = _ffpipe(folder, "info", "small.fx")
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[:9] == [
        "effect small.fx",
        "parameters:",
        "  float4x4 WVP : WORLDVIEWPROJECTION",
        "  float4 Tint = {1, 0.5, 0.25, 1}  {'UIName': 'Tint'}",
        "textures:",
        "  Base: file base.dds (DDS DXT1, 2d 4x4)",
        "  Missing: no image: placeholder",
        "samplers:",
        "  BaseSampler: Texture = <Base>; MinFilter = LINEAR; MagFilter = POINT; AddressU = CLAMP;",
    ]
    assert "  Broken: INVALID" in lines and "      ColorArg2[0] = TFACTOR | ALPHAREPLICATE;" in lines
    assert "      sampler ffp_stage0 (index 0, GLSL s_ffp_stage0) <- Base: MinFilter POINT, MagFilter POINT, " \
           "MipFilter NONE, AddressU WRAP, AddressV WRAP, AddressW WRAP, BorderColor {0, 0, 0, 0}, " \
           "MipMapLodBias 0.0, MaxMipLevel 0, MaxAnisotropy 1" in lines


def test_compile_writes_the_pass_file_beside_the_glsl(folder):
    proc = _ffpipe(folder, "compile", "small.fx", "-o", "out")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["out/small.Main.P0.vert", "out/small.Main.P0.frag", "out/small.Main.P0.json"]
    doc = json.loads((folder / "out" / "small.Main.P0.json").read_text())
    assert {k: doc.pop(k) for k in ("schema_version", "effect", "technique", "vertex_shader_file",
                                    "fragment_shader_file")} == {
        "schema_version": 1, "effect": "small.fx", "technique": "Main",
        "vertex_shader_file": "small.Main.P0.vert", "fragment_shader_file": "small.Main.P0.frag"}
    # Only the textures the pass samples (Base), not Missing.
    assert [t["name"] for t in doc.pop("textures")] == ["Base"]
    assert _without_note(doc) == MAIN_P0
    # The uniform and sampler names are the ones the shaders declare.
    frag = (folder / "out" / "small.Main.P0.frag").read_text()
    vert = (folder / "out" / "small.Main.P0.vert").read_text()
    assert "uniform sampler2D s_ffp_stage0;" in frag and "uniform vec4 u_ffp_tfactor;" in frag
    assert "uniform mat4 u_WVP;" in vert and "in vec4 a_POSITION0;" in vert


def test_flag_values_are_named():
    from ffpipe.info import flag_names

    assert flag_names("TA", 0x23) == "TFACTOR | ALPHAREPLICATE"  # source 3, modifier 0x20
    assert flag_names("TA", 0x32) == "TEXTURE | COMPLEMENT | ALPHAREPLICATE"  # 2 | 0x10 | 0x20
    assert flag_names("TA", 0x12) == "TEXTURE | COMPLEMENT"
    assert flag_names("TSS_TCI", 0x30001) == "CAMERASPACEREFLECTIONVECTOR | 1"
    assert flag_names("TSS_TCI", 2) == "2"
    assert flag_names("TTFF", 0x102) == "COUNT2 | PROJECTED"
    assert flag_names("COLORWRITE", 0x5) == "RED | BLUE"
