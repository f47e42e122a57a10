"""Cube map reads: face selection and face (u, v) worked by hand from D3D9's table, texels read from a
hand-made cube on the interpreter, and the same directions on the GPU."""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe import api
from ffpipe.frame import TextureImage
from ffpipe.front import parse_text
from ffpipe.ir.module import SamplerState
from ffpipe.raster.cube import CubeSampler, cube_face
from tests import dds_kit as K
from tests.environment import require_gl


def test_face_and_coordinates_follow_the_d3d9_table():
    face, uv = cube_face(np.array([[1, 0.2, -0.3], [-0.5, 2, 0.4], [0.1, -0.2, -4], [-3, 1, 2], [0.5, -1, 0.25],
                                   [0.2, 0.4, 0.8]], dtype=np.float32))
    assert face.tolist() == [0, 2, 5, 1, 3, 4]
    expected = [
        (0.65, 0.4),     # +X: sc = -z = 0.3, tc = -y = -0.2, |ma| = 1: ((0.3 + 1) / 2, (-0.2 + 1) / 2)
        (0.375, 0.6),    # +Y: sc = x = -0.5, tc = z = 0.4, |ma| = 2: ((-0.25 + 1) / 2, (0.2 + 1) / 2)
        (0.4875, 0.525),  # -Z: sc = -x = -0.1, tc = -y = 0.2, |ma| = 4: ((-0.025 + 1) / 2, (0.05 + 1) / 2)
        (5 / 6, 1 / 3),  # -X: sc = z = 2, tc = -y = -1, |ma| = 3: ((2/3 + 1) / 2, (-1/3 + 1) / 2)
        (0.75, 0.375),   # -Y: sc = x = 0.5, tc = -z = -0.25, |ma| = 1: ((0.5 + 1) / 2, (-0.25 + 1) / 2)
        (0.625, 0.25),   # +Z: sc = x = 0.2, tc = -y = -0.4, |ma| = 0.8: ((0.25 + 1) / 2, (-0.5 + 1) / 2)
    ]
    np.testing.assert_allclose(uv, expected, atol=1e-6)


def _patterned_cube() -> np.ndarray:
    """(6, 4, 4, 4) uint8: texel (face f, row r, column c) = (40 f, 16 r, 16 c, 255)."""
    f, r, c = np.meshgrid(np.arange(6), np.arange(4), np.arange(4), indexing="ij")
    return np.stack([40 * f, 16 * r, 16 * c, np.full_like(f, 255)], axis=-1).astype(np.uint8)


def test_point_reads_the_texel_of_the_face_coordinates():
    sampler = CubeSampler(TextureImage([_patterned_cube()], "cube"), SamplerState())  # POINT by default
    got = sampler.sample(np.array([[1, 0.2, -0.3], [0.1, -0.2, -4], [0.5, -1, 0.25]], dtype=np.float32)) * 255
    # +X (0.65, 0.4) on 4 texels: column floor(2.6) = 2, row floor(1.6) = 1
    # -Z (0.4875, 0.525): column floor(1.95) = 1, row floor(2.1) = 2;  -Y (0.75, 0.375): column 3, row 1
    assert np.rint(got).tolist() == [[0, 16, 32, 255], [200, 32, 16, 255], [120, 16, 48, 255]]


def test_linear_clamps_at_the_face_edge():
    sampler = CubeSampler(TextureImage([_patterned_cube()], "cube"), SamplerState(min_filter=2, mag_filter=2))
    # +X at u = (-z + 1) / 2 = 0.99 (z = -0.98), v = 0.5 (y = 0): 3.96 - 0.5 = 3.46 -> columns 3 and 4, which
    # CLAMP reads as 3 (no neighbouring face); v = 2 - 0.5 -> rows 1 and 2, half each: 16 * 1.5 = 24.
    got = sampler.sample(np.array([[1, 0, -0.98]], dtype=np.float32))[0] * 255
    assert got.tolist() == pytest.approx([0, 24, 48, 255], abs=0.01)


