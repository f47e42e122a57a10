"""The four classic effects of issue 4 (water, dot3, fog, glow) against values worked by hand.

Every render here is the interpreter's, on the screen quad (identity matrices, so clip space is view space
and world space: corners (+-1, +-1) at z = 0.1, normal (0, 0, -1), tangent (1, 0, 0), binormal (0, -1, 0),
eye at the origin). Texture images are replaced by small constant or two-colour PNGs so that a stage's
texel is known exactly. Pixel column i of a W-wide render sits at clip x = 2i/W - 1 (D3D9 pixel centres);
row j at clip y = 1 - 2j/H.

Numbers used by several tests, from the corner (1, 1, 0.1) (all four corners agree up to sign):
|P| = sqrt(2.01) = 1.4177447, so the unit vector from the eye is E = (0.7053456, 0.7053456, 0.0705346) and
N.V = 0.1 / 1.4177447 = 0.0705346 (a grazing view at every corner).
"""

from __future__ import annotations

import numpy as np
import pytest

from ffpipe import api
from ffpipe.imageio import save_png
from ffpipe.load import load
from ffpipe.resources import effects_dir

SIZE = 64


@pytest.fixture(scope="module")
def pngs(tmp_path_factory):
    """Texture images by name: constant 1x1 colours, and a 64x64 image red on the left, green on the right."""
    folder = tmp_path_factory.mktemp("issue4_textures")

    def write(name, image):
        return str(save_png(np.asarray(image, dtype=np.uint8), folder / f"{name}.png"))

    def flat(*rgba):
        return np.array([[rgba]], dtype=np.uint8)

    halves = np.zeros((64, 64, 4), dtype=np.uint8)
    halves[..., 3] = 255
    halves[:, :32, 0] = 255
    halves[:, 32:, 1] = 255
    return {
        "flat_bump": write("flat_bump", flat(128, 128, 255, 255)),
        "bump_du1": write("bump_du1", flat(255, 128, 255, 255)),
        "bump_lum": write("bump_lum", flat(128, 128, 102, 255)),
        "halves": write("halves", halves),
        "red": write("red", flat(255, 0, 0, 255)),
        "flat_normal": write("flat_normal", flat(128, 128, 255, 255)),
        "normal_to_u": write("normal_to_u", flat(204, 128, 230, 255)),
        "normal_to_v": write("normal_to_v", flat(128, 204, 230, 255)),
        "base": write("base", flat(200, 100, 50, 255)),
        "tiles": write("tiles", flat(201, 100, 51, 255)),
        "stone": write("stone", flat(60, 30, 10, 255)),
    }


def effect(name):
    return load(effects_dir() / name)


def render(fx, technique, sets=None, textures=None, pass_name=None, mesh="quad", size=SIZE):
    options = api.RenderOptions(technique=technique, pass_name=pass_name, mesh=mesh, size=(size, size),
                                sets=sets or {}, textures=textures or {})
    return api.render(fx, options, "interp").astype(int)


def assert_region(image, rgba, rows=slice(8, 56), cols=slice(8, 56), tol=1):
    region = image[rows, cols].reshape(-1, image.shape[-1])
    want = np.array(rgba)
    assert np.all(np.abs(region[:, :len(want)] - want) <= tol), np.unique(region, axis=0)[:5]


# -- water.fx ----------------------------------------------------------------------------------------------
#
# TEXCOORD1 (the sphere-map lookup) on the quad: N = (0, 0, -1), so R = reflect(E, N) = (Ex, Ey, -Ez) and
# m = 2 sqrt(Ex^2 + Ey^2 + (1 + Ez)^2) = 2 sqrt(0.9950248 + 1.1460443) = 2.9264786, u = 0.5 + Ex/m =
# 0.5 + 0.2410221 at x = +1: affine over the quad, u = 0.5 + 0.2410221 x. With the `halves` sky (texel
# columns 0..31 red, 32..63 green, bilinear), red and green mix 50/50 at u = 0.5, i.e. column 32.

@pytest.fixture(scope="module")
def water():
    return effect("water.fx")


