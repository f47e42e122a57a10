"""The meshes a frame can draw: a screen quad, a UV sphere, a torus, or a mesh file; and the camera for each.

Winding: Direct3D's default CullMode = CCW culls triangles that run counter-clockwise on the screen, so
every front face here runs clockwise as seen from outside. In world coordinates that means the
component-wise cross product (b - a) x (c - a) points out of the surface (toward a viewer outside);
`_orient_outward` enforces it against the analytic normals, and tests/scene checks it on the screen.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..frame import Geometry
from .camera import SceneMatrices, framing_camera, rotation_x
from .mesh_files import load_mesh_file

BUILTIN_MESHES = ("quad", "sphere", "torus")

SPHERE_SLICES, SPHERE_STACKS = 64, 32
TORUS_MAJOR, TORUS_MINOR = 1.0, 0.4
TORUS_RINGS, TORUS_SIDES = 128, 80  # 2 * 128 * 80 = 20480 triangles
QUAD_Z = 0.1
# Tilt that shows the torus hole and its inner wall: +y turns toward the camera (at -z) by 60 degrees.
TORUS_TILT = math.radians(-60.0)


def _white(n: int) -> np.ndarray:
    return np.ones((n, 4), dtype=np.float32)


def _with_w(p: np.ndarray) -> np.ndarray:
    return np.concatenate([p, np.ones((len(p), 1))], axis=1).astype(np.float32)


def make_quad() -> Geometry:
    """Two clockwise triangles covering clip space at z = 0.1, w = 1; TEXCOORD0 (0,0) at the top-left of
    the screen (clip (-1, +1), as D3D clip y points up) and (1,1) at the bottom-right."""
    xy = np.array([[-1, 1], [1, 1], [1, -1], [-1, -1]], dtype=np.float32)  # TL, TR, BR, BL
    uv = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float32)
    pos = np.concatenate([xy, np.full((4, 1), QUAD_Z), np.ones((4, 1))], axis=1).astype(np.float32)
    attrs = {
        "POSITION0": pos,
        "NORMAL0": np.tile(np.float32([0, 0, -1]), (4, 1)),
        "TEXCOORD0": uv,
        "COLOR0": _white(4),
        "TANGENT0": np.tile(np.float32([1, 0, 0]), (4, 1)),    # +u runs along +x
        "BINORMAL0": np.tile(np.float32([0, -1, 0]), (4, 1)),  # +v runs down the screen
    }
    return Geometry(attrs, np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int32))


def _grid_indices(cols: int, rows: int) -> np.ndarray:
    """Two triangles per cell of a (rows+1) x (cols+1) vertex grid (vertex (r, c) at r*(cols+1)+c)."""
    r, c = np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij")
    a = (r * (cols + 1) + c).ravel()
    b, d = a + 1, a + cols + 1
    e = d + 1
    return np.concatenate([np.stack([a, b, e], 1), np.stack([a, e, d], 1)]).astype(np.int32)


def _orient_outward(indices: np.ndarray, pos: np.ndarray, normals: np.ndarray) -> np.ndarray:
    """Reverse every triangle whose (b-a) x (c-a) disagrees with its vertices' normals (so fronts are
    clockwise on the D3D screen); zero-area triangles are dropped."""
    a, b, c = (pos[indices[:, k]] for k in range(3))
    geo = np.cross(b - a, c - a)
    area = np.linalg.norm(geo, axis=1)
    keep = area > 1e-12 * max(1.0, float(area.max()))
    facing = np.einsum("ij,ij->i", geo, normals[indices].sum(axis=1))
    out = indices.copy()
    flip = facing < 0
    out[flip] = out[flip][:, [0, 2, 1]]
    return out[keep]


def make_sphere(slices: int = SPHERE_SLICES, stacks: int = SPHERE_STACKS) -> Geometry:
    """A smooth UV sphere of radius 1: u runs around (0.5 faces the camera at -z, increasing to the right),
    v from 0 at the north pole (+y) to 1 at the south pole, so an image maps upright."""
    u = np.linspace(0.0, 1.0, slices + 1)
    v = np.linspace(0.0, 1.0, stacks + 1)
    vv, uu = np.meshgrid(v, u, indexing="ij")
    phi, theta = 2 * np.pi * (uu - 0.5), np.pi * vv
    n = np.stack([np.sin(theta) * np.sin(phi), np.cos(theta), -np.sin(theta) * np.cos(phi)], -1)
    # Unit dP/du and dP/dv.
    tangent = np.stack([np.cos(phi), np.zeros_like(phi), np.sin(phi)], -1)
    binormal = np.stack([np.cos(theta) * np.sin(phi), -np.sin(theta), -np.cos(theta) * np.cos(phi)], -1)
    n, tangent, binormal = (x.reshape(-1, 3) for x in (n, tangent, binormal))
    indices = _orient_outward(_grid_indices(slices, stacks), n, n)
    return _geometry(n, n, np.stack([uu, vv], -1).reshape(-1, 2), tangent, binormal, indices)


def make_torus(rings: int = TORUS_RINGS, sides: int = TORUS_SIDES,
               major: float = TORUS_MAJOR, minor: float = TORUS_MINOR) -> Geometry:
    """A smooth torus around the y axis: u around the ring (0.5 nearest the camera), v around the tube
    (0 on the outer equator, then over the top)."""
    u = np.linspace(0.0, 1.0, rings + 1)
    v = np.linspace(0.0, 1.0, sides + 1)
    vv, uu = np.meshgrid(v, u, indexing="ij")
    phi, psi = 2 * np.pi * (uu - 0.5), 2 * np.pi * vv
    radial = np.stack([np.sin(phi), np.zeros_like(phi), -np.cos(phi)], -1)
    up = np.array([0.0, 1.0, 0.0])
    n = np.cos(psi)[..., None] * radial + np.sin(psi)[..., None] * up
    pos = major * radial + minor * n
    tangent = np.stack([np.cos(phi), np.zeros_like(phi), np.sin(phi)], -1)
    binormal = -np.sin(psi)[..., None] * radial + np.cos(psi)[..., None] * up
    pos, n, tangent, binormal = (x.reshape(-1, 3) for x in (pos, n, tangent, binormal))
    indices = _orient_outward(_grid_indices(rings, sides), pos, n)
    return _geometry(pos, n, np.stack([uu, vv], -1).reshape(-1, 2), tangent, binormal, indices)


def _geometry(pos, normal, uv, tangent, binormal, indices) -> Geometry:
    attrs = {
        "POSITION0": _with_w(pos),
        "NORMAL0": normal.astype(np.float32),
        "TEXCOORD0": uv.astype(np.float32),
        "COLOR0": _white(len(pos)),
        "TANGENT0": tangent.astype(np.float32),
        "BINORMAL0": binormal.astype(np.float32),
    }
    return Geometry(attrs, indices)


_BUILDERS = {"quad": make_quad, "sphere": make_sphere, "torus": make_torus}


def make_mesh(spec: str, base_dir: str | Path | None = None) -> Geometry:
    """A built-in mesh by name (case-insensitive) or a mesh file (relative paths from `base_dir`)."""
    builder = _BUILDERS.get(spec.strip().lower())
    if builder is not None:
        return builder()
    path = Path(spec)
    if base_dir is not None and not path.is_absolute():
        path = Path(base_dir) / path
    return load_mesh_file(path, spec)


def scene_for(spec: str, geometry: Geometry, size: tuple[int, int]) -> SceneMatrices:
    """The matrices that frame a mesh: identity for the quad (it is already in clip space); otherwise a
    left-handed 45-degree camera on -z looking at the object (the torus tilted to show its hole)."""
    name = spec.strip().lower()
    if name == "quad":
        return SceneMatrices()
    aspect = size[0] / size[1]
    if name == "sphere":
        return framing_camera((0.0, 0.0, 0.0), 1.0, aspect)
    if name == "torus":
        radius = TORUS_MAJOR + TORUS_MINOR
        return framing_camera((0.0, 0.0, 0.0), radius, aspect, world=rotation_x(TORUS_TILT))
    pos = geometry.attributes["POSITION0"][:, :3].astype(np.float64)
    lo, hi = pos.min(axis=0), pos.max(axis=0)
    center = (lo + hi) / 2.0
    radius = float(np.linalg.norm(pos - center, axis=1).max()) or 1.0
    return framing_camera(tuple(float(x) for x in center), radius, aspect)
