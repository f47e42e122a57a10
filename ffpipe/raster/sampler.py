"""Texture sampling for the interpreter: D3D9 filters, address modes and mip selection on RGBA8 levels.

Texels are byte/255 in float32; (u, v) = (0, 0) is the top-left of the stored image and texel centres sit at
(i + 0.5) / N. The level of detail comes from screen-space derivatives taken per 2x2 quad the way llvmpipe
takes them (coarse: top-right minus top-left, bottom-left minus top-left), so fragment invocations must come
in quad order (4 consecutive invocations per quad, layout of interpolate.QUAD_DX/QUAD_DY).
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..ffp.states import ENUMS
from ..frame import BoundSampler, TextureImage
from ..ir.module import SamplerState

F32 = np.float32
TEXF = ENUMS["TEXF"]
TADDRESS = ENUMS["TADDRESS"]
UNBOUND = np.array([0.0, 0.0, 0.0, 1.0], dtype=F32)

SampleFn = Callable[[np.ndarray, str], np.ndarray]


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
    """floor() as int64, with non-finite or huge coordinates pinned to a range integer math survives."""
    x = np.nan_to_num(x, nan=0.0, posinf=2.0**30, neginf=-(2.0**30))
    return np.floor(np.clip(x, -(2.0**30), 2.0**30)).astype(np.int64)


class _Level:
    """One mip level as float32 texels (H*W, 4) with its size."""

    def __init__(self, texels: np.ndarray):
        self.height, self.width = texels.shape[:2]
        self.data = texels.reshape(-1, 4).astype(F32) / F32(255)


class Sampler:
    """Samples one bound texture with one SamplerState (see `make_sample_fn` for the SampleFn form)."""

    def __init__(self, image: TextureImage | None, state: SamplerState):
        self.state = state
        self.image = image
        self.levels = [_Level(lv) for lv in image.levels] if image is not None else []
        self.border = np.asarray(state.border_color, dtype=F32)

    # ------------------------------------------------------------------ one level

    def _fetch(self, level: _Level, iu: np.ndarray, iv: np.ndarray) -> np.ndarray:
        x, bx = address(iu, level.width, self.state.address_u)
        y, by = address(iv, level.height, self.state.address_v)
        texels = level.data[y * level.width + x]
        border = bx if by is None else (by if bx is None else (bx | by))
        if border is not None:
            texels = np.where(border[:, None], self.border[None, :], texels)
        return texels

    def _filter(self, level: _Level, uv: np.ndarray, linear: bool) -> np.ndarray:
        u = uv[:, 0] * F32(level.width)
        v = uv[:, 1] * F32(level.height)
        if not linear:
            return self._fetch(level, _texel_index(u), _texel_index(v))
        su, sv = u - F32(0.5), v - F32(0.5)
        x0, y0 = _texel_index(su), _texel_index(sv)
        fu = (su - np.floor(su)).astype(F32)[:, None]
        fv = (sv - np.floor(sv)).astype(F32)[:, None]
        t00 = self._fetch(level, x0, y0)
        t10 = self._fetch(level, x0 + 1, y0)
        t01 = self._fetch(level, x0, y0 + 1)
        t11 = self._fetch(level, x0 + 1, y0 + 1)
        one = F32(1.0)
        top = t00 * (one - fu) + t10 * fu
        bottom = t01 * (one - fu) + t11 * fu
        return top * (one - fv) + bottom * fv

    # ------------------------------------------------------------------ level of detail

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
        size = np.array([self.levels[0].width, self.levels[0].height], dtype=F32)
        q = uv.reshape(-1, 4, 2)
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
            uv = coord[:, :2] / coord[:, 3:4] if mode == "proj" else coord[:, :2]
        uv = uv.astype(F32)
        st = self.state
        if mode == "lod":
            lam = coord[:, 3].astype(F32) + F32(st.mip_lod_bias)
        else:
            lam = self.lod(uv, quads) + F32(st.mip_lod_bias)
            if mode == "bias":
                lam = lam + coord[:, 3]
        return self._sample_lod(uv, lam)

    def _sample_lod(self, uv: np.ndarray, lam: np.ndarray) -> np.ndarray:
        st = self.state
        top = len(self.levels) - 1
        base = min(st.max_mip_level, top)
        minify = lam > 0
        min_linear = st.min_filter != TEXF["POINT"]
        mag_linear = st.mag_filter != TEXF["POINT"]
        out = np.empty((uv.shape[0], 4), dtype=F32)
        if st.mip_filter == TEXF["NONE"] or top == 0:
            levels = np.full(uv.shape[0], base, dtype=np.int64)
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
        for linear in (False, True):
            which = np.where(minify, min_linear, mag_linear) == linear
            if not which.any():
                continue
            idx = np.flatnonzero(which)
            out[idx] = self._sample_levels(uv[idx], levels[idx], None if frac is None else frac[idx], linear)
        return out

    def _sample_levels(self, uv: np.ndarray, levels: np.ndarray, frac: np.ndarray | None,
                       linear: bool) -> np.ndarray:
        out = np.empty((uv.shape[0], 4), dtype=F32)
        top = len(self.levels) - 1
        for lv in np.unique(levels):
            idx = np.flatnonzero(levels == lv)
            value = self._filter(self.levels[lv], uv[idx], linear)
            if frac is not None and lv < top:
                f = frac[idx][:, None]
                upper = np.flatnonzero(f[:, 0] > 0)
                if upper.size:
                    nxt = self._filter(self.levels[lv + 1], uv[idx[upper]], linear)
                    value[upper] = value[upper] * (F32(1) - f[upper]) + nxt * f[upper]
            out[idx] = value
        return out


def make_sample_fn(bound: BoundSampler | None, quads: bool) -> SampleFn:
    """A SampleFn for the evaluator; `quads=True` when invocations come in 2x2 quad order (fragment stage)."""
    sampler = Sampler(bound.image if bound else None, bound.state if bound else SamplerState())
    return lambda coord, mode: sampler.sample(coord, mode, quads)
