"""D3D9's vertex colours without a loader that knows the mesh: the unlit fixed-function vertex stage reads
COLOR0 (and COLOR1 when the pixel stage reads specular), and the frame builder supplies a colour the mesh lacks as a
constant attribute: white diffuse, (0, 0, 0, 1) specular."""

from __future__ import annotations

import numpy as np

from ffpipe.frame import Geometry
from ffpipe.ir.module import Pass
from ffpipe.ir.nodes import INPUT, VERTEX, Program, Var
from ffpipe.ir.types import FLOAT2, FLOAT4
from ffpipe.load import load_text
from ffpipe.raster import InterpBackend
from ffpipe.scene.frame_builder import build_frame, with_default_elements
from ffpipe.scene.meshes import make_mesh


def reading(*semantics: str) -> Pass:
    inputs = [Var(s.lower(), FLOAT2 if s.startswith("TEXCOORD") else FLOAT4, INPUT, s) for s in semantics]
    return Pass("p", vertex=Program(VERTEX, "vs", inputs=inputs))


def test_missing_elements_become_constant_attributes() -> None:
    pos = np.zeros((3, 4), np.float32)
    geometry = Geometry({"POSITION0": pos}, np.array([[0, 1, 2]], np.int32))
    out = with_default_elements(geometry, [reading("POSITION0", "COLOR0"), reading("COLOR1", "TEXCOORD0")])
    np.testing.assert_array_equal(out.attributes["COLOR0"], [[1, 1, 1, 1]] * 3)
    np.testing.assert_array_equal(out.attributes["COLOR1"], [[0, 0, 0, 1]] * 3)
    assert out.attributes["COLOR0"].dtype == np.float32
    np.testing.assert_array_equal(out.attributes["TEXCOORD0"], [[0, 0]] * 3)  # (0, 0, 0, 1) cut to a float2
    assert set(geometry.attributes) == {"POSITION0"}  # the mesh is not changed


def test_a_colour_the_mesh_has_is_kept() -> None:
    mesh = make_mesh("quad")
    colors = np.tile(np.array([0.2, 0.4, 0.6, 0.8], np.float32), (4, 1))
    geometry = Geometry({**mesh.attributes, "COLOR0": colors}, mesh.indices)
    out = with_default_elements(geometry, [reading("COLOR0", "COLOR1")])
    np.testing.assert_array_equal(out.attributes["COLOR0"], colors)
    np.testing.assert_array_equal(out.attributes["COLOR1"], [[0, 0, 0, 1]] * 4)


SPECULAR = """
technique T { pass P {
    Lighting = FALSE; SpecularEnable = TRUE;
    ColorOp[0] = SelectArg1; ColorArg1[0] = Specular;
    AlphaOp[0] = SelectArg1; AlphaArg1[0] = Specular;
} }
technique U { pass P { TexCoordIndex[0] = 1; Texture[0] = <Tex>; ColorOp[0] = SelectArg1; ColorArg1[0] = Texture; } }
texture Tex < string function = "Gen"; int width = 4; int height = 4; >;
float4 Gen(float2 uv : POSITION, float2 ts : PSIZE) : COLOR { return float4(uv, 0, 1); }
"""


def test_fixed_function_pass_on_a_mesh_without_specular_renders_the_default_specular() -> None:
    # The quad has COLOR0 and no COLOR1: the pass is lowered for the quad's vertex format, so the fixed vertex
    # stage does not read COLOR1 and hands on the default specular (0, 0, 0, 1); selecting it gives black with
    # alpha 255 (the documentation's white would give 255s).
    effect = load_text(SPECULAR, "spec.fx")
    frame = build_frame(effect, "T", "quad", (4, 4))
    assert "COLOR1" not in frame.draws[0].geometry.attributes
    image = InterpBackend().render(frame)
    assert tuple(int(c) for c in image[2, 2]) == (0, 0, 0, 255)


def test_a_missing_texture_coordinate_reads_zero() -> None:
    # Stage 0 reads TEXCOORD1, which the quad lacks: every pixel samples uv (0, 0), the top-left texel of the
    # 4x4 texture shader, whose centre is uv (0.125, 0.125): colour (0.125, 0.125, 0, 1), bytes
    # round(0.125 * 255) = round(31.875) = 32.
    effect = load_text(SPECULAR, "spec.fx")
    frame = build_frame(effect, "U", "quad", (4, 4))
    image = InterpBackend().render(frame)
    assert tuple(int(c) for c in image[1, 2]) == (32, 32, 0, 255)


def test_fixed_function_vertex_stage_passes_the_mesh_diffuse_to_the_pixels() -> None:
    # ColorOp SELECTARG1(Diffuse): the mesh's COLOR0 (0.2, 0.4, 0.6, 0.8) -> bytes (51, 102, 153, 204), the
    # same at every vertex so interpolation is exact. (Before, the fixed vertex stage gave white.)
    effect = load_text("technique T { pass P { Lighting = FALSE; ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse;"
                       " AlphaOp[0] = SelectArg1; AlphaArg1[0] = Diffuse; } }", "diffuse.fx")
    frame = build_frame(effect, None, "quad", (4, 4))
    mesh = frame.draws[0].geometry
    colors = np.tile(np.array([0.2, 0.4, 0.6, 0.8], np.float32), (len(mesh.attributes["POSITION0"]), 1))
    frame.draws[0].geometry = Geometry({**mesh.attributes, "COLOR0": colors}, mesh.indices)
    image = InterpBackend().render(frame)
    assert tuple(int(c) for c in image[2, 2]) == (51, 102, 153, 204)
