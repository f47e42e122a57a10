"""Direct3D 9 primitive types as the index lists a `Geometry` holds (each primitive's provoking vertex first).

D3D9 draws six topologies (D3DPRIMITIVETYPE); ffpipe's back ends draw lists. Strips and fans become lists
with D3D9's winding and provoking vertex kept:

- triangle strip: triangle i is (i, i+1, i+2) for even i and (i, i+2, i+1) for odd i, so that every
  triangle winds like the first and vertex i stays first (the one flat shading takes its colours from);
- triangle fan: triangle i is (i+1, i+2, 0), a rotation of (0, i+1, i+2) with the same winding, whose first
  vertex i+1 is the one D3D9 flat-shades fan triangle i with (GL's first-vertex convention does the same);
- line strip: segment i is (i, i+1).

With an index list, the same rules run over the indices instead of the vertex numbers.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..diagnostics import UsageError
from ..frame import LINES, POINTS, TRIANGLES

# D3DPT_* name (lower case) -> (Geometry primitive, what one primitive is called, vertices per list primitive
# or the least a strip or fan needs).
PRIMITIVE_TYPES: dict[str, tuple[str, str, int]] = {
    "pointlist": (POINTS, "point list", 1),
    "linelist": (LINES, "line list", 2),
    "linestrip": (LINES, "line strip", 2),
    "trianglelist": (TRIANGLES, "triangle list", 3),
    "trianglestrip": (TRIANGLES, "triangle strip", 3),
    "trianglefan": (TRIANGLES, "triangle fan", 3),
}
_LISTS = ("pointlist", "linelist", "trianglelist")


def primitive_list(primitive_type: str, vertex_count: int,
                   indices: Sequence[int] | np.ndarray | None = None) -> tuple[str, np.ndarray]:
    """(Geometry primitive kind, int32 indices (N, k)) for `vertex_count` vertices drawn as `primitive_type`
    (a D3DPT_ name such as "TriangleStrip", any case, without the prefix), through `indices` when given.

    Counts that make no primitive, a list whose count is not a whole number of primitives, and indices
    outside the vertices are UsageErrors (the caller adds where they were written)."""
    key = primitive_type.lower().removeprefix("d3dpt_")
    if key not in PRIMITIVE_TYPES:
        raise UsageError(f"unknown primitive type '{primitive_type}' (one of: "
                         f"{', '.join(PRIMITIVE_TYPES)})")
    kind, name, per = PRIMITIVE_TYPES[key]
    order = np.arange(vertex_count, dtype=np.int64) if indices is None else _checked(indices, vertex_count)
    n = order.size
    what = "indices" if indices is not None else "vertices"
    if key in _LISTS:
        if n == 0 or n % per:
            unit = {1: "point", 2: "line", 3: "triangle"}[per]
            raise UsageError(f"a {name} needs a whole number of {unit}s ({per} {what} each), got {n} {what} "
                             f"(Direct3D 9 counts primitives, not {what})")
        return kind, order.reshape(-1, per).astype(np.int32)
    if n < per:
        raise UsageError(f"a {name} needs at least {per} {what}, got {n} (Direct3D 9 draws nothing for it)")
    i = np.arange(n - per + 1)
    if key == "linestrip":
        local = np.stack([i, i + 1], axis=1)
    elif key == "trianglestrip":
        odd = (i % 2).astype(bool)
        local = np.stack([i, np.where(odd, i + 2, i + 1), np.where(odd, i + 1, i + 2)], axis=1)
    else:  # trianglefan
        local = np.stack([i + 1, i + 2, np.zeros_like(i)], axis=1)
    return kind, order[local].astype(np.int32)


def _checked(indices: Sequence[int] | np.ndarray, vertex_count: int) -> np.ndarray:
    order = np.asarray(indices)
    if order.ndim != 1:
        raise UsageError(f"an index list must be one list of integers, not an array of shape {order.shape}")
    if order.size and not np.issubdtype(order.dtype, np.integer) and not np.all(np.mod(order, 1) == 0):
        raise UsageError("indices must be whole numbers")
    order = order.astype(np.int64)
    bad = np.flatnonzero((order < 0) | (order >= vertex_count))
    if bad.size:
        raise UsageError(f"index {int(order[bad[0]])} (entry {int(bad[0])}) is outside the {vertex_count} "
                         f"vertices (0..{vertex_count - 1})")
    return order
