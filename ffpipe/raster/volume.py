"""Volume texture sampling for the interpreter: D3D9 filters and address modes in three dimensions.

A "volume" TextureImage level is (D, H, W, 4): slice 0 holds w in [0, 1 / D), as u runs along a row and v down
the rows. Texel centres sit at (i + 0.5) / N on each axis, AddressU/V/W address the three axes, and LINEAR is
the trilinear blend of the 8 texels around the coordinate: with fractions (fu, fv, fw) of the coordinate past
the lower texel centres, the texel (i + a, j + b, k + c) weighs (a ? fu : 1 - fu) (b ? fv : 1 - fv)
(c ? fw : 1 - fw). The level of detail is a 2D read's with the third derivative added to the lengths:
lambda = log2(max(|d(u W, v H, w D)/dx|, |d(u W, v H, w D)/dy|)) per quad. Mip levels are the ones stored
(each halves all three sizes); ffpipe builds no volume mip chain.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from ..frame import TextureImage
from ..ir.module import SamplerState
from .sampler import _UNIT_BYTES, TADDRESS, Sampler, _floor_index, _texel_index, address

F32 = np.float32


class _VolumeLevel:
    """One mip level as float32 texels (D*H*W, 4), converted on first use."""

    def __init__(self, texels: np.ndarray):
        self.depth, self.height, self.width = texels.shape[:3]
        self._texels = texels

    @cached_property
    def data(self) -> np.ndarray:
        return np.take(_UNIT_BYTES, self._texels.reshape(-1, 4))


class VolumeSampler(Sampler):
    """Samples a "volume" TextureImage through one SamplerState; coordinates are (u, v, w)."""

    DIMS = 3

    def __init__(self, image: TextureImage | None, state: SamplerState):
        self.state = state
        self.levels = [_VolumeLevel(lv) for lv in image.levels] if image is not None else []  # type: ignore[misc]
        self.border = np.asarray(state.border_color, dtype=F32)

    def extent(self, level: int) -> np.ndarray:
        lv = self.levels[level]
        return np.array([lv.width, lv.height, lv.depth], dtype=np.float64)  # type: ignore[attr-defined]

    def fetch3(self, level: _VolumeLevel, taps: list[tuple[np.ndarray, np.ndarray, np.ndarray]]) -> list[np.ndarray]:
        """Texels (N, 4) at the integer coordinates (x, y, z) of each tap."""
        st = self.state
        modes = (st.address_u, st.address_v, st.address_w)
        sizes = (level.width, level.height, level.depth)
        cache: dict[int, tuple[np.ndarray, np.ndarray | None]] = {}
        out = []
        for tap in taps:
            (x, out_x), (y, out_y), (z, out_z) = (
                cache.setdefault(id(i), address(i, n, m)) for i, n, m in zip(tap, sizes, modes, strict=True))
            texels = np.take(level.data, (z * level.height + y) * level.width + x, axis=0)
            outside = [o for o in (out_x, out_y, out_z) if o is not None]
            if outside and TADDRESS["BORDER"] in modes:
                texels = np.where(np.logical_or.reduce(outside)[:, None], self.border[None, :], texels)
            out.append(texels)
        return out

    def _filter(self, level, uvw: np.ndarray, linear: bool) -> np.ndarray:  # type: ignore[override]
        t = uvw * np.array([level.width, level.height, level.depth], dtype=F32)
        if not linear:
            return self.fetch3(level, [tuple(_texel_index(t[:, k]) for k in range(3))])[0]  # type: ignore[list-item]
        s = t - F32(0.5)
        fl = np.floor(s)
        lo = [_floor_index(fl[:, k]) for k in range(3)]
        hi = [i + 1 for i in lo]
        corners = [(a, b, c) for c in (0, 1) for b in (0, 1) for a in (0, 1)]  # x fastest, then y, then z
        taps = self.fetch3(level, [((lo, hi)[a][0], (lo, hi)[b][1], (lo, hi)[c][2]) for a, b, c in corners])
        f = (s - fl).astype(F32)
        fu, fv, fw = (f[:, k:k + 1] for k in range(3))
        one = F32(1)
        # Lerp along u for each (v, w) pair, then along v, then along w: a GPU's order of the same blends.
        rows = [taps[i] * (one - fu) + taps[i + 1] * fu for i in (0, 2, 4, 6)]
        planes = [rows[0] * (one - fv) + rows[1] * fv, rows[2] * (one - fv) + rows[3] * fv]
        return (planes[0] * (one - fw) + planes[1] * fw).astype(F32)

