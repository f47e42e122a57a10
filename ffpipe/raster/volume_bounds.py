"""Error bounds of volume texture reads for the bounded interpreter: a 2D read's bounds (sampler_bounds) with a
third axis. POINT: where floor(w D) may change within the bound, as for u and v, every admissible texel is
fetched and the read is ambiguous. LINEAR: the coordinate's bound times the footprint's slope along each of
the three axes, plus the other filter's rounding of three weights and three lerps."""

from __future__ import annotations

import numpy as np

from .sampler import Sampler, _floor_index
from .sampler_bounds import LERP_LSB, ULP, WEIGHT_STEP, point_bound, sample_bounded
from .volume import VolumeSampler

F32 = np.float32


def volume_filter_bound(sampler: Sampler, level: int, uvw: np.ndarray, e_uvw: np.ndarray, linear: bool,
                        reference: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One level's filter at `uvw` +- `e_uvw` against `reference` (N, 4): (coordinate bound (N,), the filter's
    own bound (N,), ambiguity (N,))."""
    assert isinstance(sampler, VolumeSampler)
    lv = sampler.levels[level]
    with np.errstate(all="ignore"):
        t = uvw * sampler.extent(level).astype(F32)
        e = e_uvw * sampler.extent(level).astype(F32) + F32(4 * ULP) * np.abs(t)  # in texels
    n = uvw.shape[0]
    if not linear:
        return point_bound(lambda xyz: sampler.fetch3(lv, [tuple(xyz)])[0], t, e, reference)  # type: ignore[arg-type]
    s = t - F32(0.5)
    base = [_floor_index(np.floor(s[:, k])) for k in range(3)]
    corners = [(a, b, c) for c in (0, 1) for b in (0, 1) for a in (0, 1)]
    taps = np.stack(sampler.fetch3(lv, [(base[0] + a, base[1] + b, base[2] + c) for a, b, c in corners]))
    cube = taps.reshape(2, 2, 2, n, 4)  # [c][b][a]
    # The steepest texel difference along each axis (u: a, v: b, w: c), over the footprint's four edges.
    slopes = [np.abs(np.diff(cube, axis=axis)).max(axis=(0, 1, 2, 4)) for axis in (2, 1, 0)]
    crosses = np.floor(s - e) != np.floor(s + e)  # the footprint itself may move: the steepest slope, 1
    with np.errstate(all="ignore"):
        err = sum(e[:, k] * np.where(crosses[:, k], 1.0, slopes[k]) for k in range(3))
    err = np.where(np.isnan(err), np.inf, err)
    own = F32(2 * WEIGHT_STEP) * sum(slopes) + F32(1.5 * LERP_LSB)  # three rounded weights, one more lerp
    return np.minimum(err, F32(1.0)).astype(F32), own.astype(F32), np.zeros(n, dtype=bool)


def bounded_volume_fn(sampler: VolumeSampler, quads: bool):
    """`sampler` as the bounded evaluator's sample function."""
    return lambda coord, err, mode: sample_bounded(sampler, coord, err, mode, quads, volume_filter_bound)
