"""Scene files: every key and value form read into a Scene, and each mistake reported at its line and column."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from ffpipe.diagnostics import EffectError, UsageError
from ffpipe.ffp.states import ENUMS
from ffpipe.ir.module import TextureDecl
from ffpipe.load import load_text
from ffpipe.scene.model import Camera, Scene
from ffpipe.scene.scene_file import load_scene, scene_from_text

EFFECT = """
float4 Tint = {1, 1, 1, 1};
texture BaseTex;
sampler S = sampler_state { Texture = <BaseTex>; };
technique T { pass P { ColorOp[0] = SelectArg1; ColorArg1[0] = TFactor; } }
technique U { pass P { } }
"""

FULL = """\
size: [320, 200]
clear: 0xff336699
camera: {eye: [0, 1, -5], at: [0, 0, 0], up: [0, 1, 0], fov: 45, near: 0.5, far: 50}
device:
  Lighting: true
  ZEnable: false
  CullMode: None
  ColorArg1[1]: "Texture | AlphaReplicate"
  AlphaOp[0]: 2
  AlphaRef: 128
  FogStart: 0.25
  Ambient: 0xff202020
  TextureFactor: [0.5, 0.25, 0, 1]
  LightDiffuse[2]: [1, 0.5, 0.25]
  LightDirection[0]: [0, 0, 1]
  WorldTransform[0]: [2,0,0,0, 0,2,0,0, 0,0,2,0, 1,2,3,1]
  ViewTransform: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 5, 1]]
  Texture[0]: base.png
  VertexShader: null
draws:
  - effect: lit.fx
    technique: U
    parameters: {Tint: 0xff336699}
    textures: {BaseTex: base.png}
    states: {CullMode: CW}
    primitive: TriangleStrip
    vertices:
      format: [POSITION, COLOR0, TEXCOORD1:FLOAT3]
      data:
        - [0, 0, 0, 0xff000000, 0, 0, 0]
        - [1, 0, 0, 0xff000000, 1, 0, 0]
        - [0, 1, 0, 0xff000000, 0, 1, 0]
    indices: [0, 1, 2]
  - mesh: torus
    effect: null
  - mesh: Quad
