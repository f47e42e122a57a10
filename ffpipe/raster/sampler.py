"""Texture sampling for the interpreter: D3D9 filters, address modes and mip selection on RGBA8 levels.

Texels are byte/255 in float32; (u, v) = (0, 0) is the top-left of the stored image and texel centres sit at
(i + 0.5) / N. The level of detail comes from screen-space derivatives taken per 2x2 quad the way llvmpipe
takes them (coarse: pixel (x+1, y) minus pixel (x, y), and pixel (x, y+1) minus pixel (x, y), in GL window
coordinates from the quad's even origin (x, y)), so fragment invocations must come in quad order
(4 consecutive invocations per quad, layout of coverage.QUAD_DX/QUAD_DY).
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from ..back.numpy import SampleFn
from ..ffp.states import ENUMS
from ..frame import BoundSampler, TextureImage
from ..ir.module import SamplerState

F32 = np.float32
TEXF = ENUMS["TEXF"]
TADDRESS = ENUMS["TADDRESS"]
UNBOUND = np.array([0.0, 0.0, 0.0, 1.0], dtype=F32)


def build_mips(level0: np.ndarray) -> list[np.ndarray]:
    """The full mip chain from `level0` (H, W, 4) uint8 down to 1x1, each level a 2x2 box filter of the one
    above rounded to bytes ((a + b + c + d + 2) // 4); a dimension already 1 is averaged along the other only.
    An odd dimension drops its last row/column (the next level is floor(N / 2))."""
    levels = [np.ascontiguousarray(level0, dtype=np.uint8)]
    while levels[-1].shape[0] > 1 or levels[-1].shape[1] > 1:
        a = levels[-1].astype(np.uint32)
        h, w = a.shape[:2]
        if h > 1:
            a = a[: h // 2 * 2]
            a = a[0::2] + a[1::2]
        else:
            a = a * 2
        if w > 1:
            a = a[:, : w // 2 * 2]
            a = a[:, 0::2] + a[:, 1::2]
        else:
            a = a * 2
        levels.append(((a + 2) // 4).astype(np.uint8))
    return levels


def fast_log2(x: np.ndarray) -> np.ndarray:
    """log2 with the mantissa's log replaced by the chord: for x = m * 2**e, m in [1, 2): e + (m - 1).
    Exact at powers of two, monotonic; 0 and negatives give -inf, NaN stays NaN."""
    x = np.asarray(x, dtype=F32)
    m, e = np.frexp(x)  # x = m * 2**e with m in [0.5, 1)
    with np.errstate(invalid="ignore"):
        out = (e.astype(F32) - F32(1)) + (F32(2) * m - F32(1))
    out = np.where(x > 0, out, F32(-np.inf))
    return np.where(np.isnan(x), F32(np.nan), np.where(np.isinf(x), F32(np.inf), out)).astype(F32)


def address(i: np.ndarray, n: int, mode: int) -> tuple[np.ndarray, np.ndarray | None]:
    """Map integer texel indices into [0, n); the second result marks BORDER taps that read the border colour."""
    if mode == TADDRESS["WRAP"]:
        return np.mod(i, n), None
    if mode == TADDRESS["MIRROR"]:
        m = np.mod(i, 2 * n)
        return np.where(m >= n, 2 * n - 1 - m, m), None
    if mode == TADDRESS["MIRRORONCE"]:
        m = np.where(i < 0, -1 - i, i)
        return np.minimum(m, n - 1), None
    if mode == TADDRESS["BORDER"]:
        outside = (i < 0) | (i >= n)
        return np.clip(i, 0, n - 1), outside
    return np.clip(i, 0, n - 1), None  # CLAMP


def _texel_index(x: np.ndarray) -> np.ndarray:
    """floor() as int64, with non-finite or huge coordinates pinned to a range integer math survives
    (infinities to the bounds, NaN to 0)."""
    return _floor_index(np.floor(x))


def _floor_index(floored: np.ndarray) -> np.ndarray:
    """`floored` (already integral) clamped to +-2**30 as int64, NaN read as 0. Clamping after the floor
    equals flooring the clamped value because the bounds are integers."""
    pinned = np.clip(floored, -(2.0**30), 2.0**30)
    np.copyto(pinned, 0, where=np.isnan(pinned))
    return pinned.astype(np.int64)


# Byte -> float32 texel value, the same division `byte / 255` in float32, done once per byte value.
_UNIT_BYTES = np.arange(256, dtype=F32) / F32(255)


class _Level:
    """One mip level as float32 texels (H*W, 4) with its size; converted on first use, so the levels a
    sampler never reads (every one but the base without mip filtering) cost nothing."""

    def __init__(self, texels: np.ndarray):
        self.height, self.width = texels.shape[:2]
        self._texels = texels

    @cached_property
    def data(self) -> np.ndarray:
        return np.take(_UNIT_BYTES, self._texels.reshape(-1, 4))


class Sampler:
    """Samples one bound texture with one SamplerState (see `make_sample_fn` for the SampleFn form)."""

    DIMS = 2  # coordinates per texel address: (u, v)

    def __init__(self, image: TextureImage | None, state: SamplerState):
        self.state = state
        self.levels = [_Level(lv) for lv in image.levels] if image is not None else []
        self.border = np.asarray(state.border_color, dtype=F32)

    @property
    def needs_derivatives(self) -> bool:
        """Whether sampling reads the level of detail, which implicit modes take from 2x2 quad derivatives:
        to pick mip levels, or to choose between different minification and magnification filters."""
        st = self.state
        mips = st.mip_filter != TEXF["NONE"] and len(self.levels) > 1
        return bool(self.levels) and (mips or (st.min_filter != TEXF["POINT"]) != (st.mag_filter != TEXF["POINT"]))

    # ------------------------------------------------------------------ one level

    def _fetch(self, level: _Level, xs: list[np.ndarray], ys: list[np.ndarray]) -> list[np.ndarray]:
        """Texels (N, 4) at the integer coordinates (xs[k], ys[k]) of each tap k."""
        st = self.state
        ax = {id(x): address(x, level.width, st.address_u) for x in xs}  # each distinct column once
        ay = {id(y): address(y, level.height, st.address_v) for y in ys}
        border = st.address_u == TADDRESS["BORDER"] or st.address_v == TADDRESS["BORDER"]
        taps = []
        for x, y in zip(xs, ys, strict=True):
            (col, out_x), (row, out_y) = ax[id(x)], ay[id(y)]
            texels = np.take(level.data, row * level.width + col, axis=0)
            if border:
                outside = out_x if out_y is None else (out_y if out_x is None else (out_x | out_y))
                if outside is not None:
                    texels = np.where(outside[:, None], self.border[None, :], texels)
            taps.append(texels)
        return taps

    def _filter(self, level: _Level, uv: np.ndarray, linear: bool) -> np.ndarray:
        u = uv[:, 0] * F32(level.width)
        v = uv[:, 1] * F32(level.height)
        if not linear:
            return self._fetch(level, [_texel_index(u)], [_texel_index(v)])[0]
        su, sv = u - F32(0.5), v - F32(0.5)
        fl_u, fl_v = np.floor(su), np.floor(sv)
        x0, y0 = _floor_index(fl_u), _floor_index(fl_v)
        x1, y1 = x0 + 1, y0 + 1
        t00, t10, t01, t11 = self._fetch(level, [x0, x1, x0, x1], [y0, y0, y1, y1])
        one = F32(1.0)
        # The weights repeated for the 4 channels, so that every product below runs on two arrays of the same
        # contiguous shape (broadcasting an (N, 1) column would make NumPy loop over rows of 4).
        fu, fv = (np.repeat(f, 4).reshape(-1, 4) for f in (su - fl_u, sv - fl_v))
        gu, gv = one - fu, one - fv
        # top = t00 (1 - fu) + t10 fu, bottom likewise, then blended by fv: the same float32 operations in
        # the same order as a GPU's bilinear filter, written with out= to spare temporaries.
        top = np.multiply(t00, gu)
        top += t10 * fu
        bottom = np.multiply(t01, gu)
        bottom += t11 * fu
        top *= gv
        bottom *= fv
        top += bottom
        return top

    # ------------------------------------------------------------------ level of detail

    def extent(self, level: int) -> np.ndarray:
        """The texel counts of `level` along each coordinate: (W, H)."""
        lv = self.levels[level]
        return np.array([lv.width, lv.height], dtype=np.float64)

    def lod(self, uv: np.ndarray, quads: bool) -> np.ndarray:
        """lambda ~ log2(max(|dUV/dx * size|, |dUV/dy * size|)) per quad, or 0 without quads.

        Computed as llvmpipe does: half the piecewise-linear log2 (`fast_log2`) of the larger squared length.
        It equals the exact log2 wherever a decision is taken (the sign for min/mag, the half-integers for
        POINT mips, since both are exact at powers of two) and differs only in the trilinear weight, where it
        matched llvmpipe within 1 LSB on a receding plane (the exact log2 was up to 5 LSB off).
        """
        n = uv.shape[0]
        if not quads or n % 4 or not self.levels:
            return np.zeros(n, dtype=F32)
        size = self.extent(0).astype(F32)
        q = uv.reshape(-1, 4, self.DIMS)
        dx = (q[:, 1] - q[:, 0]) * size
        dy = (q[:, 2] - q[:, 0]) * size
        rho2 = np.maximum((dx * dx).sum(axis=1), (dy * dy).sum(axis=1)).astype(F32)
        return np.repeat(F32(0.5) * fast_log2(rho2), 4)

    def sample(self, coord: np.ndarray, mode: str = "plain", quads: bool = False) -> np.ndarray:
        """RGBA (N, 4) float32 for coordinates (N, 2) or (N, 4) in a Sample mode ('plain', 'proj', 'bias', 'lod')."""
        coord = np.asarray(coord, dtype=F32)
        n = coord.shape[0]
        if not self.levels:
            return np.broadcast_to(UNBOUND, (n, 4)).copy()
        with np.errstate(divide="ignore", invalid="ignore"):
            uv = coord[:, :self.DIMS] / coord[:, 3:4] if mode == "proj" else coord[:, :self.DIMS]
        uv = uv.astype(F32)
        st = self.state
        if not self.needs_derivatives:  # one filter on one level whatever lambda is
            linear = st.min_filter != TEXF["POINT"]
            return self._filter(self.levels[min(st.max_mip_level, len(self.levels) - 1)], uv, linear)
        if mode == "lod":
            lam = coord[:, 3].astype(F32) + F32(st.mip_lod_bias)
        else:
            lam = self.lod(uv, quads) + F32(st.mip_lod_bias)
            if mode == "bias":
                lam = lam + coord[:, 3]
        return self._sample_lod(uv, lam)

    def _levels(self, lam: np.ndarray) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
        """Per invocation: the mip level, the trilinear weight of the next level (None without it) and
        whether the filter is the linear one (minification or magnification by the sign of lambda)."""
        st = self.state
        top = len(self.levels) - 1
        base = min(st.max_mip_level, top)
        minify = lam > 0
        if st.mip_filter == TEXF["NONE"] or top == 0:
            levels = np.full(lam.shape[0], base, dtype=np.int64)
            frac = None
        else:
            clamped = np.clip(np.nan_to_num(lam, nan=0.0), base, top)
            if st.mip_filter == TEXF["POINT"]:
                levels = (np.ceil(clamped + F32(0.5)) - 1).astype(np.int64)  # GL: round half down
                levels = np.clip(levels, base, top)
                frac = None
            else:
                levels = np.floor(clamped).astype(np.int64)
                frac = (clamped - levels).astype(F32)
        return levels, frac, np.where(minify, st.min_filter != TEXF["POINT"], st.mag_filter != TEXF["POINT"])

    def _sample_lod(self, uv: np.ndarray, lam: np.ndarray) -> np.ndarray:
        levels, frac, linear = self._levels(lam)
        if linear.all() or not linear.any():  # one filter for everybody: no regrouping
            return self._sample_levels(uv, levels, frac, bool(linear.all()))
        out = np.empty((uv.shape[0], 4), dtype=F32)
        for kind in (False, True):
            idx = np.flatnonzero(linear == kind)
            out[idx] = self._sample_levels(np.take(uv, idx, axis=0), levels[idx], None if frac is None else frac[idx],
                                            kind)
        return out

    def _sample_levels(self, uv: np.ndarray, levels: np.ndarray, frac: np.ndarray | None,
                       linear: bool) -> np.ndarray:
        top = len(self.levels) - 1
        present = np.flatnonzero(np.bincount(levels, minlength=top + 1))  # levels are in [0, top]
        if present.size == 1 and frac is None:
            return self._filter(self.levels[present[0]], uv, linear)
        out = np.empty((uv.shape[0], 4), dtype=F32)
        for lv in present:
            idx = np.flatnonzero(levels == lv)
            value = self._filter(self.levels[lv], np.take(uv, idx, axis=0), linear)
            if frac is not None and lv < top:
                f = frac[idx][:, None]
                upper = np.flatnonzero(f[:, 0] > 0)
                if upper.size:
                    nxt = self._filter(self.levels[lv + 1], np.take(uv, idx[upper], axis=0), linear)
                    value[upper] = value[upper] * (F32(1) - f[upper]) + nxt * f[upper]
            out[idx] = value
        return out


def bound_sampler(bound: BoundSampler | None) -> Sampler:
    """The Sampler of a binding (an unbound one reads (0, 0, 0, 1))."""
    return Sampler(bound.image if bound else None, bound.state if bound else SamplerState())


def sample_fn(sampler: Sampler, quads: bool) -> SampleFn:
    """`sampler` as the evaluator's SampleFn; `quads=True` when invocations come in 2x2 quad order."""
    return lambda coord, mode: sampler.sample(coord, mode, quads)


def make_sample_fn(bound: BoundSampler | None, quads: bool) -> SampleFn:
    """A SampleFn for the evaluator; `quads=True` when invocations come in 2x2 quad order (fragment stage)."""
    return sample_fn(bound_sampler(bound), quads)
