"""Volume reads: texels and trilinear weights worked by hand on a 2x2x2 volume, each address mode on w and a
stored level on both back ends, the level of detail's w term, a mipmapped frame against the GPU, and the
bounded interpreter's ambiguity on a slice edge."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from ffpipe import api
from ffpipe.ffp.states import ENUMS
from ffpipe.frame import TextureImage
from ffpipe.front import parse_text
from ffpipe.ir.module import SamplerState
from ffpipe.raster.volume import VolumeSampler
from ffpipe.raster.volume_bounds import bounded_volume_fn
from tests import dds_kit as K
from tests.environment import require_gl

TEXF, TADDRESS = ENUMS["TEXF"], ENUMS["TADDRESS"]


def _corners() -> np.ndarray:
    """(2, 2, 2, 4) uint8 indexed [z, y, x]: red only at (x, y, z) = (1, 1, 1), green only at (0, 0, 0), blue
    on slice z = 1, alpha 255 everywhere; so red, green and blue read out three of the trilinear weights."""
    v = np.zeros((2, 2, 2, 4), dtype=np.uint8)
    v[1, 1, 1, 0] = 255
    v[0, 0, 0, 1] = 255
    v[1, :, :, 2] = 255
    v[..., 3] = 255
    return v


LINEAR = SamplerState(min_filter=TEXF["LINEAR"], mag_filter=TEXF["LINEAR"])


def test_point_reads_the_texel_the_coordinate_falls_in():
    sampler = VolumeSampler(TextureImage([_corners()], "volume"), SamplerState())  # POINT by default
    # (u, v, w) * 2 floored: (0.75, 0.75, 0.75) -> texel (1, 1, 1); (0.25, 0.25, 0.25) -> (0, 0, 0);
    # (0.25, 0.75, 0.6) -> (0, 1, 1), on slice 1 only
    got = sampler.sample(np.array([[0.75, 0.75, 0.75], [0.25, 0.25, 0.25], [0.25, 0.75, 0.6]], np.float32))
    assert np.rint(got * 255).tolist() == [[255, 0, 255, 255], [0, 255, 0, 255], [0, 0, 255, 255]]


@pytest.mark.parametrize(("mode", "red", "green", "blue"), [
    # (u, v, w) = (0.5, 0.625, 0.875) on 2 texels per axis: u*2 - 0.5 = 0.5, v*2 - 0.5 = 0.75, w*2 - 0.5 = 1.25,
    # so x0 = 0, y0 = 0, z0 = 1 and (fu, fv, fw) = (0.5, 0.75, 0.25); the upper w tap is z = 2.
    # WRAP: z = 2 is slice 0. Red (1, 1, 1) weighs fu fv (1 - fw) = 0.5 * 0.75 * 0.75 = 0.28125; green
    # (0, 0, 0), the wrapped upper tap, (1 - fu)(1 - fv) fw = 0.5 * 0.25 * 0.25 = 0.03125; blue (slice 1)
    # 1 - fw = 0.75.
    (TADDRESS["WRAP"], 0.28125, 0.03125, 0.75),
    # CLAMP: both w taps are slice 1: red fu fv = 0.375, green 0, blue 1.
    (TADDRESS["CLAMP"], 0.375, 0.0, 1.0),
])
def test_linear_blends_the_eight_texels_with_trilinear_weights(mode, red, green, blue):
    sampler = VolumeSampler(TextureImage([_corners()], "volume"), replace(LINEAR, address_w=mode))
    got = sampler.sample(np.array([[0.5, 0.625, 0.875]], np.float32))[0]
    np.testing.assert_allclose(got, [red, green, blue, 1.0], atol=1e-6)


EFFECT = """
float3 Coord = float3(0.25, 0.25, 0.25);
texture Vol;
sampler3D S = sampler_state { Texture = <Vol>; AddressU = Clamp; AddressV = Clamp; AddressW = %s;
                              BorderColor = 0x80402010; };
