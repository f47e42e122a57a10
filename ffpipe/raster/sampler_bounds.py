"""Error bounds of texture reads, and sampling ambiguity, for the bounded interpreter (`ffpipe verify`).

A sample's coordinate arrives with an error bound. The value is always the reference `Sampler.sample`;
the bound says how far the other back end's texel may be from it:

- POINT filtering: where `floor(u * W)` changes within the coordinate's bound (a coordinate on a texel
  edge, such as u = 0.5 on an even-sized texture), every admissible texel is fetched and the bound covers
  all of them; the invocation is marked *ambiguous*.
- LINEAR filtering: the coordinate's bound times the footprint's slope (texel differences per texel), plus
  the other filter's own rounding: coordinates and weights quantised (`WEIGHT_STEP` of each lerp's span,
  twice) and its byte lerps (`LERP_LSB`).
- Mip selection: the level of detail's bound comes from the coordinates' bounds through the quad
  derivatives; where a POINT mip choice, a trilinear weight or the minification/magnification switch
  changes within it, the sample is re-evaluated at both ends (and at the integer level in between) and the
  bound covers all of them (ambiguous when a choice changed).
"""

from __future__ import annotations

import itertools
from collections.abc import Callable

import numpy as np

from .sampler import TEXF, Sampler, _floor_index, fast_log2

F32 = np.float32
ULP = 2.0 ** -23
# The other back end's linear filter on RGBA8 (llvmpipe's fixed-point path): coordinates and weights with 8
# fractional bits, each rounded (off by up to 1/512 of the span it weighs), and each lerp rounded to a byte
# (the row lerps and the column lerp: at most 1 LSB in all, `LERP_LSB`; the mip lerp half an LSB more).
WEIGHT_STEP = 2.0 ** -9
LERP_LSB = 1.0 / 255.0
MIP_LERP_LSB = 0.5 / 255.0
# How far the other back end's level of detail may be from ours where it decides (min/mag, POINT level): its
# derivatives and log2 are its own (a fuzzed minification at lambda = 0.001 chose the other filter).
DECISION_LAMBDA = 2.0 ** -6


