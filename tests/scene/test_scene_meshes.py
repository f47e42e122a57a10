"""Mesh attributes and winding: fronts must run clockwise on the D3D screen (y down) through the default
camera, which the test checks by projecting the vertices itself."""

import numpy as np
import pytest

from ffpipe.diagnostics import UsageError
from ffpipe.scene.meshes import make_mesh, scene_for

SIZE = (160, 120)


def _window(geometry, scene, size=SIZE):
    """Hand-rolled D3D transform: clip = p W V P, NDC = clip / w, window y grows downward."""
    clip = geometry.attributes["POSITION0"].astype(np.float64) @ scene.world @ scene.view @ scene.projection
    ndc = clip[:, :2] / clip[:, 3:4]
    w, h = size
    return np.stack([(ndc[:, 0] + 1) / 2 * w, (1 - ndc[:, 1]) / 2 * h], axis=1)


def _screen_area(win, tris):
    """Shoelace cross product in window coordinates; > 0 is clockwise as seen on a y-down screen."""
    a, b, c = win[tris[:, 0]], win[tris[:, 1]], win[tris[:, 2]]
    return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])


def test_screen_area_sign_convention_on_a_known_clockwise_triangle():
    win = np.array([[0.0, 0.0], [10.0, 0.0], [0.0, 10.0]])  # top-left, top-right, bottom-left
    assert _screen_area(win, np.array([[0, 1, 2]]))[0] > 0


def test_quad_covers_clip_space_with_top_left_texcoord_zero():
    g = make_mesh("quad")
    pos, uv = g.attributes["POSITION0"], g.attributes["TEXCOORD0"]
    tl = int(np.flatnonzero((pos[:, 0] == -1) & (pos[:, 1] == 1))[0])
    br = int(np.flatnonzero((pos[:, 0] == 1) & (pos[:, 1] == -1))[0])
    np.testing.assert_array_equal(uv[tl], [0, 0])
    np.testing.assert_array_equal(uv[br], [1, 1])
    np.testing.assert_allclose(pos[:, 2:], np.tile([0.1, 1.0], (4, 1)), rtol=1e-6)
    np.testing.assert_array_equal(g.attributes["COLOR0"], np.ones((4, 4)))
    np.testing.assert_array_equal(g.attributes["NORMAL0"], np.tile([0, 0, -1], (4, 1)))
    assert g.indices.dtype == np.int32 and g.indices.shape == (2, 3)


def test_quad_triangles_are_clockwise_on_screen():
    g = make_mesh("quad")
    area = _screen_area(_window(g, scene_for("quad", g, SIZE)), g.indices)
    assert np.all(area > 0)
    assert area.sum() == pytest.approx(SIZE[0] * SIZE[1] * 2)  # twice the screen area: full coverage


def _assert_fronts_clockwise(g, scene, outward_world, min_each=None):
    tris = g.indices
    pos = (g.attributes["POSITION0"].astype(np.float64) @ scene.world)[:, :3]
    centroid = pos[tris].mean(axis=1)
    facing = np.einsum("ij,ij->i", outward_world, scene.eye.astype(np.float64) - centroid)
    facing /= np.linalg.norm(scene.eye - centroid, axis=1)
    area = _screen_area(_window(g, scene), tris)
    front, back = facing > 0.05, facing < -0.05  # leave out triangles seen edge-on
    min_each = len(tris) // 5 if min_each is None else min_each
    assert front.sum() >= min_each and back.sum() >= min_each
    assert np.all(area[front] > 0), "a triangle facing the camera runs counter-clockwise"
    assert np.all(area[back] < 0), "a triangle facing away runs clockwise"


def test_sphere_fronts_are_clockwise_through_the_default_camera():
    g = make_mesh("sphere")
    scene = scene_for("sphere", g, SIZE)
    centroid = g.attributes["POSITION0"][:, :3][g.indices].mean(axis=1).astype(np.float64)
    _assert_fronts_clockwise(g, scene, centroid / np.linalg.norm(centroid, axis=1, keepdims=True))


def test_torus_fronts_are_clockwise_through_the_default_camera():
    g = make_mesh("torus")
    scene = scene_for("torus", g, SIZE)
    c = g.attributes["POSITION0"][:, :3][g.indices].mean(axis=1).astype(np.float64)
    ring = c * [1, 0, 1]
    ring = ring / np.linalg.norm(ring, axis=1, keepdims=True) * 1.0  # nearest point of the major circle
    outward = np.concatenate([c - ring, np.zeros((len(c), 1))], axis=1) @ scene.world  # rotation only
    _assert_fronts_clockwise(g, scene, outward[:, :3])


def test_torus_is_tilted_so_its_top_faces_the_camera():
    g = make_mesh("torus")
    scene = scene_for("torus", g, SIZE)
    axis = np.array([0, 1, 0, 0]) @ scene.world  # the torus axis in world space
    to_eye = scene.eye / np.linalg.norm(scene.eye)
    angle = np.degrees(np.arccos(np.dot(axis[:3], to_eye)))
    assert angle == pytest.approx(30, abs=1)  # 60 degree tilt: seen 30 degrees off its axis, into the hole


def test_sphere_attributes_are_a_unit_sphere_with_tangent_frames():
    g = make_mesh("sphere")
    a = g.attributes
    p, n = a["POSITION0"], a["NORMAL0"]
    np.testing.assert_allclose(np.linalg.norm(p[:, :3], axis=1), 1, atol=1e-6)
    np.testing.assert_allclose(p[:, 3], 1)
    np.testing.assert_allclose(n, p[:, :3], atol=1e-6)
    np.testing.assert_allclose(np.einsum("ij,ij->i", a["TANGENT0"], n), 0, atol=1e-6)
    np.testing.assert_allclose(np.einsum("ij,ij->i", a["BINORMAL0"], n), 0, atol=1e-6)
    assert a["TEXCOORD0"].min() == 0 and a["TEXCOORD0"].max() == 1
    # v = 0 at the north pole (+y): an image maps upright.
    np.testing.assert_allclose(p[a["TEXCOORD0"][:, 1] == 0, 1], 1, atol=1e-6)
    assert 3000 < len(g.indices) < 5000
    for k in a:
        assert a[k].dtype == np.float32


