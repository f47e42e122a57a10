"""D3DX matrix math in the row-vector convention, and the matrices a scene gives a frame.

Matrices are D3DXMATRIX rows (`M[row][col]`, translation in row 3), so `v' = v @ M` for a row vector `v`
and World * View * Projection compose left to right. Computed in float64 and handed
out as float32, the precision a D3D9 application would upload.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

Vec3 = tuple[float, float, float]


def _normalize(v: np.ndarray) -> np.ndarray:
    n = float(np.linalg.norm(v))
    if n == 0.0:
        raise ValueError("cannot normalize a zero vector")
    return v / n


def look_at_lh(eye: Vec3, at: Vec3, up: Vec3) -> np.ndarray:
    """D3DXMatrixLookAtLH: view space has +z from `eye` toward `at`, +y near `up`, +x to the right."""
    e, a, u = (np.asarray(x, dtype=np.float64) for x in (eye, at, up))
    zaxis = _normalize(a - e)
    xaxis = _normalize(np.cross(u, zaxis))
    yaxis = np.cross(zaxis, xaxis)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2] = xaxis, yaxis, zaxis
    m[3, :3] = (-xaxis @ e, -yaxis @ e, -zaxis @ e)
    return m.astype(np.float32)


def perspective_fov_lh(fov_y: float, aspect: float, zn: float, zf: float) -> np.ndarray:
    """D3DXMatrixPerspectiveFovLH: `fov_y` in radians, aspect = width / height; maps view z in [zn, zf]
    to clip z in [0, w] with w = view z."""
    y_scale = 1.0 / math.tan(fov_y / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = y_scale / aspect
    m[1, 1] = y_scale
    m[2, 2] = zf / (zf - zn)
    m[2, 3] = 1.0
    m[3, 2] = -zn * zf / (zf - zn)
    return m.astype(np.float32)


def rotation_x(angle: float) -> np.ndarray:
    """D3DXMatrixRotationX: `angle` radians; with row vectors, +y turns toward +z for a positive angle."""
    c, s = math.cos(angle), math.sin(angle)
    m = np.eye(4)
    m[1, 1], m[1, 2], m[2, 1], m[2, 2] = c, s, -s, c
    return m.astype(np.float32)


def translation(x: float, y: float, z: float) -> np.ndarray:
    """D3DXMatrixTranslation: the offset sits in row 3."""
    m = np.eye(4)
    m[3, :3] = (x, y, z)
    return m.astype(np.float32)


def _identity() -> np.ndarray:
    return np.eye(4, dtype=np.float32)


@dataclass
class SceneMatrices:
    """World, View, Projection (D3DXMATRIX rows, float32) for one frame; the eye follows from View."""

    world: np.ndarray = field(default_factory=_identity)
    view: np.ndarray = field(default_factory=_identity)
    projection: np.ndarray = field(default_factory=_identity)

    @property
    def eye(self) -> np.ndarray:
        """World-space camera position: row 3 of the inverse View (one source of truth with View)."""
        inv = np.linalg.inv(self.view.astype(np.float64))
        return inv[3, :3].astype(np.float32)


FOV_Y = math.radians(45.0)
Z_NEAR, Z_FAR = 0.1, 100.0
# Camera distance per unit of bounding radius: a unit sphere is seen from z = -3.2 (about 1.22 times the
# distance at which it would touch the frame), which leaves a margin around the silhouette.
DISTANCE_PER_RADIUS = 3.2


def framing_camera(center: Vec3, radius: float, aspect: float,
                   world: np.ndarray | None = None) -> SceneMatrices:
    """A left-handed camera on the -z side of `center`, looking at it with +y up, far enough that a
    bounding sphere of `radius` fits both the vertical and the horizontal field of view.

    The near/far planes scale with the distance (0.1 and 100 at the unit sphere's 3.2), so a large file
    mesh keeps the depth precision of the built-in ones.
    """
    half_y = FOV_Y / 2.0
    half_x = math.atan(math.tan(half_y) * aspect)
    narrow = min(half_y, half_x)
    distance = radius * DISTANCE_PER_RADIUS * math.sin(half_y) / math.sin(narrow)
    scale = distance / DISTANCE_PER_RADIUS
    cx, cy, cz = center
    view = look_at_lh((cx, cy, cz - distance), (cx, cy, cz), (0.0, 1.0, 0.0))
    proj = perspective_fov_lh(FOV_Y, aspect, Z_NEAR * scale, Z_FAR * scale)
    return SceneMatrices(world=_identity() if world is None else world, view=view, projection=proj)