EFFECT = """
textureCUBE Env;
samplerCUBE S = sampler_state { Texture = <Env>; };
float3 Dir = float3(1, 0, 0);
float4 ps() : COLOR { return texCUBE(S, Dir); }
technique T { pass P { PixelShader = compile ps_2_0 ps(); } }
"""
# One direction per face, away from the face centre (so a transposed or flipped face shows) and from seams.
DIRECTIONS = {"1,0.2,-0.3": 0, "-3,1,2": 1, "-0.5,2,0.4": 2, "0.5,-1,0.25": 3, "0.2,0.4,0.8": 4, "0.1,-0.2,-4": 5}


@pytest.mark.parametrize("backend", ["interp", "gpu"])
def test_each_face_reads_its_texel_on_both_back_ends(backend, tmp_path):
    if backend == "gpu":
        require_gl()
    cube = _patterned_cube()
    argb = [int(t[3]) << 24 | int(t[0]) << 16 | int(t[1]) << 8 | int(t[2]) for t in cube.reshape(-1, 4)]
    path = tmp_path / "pattern.dds"
    path.write_bytes(K.dds(4, 4, K.texels32(*argb), fmt=K.A8R8G8B8, caps2=K.CUBE_ALL_FACES))
    effect = parse_text(EFFECT, "cube.fx")
    assert effect.techniques[0].error is None
    # Expected texels from the face (u, v) worked in test_face_and_coordinates_follow_the_d3d9_table:
    # +X (0.65, 0.4) -> row 1 col 2; -X (5/6, 1/3) -> row 1 col 3; +Y (0.375, 0.6) -> row 2 col 1;
    # -Y (0.75, 0.375) -> row 1 col 3; +Z (0.625, 0.25) -> row 1 col 2; -Z (0.4875, 0.525) -> row 2 col 1.
    cells = {0: (1, 2), 1: (1, 3), 2: (2, 1), 3: (1, 3), 4: (1, 2), 5: (2, 1)}
    for direction, face in DIRECTIONS.items():
        options = api.RenderOptions(mesh="quad", size=(8, 8), sets={"Dir": direction}, textures={"S": str(path)})
        image = api.render(effect, options, backend)
        row, col = cells[face]
        assert image[4, 4].tolist() == [40 * face, 16 * row, 16 * col, 255], (direction, face)


def test_bounds_mark_a_direction_that_may_change_face():
    from ffpipe.raster.cube_bounds import sample_cube_bounded

    cube = CubeSampler(TextureImage([_patterned_cube()], "cube"), SamplerState())
    coord = np.array([[1, 0.995, 0], [1, 0.2, -0.3]], dtype=np.float32)
    value, bound, _own, ambiguous = sample_cube_bounded(cube, coord, np.full((2, 3), 0.01, np.float32), "plain",
                                                        False)
    # (1, 0.995, 0) +- 0.01: |y| may reach 1.005 > |x| down to 0.99, so face +Y may be read instead of +X.
    # (1, 0.2, -0.3): u = 0.65 moves by at most (0.01 + 0.3 * 0.01) / (2 * 0.99) = 0.0066, i.e. 4 * 0.0066 =
    # 0.026 texels from 2.6: the same POINT texel, no bound.
    assert ambiguous.tolist() == [True, False] and bound.tolist() == [1.0, 0.0]
    assert np.rint(value[1] * 255).tolist() == [0, 16, 32, 255]


def test_level_of_detail_follows_the_face_coordinates_by_the_quotient_rule():
    levels = [np.zeros((6, 32 >> k, 32 >> k, 4), np.uint8) for k in range(6)]
    cube = CubeSampler(TextureImage(levels, "cube"), SamplerState(min_filter=2, mag_filter=2, mip_filter=2))
    quad = np.array([[1, 0, 0], [1, 0, -0.125], [1, 0.0625, 0], [1, 0.0625, -0.125]], np.float32)
    face, _uv = cube_face(quad)
    # All on +X with |ma| = 1 and d|ma| = 0: du = dsc / 2 = -dz / 2 = 0.0625 of the face, 2 of its 32 texels
    # across x; dv = dtc / 2 = -dy / 2 = -0.03125, 1 texel down y: lambda = log2(max(2, 1)) = 1.
    assert cube.lod(quad, face, quads=True).tolist() == [1.0] * 4
    # |ma| = 2 doubles the direction's length: the same steps are half as long on the face, lambda = 0.
    assert cube.lod(quad * np.float32([2, 1, 1]), face, quads=True).tolist() == [0.0] * 4