float4 ps() : COLOR { return tex3D(S, Coord); }
technique T { pass P { PixelShader = compile ps_2_0 ps(); } }
"""
# POINT reads slice floor(2 w), addressed by AddressW on 2 slices (u = v = 0.25 read column 0, row 0):
#   w = -0.25 -> -1: WRAP 1, MIRROR 0 (-1 mod 4 = 3 -> 2*2 - 1 - 3), MIRRORONCE 0 (-1 -> 0), CLAMP 0
#   w =  1.25 ->  2: WRAP 0, MIRROR 1 (2 -> 4 - 1 - 2), MIRRORONCE 1, CLAMP 1
#   w =  2.25 ->  4: WRAP 0, MIRROR 0 (4 mod 4 = 0), MIRRORONCE 1 (clamped), CLAMP 1
#   w = -0.75 -> -2: WRAP 0, MIRROR 1 (-2 mod 4 = 2 -> 1), MIRRORONCE 1 (-2 -> 1), CLAMP 0
# and BORDER reads the border colour 0x80402010 (A 0x80, R 0x40, G 0x20, B 0x10) at every one of them.
W = (-0.25, 1.25, 2.25, -0.75)
SLICES = {"Wrap": (1, 0, 0, 0), "Mirror": (0, 1, 0, 1), "MirrorOnce": (0, 1, 1, 1), "Clamp": (0, 1, 1, 0)}


@pytest.mark.parametrize("backend", ["interp", "gpu"])
@pytest.mark.parametrize("mode", ["Wrap", "Mirror", "MirrorOnce", "Clamp", "Border"])
def test_each_address_mode_on_w_reads_its_slice_on_both_back_ends(backend, mode, tmp_path):
    if backend == "gpu":
        require_gl()
    argb = [int(t[3]) << 24 | int(t[0]) << 16 | int(t[1]) << 8 | int(t[2]) for t in _corners().reshape(-1, 4)]
    path = tmp_path / "corners.dds"
    path.write_bytes(K.dds(2, 2, K.texels32(*argb), fmt=K.A8R8G8B8, caps2=K.VOLUME, depth=2))
    effect = parse_text(EFFECT % mode, "volume.fx")
    assert effect.techniques[0].error is None
    for i, w in enumerate(W):
        options = api.RenderOptions(mesh="quad", size=(4, 4), sets={"Coord": f"0.25,0.25,{w}"},
                                    textures={"S": str(path)})
        pixel = api.render(effect, options, backend)[2, 2].tolist()
        if mode == "Border":
            assert pixel == [0x40, 0x20, 0x10, 0x80], (mode, w)
        else:  # texel (0, 0, z): green on slice 0, blue on slice 1
            z = SLICES[mode][i]
            assert pixel == [0, 255 * (z == 0), 255 * (z == 1), 255], (mode, w)


def test_bounds_mark_a_point_read_on_a_slice_edge():
    sampler = VolumeSampler(TextureImage([_corners()], "volume"), SamplerState())
    read = bounded_volume_fn(sampler, False)
    coord = np.array([[0.25, 0.25, 0.5], [0.25, 0.25, 0.25]], np.float32)
    value, bound, _own, ambiguous = read(coord, np.full((2, 3), 1e-3, np.float32), "plain")
    # w = 0.5 +- 0.001 gives 2 w = 1 +- 0.002: slice 0 or 1 (green or blue), a whole-channel difference;
    # w = 0.25 gives 0.5 +- 0.002, inside slice 0.
    assert ambiguous.tolist() == [True, False] and bound.tolist() == [1.0, 0.0]
    assert np.rint(value[1] * 255).tolist() == [0, 255, 0, 255]


def test_level_of_detail_counts_the_w_derivative():
    sampler = VolumeSampler(TextureImage([_corners()], "volume"), SamplerState())
    # One quad (pixels (x, y), (x+1, y), (x, y+1), (x+1, y+1)): one step in x moves w by 1 (2 texels of 2
    # slices), one step in y moves u by 0.5 (1 texel). rho^2 = max(2^2, 1^2) = 4, lambda = log2(4) / 2 = 1;
    # without the w term it would be log2(1) / 2 = 0.
    quad = np.array([[0, 0, 0], [0, 0, 1], [0.5, 0, 0], [0.5, 0, 1]], np.float32)
    assert sampler.lod(quad, True).tolist() == [1.0] * 4


@pytest.mark.parametrize("backend", ["interp", "gpu"])
def test_lod_reads_a_stored_volume_level_on_both_back_ends(backend, tmp_path):
    if backend == "gpu":
        require_gl()
    # Level 0 is 2x2x2 black, level 1 (1x1x1) one texel 0xFF0A141E: tex3Dlod at level 1 reads (10, 20, 30, 255).
    path = tmp_path / "mips.dds"
    path.write_bytes(K.dds(2, 2, K.texels32(*[0xFF000000] * 8, 0xFF0A141E), fmt=K.A8R8G8B8, caps2=K.VOLUME,
                           depth=2, mips=2))
    text = ("texture Vol; sampler3D S = sampler_state { Texture = <Vol>; MipFilter = Point; };\n"
            "float4 ps() : COLOR { return tex3Dlod(S, float4(0.25, 0.25, 0.25, %s)); }\n"
            "technique T { pass P { PixelShader = compile ps_3_0 ps(); } }\n")
    for level, texel in (("0", [0, 0, 0, 255]), ("1", [10, 20, 30, 255])):
        effect = parse_text(text % level, "mips.fx")
        options = api.RenderOptions(mesh="quad", size=(4, 4), textures={"S": str(path)})
        assert api.render(effect, options, backend)[2, 2].tolist() == texel, level


def test_mipmapped_volume_frame_verifies_against_the_gpu(tmp_path):
    """A frame where only w changes fast across the screen (about 2.9 texels of the 8 slices per pixel, so
    lambda ~ log2(2.9) ~ 1.5 picks levels 1 and 2 from the w derivative alone) with trilinear filtering over
    a 4-level volume of random texels: GPU and interpreter agree within the derived bounds."""
    require_gl()
    rng = np.random.default_rng(1)
    words: list[int] = []
    for level in range(4):
        n = 8 >> level
        rgb = rng.integers(0, 256, size=(n, n, n, 3)).astype(np.uint32)
        words += [int(w) for w in (0xFF << 24 | rgb[..., 0] << 16 | rgb[..., 1] << 8 | rgb[..., 2]).reshape(-1)]
    path = tmp_path / "noise.dds"
    path.write_bytes(K.dds(8, 8, K.texels32(*words), fmt=K.A8R8G8B8, caps2=K.VOLUME, depth=8, mips=4))
    effect = parse_text("""
