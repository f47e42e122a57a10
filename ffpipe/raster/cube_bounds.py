"""Error bounds of cube map reads for the bounded interpreter: the direction's bound carried to the face
(u, v), then each face's read bounded as a 2D one (sampler_bounds). Where the bound lets the major axis or its
sign change (a direction near a cube edge or corner), the other back end may read another face: the sample
is ambiguous with a bound of the whole range. The level of detail of a quad whose pixels read different faces
may be any level."""

from __future__ import annotations

import numpy as np

from .cube import CubeSampler, cube_face
from .sampler import Sampler
from .sampler_bounds import bounded_sample_fn, lod_bound, sample_bounded
from .volume import VolumeSampler
from .volume_bounds import bounded_volume_fn

F32 = np.float32
ULP = 2.0 ** -23
SPANNING_LAMBDA = 32.0  # more levels than any texture has


def _face_bounds(direction: np.ndarray, err: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(face, face (u, v), their bound (N, 2), whether the face itself may differ (N,))."""
    face, uv = cube_face(direction)
    a = np.abs(direction.astype(np.float64))
    e = err.astype(np.float64)
    axis = face // 2
    rows = np.arange(direction.shape[0])
    ma, e_ma = a[rows, axis], e[rows, axis]
    others = np.stack([(axis + 1) % 3, (axis + 2) % 3], axis=1)
    # u = (sc / |ma| + 1) / 2: |du| <= (e_sc + |sc / ma| e_ma) / (2 (|ma| - e_ma)), likewise v
    side = np.take_along_axis(a, others, axis=1)
    e_side = np.take_along_axis(e, others, axis=1)
    low = ma - e_ma
    with np.errstate(all="ignore"):
        e_uv = np.where(low[:, None] > 0, (e_side + side / ma[:, None] * e_ma[:, None]) / (2 * low[:, None]), np.inf)
    e_uv = e_uv + 4 * ULP  # the quotient's and the sum's own rounding
    rival = (side + e_side).max(axis=1)
    may_switch = (low <= rival) | (low <= 0) | ~np.isfinite(low)
    return face, uv, e_uv.astype(F32), may_switch


def sample_cube_bounded(cube: CubeSampler, coord: np.ndarray, coord_err: np.ndarray, mode: str,
                        quads: bool) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The reference cube sample (N, 4), the coordinate's bound (N,), the filter's own (N,), ambiguity (N,)."""
    value = cube.sample(coord, mode, quads)
    n = value.shape[0]
    zero = np.zeros(n, dtype=F32)
    if not cube.faces:
        return value, zero, zero, np.zeros(n, dtype=bool)
    coord = np.asarray(coord, dtype=F32)
    err = np.asarray(coord_err, dtype=F32)
    if mode == "proj":
        with np.errstate(all="ignore"):
            w = coord[:, 3:4]
            direction = (coord[:, :3] / w).astype(F32)
            d = np.abs(w) - err[:, 3:4]
            e_dir = np.where(d > 0, (err[:, :3] + np.abs(direction) * err[:, 3:4]) / d, np.inf) + 4 * ULP
    else:
        direction, e_dir = coord[:, :3], err[:, :3]
    face, uv, e_uv, may_switch = _face_bounds(direction, e_dir)
    # The same explicit level the reference read used, with lambda's bound from the face (u, v).
    if mode == "lod":
        lam, e_lam = coord[:, 3], err[:, 3]
    else:
        lam = cube.lod(direction, face, quads)
        e_lam = lod_bound(cube.faces[0], uv, e_uv, quads) if cube.needs_derivatives else zero
        if quads and n % 4 == 0 and cube.needs_derivatives:
            # A quad whose pixels read different faces has no one face to differentiate on: GPUs take the
            # level of detail their own way there, so any level is admissible.
            q = face.reshape(-1, 4)
            e_lam = np.where(np.repeat((q != q[:, :1]).any(axis=1), 4), F32(SPANNING_LAMBDA), e_lam)
        if mode == "bias":
            lam, e_lam = lam + coord[:, 3], e_lam + err[:, 3]
    face_coord = np.concatenate([uv, zero[:, None], lam.reshape(n, 1).astype(F32)], axis=1)
    face_err = np.concatenate([e_uv, zero[:, None], e_lam.reshape(n, 1).astype(F32)], axis=1)
    bound, own, amb = zero.copy(), zero.copy(), np.zeros(n, dtype=bool)
    for f in range(6):
        idx = np.flatnonzero(face == f)
        if idx.size:
            _v, bound[idx], own[idx], amb[idx] = sample_bounded(
                cube.faces[f], face_coord[idx], face_err[idx], "lod", quads)
    bound = np.where(may_switch, F32(1.0), bound)
    return value, bound, own, amb | may_switch


def bounded_texture_fn(sampler: Sampler | CubeSampler, quads: bool):
    """The bounded evaluator's sample function for a 2D, cube or volume sampler."""
    if isinstance(sampler, CubeSampler):
        return lambda coord, err, mode: sample_cube_bounded(sampler, coord, err, mode, quads)
    if isinstance(sampler, VolumeSampler):
        return bounded_volume_fn(sampler, quads)
    return bounded_sample_fn(sampler, quads)
