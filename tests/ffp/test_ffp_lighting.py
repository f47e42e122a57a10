"""D3D9 fixed-function lighting evaluated by the NumPy evaluator on chosen vertices, each expected value
worked by hand from the D3D9 lighting equations.

The kit's camera (ffp_kit.CAMERA): World = identity, View = translate (0, 0, 5), so a world point P is at
P + (0, 0, 5) in eye space, the normal matrix is the identity, and world light positions move by (0, 0, 5)
(View only) while directions do not change.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from ffp_kit import lower, make_pass, run_vertex

from ffpipe.back.glsl.emit import emit_pass
from ffpipe.diagnostics import Diagnostics
from ffpipe.ffp import DeviceState, lower_pass
from ffpipe.ir.module import ParamRef

# A pass whose stage 0 shows the diffuse (and, with SPEC, the specular) so the vertex stage writes them.
SHOW = {"Texture[0]": ParamRef("T0"), "ColorOp[0]": "SELECTARG1", "ColorArg1[0]": "DIFFUSE",
        "AlphaOp[0]": "SELECTARG1", "AlphaArg1[0]": "DIFFUSE"}
SPEC = {**SHOW, "SpecularEnable": True}
WHITE_MATERIAL = {"DiffuseMaterialSource": "MATERIAL", "MaterialDiffuse": (1.0, 1.0, 1.0, 1.0)}
ORIGIN_FACING_EYE = {"POSITION0": [0, 0, 0, 1], "NORMAL0": [0, 0, -1]}


def lit(states: dict[str, object], vertex: dict[str, object] | None = None, **kw) -> dict[str, np.ndarray]:
    _, p, _ = lower(states, vertex=None, **kw)
    return run_vertex(p, vertex or ORIGIN_FACING_EYE)


# -- directional light, diffuse ------------------------------------------------------------------------------

@pytest.mark.parametrize(("normal", "ndotl"), [((0, 0, -1), 1.0), ((0, 0.6, -0.8), 0.8), ((0, 0, 1), 0.0)])
def test_default_light_diffuse_is_md_times_ld_times_n_dot_l(normal, ndotl) -> None:
    # The default light: directional, direction (0, 0, 1), so L = (0, 0, -1); Ld = (1, 1, 1, 0).
    # Md = (0.5, 0.25, 1, 0.75): COLOR0.rgb = Md.rgb * max(N.L, 0), alpha = Md.a. N = (0, 0.6, -0.8) gives
    # N.L = 0.8: (0.4, 0.2, 0.8); facing away (N.L = -1) gives black.
    states = {**SHOW, "LightEnable[0]": True, "DiffuseMaterialSource": "MATERIAL",
              "MaterialDiffuse": (0.5, 0.25, 1.0, 0.75)}
    out = lit(states, {"POSITION0": [0, 0, 0, 1], "NORMAL0": list(normal)})
    np.testing.assert_allclose(out["COLOR0"][0], [0.5 * ndotl, 0.25 * ndotl, 1.0 * ndotl, 0.75], atol=1e-6)


def test_ambient_emissive_and_light_ambient_terms() -> None:
    # Ambient = 0x00336699 -> (0.2, 0.4, 0.6); Ma = 0.5, La = (0.1, 0.2, 0.3), Me = (0.1, 0, 0); the light's
    # diffuse is 0 so only ambient terms remain:
    #   r = 0.1 + 0.5*0.2 + 0.5*0.1 = 0.25, g = 0.5*0.4 + 0.5*0.2 = 0.3, b = 0.5*0.6 + 0.5*0.3 = 0.45
    states = {**SHOW, "LightEnable[0]": True, "LightDiffuse[0]": (0.0, 0.0, 0.0, 0.0),
              "LightAmbient[0]": (0.1, 0.2, 0.3, 1.0), "Ambient": 0x00336699,
              "MaterialAmbient": (0.5, 0.5, 0.5, 1.0), "MaterialEmissive": (0.1, 0.0, 0.0, 0.0),
              "DiffuseMaterialSource": "MATERIAL", "MaterialDiffuse": (0.0, 0.0, 0.0, 1.0)}
    np.testing.assert_allclose(lit(states)["COLOR0"][0], [0.25, 0.3, 0.45, 1.0], atol=1e-6)


ROTATE_Y = (0.0, 0.0, -1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)  # x -> -z, z -> x


def test_light_direction_is_transformed_by_view() -> None:
    # ViewTransform = the rotation by 90 degrees about y (D3DX rows (0, 0, -1), (0, 1, 0), (1, 0, 0)) then
    # (0, 0, 5): the world direction (0, 0, 1) becomes (1, 0, 0), L = (-1, 0, 0). The object normal (0, 0, -1)
    # turns the same way (the normal matrix of a rotation is the rotation): N_eye = (-1, 0, 0), N.L = 1.
    view = ROTATE_Y[:12] + (0.0, 0.0, 5.0, 1.0)
    out = lit({**SHOW, **WHITE_MATERIAL, "LightEnable[0]": True, "ViewTransform": view})
    np.testing.assert_allclose(out["COLOR0"][0], [1, 1, 1, 1], atol=1e-6)


def test_light_direction_is_not_transformed_by_world() -> None:
    # WorldTransform[0] = the same rotation, View = the kit's translation: the light stays L = (0, 0, -1),
    # while the object normal (1, 0, 0) becomes (0, 0, -1): N.L = 1 (had World turned the light too,
    # L = (-1, 0, 0) and N.L = 0).
    out = lit({**SHOW, **WHITE_MATERIAL, "LightEnable[0]": True, "WorldTransform[0]": ROTATE_Y},
              {"POSITION0": [0, 0, 0, 1], "NORMAL0": [1, 0, 0]})
    np.testing.assert_allclose(out["COLOR0"][0], [1, 1, 1, 1], atol=1e-6)


# -- point light: attenuation and range ------------------------------------------------------------------------

POINT = {**SHOW, **WHITE_MATERIAL, "LightEnable[0]": True, "LightType[0]": "POINT",
         "LightPosition[0]": (0.0, 0.0, -2.0), "LightDiffuse[0]": (0.9, 0.6, 0.3, 1.0), "LightRange[0]": 10.0,
         "LightAttenuation0[0]": 1.0, "LightAttenuation1[0]": 0.5, "LightAttenuation2[0]": 0.25}


def test_point_light_attenuation() -> None:
    # Light at world (0, 0, -2) = eye (0, 0, 3); vertex at eye (0, 0, 5): D = (0, 0, -2), d = 2, L = (0, 0, -1),
    # N.L = 1; atten = 1 / (1 + 0.5*2 + 0.25*4) = 1/3: COLOR0.rgb = (0.9, 0.6, 0.3) / 3 = (0.3, 0.2, 0.1).
    np.testing.assert_allclose(lit(POINT)["COLOR0"][0], [0.3, 0.2, 0.1, 1.0], atol=1e-6)


def test_point_light_beyond_its_range_adds_nothing() -> None:
    # d = 2 > Range 1.5
    np.testing.assert_allclose(lit({**POINT, "LightRange[0]": 1.5})["COLOR0"][0], [0, 0, 0, 1])


def test_zero_attenuation_sum_adds_nothing_and_warns() -> None:
    states = {**POINT, **{f"LightAttenuation{k}[0]": 0.0 for k in range(3)}}
    _, p, diags = lower(states, vertex=None)
    assert any("LightAttenuation0..2 all 0" in w for w in diags.warnings)
    np.testing.assert_allclose(run_vertex(p, ORIGIN_FACING_EYE)["COLOR0"][0], [0, 0, 0, 1])


def test_a_light_at_the_vertex_is_finite() -> None:
    # Light at world (0, 0, 0) = the vertex: D = 0, d = 0, L = 0 (not NaN): N.L = 0, only atten = 1/1 on
    # the ambient term (La = 0.5): COLOR0.rgb = Ma * La = 0.5.
    states = {**POINT, "LightPosition[0]": (0.0, 0.0, 0.0), "LightAmbient[0]": (0.5, 0.5, 0.5, 1.0),
              "MaterialAmbient": (1.0, 1.0, 1.0, 1.0)}
    np.testing.assert_allclose(lit(states)["COLOR0"][0], [0.5, 0.5, 0.5, 1.0], atol=1e-6)


# -- spot light: inside, falloff region, outside ------------------------------------------------------------

COS30, COS45 = math.cos(math.radians(30)), math.cos(math.radians(45))
SPOT = {**POINT, "LightType[0]": "SPOT", "LightDirection[0]": (0.0, 0.0, 1.0), "LightDiffuse[0]": (1.0, 1.0, 1.0, 1.0),
        "LightAttenuation1[0]": 0.0, "LightAttenuation2[0]": 0.0, "LightTheta[0]": math.radians(60),
        "LightPhi[0]": math.radians(90), "LightFalloff[0]": 2.0}


def spot_vertex(x: float) -> dict[str, object]:
    return {"POSITION0": [x, 0, 0, 1], "NORMAL0": [0, 0, -1]}


@pytest.mark.parametrize(("x", "expected"), [
    # On the axis: rho = 1 > cos(Theta/2) = cos 30: spot = 1, N.L = 1.
    (0.0, 1.0),
    # Vertex at eye (1.5, 0, 5): D = (-1.5, 0, -2), d = 2.5, -L = (1.5, 0, 2)/2.5, rho = 2/2.5 = 0.8, between
    # cos 45 = 0.707107 and cos 30 = 0.866025: spot = ((0.8 - 0.707107) / (0.866025 - 0.707107))^2
    # = (0.092893 / 0.158919)^2 = 0.584534^2 = 0.341680; N.L = dot((0, 0, -1), (-1.5, 0, -2)/2.5) = 0.8:
    # 0.8 * 0.341680 = 0.273344.
    (1.5, 0.8 * ((0.8 - COS45) / (COS30 - COS45)) ** 2),
    # Vertex at eye (8/3, 0, 5): d = sqrt(64/9 + 4) = 10/3, rho = 2 / (10/3) = 0.6 <= cos 45: spot = 0.
    (8.0 / 3.0, 0.0),
])
def test_spot_cone(x: float, expected: float) -> None:
    out = lit(SPOT, spot_vertex(x))
    np.testing.assert_allclose(out["COLOR0"][0], [expected] * 3 + [1.0], atol=2e-6)


def test_spot_with_phi_not_above_theta_has_the_theta_cone_with_a_hard_edge() -> None:
    # Theta = 60 degrees, Phi = 30 degrees: inside Theta's cone (rho = 1) spot = 1; at rho = 0.8 < cos 30 the
    # cone has ended: 0 (no division by cos(Theta/2) - cos(Phi/2) <= 0).
    states = {**SPOT, "LightPhi[0]": math.radians(30)}
    np.testing.assert_allclose(lit(states, spot_vertex(0.0))["COLOR0"][0], [1, 1, 1, 1], atol=1e-6)
    np.testing.assert_allclose(lit(states, spot_vertex(1.5))["COLOR0"][0], [0, 0, 0, 1], atol=1e-6)


# -- specular ------------------------------------------------------------------------------------------------

SPECULAR = {**SPEC, **WHITE_MATERIAL, "LightEnable[0]": True, "LightSpecular[0]": (1.0, 0.5, 0.25, 1.0),
            "SpecularMaterialSource": "MATERIAL", "MaterialSpecular": (1.0, 1.0, 1.0, 1.0),
            "MaterialPower": 2.0}


def test_specular_power() -> None:
    # L = (0, 0, -1); vertex at eye (0, 0, 5): V = normalize(-P) = (0, 0, -1), H = (0, 0, -1).
    # N = (0, 0.6, -0.8): N.L = 0.8 > 0, N.H = 0.8, 0.8^2 = 0.64: COLOR1 = Ms * Ls * 0.64
    # = (0.64, 0.32, 0.16, 0.64).
    out = lit(SPECULAR, {"POSITION0": [0, 0, 0, 1], "NORMAL0": [0, 0.6, -0.8]})
    np.testing.assert_allclose(out["COLOR1"][0], [0.64, 0.32, 0.16, 0.64], atol=1e-6)


def test_power_zero_gives_a_factor_of_one() -> None:
    out = lit({**SPECULAR, "MaterialPower": 0.0}, {"POSITION0": [0, 0, 0, 1], "NORMAL0": [0, 0.6, -0.8]})
    np.testing.assert_allclose(out["COLOR1"][0], [1.0, 0.5, 0.25, 1.0], atol=1e-6)


@pytest.mark.parametrize(("local_viewer", "expected"), [
    # Vertex at world (3, 0, -1) = eye (3, 0, 4). Local viewer: V = normalize(-3, 0, -4) = (-0.6, 0, -0.8),
    # L + V = (-0.6, 0, -1.8), |L + V| = sqrt(3.6) = 1.897367, H = (-0.316228, 0, -0.948683); N = (0, 0, -1):
    # N.H = 0.948683, Power 1.
    (True, 0.948683),
    # Non-local viewer: V = (0, 0, -1), H = (0, 0, -1), N.H = 1.
    (False, 1.0),
])
def test_local_and_non_local_viewer(local_viewer: bool, expected: float) -> None:
    states = {**SPECULAR, "MaterialPower": 1.0, "LocalViewer": local_viewer, "LightSpecular[0]": (1.0,) * 4}
    out = lit(states, {"POSITION0": [3, 0, -1, 1], "NORMAL0": [0, 0, -1]})
    np.testing.assert_allclose(out["COLOR1"][0], [expected] * 4, atol=1e-6)


def test_specular_only_where_n_dot_l_is_positive() -> None:
    # Same vertex, N = (-1, 0, 0): N.L = 0, but N.H = 0.316228 > 0 (local viewer), so without the rule
    # COLOR1 would be 0.316; D3D9 gives 0.
    states = {**SPECULAR, "MaterialPower": 1.0, "LightSpecular[0]": (1.0,) * 4}
    out = lit(states, {"POSITION0": [3, 0, -1, 1], "NORMAL0": [-1, 0, 0]})
    np.testing.assert_allclose(out["COLOR1"][0], [0, 0, 0, 0], atol=1e-6)


def test_specular_enable_false_passes_the_vertex_specular_through_unlit() -> None:
    states = {**SHOW, "ColorArg1[0]": "SPECULAR", "LightEnable[0]": True}
    out = lit(states, {**ORIGIN_FACING_EYE, "COLOR1": [0.25, 0.5, 0.75, 1.0]})
    np.testing.assert_allclose(out["COLOR1"][0], [0.25, 0.5, 0.75, 1.0])


# -- colour sources --------------------------------------------------------------------------------------------

VERTEX_COLOURS = {**ORIGIN_FACING_EYE, "COLOR0": [0.2, 0.4, 0.6, 0.5], "COLOR1": [0.6, 0.4, 0.2, 0.25]}
# No light: COLOR0.rgb = Me (the emissive source), alpha = Md.a.
EMISSIVE = {**SHOW, "DiffuseMaterialSource": "MATERIAL", "MaterialDiffuse": (0.0, 0.0, 0.0, 1.0),
            "MaterialEmissive": (0.1, 0.1, 0.1, 1.0)}


@pytest.mark.parametrize(("states", "rgb"), [
    ({"EmissiveMaterialSource": "COLOR1"}, [0.2, 0.4, 0.6]),   # the vertex diffuse
    ({"EmissiveMaterialSource": "COLOR2"}, [0.6, 0.4, 0.2]),   # the vertex specular
    ({"EmissiveMaterialSource": "MATERIAL"}, [0.1, 0.1, 0.1]),
    ({"EmissiveMaterialSource": "COLOR1", "ColorVertex": False}, [0.1, 0.1, 0.1]),  # ColorVertex FALSE
])
def test_each_colour_source(states: dict[str, object], rgb: list[float]) -> None:
    out = lit({**EMISSIVE, **states}, VERTEX_COLOURS)
    np.testing.assert_allclose(out["COLOR0"][0], [*rgb, 1.0], atol=1e-6)


def test_the_diffuse_source_gives_the_alpha() -> None:
    # DiffuseMaterialSource COLOR1 (the default): Md = the vertex diffuse, alpha 0.5.
    out = lit({**SHOW}, VERTEX_COLOURS)
    np.testing.assert_allclose(out["COLOR0"][0], [0, 0, 0, 0.5])


def test_a_source_the_vertices_lack_reads_the_material() -> None:
    # The host's vertices carry no colours (a vertex format, or the pass's FVF): COLOR1 reads
    # MaterialEmissive, and the program reads no COLOR0 input.
    states = {**EMISSIVE, "EmissiveMaterialSource": "COLOR1"}
    device = DeviceState(vertex_format=frozenset({"POSITION0", "NORMAL0"}))
    effect, p = make_pass(states, vertex=None)
    lower_pass(effect, p, Diagnostics(), device)
    assert p.vertex.input("COLOR0") is None
    np.testing.assert_allclose(run_vertex(p, ORIGIN_FACING_EYE)["COLOR0"][0], [0.1, 0.1, 0.1, 1.0], atol=1e-6)
    _, p2, _ = lower({**states, "FVF": "XYZ | NORMAL"}, vertex=None)
    assert p2.vertex.input("COLOR0") is None


def test_lighting_false_without_vertex_colours_gives_white() -> None:
    _, p, _ = lower({**SHOW, "Lighting": False, "FVF": "XYZ"}, vertex=None)
    assert p.vertex.input("COLOR0") is None
    np.testing.assert_allclose(run_vertex(p, {"POSITION0": [0, 0, 0, 1]})["COLOR0"][0], [1, 1, 1, 1])


# -- normals -----------------------------------------------------------------------------------------------------

def test_normals_are_renormalised_only_with_normalizenormals() -> None:
    # N = (0, 0, -2): unnormalised N.L = 2, so COLOR0 = sat(Md * 2) = 1 for Md = 0.5; normalised N.L = 1: 0.5.
    states = {**SHOW, "LightEnable[0]": True, "DiffuseMaterialSource": "MATERIAL",
              "MaterialDiffuse": (0.5, 0.5, 0.5, 1.0)}
    vertex = {"POSITION0": [0, 0, 0, 1], "NORMAL0": [0, 0, -2]}
    np.testing.assert_allclose(lit(states, vertex)["COLOR0"][0], [1, 1, 1, 1], atol=1e-6)
    np.testing.assert_allclose(lit({**states, "NormalizeNormals": True}, vertex)["COLOR0"][0],
                               [0.5, 0.5, 0.5, 1], atol=1e-6)


def test_a_zero_normal_normalised_is_zero_not_nan() -> None:
    states = {**SHOW, **WHITE_MATERIAL, "LightEnable[0]": True, "NormalizeNormals": True}
    out = lit(states, {"POSITION0": [0, 0, 0, 1], "NORMAL0": [0, 0, 0]})
    np.testing.assert_allclose(out["COLOR0"][0], [0, 0, 0, 1])


def test_a_zero_light_direction_lights_nothing() -> None:
    states = {**SHOW, **WHITE_MATERIAL, "LightEnable[0]": True, "LightDirection[0]": (0.0, 0.0, 0.0)}
    np.testing.assert_allclose(lit(states)["COLOR0"][0], [0, 0, 0, 1])


def test_lights_with_any_index_add_up_and_share_a_program_across_values() -> None:
    # Two default lights (indices 3 and 70000) each give Md * Ld * N.L = 0.25: sum 0.5.
    states = {**SHOW, "DiffuseMaterialSource": "MATERIAL", "MaterialDiffuse": (0.25, 0.25, 0.25, 1.0),
              "LightEnable[3]": True, "LightEnable[70000]": True}
    _, p, _ = lower(states, vertex=None)
    np.testing.assert_allclose(run_vertex(p, ORIGIN_FACING_EYE)["COLOR0"][0], [0.5, 0.5, 0.5, 1], atol=1e-6)
    _, q, _ = lower({**states, "MaterialDiffuse": (0.5, 0.5, 0.5, 1.0)}, vertex=None)
    # The same program text (the GPU back end caches by it), different values.
    assert emit_pass(p).vertex == emit_pass(q).vertex and p.constants != q.constants