float4x4 WorldViewProj : WorldViewProjection;
texture V;
sampler3D S = sampler_state { Texture = <V>; MinFilter = Linear; MagFilter = Linear; MipFilter = Linear; };
struct O { float4 p : POSITION; float3 t : TEXCOORD0; };
O vs(float4 p : POSITION)
{
    O o; o.p = mul(p, WorldViewProj); o.t = float3(0.3 * p.x, 0.2 * p.y, 23.3 * p.x + 11.9 * p.y + 3.1 * p.z);
    return o;
}
float4 ps(float3 t : TEXCOORD0) : COLOR { return tex3D(S, t); }
technique T { pass P { VertexShader = compile vs_2_0 vs(); PixelShader = compile ps_2_0 ps(); } }
""", "noise.fx")
    (result,) = api.verify(effect, api.RenderOptions(size=(128, 128), textures={"S": str(path)}))
    assert result.comparison.verdict == "pass", result.comparison.reasons



@pytest.mark.parametrize("backend", ["interp", "gpu"])
def test_a_2d_image_bound_to_a_volume_sampler_is_read_as_one_slice(backend, tmp_path):
    if backend == "gpu":
        require_gl()
    path = tmp_path / "flat.dds"
    path.write_bytes(K.dds(1, 1, K.texels32(0xFF0A141E), fmt=K.A8R8G8B8))
    effect = parse_text(EFFECT % "Clamp", "volume.fx")
    # one 1x1 slice under CLAMP: every (u, v, w) reads its texel, A8R8G8B8 0xFF0A141E
    options = api.RenderOptions(mesh="quad", size=(4, 4), sets={"Coord": "0.25,0.25,0.9"}, textures={"S": str(path)})
    assert api.render(effect, options, backend)[2, 2].tolist() == [10, 20, 30, 255]
