"""--set value parsing: counts, D3DXMATRIX row order, D3DCOLOR, and messages that name the parameter."""

import numpy as np
import pytest

from ffpipe.diagnostics import UsageError
from ffpipe.ir.types import BOOL, FLOAT, FLOAT3, FLOAT4, FLOAT4X4, SAMPLER2D
from ffpipe.scene.values import parse_value, split_assignment


def test_comma_list_for_a_float3():
    v = parse_value("0.7071, 0,-0.7071", FLOAT3, "LightDir")
    assert v.dtype == np.float32 and v.shape == (3,)
    np.testing.assert_allclose(v, [0.7071, 0, -0.7071], rtol=1e-6)


def test_braces_are_accepted():
    np.testing.assert_allclose(parse_value("{1, 2, 3}", FLOAT3, "P"), [1, 2, 3])


def test_sixteen_numbers_are_d3dxmatrix_rows():
    v = parse_value(",".join(str(i) for i in range(16)), FLOAT4X4, "M")
    assert v.shape == (4, 4)
    assert v[3, 0] == 12 and v[0, 3] == 3  # translation row 3 holds the 13th..15th numbers


def test_scalar_and_bool():
    assert parse_value("2.5", FLOAT, "S").shape == ()
    assert float(parse_value("2.5", FLOAT, "S")) == 2.5
    assert float(parse_value("true", BOOL, "B")) == 1.0


def test_d3dcolor_is_argb_hex_to_rgba():
    v = parse_value("0x80FF0040", FLOAT4, "C")
    np.testing.assert_allclose(v, [1.0, 0.0, 64 / 255, 128 / 255], rtol=1e-6)
    np.testing.assert_allclose(parse_value("0x80FF0040", FLOAT3, "C"), [1.0, 0.0, 64 / 255], rtol=1e-6)


def test_wrong_count_names_the_parameter_and_the_expected_count():
    with pytest.raises(UsageError, match=r"--set LightDir: a float3 takes 3 number\(s\).*got 2"):
        parse_value("1,0", FLOAT3, "LightDir")
    with pytest.raises(UsageError, match="float4x4 takes 16"):
        parse_value("1,0,0,1", FLOAT4X4, "M")


def test_bad_number_is_reported():
    with pytest.raises(UsageError, match="--set L: 'abc' is not a number"):
        parse_value("1,abc,0", FLOAT3, "L")
    with pytest.raises(UsageError, match="not a finite number"):
        parse_value("nan", FLOAT, "S")
    with pytest.raises(UsageError, match="expected 3"):
        parse_value("1,,2", FLOAT3, "L")


def test_sampler_points_to_texture_option():
    with pytest.raises(UsageError, match="--texture"):
        parse_value("x.png", SAMPLER2D, "S")


def test_split_assignment():
    assert split_assignment("LightDir = 1,0,0") == ("LightDir", "1,0,0")
    with pytest.raises(UsageError, match="NAME=VALUE"):
        split_assignment("LightDir")
