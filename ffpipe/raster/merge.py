"""Output merger: depth test, alpha blending and colour write mask against an RGBA8 target, in primitive order.

Fragments are sorted by (pixel, primitive); the k-th fragment of every pixel is then resolved in round k, all
pixels at once. Each round reads the depth and the stored bytes the previous round left, exactly the sequential
order a GPU guarantees, for every depth function and blend mode; the number of rounds is the depth complexity.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..ffp.states import ENUMS
from ..ir.module import RenderState

F32 = np.float32
CMP = ENUMS["CMP"]
BLEND = ENUMS["BLEND"]
BLENDOP = ENUMS["BLENDOP"]

DEPTH_TESTS: dict[int, Callable[[np.ndarray, np.ndarray], np.ndarray]] = {
    CMP["NEVER"]: lambda d, buf: np.zeros(d.shape, dtype=bool),
    CMP["LESS"]: np.less,
    CMP["EQUAL"]: np.equal,
    CMP["LESSEQUAL"]: np.less_equal,
    CMP["GREATER"]: np.greater,
    CMP["NOTEQUAL"]: np.not_equal,
    CMP["GREATEREQUAL"]: np.greater_equal,
    CMP["ALWAYS"]: lambda d, buf: np.ones(d.shape, dtype=bool),
}


class Target:
    """One RGBA8 colour buffer and a float32 depth buffer, rows in GL order (row 0 = bottom)."""

    def __init__(self, width: int, height: int, clear_color: tuple[float, float, float, float]):
        self.width, self.height = width, height
        clear = np.rint(np.clip(np.asarray(clear_color, dtype=F32), 0, 1) * F32(255)).astype(np.uint8)
        self.color = np.tile(clear, (height * width, 1))
        self.depth = np.ones(height * width, dtype=F32)

    def image(self) -> np.ndarray:
        """(H, W, 4) uint8 with row 0 the top of the screen."""
        return self.color.reshape(self.height, self.width, 4)[::-1].copy()


def _factor(kind: int, src: np.ndarray, dst: np.ndarray, constant: np.ndarray) -> np.ndarray:
    """A D3D blend factor as (F, 4) (or broadcastable) float32."""
    one = F32(1.0)
    sa, da = src[:, 3:4], dst[:, 3:4]
    if kind == BLEND["ZERO"]:
        return np.zeros((1, 4), dtype=F32)
    if kind == BLEND["ONE"]:
        return np.ones((1, 4), dtype=F32)
    if kind == BLEND["SRCCOLOR"]:
        return src
    if kind == BLEND["INVSRCCOLOR"]:
        return one - src
    if kind in (BLEND["SRCALPHA"], BLEND["BOTHSRCALPHA"]):
        return np.repeat(sa, 4, axis=1)
    if kind in (BLEND["INVSRCALPHA"], BLEND["BOTHINVSRCALPHA"]):
        return np.repeat(one - sa, 4, axis=1)
    if kind == BLEND["DESTALPHA"]:
        return np.repeat(da, 4, axis=1)
    if kind == BLEND["INVDESTALPHA"]:
        return np.repeat(one - da, 4, axis=1)
    if kind == BLEND["DESTCOLOR"]:
        return dst
    if kind == BLEND["INVDESTCOLOR"]:
        return one - dst
    if kind == BLEND["SRCALPHASAT"]:
        f = np.minimum(sa, one - da)
        return np.concatenate([np.repeat(f, 3, axis=1), np.ones_like(f)], axis=1)
    if kind == BLEND["BLENDFACTOR"]:
        return constant[None, :]
    if kind == BLEND["INVBLENDFACTOR"]:
        return (one - constant)[None, :]
    raise ValueError(f"unknown blend factor {kind}")


def blend(src: np.ndarray, dst: np.ndarray, state: RenderState) -> np.ndarray:
    """The blended colour (F, 4) float32 of source fragments over destination colours (both in [0, 1])."""
    constant = np.asarray(state.blend_factor, dtype=F32)
    src_kind, dst_kind = state.src_blend, state.dest_blend
    # BOTHSRCALPHA / BOTHINVSRCALPHA set the destination factor too and override DestBlend.
    if src_kind == BLEND["BOTHSRCALPHA"]:
        dst_kind = BLEND["INVSRCALPHA"]
    elif src_kind == BLEND["BOTHINVSRCALPHA"]:
        dst_kind = BLEND["SRCALPHA"]
    op = state.blend_op
    if op == BLENDOP["MIN"]:
        return np.minimum(src, dst)
    if op == BLENDOP["MAX"]:
        return np.maximum(src, dst)
    s = src * _factor(src_kind, src, dst, constant)
    d = dst * _factor(dst_kind, src, dst, constant)
    if op == BLENDOP["SUBTRACT"]:
        return s - d
    if op == BLENDOP["REVSUBTRACT"]:
        return d - s
    return s + d


def to_bytes(color: np.ndarray) -> np.ndarray:
    """round(clamp(v, 0, 1) * 255) as uint8."""
    return np.rint(np.clip(np.nan_to_num(color, nan=0.0), F32(0), F32(1)) * F32(255)).astype(np.uint8)


def merge(target: Target, pixel: np.ndarray, prim: np.ndarray, depth: np.ndarray, color: np.ndarray,
          state: RenderState) -> None:
    """Resolve fragments (flat GL pixel index, primitive order key, depth, colour (F, 4)) into `target`."""
    if pixel.size == 0:
        return
    order = np.lexsort((prim, pixel))
    pixel, depth, color = pixel[order], depth[order], color[order]
    first = np.r_[True, pixel[1:] != pixel[:-1]]
    starts = np.flatnonzero(first)
    rank = np.arange(pixel.size) - np.repeat(starts, np.diff(np.r_[starts, pixel.size]))
    by_round = np.argsort(rank, kind="stable")
    bounds = np.searchsorted(rank[by_round], np.arange(rank.max() + 2))
    src = np.clip(np.nan_to_num(color, nan=0.0), F32(0), F32(1)).astype(F32)
    test = DEPTH_TESTS[state.z_func] if state.z_enable else None
    write_depth = state.z_enable and state.z_write
    mask = np.array([(state.color_write >> c) & 1 for c in range(4)], dtype=bool)
    for k in range(bounds.size - 1):
        sel = by_round[bounds[k]:bounds[k + 1]]
        p = pixel[sel]
        if test is not None:
            passed = test(depth[sel], target.depth[p])
            sel, p = sel[passed], p[passed]
            if write_depth:
                target.depth[p] = depth[sel]
        if not mask.any() or sel.size == 0:
            continue
        s = src[sel]
        if state.alpha_blend:
            dst = target.color[p].astype(F32) / F32(255)
            out = to_bytes(blend(s, dst, state))
        else:
            out = to_bytes(s)
        if mask.all():
            target.color[p] = out
        else:
            target.color[p] = np.where(mask[None, :], out, target.color[p])