"""


@pytest.fixture
def folder(tmp_path):
    Image.new("RGBA", (2, 2), (10, 20, 30, 255)).save(tmp_path / "base.png")
    (tmp_path / "lit.fx").write_text(EFFECT)
    return tmp_path


def _error(text: str, folder) -> str:
    with pytest.raises(EffectError) as info:
        scene_from_text(text, "s.yaml", base_dir=folder)
    return info.value.render()


def test_every_key_and_value_form(folder):
    (folder / "scene.yaml").write_text(FULL)
    scene = load_scene(folder / "scene.yaml")
    assert scene.size == (320, 200) and scene.base_dir == folder
    assert scene.clear == (0x33 / 255, 0x66 / 255, 0x99 / 255, 1.0)  # 0xAARRGGBB -> (RR, GG, BB, AA) / 255
    assert scene.camera == Camera((0, 1, -5), (0, 0, 0), (0, 1, 0), 45, 0.5, 50)
    d = {key: sv.value for key, sv in scene.device.items()}
    assert d[("Lighting", None)] is True and d[("ZEnable", None)] == ENUMS["ZB"]["FALSE"] == 0
    assert d[("CullMode", None)] == 1  # D3DCULL_NONE
    assert d[("ColorArg1", 1)] == 2 | 0x20  # D3DTA_TEXTURE | D3DTA_ALPHAREPLICATE
    assert d[("AlphaOp", 0)] == 2 and d[("AlphaRef", None)] == 128 and d[("FogStart", None)] == 0.25
    assert d[("Ambient", None)] == (0x20 / 255, 0x20 / 255, 0x20 / 255, 1.0)
    assert d[("TextureFactor", None)] == (0.5, 0.25, 0.0, 1.0)
    assert d[("LightDiffuse", 2)] == (1.0, 0.5, 0.25) and d[("LightDirection", 0)] == (0.0, 0.0, 1.0)
    assert d[("WorldTransform", 0)] == (2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 1, 2, 3, 1)
    assert d[("ViewTransform", None)][12:] == (0, 0, 5, 1)  # four rows, read row after row
    assert isinstance(d[("Texture", 0)], TextureDecl) and d[("Texture", 0)].resource == str(folder / "base.png")
    assert d[("VertexShader", None)] is None
    lit, torus, quad = scene.draws
    assert lit.effect is not None and lit.effect.path.endswith("lit.fx") and lit.technique == "U"
    assert lit.parameters["Tint"].text == "0xff336699"
    assert lit.textures == {"BaseTex": folder / "base.png"}
    assert {k: sv.value for k, sv in lit.states.items()} == {("CullMode", None): 2}
    assert lit.primitive == "trianglestrip"
    assert [e.written for e in lit.vertices.format] == ["POSITION0:FLOAT3", "COLOR0:D3DCOLOR", "TEXCOORD1:FLOAT3"]
    np.testing.assert_array_equal(lit.vertices.attributes["COLOR0"], [[0, 0, 0, 1]] * 3)
    np.testing.assert_array_equal(lit.indices, [0, 1, 2])
    assert torus.mesh == "torus" and torus.fixed_function and torus.effect is None
    assert quad.mesh == "Quad" and not quad.fixed_function
    assert scene.uses_command_effect  # the quad names no effect


def test_a_scene_built_in_code_takes_the_same_structure(folder):
    effect = load_text(EFFECT, "in_memory.fx")
    scene = Scene.from_dict({
        "size": (8, 4), "clear": [0, 0, 0, 1], "device": {"LightType[0]": "Spot", "Lighting": False},
        "draws": [{"effect": effect, "vertices": {"format": ["POSITIONT", "COLOR0"],
                                                  "data": np.array([[0, 0, 0.5, 1, 0xFF00FF00]] * 3)}}],
    }, base_dir=folder)
    assert scene.size == (8, 4) and scene.draws[0].effect is effect
    assert scene.device[("LightType", 0)].value == 2 and scene.device[("Lighting", None)].value is False
    np.testing.assert_array_equal(scene.draws[0].vertices.attributes["COLOR0"], [[0, 1, 0, 1]] * 3)
    with pytest.raises(EffectError, match="error: device: unknown state 'Ligthing' \\(did you mean 'Lighting'\\?\\)"):
        Scene.from_dict({"device": {"Ligthing": True}, "draws": [{"mesh": "quad"}]})
    with pytest.raises(EffectError, match="error: size must lie in 1..8192, got '0'"):
        Scene.from_dict({"size": [0, 3], "draws": [{"mesh": "quad"}]})


def test_a_missing_scene_file_is_a_usage_error(tmp_path):
    with pytest.raises(UsageError, match="no such scene file"):
        load_scene(tmp_path / "none.yaml")


CASES = [
    ("sise: [4, 4]\ndraws: [{mesh: quad}]\n",
     "s.yaml:1:1: error: unknown key 'sise' in the scene (did you mean 'size'?)\n"
     "    sise: [4, 4]\n"
     "    ^~~~"),
    ("draws:\n  - mesh: quad\n    statse: {}\n",
     "s.yaml:3:5: error: unknown key 'statse' in draw 0 (did you mean 'states'?)\n"
     "        statse: {}\n"
     "        ^~~~~~"),
    ("device:\n  LightTipe[0]: Directional\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:3: error: unknown state 'LightTipe' (did you mean 'LightType'?)\n"
     "      LightTipe[0]: Directional\n"
     "      ^~~~~~~~~~~~"),
    ("device:\n  LightType[0]: Directoinal\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:17: error: 'Directoinal' is not a valid value for LightType[0]; expected one of POINT, SPOT, "
     "DIRECTIONAL (did you mean 'DIRECTIONAL'?)\n"
     "      LightType[0]: Directoinal\n"
     "                    ^~~~~~~~~~~"),
    ('device:\n  ColorArg1[0]: "Texture | Diffuse"\ndraws: [{mesh: quad}]\n',
     "s.yaml:2:28: error: ColorArg1[0] combines two sources; only COMPLEMENT and ALPHAREPLICATE may be added "
     "with '|'\n"
     '      ColorArg1[0]: "Texture | Diffuse"\n'
     "                               ^~~~~~~"),
    ('device:\n  CullMode: "None | CW"\ndraws: [{mesh: quad}]\n',
     "s.yaml:2:21: error: CullMode takes one value; '|' combines only flags\n"
     '      CullMode: "None | CW"\n'
     "                        ^~"),
    ("device:\n  FogStart: .inf\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:13: error: FogStart must be a finite number, got '.inf'\n"
     "      FogStart: .inf\n"
     "                ^~~~"),
    ("device:\n  AlphaRef: 0.5\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:13: error: AlphaRef must be a whole number, got '0.5'\n"
     "      AlphaRef: 0.5\n"
     "                ^~~"),
    ("device:\n  ZEnable: maybe\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:12: error: 'maybe' is not a valid value for ZEnable; expected one of FALSE, TRUE, USEW\n"
     "      ZEnable: maybe\n"
     "               ^~~~~"),
    ("device:\n  Lighting: sometimes\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:13: error: Lighting takes true or false, got 'sometimes'\n"
     "      Lighting: sometimes\n"
     "                ^~~~~~~~~"),
    ("device:\n  LightDirection[0]: [0, 1]\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:22: error: LightDirection[0] takes 3 or 4 numbers, got 2\n"
     "      LightDirection[0]: [0, 1]\n"
     "                         ^"),
    ("device:\n  FogColor: 0.5\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:13: error: FogColor takes a colour (0xAARRGGBB or [r, g, b, a]), got '0.5'\n"
     "      FogColor: 0.5\n"
     "                ^~~"),
    ("device:\n  CullMode[1]: None\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:3: error: CullMode takes no index\n"
     "      CullMode[1]: None\n"
     "      ^~~~~~~~~~~"),
    ("device:\n  ColorOp[8]: Disable\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:3: error: index 8 is out of range for ColorOp (0..7)\n"
     "      ColorOp[8]: Disable\n"
     "      ^~~~~~~~~~"),
    ("device:\n  Lighting: true\n  lighting: false\ndraws: [{mesh: quad}]\n",
     "s.yaml:3:3: error: Lighting is set twice in device\n"
     "      lighting: false\n"
     "      ^~~~~~~~"),
    ("device:\n  Texture[0]: missing.png\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:15: error: texture image 'missing.png' does not exist (looked for {folder}/missing.png)\n"
     "      Texture[0]: missing.png\n"
     "                  ^~~~~~~~~~~"),
    ("device:\n  PixelShader: ps\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:16: error: PixelShader in a scene can only be null: a scene draws shaders through its effects\n"
     "      PixelShader: ps\n"
     "                   ^~"),
    ("draws:\n  - vertices:\n      format: [POSITION, COLOR0]\n      data:\n"
     "        - [0, 0, 0, 0xff000000]\n        - [0, 0, 0]\n",
     "s.yaml:6:11: error: vertex row 1 has 3 numbers; the format [POSITION0:FLOAT3, COLOR0:D3DCOLOR] takes "
     "4 (3 + 1)\n"
     "            - [0, 0, 0]\n"
     "              ^"),
    ("draws:\n  - vertices:\n      format: [POSITION]\n      data: [[0, 0, .nan]]\n",
     "s.yaml:4:21: error: an item of vertex row 0 must be a finite number, got '.nan'\n"
     "          data: [[0, 0, .nan]]\n"
     "                        ^~~~"),
    ("draws:\n  - vertices:\n      format: [POSITION]\n      data: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
     "    indices: [0, 1, 3]\n",
     "s.yaml:5:21: error: index 3 is out of range: the draw has 3 vertices (0..2)\n"
     "        indices: [0, 1, 3]\n"
     "                        ^"),
    ("draws:\n  - vertices:\n      format: [POSITION]\n      data: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
     "    primitive: trianglestirp\n",
     "s.yaml:5:16: error: unknown primitive type 'trianglestirp' (did you mean 'trianglestrip'?) (one of: "
     "pointlist, linelist, linestrip, trianglelist, trianglestrip, trianglefan)\n"
     "        primitive: trianglestirp\n"
     "                   ^~~~~~~~~~~~~"),
    ("draws:\n  - vertices:\n      format: [POSITION]\n      data: [[0, 0, 0], [1, 0, 0]]\n",
     "s.yaml:4:13: error: a triangle list needs a whole number of triangles (3 vertices each), got 2 vertices "
     "(Direct3D 9 counts primitives, not vertices)\n"
     "          data: [[0, 0, 0], [1, 0, 0]]\n"
     "                ^"),
    ("draws:\n  - vertices:\n      format: [POSITION, COLOUR0]\n      data: [[0, 0, 0, 1]]\n",
     "s.yaml:3:26: error: unknown vertex element 'COLOUR0' (did you mean 'COLOR'?) (elements: POSITION, "
     "POSITIONT, NORMAL, COLOR, TEXCOORD, PSIZE, BLENDWEIGHT, BLENDINDICES, TANGENT, BINORMAL, FOG, DEPTH, "
     "each with an optional index and :TYPE)\n"
     "          format: [POSITION, COLOUR0]\n"
     "                             ^~~~~~~"),
    ("draws:\n  - vertices:\n      format: [POSITION:FLOAT5]\n      data: [[0, 0, 0]]\n",
     "s.yaml:3:16: error: unknown vertex type 'FLOAT5' (did you mean 'FLOAT4'?) (types: FLOAT1, FLOAT2, FLOAT3, "
     "FLOAT4, D3DCOLOR, UBYTE4, UBYTE4N, SHORT2, SHORT4, SHORT2N, SHORT4N, USHORT2N, USHORT4N, FLOAT16_2, "
     "FLOAT16_4)\n"
     "          format: [POSITION:FLOAT5]\n"
     "                   ^~~~~~~~~~~~~~~"),
    ("draws:\n  - vertices:\n      format: [COLOR0]\n      data: [[1]]\n",
     "s.yaml:3:15: error: a vertex format has exactly one of POSITION (transformed by World, View and "
     "Projection) and POSITIONT (pre-transformed: x, y in pixels, z depth, rhw)\n"
     "          format: [COLOR0]\n"
     "                  ^"),
    ("draws:\n  - vertices:\n      format: [POSITION, COLOR0]\n      data: [[0, 0, 0, 0x1ffffffff]]\n",
     "s.yaml:4:24: error: COLOR0 is D3DCOLOR: it takes whole numbers in 0x00000000..0xFFFFFFFF (0xAARRGGBB)\n"
     "          data: [[0, 0, 0, 0x1ffffffff]]\n"
     "                           ^~~~~~~~~~~"),
    ("draws:\n  - mesh: nothere.obj\n",
     "s.yaml:2:11: error: mesh 'nothere.obj' is neither a built-in mesh (quad, sphere, torus) nor a file "
     "(looked for {folder}/nothere.obj)\n"
     "      - mesh: nothere.obj\n"
     "              ^~~~~~~~~~~"),
    ("draws:\n  - effect: nothere.fx\n    mesh: quad\n",
     "s.yaml:2:13: error: effect file 'nothere.fx' does not exist (looked for {folder}/nothere.fx)\n"
     "      - effect: nothere.fx\n"
     "                ^~~~~~~~~~"),
    ("draws:\n  - mesh: quad\n    indices: [0]\n",
     "s.yaml:3:5: error: 'indices' goes with 'vertices'; a mesh is a triangle list of its own\n"
     "        indices: [0]\n"
     "        ^~~~~~~"),
    ("draws:\n  - mesh: quad\n  - {}\n",
     "s.yaml:3:5: error: a draw gives either 'vertices' (with an optional 'primitive' and 'indices') or 'mesh'\n"
     "      - {}\n"
     "        ^"),
    ("draws:\n  - mesh: quad\n    effect: null\n    technique: T\n",
     "s.yaml:4:16: error: a draw with 'effect: null' has no technique\n"
     "        technique: T\n"
     "                   ^"),
    ("draws:\n  - mesh: quad\n    effect: null\n    parameters: {Tint: 1}\n",
     "s.yaml:4:5: error: a draw with 'effect: null' has no parameters: it draws with the device state alone\n"
     "        parameters: {Tint: 1}\n"
     "        ^~~~~~~~~~"),
    ("device:\n  Sampler[0]: S\ndraws: [{mesh: quad}]\n",
     "s.yaml:2:15: error: Sampler[0] binds an effect's sampler_state, which a scene has none of; set the "
     "sampler states themselves (MinFilter[0], AddressU[0], ...)\n"
     "      Sampler[0]: S\n"
     "                  ^"),
    ("draws:\n  - vertices:\n      format: [POSITION]\n",
     "s.yaml:3:7: error: vertices need 'data'\n"
     "          format: [POSITION]\n"
     "          ^"),
    ("draws:\n  - vertices:\n      format: [POSITION]\n      data: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n"
     "    indices: [0, 1.5, 2]\n",
     "s.yaml:5:18: error: an index must be a whole number, got '1.5'\n"
     "        indices: [0, 1.5, 2]\n"
     "                     ^~~"),
    ("size: [640]\ndraws: [{mesh: quad}]\n",
     "s.yaml:1:7: error: size is [width, height], got 1 numbers\n"
     "    size: [640]\n"
     "          ^"),
    ("clear: [2, 0, 0, 1]\ndraws: [{mesh: quad}]\n",
     "s.yaml:1:8: error: clear: colour components lie in [0, 1]\n"
     "    clear: [2, 0, 0, 1]\n"
     "           ^"),
    ("camera: {eye: [0, 0, 0]}\ndraws: [{mesh: quad}]\n",
     "s.yaml:1:9: error: the camera's eye, at and up give no view: eye equals at, or up is parallel to the view "
     "direction\n"
     "    camera: {eye: [0, 0, 0]}\n"
     "            ^"),
    ("camera: {fov: 200}\ndraws: [{mesh: quad}]\n",
     "s.yaml:1:15: error: camera fov is the vertical field of view in degrees, in (0, 180)\n"
     "    camera: {fov: 200}\n"
     "                  ^~~"),
    ("device: {Lighting: true}\n",
     "s.yaml:1:1: error: a scene needs 'draws', a list of draw calls\n"
     "    device: {Lighting: true}\n"
     "    ^"),
    ("draws: [{mesh: quad, x: [1, }\n",
     "s.yaml:1:29: error: invalid YAML: expected the node content, but found '}'\n"
     "    draws: [{mesh: quad, x: [1, }\n"
     "                                ^"),
]


@pytest.mark.parametrize("text, expected", CASES, ids=[str(i) for i in range(len(CASES))])
def test_mistakes_are_located_in_the_scene_file(text, expected, folder):
    assert _error(text, folder) == expected.replace("{folder}", str(folder))
