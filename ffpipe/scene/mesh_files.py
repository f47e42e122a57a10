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
    """Load one mesh (a multi-mesh file is merged); UsageError naming the file when it cannot be used."""
    import trimesh  # import here: it is slow to import and only mesh files need it

    shown = spec if spec is not None else str(path)
    if not path.is_file():
        raise UsageError(f"mesh '{shown}' is neither a built-in mesh (quad, sphere, torus) nor a file",
                         notes=[f"looked for {path}"])
    try:
        with _quiet_trimesh():
            mesh = trimesh.load(str(path), force="mesh")
            faces = np.asarray(mesh.faces, dtype=np.int64)
            vertices = np.asarray(mesh.vertices, dtype=np.float64)
            normals = np.asarray(mesh.vertex_normals, dtype=np.float64) if len(faces) else None
    except Exception as exc:  # trimesh raises many kinds for unreadable input
        raise UsageError(f"cannot read mesh file '{shown}': {exc}") from exc
    if len(faces) == 0 or len(vertices) == 0:
        raise UsageError(f"mesh file '{shown}' has no triangles")
    flip_z = np.array([1.0, 1.0, -1.0])
    pos = vertices * flip_z
    attrs = {
        "POSITION0": np.concatenate([pos, np.ones((len(pos), 1))], axis=1).astype(np.float32),
        "NORMAL0": (normals * flip_z).astype(np.float32),
        "COLOR0": np.ones((len(pos), 4), dtype=np.float32),
    }
    uv = getattr(getattr(mesh, "visual", None), "uv", None)
    if uv is not None and len(uv) == len(vertices):
        uv = np.asarray(uv, dtype=np.float64)
        attrs["TEXCOORD0"] = np.stack([uv[:, 0], 1.0 - uv[:, 1]], axis=1).astype(np.float32)
    return Geometry(attrs, faces[:, [0, 2, 1]].astype(np.int32))
