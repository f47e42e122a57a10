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

    def __init__(self, width: int, height: int, clear_color: tuple[float, float, float, float]) -> None:
        self.width, self.height = width, height
        clear = np.rint(np.clip(np.asarray(clear_color, dtype=F32), 0, 1) * F32(255)).astype(np.uint8)
        self.color = np.tile(clear, (height * width, 1))
        self.depth = np.ones(height * width, dtype=F32)

    def image(self) -> np.ndarray:
        """(H, W, 4) uint8 with row 0 the top of the screen."""
        return self.color.reshape(self.height, self.width, 4)[::-1].copy()


_ONE = F32(1.0)


def _alpha(a: np.ndarray) -> np.ndarray:
    """An (F, 1) alpha column as an (F, 4) factor."""
    return np.repeat(a, 4, axis=1)


def _src_alpha_saturate(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    f = np.minimum(src[:, 3:4], _ONE - dst[:, 3:4])
    return np.concatenate([np.repeat(f, 3, axis=1), np.ones_like(f)], axis=1)


# D3D blend factor -> (src, dst, constant) -> (F, 4) (or broadcastable) float32. BOTHSRCALPHA and
# BOTHINVSRCALPHA read as SRCALPHA and INVSRCALPHA here; `blend` sets the destination factor they imply.
BLEND_FACTORS: dict[int, Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]] = {
    BLEND["ZERO"]: lambda src, dst, k: np.zeros((1, 4), dtype=F32),
    BLEND["ONE"]: lambda src, dst, k: np.ones((1, 4), dtype=F32),
    BLEND["SRCCOLOR"]: lambda src, dst, k: src,
    BLEND["INVSRCCOLOR"]: lambda src, dst, k: _ONE - src,
    BLEND["SRCALPHA"]: lambda src, dst, k: _alpha(src[:, 3:4]),
    BLEND["BOTHSRCALPHA"]: lambda src, dst, k: _alpha(src[:, 3:4]),
    BLEND["INVSRCALPHA"]: lambda src, dst, k: _alpha(_ONE - src[:, 3:4]),
    BLEND["BOTHINVSRCALPHA"]: lambda src, dst, k: _alpha(_ONE - src[:, 3:4]),
    BLEND["DESTALPHA"]: lambda src, dst, k: _alpha(dst[:, 3:4]),
    BLEND["INVDESTALPHA"]: lambda src, dst, k: _alpha(_ONE - dst[:, 3:4]),
    BLEND["DESTCOLOR"]: lambda src, dst, k: dst,
    BLEND["INVDESTCOLOR"]: lambda src, dst, k: _ONE - dst,
    BLEND["SRCALPHASAT"]: lambda src, dst, k: _src_alpha_saturate(src, dst),
    BLEND["BLENDFACTOR"]: lambda src, dst, k: k[None, :],
    BLEND["INVBLENDFACTOR"]: lambda src, dst, k: (_ONE - k)[None, :],
}


def _factor(kind: int, src: np.ndarray, dst: np.ndarray, constant: np.ndarray) -> np.ndarray:
    """A D3D blend factor as (F, 4) (or broadcastable) float32."""
    fn = BLEND_FACTORS.get(kind)
    if fn is None:
        raise ValueError(f"unknown blend factor {kind}")
    return fn(src, dst, constant)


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


def unit(color: np.ndarray) -> np.ndarray:
    """clamp(v, 0, 1) with NaN read as 0 (what `np.nan_to_num` then `np.clip` give, in two cheaper passes)."""
    out = np.clip(color, F32(0), F32(1))
    np.copyto(out, F32(0), where=np.isnan(out))
    return out


def to_bytes(color: np.ndarray) -> np.ndarray:
    """round(clamp(v, 0, 1) * 255) as uint8, NaN as 0.

    Computed as round(clamp(v * 255, 0, 255)), the same bytes (checked for every float in [0, 1]), in place;
    fmax/fmin read NaN as the other operand, so NaN becomes 0 without a separate pass."""
    with np.errstate(over="ignore", invalid="ignore"):
        t = np.multiply(color, F32(255), dtype=F32)
    np.fmax(t, F32(0), out=t)
    np.fmin(t, F32(255), out=t)
    np.rint(t, out=t)
    return t.astype(np.uint8)


def fragment_order(pixel: np.ndarray, prim: np.ndarray) -> np.ndarray:
    """The permutation that sorts fragments by (pixel, primitive), keeping submission order within ties
    (what `np.lexsort((prim, pixel))` gives).

    The pipeline submits fragments in primitive order already; then sorting by (pixel, submission index) is
    the same order, and packing both into one unique int64 key lets NumPy's fast unstable sort do it (an
    unstable sort of unique keys is deterministic), several times faster than a stable or lexicographic one.
    """
    n = pixel.size
    bits = max(n - 1, 1).bit_length()
    in_order = bool(np.all(prim[1:] >= prim[:-1]))
    if in_order and int(pixel.min()) >= 0 and int(pixel.max()) < (1 << (62 - bits)):
        key = (pixel.astype(np.int64) << bits) | np.arange(n, dtype=np.int64)
        key.sort()
        return key & ((1 << bits) - 1)
    return np.lexsort((prim, pixel))


