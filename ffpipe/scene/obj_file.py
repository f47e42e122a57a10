"""A fast reader for the common shape of Wavefront OBJ files: `v`, `vt`, `vn` and triangle `f` lines.

Large meshes are usually exported in one regular form (every face a triangle, every corner written the same
way: `v`, `v/t`, `v//n` or `v/t/n`). That form is parsed with whole-file NumPy conversions, linear in the
file size; anything else (polygons, negative indices, odd vertex lines) returns None and the caller falls
back to trimesh. Nothing here interprets the file beyond numbers.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np


@dataclass
class ObjMesh:
    """Positions (V, 3), texture coordinates (V, 2) or None, normals (V, 3) or None, triangles (F, 3)."""

    positions: np.ndarray
    uv: np.ndarray | None
    normals: np.ndarray | None
    faces: np.ndarray


def _numbers(lines: list[bytes], width: int, allowed: tuple[int, ...]) -> np.ndarray | None:
    """The numbers of `lines` as (len(lines), width), when every line holds the same count from `allowed`."""
    if not lines:
        return np.zeros((0, width))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # text NumPy cannot read shows as a count mismatch below
        values = np.fromstring(b" ".join(lines), sep=" ")
    for count in allowed:
        if values.size == count * len(lines):
            return values.reshape(len(lines), count)[:, :width]
    return None


def _corners(lines: list[bytes]) -> np.ndarray | None:
    """Face corners as (F, 3, 3) 1-based (v, t, n) indices, 0 where absent; None for non-triangles."""
    tokens = b" ".join(lines).split()
    if not tokens or len(tokens) != 3 * len(lines):
        return None
    parts = tokens[0].count(b"/") + 1
    joined = b"/".join(tokens)
    if parts > 3 or joined.count(b"/") != len(tokens) * parts - 1:
        return None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        values = np.fromstring(joined.replace(b"//", b"/0/"), dtype=np.int64, sep="/")
    if values.size != len(tokens) * parts or (values < 0).any():
        return None
    out = np.zeros((len(lines), 3, 3), dtype=np.int64)
    out[:, :, :parts] = values.reshape(len(lines), 3, parts)
    return out


def read_obj(path: Path) -> ObjMesh | None:
    """The mesh of an OBJ file in the regular form described above, or None for any other form."""
    groups: dict[bytes, list[bytes]] = {b"v": [], b"vt": [], b"vn": [], b"f": []}
    for line in path.read_bytes().replace(b"\r", b"").split(b"\n"):
        head, _, rest = line.partition(b" ")
        group = groups.get(head)
        if group is not None:
            group.append(rest)
    positions = _numbers(groups[b"v"], 3, (3, 4, 6))
    uv = _numbers(groups[b"vt"], 2, (2, 3))
    normals = _numbers(groups[b"vn"], 3, (3,))
    corners = _corners(groups[b"f"])
    if positions is None or uv is None or normals is None or corners is None or not len(positions):
        return None
    v, t, n = (corners[:, :, k].reshape(-1) for k in range(3))
    for index, table in ((v, positions), (t, uv), (n, normals)):
        if index.max() > len(table) or (index.min() == 0 and table is positions):
            return None
    has_t, has_n = bool(t.any()), bool(n.any())
    if (has_t and not t.all()) or (has_n and not n.all()):
        return None  # some corners with a coordinate and some without: leave it to trimesh
    if not has_t and not has_n:
        return ObjMesh(positions, None, None, (v - 1).reshape(-1, 3))
    # One output vertex per distinct (v, t, n) corner.
    key = (v * (len(uv) + 1) + t) * (len(normals) + 1) + n
    unique, inverse = np.unique(key, return_inverse=True)
    first = np.empty(unique.size, dtype=np.int64)
    first[inverse] = np.arange(key.size)  # some corner of each distinct key (they are all the same)
    return ObjMesh(positions[v[first] - 1], uv[t[first] - 1] if has_t else None,
                   normals[n[first] - 1] if has_n else None, inverse.reshape(-1, 3))
