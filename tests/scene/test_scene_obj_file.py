"""The fast OBJ reader: what it reads, checked by hand and against trimesh, and what it leaves to trimesh."""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe.scene.obj_file import read_obj

SQUARE = """# two triangles sharing an edge, with texture coordinates and normals
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 2/2/1 3/3/1
f 1/1/1 3/3/1 4/4/1
"""


def test_corners_with_the_same_indices_share_one_vertex(tmp_path):
    (tmp_path / "sq.obj").write_text(SQUARE)
    m = read_obj(tmp_path / "sq.obj")
    # Four distinct (v, t, n) corners: 1/1/1, 2/2/1, 3/3/1, 4/4/1 -> four vertices, two triangles.
    assert m.positions.shape == (4, 3) and m.faces.shape == (2, 3)
    corners = m.positions[m.faces]
    np.testing.assert_array_equal(corners, [[[0, 0, 0], [1, 0, 0], [1, 1, 0]], [[0, 0, 0], [1, 1, 0], [0, 1, 0]]])
    np.testing.assert_array_equal(m.uv[m.faces], [[[0, 0], [1, 0], [1, 1]], [[0, 0], [1, 1], [0, 1]]])
    np.testing.assert_array_equal(m.normals, [[0, 0, 1]] * 4)


def test_a_position_with_two_texture_coordinates_becomes_two_vertices(tmp_path):
    (tmp_path / "seam.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.5\n"
                                       "f 1/1 2/2 3/3\nf 1/4 3/3 2/2\n")
    m = read_obj(tmp_path / "seam.obj")
    assert m.positions.shape == (4, 3) and m.normals is None  # 1/1, 2/2, 3/3 and 1/4
    np.testing.assert_array_equal(m.uv[m.faces[1, 0]], [0.5, 0.5])
    np.testing.assert_array_equal(m.positions[m.faces[1, 0]], [0, 0, 0])


def test_plain_indices_keep_the_file_vertices_and_carriage_returns_are_fine(tmp_path):
    (tmp_path / "tri.obj").write_bytes(b"v 0 0 0 1\r\nv 2 0 0 1\r\nv 0 3 0 1\r\ng x\r\nf 1 2 3\r\n")
    m = read_obj(tmp_path / "tri.obj")
    np.testing.assert_array_equal(m.positions, [[0, 0, 0], [2, 0, 0], [0, 3, 0]])  # w dropped
    np.testing.assert_array_equal(m.faces, [[0, 1, 2]])


@pytest.mark.parametrize("text", [
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n",          # a quad
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nf -3 -2 -1\n",                   # relative indices
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n",                      # an index past the vertices
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2 3\n",            # corners written two ways
    "v 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n",                        # a short vertex line
])
def test_other_forms_are_left_to_trimesh(tmp_path, text):
    (tmp_path / "m.obj").write_text(text)
    assert read_obj(tmp_path / "m.obj") is None


def test_the_fast_reader_draws_the_same_triangles_as_trimesh(tmp_path):
    trimesh = pytest.importorskip("trimesh")
    rng = np.random.default_rng(3)
    v = rng.uniform(-1, 1, (30, 3)).round(4)
    vt = rng.uniform(0, 1, (25, 2)).round(4)
    f = rng.integers(1, 26, (40, 3, 2))
    text = "".join(f"v {a} {b} {c}\n" for a, b, c in v) + "".join(f"vt {a} {b}\n" for a, b in vt)
    text += "".join("f " + " ".join(f"{i}/{j}" for i, j in face) + "\n" for face in f)
    (tmp_path / "r.obj").write_text(text)
    ours = read_obj(tmp_path / "r.obj")
    theirs = trimesh.load(str(tmp_path / "r.obj"), force="mesh", process=False)
    np.testing.assert_allclose(ours.positions[ours.faces], np.asarray(theirs.vertices)[theirs.faces])
    np.testing.assert_allclose(ours.uv[ours.faces], np.asarray(theirs.visual.uv)[theirs.faces])