def _rank_in_pixel(pixel: np.ndarray) -> np.ndarray:
    """For fragments sorted by pixel: how many earlier fragments hit the same pixel (0, 1, 2, ...)."""
    index = np.arange(pixel.size)  # fragments sorted by pixel: runs of equal pixels
    first = np.empty(pixel.size, dtype=bool)
    first[0] = True
    np.not_equal(pixel[1:], pixel[:-1], out=first[1:])
    run_start = np.maximum.accumulate(np.where(first, index, 0))
    return index - run_start


def _rounds(rank: np.ndarray) -> list[np.ndarray | None]:
    """Positions (into the pixel-sorted fragments) of round 0, 1, ...: the k-th fragment of every pixel.
    None stands for every fragment (no pixel is hit twice, the common case of a single round)."""
    top = int(rank.max())
    if top == 0:
        return [None]
    # A stable sort of small integers (radix sort on int16) keeps each round in pixel order.
    by_round = np.argsort(rank.astype(np.int16 if top < 1 << 15 else np.int64), kind="stable")
    bounds = np.searchsorted(rank[by_round], np.arange(top + 2))
    return [by_round[bounds[k]:bounds[k + 1]] for k in range(top + 1)]


def _words(rgba8: np.ndarray) -> np.ndarray:
    """A (M, 4) uint8 array viewed as (M,) uint32, one word per pixel: NumPy gathers and scatters 1-D
    arrays of words many times faster than rows of 4 bytes (the bytes are only moved, never read as numbers)."""
    return np.ascontiguousarray(rgba8).view(np.uint32).reshape(-1)


def _pick(a: np.ndarray, sel: np.ndarray | None) -> np.ndarray:
    """Rows `sel` of `a` (all rows for None); np.take is much faster than fancy indexing for 2-D rows."""
    return a if sel is None else np.take(a, sel, axis=0)


def _sorted_rounds(target: Target, pixel: np.ndarray, prim: np.ndarray) -> tuple[np.ndarray | None,
                                                                                   list[np.ndarray | None]]:
    """The fragment order (None: keep it) and the rounds within that order (see `_rounds`).

    When no pixel is hit twice, which `np.bincount` tells in one pass, every order gives the same result:
    one round, and no sorting at all."""
    if int(pixel.min()) >= 0 and int(np.bincount(pixel, minlength=target.width * target.height).max()) == 1:
        return None, [None]
    order = fragment_order(pixel, prim)
    return order, _rounds(_rank_in_pixel(pixel[order]))


def merge(target: Target, pixel: np.ndarray, prim: np.ndarray, depth: np.ndarray, color: np.ndarray,
          state: RenderState) -> None:
    """Resolve fragments (flat GL pixel index, primitive order key, depth, colour (F, 4)) into `target`."""
    if pixel.size == 0:
        return
    order, rounds = _sorted_rounds(target, pixel, prim)
    pixel, depth = _pick(pixel, order), _pick(depth, order)
    test = DEPTH_TESTS[state.z_func] if state.z_enable else None
    write_depth = state.z_enable and state.z_write
    mask = np.array([(state.color_write >> c) & 1 for c in range(4)], dtype=bool)
    words = target.color.view(np.uint32).reshape(-1)  # a view: writes land in the target
    # Without blending a fragment's bytes do not depend on the target: convert them all at once, then
    # permute 32-bit words rather than float rows.
    src = unit(_pick(color, order).astype(F32, copy=False)) if state.alpha_blend else None
    opaque = None if state.alpha_blend else _pick(_words(to_bytes(color)), order)
    for sel in rounds:
        p, d = _pick(pixel, sel), _pick(depth, sel)
        if test is not None:
            passed = test(d, target.depth[p])
            if not passed.all():
                keep = np.flatnonzero(passed)
                sel = keep if sel is None else sel[keep]
                p, d = p[keep], d[keep]
            if write_depth:
                target.depth[p] = d
        if not mask.any() or p.size == 0:
            continue
        if src is not None:
            dst = np.take(target.color, p, axis=0).astype(F32) / F32(255)
            out = _words(to_bytes(blend(_pick(src, sel), dst, state)))
        else:
            assert opaque is not None
            out = _pick(opaque, sel)
        if not mask.all():
            old = np.take(target.color, p, axis=0)
            out = _words(np.where(mask[None, :], out.view(np.uint8).reshape(-1, 4), old))
        words[p] = out