def _coordinate(coord: np.ndarray, err: np.ndarray, mode: str, dims: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """(u, v) (or (u, v, w) for `dims` 3) and their bounds; 'proj' divides by the fourth component, widening
    the bound by the quotient's slopes."""
    coord = np.asarray(coord, dtype=F32)
    err = np.asarray(err, dtype=F32)
    if mode != "proj":
        return coord[:, :dims], err[:, :dims]
    with np.errstate(all="ignore"):
        w = coord[:, 3:4]
        uv = (coord[:, :dims] / w).astype(F32)
        d = np.abs(w) - err[:, 3:4]
        e = np.where(d > 0, (err[:, :dims] + np.abs(uv) * err[:, 3:4]) / d, np.inf) + 4 * ULP * np.abs(uv)
    return uv, e.astype(F32)


def _deviation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return np.abs(a.astype(np.float64) - b).max(axis=1).astype(F32)


def point_bound(fetch: Callable[[list[np.ndarray]], np.ndarray], t: np.ndarray, e: np.ndarray,
                reference: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A POINT read at texel coordinates `t` +- `e` (N, dims): where floor() may change along an axis, every
    admissible texel (`fetch` of one index array per axis) bounds the read, which is ambiguous; more than
    two texels along an axis leave it unbounded. (coordinate bound, own bound 0, ambiguity), each (N,)."""
    n = t.shape[0]
    lo, hi = _floor_index(np.floor(t - e)), _floor_index(np.floor(t + e))
    err = np.zeros(n, dtype=F32)
    idx = np.flatnonzero(np.any(lo != hi, axis=1))
    if idx.size:
        for corner in itertools.product((lo, hi), repeat=t.shape[1]):
            tap = fetch([corner[k][idx, k] for k in range(t.shape[1])])
            err[idx] = np.maximum(err[idx], _deviation(tap, reference[idx]))
        wide = np.any(hi[idx] - lo[idx] > 1, axis=1)  # more than two texels within the bound
        err[idx[wide]] = np.inf
    return np.minimum(err, F32(1.0)), np.zeros(n, dtype=F32), err > 0


def filter_bound(sampler: Sampler, level: int, uv: np.ndarray, e_uv: np.ndarray, linear: bool,
                 reference: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """One level's filter at `uv` +- `e_uv` against `reference` (N, 4): the bound the coordinate's error
    causes (N,), the filter's own (N,), and the ambiguity (N,) bool (POINT: more than one texel)."""
    lv = sampler.levels[level]
    size = np.array([lv.width, lv.height], dtype=F32)
    with np.errstate(all="ignore"):
        t = uv * size
        e = e_uv * size + F32(4 * ULP) * np.abs(t)  # the other side's multiply, in texels
    n = uv.shape[0]
    if not linear:
        return point_bound(lambda xy: sampler._fetch(lv, [xy[0]], [xy[1]])[0], t, e, reference)
    s = t - F32(0.5)
    x0, y0 = _floor_index(np.floor(s[:, 0])), _floor_index(np.floor(s[:, 1]))
    t00, t10, t01, t11 = sampler._fetch(lv, [x0, x0 + 1, x0, x0 + 1], [y0, y0, y0 + 1, y0 + 1])
    slope_u = np.maximum(np.abs(t10 - t00), np.abs(t11 - t01)).max(axis=1)
    slope_v = np.maximum(np.abs(t01 - t00), np.abs(t11 - t10)).max(axis=1)
    # Where the bound reaches past a texel centre the footprint changes: take the steepest slope, 1.
    crosses = np.floor(s - e) != np.floor(s + e)
    su = np.where(crosses[:, 0], 1.0, slope_u)
    sv = np.where(crosses[:, 1], 1.0, slope_v)
    with np.errstate(all="ignore"):
        err = e[:, 0] * su + e[:, 1] * sv
    err = np.where(np.isnan(err), np.inf, err)
    own = F32(2 * WEIGHT_STEP) * (slope_u + slope_v) + F32(LERP_LSB)
    return np.minimum(err, F32(1.0)).astype(F32), own.astype(F32), np.zeros(n, dtype=bool)


FilterBound = Callable[[Sampler, int, np.ndarray, np.ndarray, bool, np.ndarray],
                      tuple[np.ndarray, np.ndarray, np.ndarray]]


def lod_bound(sampler: Sampler, uv: np.ndarray, e_uv: np.ndarray, quads: bool) -> np.ndarray:
    """The bound of lambda (N,): the quad derivatives' lengths move by at most the coordinates' bounds."""
    n = uv.shape[0]
    if not quads or n % 4:
        return np.zeros(n, dtype=F32)
    size = sampler.extent(0)
    dims = sampler.DIMS
    q, qe = uv.reshape(-1, 4, dims).astype(np.float64), e_uv.reshape(-1, 4, dims).astype(np.float64)

    def rho2(sign: float) -> np.ndarray:
        out = np.zeros(q.shape[0])
        for k in (1, 2):
            d = np.abs(q[:, k] - q[:, 0]) * size
            ed = (qe[:, k] + qe[:, 0]) * size + 4 * ULP * d
            m = np.maximum(d + sign * ed, 0.0)
            out = np.maximum(out, (m * m).sum(axis=1))
        return out

    with np.errstate(all="ignore"):
        lam = 0.5 * fast_log2(np.maximum((q[:, 1] - q[:, 0]) ** 2 @ size ** 2, (q[:, 2] - q[:, 0]) ** 2 @ size ** 2))
        lo, hi = 0.5 * fast_log2(rho2(-1.0)), 0.5 * fast_log2(rho2(1.0))
        e = np.maximum(lam - lo, hi - lam).astype(F32)
    e = np.where(np.isnan(e), np.inf, e) + F32(2.0 ** -16)  # the other side's log2 of the same lengths
    return np.repeat(e, 4)


def sample_bounded(sampler: Sampler, coord: np.ndarray, coord_err: np.ndarray, mode: str, quads: bool,
                   filter_fn: FilterBound = filter_bound) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The reference sample (N, 4); the bound (N,) the coordinate's error causes (ambiguous choices
    included); the filter's own bound (N,); the invocations with more than one admissible choice (N,).
    `filter_fn` bounds one level's filter (`filter_bound` for 2D samplers)."""
    value = sampler.sample(coord, mode, quads)
    n = value.shape[0]
    zero = np.zeros(n, dtype=F32)
    if not sampler.levels:
        return value, zero, zero, np.zeros(n, dtype=bool)
    uv, e_uv = _coordinate(coord, coord_err, mode, sampler.DIMS)
    st = sampler.state
    if not sampler.needs_derivatives:
        level = min(st.max_mip_level, len(sampler.levels) - 1)
        return (value, *filter_fn(sampler, level, uv, e_uv, st.min_filter != TEXF["POINT"], value))
    coord = np.asarray(coord, dtype=F32)
    if mode == "lod":
        lam = coord[:, 3].astype(F32) + F32(st.mip_lod_bias)
        e_lam = np.asarray(coord_err, dtype=F32)[:, 3]
    else:
        lam = sampler.lod(uv, quads) + F32(st.mip_lod_bias)
        e_lam = lod_bound(sampler, uv, e_uv, quads)
        if mode == "bias":
            lam = lam + coord[:, 3]
            e_lam = e_lam + np.asarray(coord_err, dtype=F32)[:, 3]
    levels, frac, linear = sampler._levels(lam)
    err, own = zero.copy(), zero.copy()
    amb = np.zeros(n, dtype=bool)
    for lv in np.unique(levels):
        idx = np.flatnonzero(levels == lv)
        for kind in (False, True):
            sel = idx[linear[idx] == kind]
            if sel.size == 0:
                continue
            uv_s, e_s, ref = np.take(uv, sel, axis=0), np.take(e_uv, sel, axis=0), value[sel]
            e_f, o_f, a_f = filter_fn(sampler, int(lv), uv_s, e_s, kind, ref)
            if frac is not None and lv + 1 < len(sampler.levels):
                e_next, o_next, a_next = filter_fn(sampler, int(lv) + 1, uv_s, e_s, kind, ref)
                e_f, a_f = np.maximum(e_f, e_next), a_f | a_next
                o_f = np.maximum(o_f, o_next) + F32(MIP_LERP_LSB + WEIGHT_STEP)
            err[sel], own[sel], amb[sel] = e_f, o_f, a_f
    # Choices that hang on lambda itself: evaluate where lambda may end, and at the level in between. A
    # choice (min/mag filter, POINT level) is taken as admissible within DECISION_LAMBDA more.
    moving = np.flatnonzero(e_lam > 0)
    if moving.size:
        uv_m, lam_m, e_m = np.take(uv, moving, axis=0), lam[moving], e_lam[moving]
        ref = value[moving]
        worst = np.zeros(moving.size, dtype=F32)
        with np.errstate(all="ignore"):
            ends = [(lam_m - e_m).astype(F32), (lam_m + e_m).astype(F32)]
            kink = np.round(lam_m).astype(F32)
            ends.append(np.where(np.abs(kink - lam_m) < e_m, kink, lam_m).astype(F32))
        for end in ends:
            worst = np.maximum(worst, _deviation(sampler._sample_lod(uv_m, end), ref))
        lv0, _, lin0 = sampler._levels(lam_m)
        point_mip = st.mip_filter == TEXF["POINT"]
        changed = np.zeros(moving.size, dtype=bool)
        for sign in (-1.0, 1.0):
            with np.errstate(all="ignore"):
                end = (lam_m + F32(sign) * (e_m + F32(DECISION_LAMBDA))).astype(F32)
            lv1, _, lin1 = sampler._levels(end)
            flips = (lin1 != lin0) | ((lv1 != lv0) & point_mip)
            if flips.any():
                other = _deviation(sampler._sample_lod(uv_m, end), ref)
                worst = np.where(flips, np.maximum(worst, other), worst)
            changed |= flips
        err[moving] = err[moving] + worst
        amb[moving] |= changed & (worst > 0)
    err = np.where(np.isnan(err), np.inf, err)
    return value, np.minimum(err, F32(1.0)), np.minimum(own, F32(1.0)), amb


def bounded_sample_fn(sampler: Sampler, quads: bool):
    """`sampler` as the bounded evaluator's sample function."""
    return lambda coord, err, mode: sample_bounded(sampler, coord, err, mode, quads)
