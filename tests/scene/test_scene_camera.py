"""D3DX camera math against matrices worked by hand (row vectors, translation in row 3)."""

import math

import numpy as np
import pytest

from ffpipe.scene.camera import SceneMatrices, framing_camera, look_at_lh, perspective_fov_lh, rotation_x


def test_look_at_from_minus_z_is_a_translation_by_plus_distance():
    m = look_at_lh((0, 0, -3), (0, 0, 0), (0, 1, 0))
    expected = np.eye(4)
    expected[3, 2] = 3.0
    np.testing.assert_allclose(m, expected, atol=1e-7)


def test_look_at_from_plus_x_turns_world_minus_x_into_view_plus_z():
    # zaxis = (-1,0,0); xaxis = up x zaxis = (0,0,1); yaxis = zaxis x xaxis = (0,1,0); row 3 = (0, 0, 3).
    m = look_at_lh((3, 0, 0), (0, 0, 0), (0, 1, 0))
    expected = np.array([[0, 0, -1, 0], [0, 1, 0, 0], [1, 0, 0, 0], [0, 0, 3, 1]], dtype=np.float64)
    np.testing.assert_allclose(m, expected, atol=1e-7)
    assert m.dtype == np.float32


def test_perspective_fov_entries_follow_the_d3dx_formula():
    # fov 90 degrees: yScale = cot(45) = 1; aspect 2: xScale = 0.5; zn 1, zf 3: 3/2 and -1*3/2.
    p = perspective_fov_lh(math.radians(90), 2.0, 1.0, 3.0)
    expected = np.array([[0.5, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1.5, 1], [0, 0, -1.5, 0]])
    np.testing.assert_allclose(p, expected, atol=1e-7)


def test_perspective_fov_45_maps_near_to_zero_and_far_to_w():
    p = perspective_fov_lh(math.radians(45), 1.0, 0.1, 100.0).astype(np.float64)
    assert p[1, 1] == pytest.approx(1 + math.sqrt(2), rel=1e-6)  # cot(22.5 degrees)
    near = np.array([0, 0, 0.1, 1]) @ p
    far = np.array([0, 0, 100.0, 1]) @ p
    assert near[2] / near[3] == pytest.approx(0.0, abs=1e-6)
    assert far[2] / far[3] == pytest.approx(1.0, abs=1e-6)


def test_rotation_x_turns_plus_y_toward_plus_z_for_a_positive_angle():
    r = rotation_x(math.radians(90))
    np.testing.assert_allclose(np.array([0, 1, 0, 1]) @ r, [0, 0, 1, 1], atol=1e-7)


def test_eye_is_recovered_from_the_view_matrix():
    s = SceneMatrices(view=look_at_lh((1, 2, -3), (0, 0, 0), (0, 1, 0)))
    np.testing.assert_allclose(s.eye, [1, 2, -3], atol=1e-5)


def test_unit_sphere_is_framed_from_minus_3_2_with_the_standard_planes():
    s = framing_camera((0, 0, 0), 1.0, 1.0)
    np.testing.assert_allclose(s.eye, [0, 0, -3.2], atol=1e-5)
    np.testing.assert_allclose(s.projection, perspective_fov_lh(math.radians(45), 1.0, 0.1, 100.0), rtol=1e-6)


def test_a_portrait_frame_moves_the_camera_back_so_the_object_fits_horizontally():
    wide = framing_camera((0, 0, 0), 1.0, 1.0)
    tall = framing_camera((0, 0, 0), 1.0, 0.5)
    # The sphere's angular radius asin(1/d) must fit the horizontal half-angle atan(tan(22.5) * aspect).
    half_x = math.atan(math.tan(math.radians(22.5)) * 0.5)
    d = -float(tall.eye[2])
    assert d > -float(wide.eye[2])
    assert math.asin(1.0 / d) < half_x
