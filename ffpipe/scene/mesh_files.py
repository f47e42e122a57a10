"""Mesh files (OBJ, PLY, glTF/GLB, STL, anything trimesh reads) as Direct3D-convention geometry.

Mesh files are authored right-handed with counter-clockwise fronts and texture v up (OBJ; trimesh turns
glTF's v into the same convention). Direct3D is left-handed with clockwise fronts and v down, so z is
negated, each triangle reversed and v flipped: the model then faces the default camera (at -z) the way it
faces a +z viewer in the authoring tool, and its outside survives the default CullMode = CCW.
"""

from __future__ import annotations

import logging
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from ..diagnostics import UsageError
from ..frame import Geometry
from .obj_file import read_obj


@contextmanager
def _quiet_trimesh():
    """trimesh logs a traceback when scipy is missing and it falls back to dense normals; keep it quiet."""
    logger = logging.getLogger("trimesh")
    level = logger.level
    logger.setLevel(logging.CRITICAL)
    try:
        yield
    finally:
        logger.setLevel(level)


def load_mesh_file(path: Path, spec: str | None = None) -> Geometry:
    """Load one mesh (a multi-mesh file is merged); UsageError naming the file when it cannot be used.
    Regular OBJ files are read by `obj_file.read_obj`; everything else through trimesh."""
    shown = spec if spec is not None else str(path)
    if not path.is_file():
        raise UsageError(f"mesh '{shown}' is neither a built-in mesh (quad, sphere, torus) nor a file",
                         notes=[f"looked for {path}"])
    obj = read_obj(path) if path.suffix.lower() == ".obj" else None
    if obj is not None:
        normals = obj.normals if obj.normals is not None else vertex_normals(obj.positions, obj.faces)
        return _geometry(obj.positions, normals, obj.uv, obj.faces)
    import trimesh  # import here: it is slow to import and only mesh files need it

    try:
        with _quiet_trimesh():
            # process=False: no vertex merging (quadratic-ish on big meshes, and not needed to draw).
            mesh = trimesh.load(str(path), force="mesh", process=False)
            faces = np.asarray(mesh.faces, dtype=np.int64)
            vertices = np.asarray(mesh.vertices, dtype=np.float64)
            # The file's own normals when it has them (trimesh keeps them in its cache); never trimesh's
            # computed ones, which are quadratic in the mesh size without scipy.
            stored = mesh._cache.get("vertex_normals") if "vertex_normals" in mesh._cache else None
    except Exception as exc:  # trimesh raises many kinds for unreadable input
        raise UsageError(f"cannot read mesh file '{shown}': {exc}") from exc
    if len(faces) == 0 or len(vertices) == 0:
        raise UsageError(f"mesh file '{shown}' has no triangles")
    if faces.min() < 0 or faces.max() >= len(vertices):
        raise UsageError(f"mesh file '{shown}' has face indices outside its {len(vertices)} vertices")
    if stored is not None and np.shape(stored) == vertices.shape:
        normals = np.asarray(stored, dtype=np.float64)
    else:
        normals = vertex_normals(vertices, faces)
    uv = getattr(getattr(mesh, "visual", None), "uv", None)
    uv = np.asarray(uv, dtype=np.float64) if uv is not None and len(uv) == len(vertices) else None
    return _geometry(vertices, normals, uv, faces)


def _geometry(vertices: np.ndarray, normals: np.ndarray, uv: np.ndarray | None, faces: np.ndarray) -> Geometry:
    """The mesh in D3D conventions: z negated, triangles reversed, v flipped."""
    flip_z = np.array([1.0, 1.0, -1.0])
    pos = vertices * flip_z
    attrs = {
        "POSITION0": np.concatenate([pos, np.ones((len(pos), 1))], axis=1).astype(np.float32),
        "NORMAL0": (normals * flip_z).astype(np.float32),
        "COLOR0": np.ones((len(pos), 4), dtype=np.float32),
    }
    if uv is not None:
        attrs["TEXCOORD0"] = np.stack([uv[:, 0], 1.0 - uv[:, 1]], axis=1).astype(np.float32)
    return Geometry(attrs, faces[:, [0, 2, 1]].astype(np.int32))


def vertex_normals(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Per-vertex normals: the unit normals of the faces around a vertex, weighted by the face's angle at
    that vertex, summed and normalised (a vertex on no face, or on degenerate faces only, gets (0, 0, 0)).
    Linear in the mesh size."""
    corners = vertices[faces]  # (F, 3 corners, 3)
    face_n = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    length = np.linalg.norm(face_n, axis=1, keepdims=True)
    face_n = np.divide(face_n, length, out=np.zeros_like(face_n), where=length > 0)
    out = np.zeros_like(vertices)
    for k in range(3):
        e1 = corners[:, (k + 1) % 3] - corners[:, k]
        e2 = corners[:, (k + 2) % 3] - corners[:, k]
        denom = np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1)
        cos = np.divide(np.einsum("ij,ij->i", e1, e2), denom, out=np.ones(len(faces)), where=denom > 0)
        weight = np.arccos(np.clip(cos, -1.0, 1.0))
        for axis in range(3):
            out[:, axis] += np.bincount(faces[:, k], weights=weight * face_n[:, axis], minlength=len(vertices))
    length = np.linalg.norm(out, axis=1, keepdims=True)
    return np.divide(out, length, out=np.zeros_like(out), where=length > 0)