def first_green_column(image, row=SIZE // 2):
    r, g = image[row, :, 0], image[row, :, 1]
    return int(np.argmax(g > r))


@pytest.mark.parametrize("technique", ["BumpEnvMap", "BumpEnvMapLuminance"])
def test_water_flat_ripples_leave_the_reflection_lookup_unperturbed(water, pngs, technique):
    # du = dv = 0 (R = G = 128): stage 1 samples the sky at TEXCOORD1 itself. FresnelBias = 1 makes the
    # DIFFUSE alpha 1, so BLENDDIFFUSEALPHA gives the texel; LumScale 0, LumOffset 1 make the luminance 1.
    image = render(water, technique, sets={"FresnelBias": "1", "LumScale": "0", "LumOffset": "1"},
                   textures={"RippleMap": pngs["flat_bump"], "SkyMap": pngs["halves"]})
    # Column 32: u = 0.5 exactly, texel coordinate 31.5, half of each -> 127.5 and 127.5 (either way by
    # float rounding); column 31: u = 0.4924682, 31.018 -> red 250, column 33: green 250.
    assert abs(image[32, 32, 0] - 127.5) <= 1 and abs(image[32, 32, 1] - 127.5) <= 1
    assert first_green_column(image) in (32, 33)
    assert abs(image[32, 31, 0] - 250) <= 1 and abs(image[32, 33, 1] - 250) <= 1
    # Column 30: u = 0.5 - 0.2410221 * 0.0625 = 0.4849361, texel coordinate 30.536 -> columns 30/31, red.
    assert_region(image, (255, 0, 0, 255), rows=slice(0, SIZE), cols=slice(0, 31))
    assert_region(image, (0, 255, 0, 255), rows=slice(0, SIZE), cols=slice(34, SIZE))


def test_water_du_shifts_the_reflection_lookup_by_bumpenvmat00(water, pngs):
    # R = 255: du = (255 - 128)/127 = 1, dv = 0. u' = u + M00 * du = u + BumpScale = u + 0.1, so the 50/50
    # point moves to 0.2410221 x = -0.1: x = -0.414900, column 32 * (1 - 0.4149) = 18.72.
    # Column 18 (x = -0.4375): u' = 0.5 - 0.105447 + 0.1 = 0.494553 -> texel coordinate 31.151, mostly red.
    # Column 19 (x = -0.40625): u' = 0.502086 -> 31.634, mostly green.
    image = render(water, "BumpEnvMap", sets={"FresnelBias": "1", "BumpScale": "0.1"},
                   textures={"RippleMap": pngs["bump_du1"], "SkyMap": pngs["halves"]})
    assert first_green_column(image) == 19
    assert_region(image, (255, 0, 0, 255), rows=slice(0, SIZE), cols=slice(0, 17))
    assert_region(image, (0, 255, 0, 255), rows=slice(0, SIZE), cols=slice(21, SIZE))


def test_water_luminance_scales_the_reflection(water, pngs):
    # B = 102: L = 0.4; sat(0.4 * LumScale + LumOffset) = sat(0.4 + 0.2) = 0.6 of the red texel, RGBA (the
    # whole texel is scaled, as Wine does; stage 1's alpha is SELECTARG1(TEXTURE)): (153, 0, 0, 153).
    textures = {"RippleMap": pngs["bump_lum"], "SkyMap": pngs["red"]}
    image = render(water, "BumpEnvMapLuminance", sets={"FresnelBias": "1", "LumScale": "1", "LumOffset": "0.2"},
                   textures=textures)
    assert_region(image, (153, 0, 0, 153))
    # 0.4 * 1 + 0.9 = 1.3 saturates to 1: the full texel.
    image = render(water, "BumpEnvMapLuminance", sets={"FresnelBias": "1", "LumScale": "1", "LumOffset": "0.9"},
                   textures=textures)
    assert_region(image, (255, 0, 0, 255))
    # The plain technique ignores the luminance.
    image = render(water, "BumpEnvMap", sets={"FresnelBias": "1"}, textures=textures)
    assert_region(image, (255, 0, 0, 255))


def test_water_low_fresnel_lets_the_deep_water_colour_through(water, pngs):
    # FresnelBias = 0: alpha = (1 - N.V)^3 with N.V = -E.N = 0.0705346: 0.9294654^3 = 0.802955 at every
    # corner. BLENDDIFFUSEALPHA: texel * a + DeepWater * (1 - a), DeepWater = (0.02, 0.16, 0.22):
    # r = 0.802955 + 0.02 * 0.197045 = 0.806896 -> 205.76 -> 206; g = 0.16 * 0.197045 = 0.031527 -> 8.04 -> 8;
    # b = 0.22 * 0.197045 = 0.043350 -> 11.05 -> 11; alpha = the sky texel's, 255.
    image = render(water, "BumpEnvMap", sets={"FresnelBias": "0"},
                   textures={"RippleMap": pngs["flat_bump"], "SkyMap": pngs["red"]})
    assert_region(image, (206, 8, 11, 255))


def test_water_ripple_texture_is_biased_around_128(water):
    from ffpipe.scene.textures import bake_texture

    texels = bake_texture(water.textures["RippleMap"]).levels[0].astype(float)
    # The slopes of a periodic height field average to zero over the tile, and so does the height:
    # R and G (128 + 127 * slope) and B (255 * (0.5 + 0.5 * h)) average 128 within rounding.
    means = texels.reshape(-1, 4).mean(axis=0)
    assert np.all(np.abs(means[:3] - np.array([128.0, 128.0, 127.5])) < 0.6), means
    # ...yet the ripples are there: the slopes reach at least half of their range.
    assert texels[..., 0].max() - texels[..., 0].min() > 127
    assert texels[..., 1].max() - texels[..., 1].min() > 127


# -- dot3.fx -----------------------------------------------------------------------------------------------
#
# The quad's tangent frame is T = (1, 0, 0), B = (0, -1, 0), N = (0, 0, -1); COLOR0 = 0.5 + 0.5 * L_t with
# L_t = (L.T, L.B, L.N). DOTPRODUCT3: d = sat(4 * sum((n - 0.5) * (c - 0.5))) with n the texel / 255.

@pytest.fixture(scope="module")
def dot3():
    return effect("dot3.fx")


def test_dot3_flat_normal_facing_the_light_is_fully_lit(dot3, pngs):
    # L = (0, 0, -1): L_t = (0, 0, 1), COLOR0 = (0.5, 0.5, 1). Texel (128, 128, 255):
    # d = 4 * (0.00196 * 0 + 0.00196 * 0 + 0.5 * 0.5) = 1 -> the base colour unchanged.
    textures = {"NormalMap": pngs["flat_normal"], "BaseMap": pngs["base"]}
    image = render(dot3, "Dot3Bump", sets={"LightDir": "0,0,-1"}, textures=textures)
    assert_region(image, (200, 100, 50, 255))
    image = render(dot3, "Dot3LightOnly", sets={"LightDir": "0,0,-1"}, textures=textures)
    assert_region(image, (255, 255, 255, 255))  # DOTPRODUCT3 writes d to alpha too


def test_dot3_light_at_60_degrees_gives_about_half(dot3, pngs):
    # L = (0.8660254, 0, -0.5): L_t = (0.8660254, 0, 0.5), COLOR0 = (0.9330127, 0.5, 0.75).
    # d = 4 * ((128/255 - 0.5) * 0.4330127 + 0.5 * 0.25) = 4 * (0.000849 + 0.125) = 0.503396 -> 128.4 -> 128.
    # Times the base (200, 100, 50)/255: 0.394820 -> 100.7 -> 101; 0.197410 -> 50.3 -> 50; 0.098705 -> 25.2 -> 25.
    textures = {"NormalMap": pngs["flat_normal"], "BaseMap": pngs["base"]}
    sets = {"LightDir": "0.8660254,0,-0.5"}
    assert_region(render(dot3, "Dot3LightOnly", sets=sets, textures=textures), (128, 128, 128, 128))
    assert_region(render(dot3, "Dot3Bump", sets=sets, textures=textures), (101, 50, 25, 255))


@pytest.mark.parametrize("texture, toward, away", [
    ("normal_to_u", "0.8660254,0,-0.5", "-0.8660254,0,-0.5"),   # +u is world +x (TANGENT)
    ("normal_to_v", "0,-0.8660254,-0.5", "0,0.8660254,-0.5"),   # +v is world -y (BINORMAL)
])
def test_dot3_tilted_normal_catches_the_light_on_its_side_only(dot3, pngs, texture, toward, away):
    # Texel (204, 128, 230) (or G/R swapped): n - 0.5 = (0.3, 0.00196, 0.401961), tilted towards +u (+v).
    # Light 60 degrees towards +u: COLOR0 - 0.5 = (0.4330127, 0, 0.25):
    #   d = 4 * (0.3 * 0.4330127 + 0.401961 * 0.25) = 4 * (0.129904 + 0.100490) = 0.921576 -> 235.0 -> 235.
    # Light 60 degrees towards -u: d = 4 * (-0.129904 + 0.100490) < 0 -> 0.
    # Light straight on (the head-on case is flatter): d = 4 * 0.401961 * 0.5 = 0.803922 -> 205.
    textures = {"NormalMap": pngs[texture]}
    assert_region(render(dot3, "Dot3LightOnly", sets={"LightDir": toward}, textures=textures), (235,) * 4)
    assert_region(render(dot3, "Dot3LightOnly", sets={"LightDir": away}, textures=textures), (0,) * 4)
    assert_region(render(dot3, "Dot3LightOnly", sets={"LightDir": "0,0,-1"}, textures=textures), (205,) * 4)


def test_dot3_ambient_technique_adds_the_texture_factor_before_the_base(dot3, pngs):
    # L = (1, 0, 0): L_t = (1, 0, 0), COLOR0 = (1, 0.5, 0.5): d = 4 * 0.00196 * 0.5 = 0.003922 (1 LSB).
    # sat(d + Ambient) * base: (0.203922 * 200, 0.403922 * 100, 0.603922 * 50) / 255
    # = (0.159938, 0.158401, 0.118416) -> (40.8, 40.4, 30.2) -> (41, 40, 30); alpha = the base's, 255.
    image = render(dot3, "Dot3BumpAmbient", sets={"LightDir": "1,0,0", "Ambient": "0.2,0.4,0.6,1"},
                   textures={"NormalMap": pngs["flat_normal"], "BaseMap": pngs["base"]})
    assert_region(image, (41, 40, 30, 255))
    # Without the ambient stage the same light leaves the base nearly black: 0.003922 * 200 = 0.78 LSB.
    image = render(dot3, "Dot3Bump", sets={"LightDir": "1,0,0"},
                   textures={"NormalMap": pngs["flat_normal"], "BaseMap": pngs["base"]})
    assert_region(image, (1, 0, 0, 255))


def test_dot3_normal_map_is_flat_on_the_brick_faces(dot3):
    from ffpipe.scene.textures import bake_texture

    texels = bake_texture(dot3.textures["NormalMap"]).levels[0].astype(int)
    # Texel (8, 8): uv = (8.5/128, 8.5/128) = 0.0664, brick (0.266, 0.531) in row 0: inside a face, far from
    # the grooves, so only the gentle unevenness tilts it (|grad| <= 0.06 * sqrt(2) = 0.085):
    # n.z >= 1/sqrt(1 + 0.0072) = 0.9964 -> B >= 0.5 + 0.5 * 0.9964 = 0.9982 -> 254.5.
    r, g, b, a = texels[8, 8]
    assert b >= 254 and abs(r - 128) <= 11 and abs(g - 128) <= 11 and a == 255
    # Texel (row 8, column 1): u = 1.5/128, brick x = 0.046875, inside the left groove's slope:
    # x0 = 0.046875/0.12 = 0.390625, g = x0^2 (3 - 2 x0) = 0.338554, dg = 6 x0 (1 - x0)/0.12 = 11.9019;
    # grad.x = 0.018 * 11.9019 * 4 + 0.06 cos(0.589049 + sin(1.251729)) = 0.856937 + 0.001933 = 0.858870,
    # grad.y = 0.06 cos(5.006916 + 2 sin(0.294524)) = 0.046049; n = (-0.858870, -0.046049, 1)/1.319007
    # = (-0.651148, -0.034912, 0.758146) -> 0.5 + 0.5 n = (0.174426, 0.482544, 0.879073) -> (44, 123, 224):
    # the face rises with u there, so its normal leans towards -u.
    assert np.all(np.abs(texels[8, 1] - np.array([44, 123, 224, 255])) <= 1), texels[8, 1]
    # Every texel is a unit normal facing out of the surface: |2 * texel/255 - 1| = 1 within 8-bit rounding.
    n = texels[..., :3] / 255.0 * 2.0 - 1.0
    assert np.all(np.abs(np.linalg.norm(n, axis=-1) - 1.0) < 0.02)
    assert n[..., 2].min() > 0.3


# -- fog.fx ------------------------------------------------------------------------------------------------
#
# On the quad the depth the fog uses is view z minus the origin's: 0.1 - 0 = 0.1 everywhere. With
# LightDir = (0, 0, -1), N.L = 1 and DIFFUSE = Material = (1, 1, 1): the stage result is the texel.
# FogTint = (0.2, 0.4, 0.6) = (51, 102, 153) in bytes.

@pytest.fixture(scope="module")
def fog():
    return effect("fog.fx")


FOG = {"LightDir": "0,0,-1", "FogTint": "0.2,0.4,0.6,1", "SpecColor": "0,0,0,1"}


@pytest.mark.parametrize("technique", ["LinearFog", "LinearFogSpecular", "LayeredFog"])
def test_fog_factor_zero_at_the_far_plane_gives_the_fog_colour(fog, pngs, technique):
    # FogEnd = 0.1 = the depth: f = (0.1 - 0.1) / (0.1 + 0.9) = 0: rgb = FogColor; alpha stays the texel's.
    # Even a strong specular (added before the fog) disappears.
    sets = {**FOG, "FogEnd": "0.1", "SpecColor": "1,1,1,1", "SpecPower": "1"}
    image = render(fog, technique, sets=sets, textures={"TileMap": pngs["tiles"]})
    assert_region(image, (51, 102, 153, 255), rows=slice(0, SIZE), cols=slice(0, SIZE), tol=0)


def test_fog_factor_one_leaves_the_lit_texture(fog, pngs):
    # FogStart = 1 > depth: f = sat((100 - 0.1) / 99) = 1: no fog, the texel (201, 100, 51).
    image = render(fog, "LinearFog", sets={**FOG, "FogStart": "1", "FogEnd": "100"},
                   textures={"TileMap": pngs["tiles"]})
    assert_region(image, (201, 100, 51, 255), rows=slice(0, SIZE), cols=slice(0, SIZE))


def test_fog_halfway_blends_texel_and_fog_colour_evenly(fog, pngs):
    # f = (1.1 - 0.1) / (1.1 + 0.9) = 0.5: (201 + 51, 100 + 102, 51 + 153) / 2 = (126, 101, 102).
    image = render(fog, "LinearFog", sets={**FOG, "FogStart": "-0.9", "FogEnd": "1.1"},
                   textures={"TileMap": pngs["tiles"]})
    assert_region(image, (126, 101, 102, 255), rows=slice(0, SIZE), cols=slice(0, SIZE))


def test_fog_specular_is_added_after_the_stages(fog, pngs):
    # No fog (f = 1). SpecPower 1: H = normalize(L + V), L = (0, 0, -1), V = -E at a corner:
    # L + V = (-0.7053456, -0.7053456, -1.0705346), |L + V| = 1.4632393, N.H = 1.0705346 / 1.4632393 = 0.731622
    # (the same at all four corners). SpecColor (0.2, 0.1, 0): COLOR1 = (0.146324, 0.073162, 0).
    # Texel (201, 100, 51)/255 + COLOR1 = (0.934560, 0.465318, 0.2) -> (238.3, 118.7, 51) -> (238, 119, 51).
    sets = {**FOG, "FogStart": "1", "FogEnd": "100", "SpecPower": "1", "SpecColor": "0.2,0.1,0,1"}
    textures = {"TileMap": pngs["tiles"]}
    assert_region(render(fog, "LinearFogSpecular", sets=sets, textures=textures), (238, 119, 51, 255))
    # LinearFog has SpecularEnable off: COLOR1 is ignored.
    assert_region(render(fog, "LinearFog", sets=sets, textures=textures), (201, 100, 51, 255))


def test_layered_fog_thickens_towards_the_bottom_of_the_quad(fog, pngs):
    # MistBottom = -1, MistTop = 1: f = (y + 1) / 2 per vertex (1 at the top corners, 0 at the bottom),
    # linear down the screen, times the depth fog's 1. Row j sits at y = 1 - 2j/64: f = 1 - j/64.
    # Row 0: f = 1, the texel. Row 32: f = 0.5, (126, 101, 102) as above.
    sets = {**FOG, "FogStart": "1", "FogEnd": "100", "MistBottom": "-1", "MistTop": "1"}
    image = render(fog, "LayeredFog", sets=sets, textures={"TileMap": pngs["tiles"]})
    assert_region(image, (201, 100, 51, 255), rows=slice(0, 1), cols=slice(0, SIZE))
    assert_region(image, (126, 101, 102, 255), rows=slice(32, 33), cols=slice(0, SIZE))
    # Red falls from 201 towards 51 (and blue rises) row by row.
    red, blue = image[:, 32, 0], image[:, 32, 2]
    assert np.all(np.diff(red) <= 0) and np.all(np.diff(blue) >= 0)
    assert red[-1] < 56 and blue[-1] > 148  # row 63: f = 1/64 -> 51 + 150/64 = 53.3; 153 - 102/64 = 151.4


# -- glow.fx -----------------------------------------------------------------------------------------------
#
# Base pass on the quad with LightDir = (0, 0, -1): lit = 1, so it shows the texel (60, 30, 10). Glow pass:
# GlowStrength = GlowPower = 1 make the rim 1 - N.V = 1 - 0.0705346 = 0.9294654 at every corner.

@pytest.fixture(scope="module")
def glow():
    return effect("glow.fx")


GLOW = {"LightDir": "0,0,-1", "GlowStrength": "1", "GlowPower": "1"}


def test_glow_pass_adds_its_colour_on_top_of_the_base(glow, pngs):
    # GlowColor (0.8, 0.4, 0.2) * 0.9294654 = (0.743572, 0.371786, 0.185893).
    # Alone (on the opaque black clear): (189.6, 94.8, 47.4) -> (190, 95, 47); alpha 255 + 1 -> 255.
    # Over the base: (60/255 + 0.743572, 30/255 + 0.371786, 10/255 + 0.185893)
    # = (0.978866, 0.489433, 0.225109) -> (249.6, 124.8, 57.4) -> (250, 125, 57).
    sets = {**GLOW, "GlowColor": "0.8,0.4,0.2,1"}
    textures = {"StoneMap": pngs["stone"]}
    base = render(glow, "RimGlow", sets=sets, textures=textures, pass_name="Base")
    shell = render(glow, "RimGlow", sets=sets, textures=textures, pass_name="Glow")
    both = render(glow, "RimGlow", sets=sets, textures=textures)
    assert_region(base, (60, 30, 10, 255))
    assert_region(shell, (190, 95, 47, 255))
    assert_region(both, (250, 125, 57, 255))
    # Everywhere both passes draw, the frame is sat(pass 0 + pass 1) (each rounding once: within 1 LSB).
    assert np.all(np.abs(both - np.minimum(base + shell, 255)) <= 1)


def test_glow_additive_blend_saturates(glow, pngs):
    # GlowColor white: 0.9294654 -> 237 alone; with the base: (1.165, 1.047, 0.968681) -> (255, 255, 247).
    image = render(glow, "RimGlow", sets={**GLOW, "GlowColor": "1,1,1,1"}, textures={"StoneMap": pngs["stone"]})
    assert_region(image, (255, 255, 247, 255))


def test_glow_shell_behind_the_surface_fails_the_depth_test(glow, pngs):
    # RimThickness = -0.03 moves the shell to z = 0.13, behind pass 0's depth 0.1: ZFunc LESSEQUAL rejects
    # every glow pixel and the frame is the base alone.
    sets = {**GLOW, "GlowColor": "1,1,1,1", "RimThickness": "-0.03"}
    image = render(glow, "RimGlow", sets=sets, textures={"StoneMap": pngs["stone"]})
    assert_region(image, (60, 30, 10, 255), rows=slice(0, SIZE), cols=slice(0, SIZE), tol=0)


def test_halo_pass_draws_back_faces_only(glow, pngs):
    # CullMode = CW culls the quad's front faces (clockwise on the screen): the halo adds nothing there.
    image = render(glow, "Halo", sets={**GLOW, "GlowColor": "1,1,1,1"}, textures={"StoneMap": pngs["stone"]})
    assert_region(image, (60, 30, 10, 255), rows=slice(0, SIZE), cols=slice(0, SIZE), tol=0)


def test_halo_rings_the_sphere_outside_its_silhouette(glow, pngs):
    # On the sphere the back of the thicker shell shows only where the object does not cover it: base and
    # halo agree inside the silhouette, and a blue ring (GlowColor's b = 1 is the largest) lies just outside.
    textures = {"StoneMap": pngs["stone"]}
    base = render(glow, "Halo", textures=textures, pass_name="Base", mesh="sphere", size=48)
    full = render(glow, "Halo", textures=textures, mesh="sphere", size=48)
    covered = base[..., :3].sum(axis=-1) > 0
    inner = covered & np.roll(covered, 2, 0) & np.roll(covered, -2, 0) & np.roll(covered, 2, 1) \
        & np.roll(covered, -2, 1)
    assert np.array_equal(full[inner], base[inner])
    ring = ~covered & (full[..., 2] > 40)
    assert ring.sum() > 50
    # The ring hugs the silhouette: every ring pixel is within 4 pixels of a covered one.
    near = np.zeros_like(covered)
    for dy in range(-4, 5):
        for dx in range(-4, 5):
            near |= np.roll(np.roll(covered, dy, 0), dx, 1)
    assert np.all(near[ring])
