"""The conformance cases of the fixed-function vertex pipeline: an all-pairs design over lighting, colour
sources, material, viewer and normal options, attenuation and spot parameters, fog modes and texgen.

Every value below is a group of pass-state lines. Light positions, cone angles and ranges are chosen so
that across a tile's four vertices (vertex_scene.py) some lights are inside and some outside a cone or a
range, without a vertex sitting on an edge where float rounding could pick the other side.
"""

from __future__ import annotations

from .cases import Case
from .pairwise import all_pairs
from .vertex_scene import PROJECTIONS, texgen_states

PART = "vertex"

LIGHT_TYPES = ("DIRECTIONAL", "POINT", "SPOT")
SOURCES = ("MATERIAL", "COLOR1", "COLOR2")
# (Diffuse, Ambient, Specular, Emissive) material colours, and the power.
MATERIALS = (
    ("float4(0.9, 0.8, 0.7, 0.6)", "float4(0.3, 0.2, 0.1, 1)", "float4(0.8, 0.8, 0.8, 1)", "float4(0, 0, 0, 0)"),
    ("float4(0.5, 0.6, 0.9, 1)", "float4(0.6, 0.6, 0.6, 1)", "float4(0.4, 0.9, 0.3, 1)", "float4(0.1, 0.05, 0.2, 1)"),
    ("float4(1.4, 0.2, 0.6, 0.8)", "float4(0, 0.4, 0.2, 1)", "float4(1, 0.5, 0.2, 1)", "float4(0.2, 0.3, 0, 1)"),
)
POWERS = ("0", "4", "23.5")
# (Attenuation0, Attenuation1, Attenuation2, Range).
ATTENUATIONS = (("1", "0", "0", "100"), ("0.4", "0.6", "0", "100"), ("0.2", "0.3", "0.9", "100"),
                ("0.5", "0.5", "0", "0.9"))
# (Theta, Phi, Falloff) in radians: wide, narrow with a soft edge, a hard edge (Phi = Theta).
SPOTS = (("0.5", "2.2", "1"), ("0.3", "1.4", "2.5"), ("1.2", "1.2", "1"))
FOG = ("NONE", "VERTEX LINEAR", "VERTEX EXP", "VERTEX EXP2", "TABLE LINEAR", "TABLE EXP", "TABLE EXP2")
TEXGEN = ("PASSTHRU", "CAMERASPACENORMAL", "CAMERASPACEPOSITION", "CAMERASPACEREFLECTIONVECTOR", "SPHEREMAP")
BOOLS = ("TRUE", "FALSE")
AMBIENTS = ("0xff202020", "0xff4a3015")

# Where each light sits (world = eye space here; a tile spans x, y in +-0.5 at z 0.3 to 0.7): light 0 in
# front of the tile, light 5 off to one side.
LIGHT_PLACES = {0: ("float3(0.1, -0.05, 0)", "float3(0.05, 0.03, 1)"),
                5: ("float3(-0.6, 0.45, 0.1)", "float3(0.5, -0.4, 1)")}
LIGHT_COLORS = {0: ("float4(0.9, 0.85, 0.7, 1)", "float4(0.6, 0.6, 0.5, 1)", "float4(0.15, 0.1, 0.05, 1)"),
                5: ("float4(0.3, 0.5, 0.9, 1)", "float4(0.7, 0.3, 0.2, 1)", "float4(0.05, 0.1, 0.2, 1)")}


def light_states(n: int, kind: str, attenuation: tuple[str, ...], spot: tuple[str, ...]) -> list[str]:
    """Light n of `kind`, with its place, colours, attenuation and cone."""
    position, direction = LIGHT_PLACES[n]
    diffuse, specular, ambient = LIGHT_COLORS[n]
    lines = [f"LightEnable[{n}] = TRUE;", f"LightType[{n}] = {kind};", f"LightDiffuse[{n}] = {diffuse};",
             f"LightSpecular[{n}] = {specular};", f"LightAmbient[{n}] = {ambient};",
             f"LightDirection[{n}] = {direction};"]
    if kind != "DIRECTIONAL":
        a0, a1, a2, rng = attenuation
        lines += [f"LightPosition[{n}] = {position};", f"LightAttenuation0[{n}] = {a0};",
                  f"LightAttenuation1[{n}] = {a1};", f"LightAttenuation2[{n}] = {a2};", f"LightRange[{n}] = {rng};"]
    if kind == "SPOT":
        theta, phi, falloff = spot
        lines += [f"LightTheta[{n}] = {theta};", f"LightPhi[{n}] = {phi};", f"LightFalloff[{n}] = {falloff};"]
    return lines


def fog_states(fog: str, range_fog: str) -> list[str]:
    if fog == "NONE":
        return []
    where, mode = fog.split()
    lines = ["FogEnable = TRUE;", "FogStart = 0.2;", "FogEnd = 0.95;", "FogDensity = 1.3;",
             f"RangeFogEnable = {range_fog};"]
    return lines + ([f"FogTableMode = {mode};"] if where == "TABLE" else [f"FogVertexMode = {mode};"])


DESIGNS = 6  # independent all-pairs designs (seeds): each meets every pair, together they meet more


def vertex_cases(designs: int = DESIGNS) -> list[Case]:
    """`designs` all-pairs designs, each with a seed of its own: in each, every pair of values of any two
    parameters meets in some case."""
    return [case for seed in range(designs) for case in design_cases(seed)]


def design_cases(seed: int) -> list[Case]:
    """One all-pairs design: every pair of values of any two parameters meets in some case."""
    parameters = [LIGHT_TYPES, ("OFF", *LIGHT_TYPES), SOURCES, SOURCES, SOURCES, SOURCES, BOOLS,
                  range(len(MATERIALS)), POWERS, BOOLS, BOOLS, BOOLS, ATTENUATIONS, SPOTS, FOG, BOOLS, TEXGEN,
                  AMBIENTS, ("TRUE", "TRUE", "TRUE", "FALSE"), tuple(PROJECTIONS)]
    cases = []
    for i, row in enumerate(all_pairs(parameters, seed=seed)):
        (type0, type5, diffuse_src, ambient_src, specular_src, emissive_src, color_vertex, material, power,
         local_viewer, normalize, specular, attenuation, spot, fog, range_fog, texgen, ambient, lighting,
         projection) = row
        md, ma, ms, me = MATERIALS[material]
        states = [f"Lighting = {lighting};", f"Ambient = {ambient};", f"ColorVertex = {color_vertex};",
                  f"DiffuseMaterialSource = {diffuse_src};", f"AmbientMaterialSource = {ambient_src};",
                  f"SpecularMaterialSource = {specular_src};", f"EmissiveMaterialSource = {emissive_src};",
                  f"MaterialDiffuse = {md};", f"MaterialAmbient = {ma};", f"MaterialSpecular = {ms};",
                  f"MaterialEmissive = {me};", f"MaterialPower = {power};", f"LocalViewer = {local_viewer};",
                  f"NormalizeNormals = {normalize};", f"SpecularEnable = {specular};"]
        states += light_states(0, type0, attenuation, spot)
        if type5 != "OFF":
            states += light_states(5, type5, attenuation, spot)
        states += fog_states(fog, range_fog)
        states += texgen_states(texgen)
        name = f"vertex-{seed}-{i:03d}-{type0.lower()}{'' if type5 == 'OFF' else '+' + type5.lower()}"
        cases.append(Case(name, f"vertex: {type0} light (pairwise)", tuple(states), part=PART,
                          projection=projection))
    return cases
