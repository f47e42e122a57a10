"""The founding effect, effects/velvet.fx, through the public API."""

from __future__ import annotations

import pytest

from ffpipe.diagnostics import Diagnostics
from ffpipe.front import parse_file
from ffpipe.ir import nodes as ir
from ffpipe.ir.module import ParamRef
from ffpipe.ir.types import FLOAT3, FLOAT4, FLOAT4X4, mat, vec
from ffpipe.ir.validate import validate_pass, validate_program

from .conftest import REPO


@pytest.fixture(scope="module")
def parsed():
    diagnostics = Diagnostics()
    return parse_file(str(REPO / "effects" / "velvet.fx"), diagnostics), diagnostics


@pytest.fixture(scope="module")
def velvet(parsed):
    return parsed[0]


def test_parses_without_warnings(parsed):
    assert parsed[1].warnings == []


def test_parameters(velvet):
    params = velvet.parameters
    assert {n: (p.type, p.semantic) for n, p in params.items()} == {
        "WorldViewProj": (FLOAT4X4, "WORLDVIEWPROJECTION"),
        "World": (FLOAT4X4, "WORLD"),
        "WorldIT": (FLOAT4X4, "WORLDINVERSETRANSPOSE"),
        "EyePos": (FLOAT3, "CAMERAPOSITION"),
        "LightDir": (FLOAT3, None),
    }
    assert params["LightDir"].value == (1.0, 0.0, -1.0)
    assert params["LightDir"].annotations == {"UIName": "Direction to the light"}


def test_three_techniques_of_one_pass(velvet):
    assert [t.name for t in velvet.techniques] == ["SteelVelvet", "ColorOnly", "AlphaOnly"]
    assert all(len(t.passes) == 1 and t.passes[0].name == "P0" for t in velvet.techniques)


def test_every_pass_validates(velvet):
    for t in velvet.techniques:
        validate_pass(t.passes[0])


def test_vertex_program_signature(velvet):
    vp = velvet.techniques[0].passes[0].vertex
    assert vp.stage == "vertex" and vp.name == "AnisotropicVS"
    assert [(v.semantic, v.type) for v in vp.inputs] == [("POSITION0", FLOAT4), ("NORMAL0", FLOAT3)]
    assert [(v.semantic, v.type) for v in vp.outputs] == [("POSITION0", FLOAT4), ("TEXCOORD0", vec(2))]
    assert sorted(u.name for u in vp.uniforms) == ["EyePos", "LightDir", "World", "WorldIT", "WorldViewProj"]
    assert vp.samplers == []


def test_vertex_program_body(velvet):
    vp = velvet.techniques[0].passes[0].vertex
    assigns = [s for s in vp.body if isinstance(s, ir.Assign)]
    lookup_writes = [s.mask for s in assigns if s.target.name == "OUT_Lookup" and s.mask is not None]
    assert lookup_writes == [(0,), (1,)]
    normal = next(s.value for s in assigns if s.target.name == "N")
    mul = normal.args[0]
    assert mul.func == "mul" and isinstance(mul.args[1], ir.Convert) and mul.args[1].type == mat(3, 3)


def test_each_pass_compiles_its_own_vertex_program(velvet):
    programs = [t.passes[0].vertex for t in velvet.techniques]
    assert len({id(p) for p in programs}) == 3


def test_stage_zero_states(velvet):
    def states(i):
        return {
            k: v.value
            for k, v in velvet.techniques[i].passes[0].states.items()
            if k[0] not in ("VertexShader", "Texture")
        }

    # D3D9 numbers (d3d9types.h), independent of the ffp/states.py tables the front end reads.
    modulate4x, selectarg1 = 6, 2  # D3DTOP_*
    texture, alphareplicate = 2, 0x20  # D3DTA_*
    common = {
        ("PixelShader", None): None,
        ("MinFilter", 0): 2,
        ("MagFilter", 0): 2,
        ("AddressU", 0): 3,
        ("AddressV", 0): 3,
    }
    assert states(0) == {
        **common,
        ("MipFilter", 0): 0,
        ("ColorOp", 0): modulate4x,
        ("ColorArg1", 0): texture,
        ("ColorArg2", 0): texture | alphareplicate,
    }
    assert states(1) == {**common, ("ColorOp", 0): selectarg1, ("ColorArg1", 0): texture}
    assert states(2) == {
        **common,
        ("ColorOp", 0): selectarg1,
        ("ColorArg1", 0): texture | alphareplicate,
    }
    for t in velvet.techniques:
        texture = t.passes[0].states[("Texture", 0)].value
        assert isinstance(texture, ParamRef) and texture.name == "VelvetLookup"
        assert t.passes[0].fragment is None


def test_texture_shader_program(velvet):
    decl = velvet.textures["VelvetLookup"]
    assert (decl.width, decl.height, decl.resource) == (256, 256, None)
    program = decl.function
    validate_program(program)
    assert program.stage == "texture" and program.name == "MakeVelvetLookup"
    assert [v.semantic for v in program.inputs] == ["POSITION0", "PSIZE0"]
    assert [(v.semantic, v.type) for v in program.outputs] == [("COLOR0", FLOAT4)]
