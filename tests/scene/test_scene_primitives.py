"""D3D9 primitive types to index lists: winding, provoking vertices and the counts that draw nothing."""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe.diagnostics import UsageError
from ffpipe.scene.primitives import primitive_list


def test_lists_group_consecutive_vertices():
    kind, idx = primitive_list("TriangleList", 6)
    assert kind == "triangles" and idx.tolist() == [[0, 1, 2], [3, 4, 5]] and idx.dtype == np.int32
    kind, idx = primitive_list("LINELIST", 4)
    assert kind == "lines" and idx.tolist() == [[0, 1], [2, 3]]
    kind, idx = primitive_list("pointlist", 3)
    assert kind == "points" and idx.tolist() == [[0], [1], [2]]


def test_a_strip_reverses_every_other_triangle_and_keeps_vertex_i_first():
    # D3D9: triangle i of a strip is (i, i+1, i+2) for even i, (i, i+2, i+1) for odd i.
    kind, idx = primitive_list("trianglestrip", 6)
    assert kind == "triangles"
    assert idx.tolist() == [[0, 1, 2], [1, 3, 2], [2, 3, 4], [3, 5, 4]]


def test_strip_triangles_all_wind_the_same_way():
    # A zig-zag strip across the screen: 0 2 4 on top, 1 3 5 below (D3D window coordinates, y down).
    xy = np.array([[0, 0], [0, 1], [1, 0], [1, 1], [2, 0], [2, 1]], dtype=float)
    _, idx = primitive_list("trianglestrip", 6)
    a, b, c = xy[idx[:, 0]], xy[idx[:, 1]], xy[idx[:, 2]]
    signed = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (c[:, 0] - a[:, 0]) * (b[:, 1] - a[:, 1])
    assert np.all(signed < 0)  # (0, 1, 2) is counter-clockwise on the screen, and so is every other one


def test_a_fan_rotates_its_triangles_so_that_vertex_i_plus_1_provokes():
    # Fan triangle i is (0, i+1, i+2) in D3D9's order; flat shading takes vertex i+1, so it comes first.
    kind, idx = primitive_list("TriangleFan", 5)
    assert kind == "triangles" and idx.tolist() == [[1, 2, 0], [2, 3, 0], [3, 4, 0]]


def test_a_line_strip_joins_neighbours():
    assert primitive_list("linestrip", 4)[1].tolist() == [[0, 1], [1, 2], [2, 3]]


def test_an_index_list_is_read_through():
    _, idx = primitive_list("trianglestrip", 10, [7, 3, 9, 1])
    assert idx.tolist() == [[7, 3, 9], [3, 1, 9]]
    _, idx = primitive_list("linelist", 4, np.array([3, 2, 2, 0]))
    assert idx.tolist() == [[3, 2], [2, 0]]
    assert primitive_list("d3dpt_trianglefan", 4, [0, 1, 2, 3])[1].tolist() == [[1, 2, 0], [2, 3, 0]]


@pytest.mark.parametrize(("kind", "count", "message"), [
    ("trianglestrip", 2, "a triangle strip needs at least 3 vertices, got 2 (Direct3D 9 draws nothing for it)"),
    ("trianglefan", 0, "a triangle fan needs at least 3 vertices, got 0"),
    ("linestrip", 1, "a line strip needs at least 2 vertices, got 1"),
    ("trianglelist", 7, "a triangle list needs a whole number of triangles (3 vertices each), got 7 vertices"),
    ("linelist", 3, "a line list needs a whole number of lines (2 vertices each), got 3"),
    ("pointlist", 0, "a point list needs a whole number of points"),
])
def test_counts_that_make_no_primitive_are_usage_errors(kind, count, message):
    with pytest.raises(UsageError) as err:
        primitive_list(kind, count)
    assert message in err.value.message


def test_bad_names_and_indices_are_usage_errors():
    with pytest.raises(UsageError, match="unknown primitive type 'quadlist'.*trianglefan"):
        primitive_list("quadlist", 4)
    with pytest.raises(UsageError, match=r"index 4 \(entry 2\) is outside the 4 vertices \(0..3\)"):
        primitive_list("trianglelist", 4, [0, 1, 4])
    with pytest.raises(UsageError, match="index -1"):
        primitive_list("pointlist", 4, [-1])
    with pytest.raises(UsageError, match="a triangle list needs a whole number of triangles .* got 2 indices"):
        primitive_list("trianglelist", 4, [0, 1])
    with pytest.raises(UsageError, match="whole numbers"):
        primitive_list("pointlist", 4, [0.5])