def test_torus_has_about_20k_triangles_at_the_tube_radius():
    g = make_mesh("torus")
    p = g.attributes["POSITION0"][:, :3].astype(np.float64)
    ring = np.linalg.norm(p[:, [0, 2]], axis=1)
    np.testing.assert_allclose(np.hypot(ring - 1.0, p[:, 1]), 0.4, atol=1e-6)
    assert 18000 <= len(g.indices) <= 22000
    assert set(g.attributes) >= {"POSITION0", "NORMAL0", "TEXCOORD0", "COLOR0", "TANGENT0", "BINORMAL0"}


CUBE_OBJ = """# unit cube, right-handed, counter-clockwise fronts
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
f 1/1 4/4 3/3 2/2
f 5/1 6/2 7/3 8/4
f 1/1 2/2 6/3 5/4
f 4/1 8/4 7/3 3/2
f 1/1 5/2 8/3 4/4
f 2/1 3/4 7/3 6/2
"""


def test_obj_file_keeps_outside_faces_clockwise_and_flips_v(tmp_path):
    (tmp_path / "cube.obj").write_text(CUBE_OBJ)
    g = make_mesh("cube.obj", base_dir=tmp_path)
    scene = scene_for("cube.obj", g, SIZE)
    pos = g.attributes["POSITION0"][:, :3].astype(np.float64)
    centroid = pos[g.indices].mean(axis=1)
    axis = np.argmax(np.abs(centroid), axis=1)  # each face's centroid lies on its outward axis
    outward = np.zeros_like(centroid)
    outward[np.arange(len(axis)), axis] = np.sign(centroid[np.arange(len(axis)), axis])
    _assert_fronts_clockwise(g, scene, outward, min_each=2)
    uv = g.attributes["TEXCOORD0"]
    assert set(np.round(uv.ravel(), 6)) <= {0.0, 1.0}
    # OBJ vt (0,0) is the bottom-left of the image: in D3D terms (0, 1).
    bottom = g.attributes["TEXCOORD0"][np.isclose(g.attributes["TEXCOORD0"][:, 0], 0)]
    assert np.isclose(bottom[:, 1], 1).any()
    np.testing.assert_allclose(np.linalg.norm(g.attributes["NORMAL0"], axis=1), 1, atol=1e-5)


def test_missing_mesh_file_is_a_usage_error_naming_it(tmp_path):
    with pytest.raises(UsageError, match="nothere.obj"):
        make_mesh(str(tmp_path / "nothere.obj"))


def test_unreadable_mesh_file_is_a_usage_error_naming_it(tmp_path):
    bad = tmp_path / "bad.ply"
    bad.write_text("this is not a ply file\n")
    with pytest.raises(UsageError, match="bad.ply"):
        make_mesh(str(bad))


def test_builtin_names_are_case_insensitive():
    assert len(make_mesh("Sphere").indices) == len(make_mesh("sphere").indices)


def test_vertex_normals_weight_each_face_by_its_angle_at_the_vertex():
    from ffpipe.scene.mesh_files import vertex_normals

    # Vertex 0 at the origin: face A = (0, 1, 2) lies in z = 0 with a right angle there, normal +z
    # (cross((1,0,0), (0,1,0)) = (0,0,1)); face B = (0, 3, 4) lies in x = 0 with a 45 degree angle there,
    # normal cross((0,1,0), (0,1,1)) = (1, 0, 0). Sum: pi/2 (0,0,1) + pi/4 (1,0,0), i.e. (1, 0, 2) / sqrt(5).
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 1, 0], [0, 1, 1]], dtype=np.float64)
    f = np.array([[0, 1, 2], [0, 3, 4]])
    n = vertex_normals(v, f)
    np.testing.assert_allclose(n[0], np.array([1, 0, 2]) / np.sqrt(5), atol=1e-12)
    np.testing.assert_allclose(n[1], [0, 0, 1], atol=1e-12)  # on face A only
    np.testing.assert_allclose(n[4], [1, 0, 0], atol=1e-12)  # on face B only
    # A degenerate face contributes nothing, and a vertex on no face has a zero normal.
    lone = vertex_normals(np.vstack([v, [[5, 5, 5]]]), np.array([[0, 1, 1], [0, 1, 2]]))
    np.testing.assert_allclose(lone[5], [0, 0, 0])
    np.testing.assert_allclose(lone[0], [0, 0, 1], atol=1e-12)


def test_a_mesh_file_keeps_its_own_normals(tmp_path):
    # The normals in the file point along +x whatever the faces say; D3D's z flip leaves x alone.
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nvn 1 0 0\nvn 1 0 0\n"
                                      "f 1//1 2//2 3//3\n")
    g = make_mesh("tri.obj", base_dir=tmp_path)
    np.testing.assert_allclose(g.attributes["NORMAL0"], [[1, 0, 0]] * 3)


def test_a_mesh_file_without_normals_gets_them_from_its_faces(tmp_path):
    # Counter-clockwise in the file seen from +z: normal +z, which D3D's z flip makes -z.
    (tmp_path / "tri.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    g = make_mesh("tri.obj", base_dir=tmp_path)
    np.testing.assert_allclose(g.attributes["NORMAL0"], [[0, 0, -1]] * 3, atol=1e-6)
