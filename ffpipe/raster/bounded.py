"""The interpreter with error bounds: the same frame as `InterpBackend`, drawn by the bounded evaluator.

The image is the reference image, byte for byte (the bounded evaluator computes values with the plain
evaluator's functions, and the raster stages are the same calls). Beside it come, per pixel and channel,
the bound in LSB of how far another correct back end may be from it, whether the pixel was *ambiguous*
(a sample with several admissible texels or levels, or a discard on its threshold) and the provenance of
its bound (label numbers into `labels`).

Inputs of the error model (documented in docs/verification.md):
- vertex attributes and uniforms are exact; every IR operation adds its rounding allowance (bounds.py);
- interpolation: each varying's bound at a vertex is interpolated with the same weights as the value, plus
  `INTERP_REL` of the primitive's largest corner magnitude (relative to the corners, not to the result);
- texture reads: sampler_bounds.py;
- the stored colour: clamped, then `floor(255 e) + 1` LSB (the +1 is the 8-bit rounding); blending reads
  the stored bytes with their bounds and adds `BLEND_LSB` for fixed-point blend arithmetic.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..back.numpy.bounds import NO_LABEL, Bounded, Labels, compile_bounded, evaluate_bounded
from ..diagnostics import UsageError
from ..frame import POINTS, DrawPass, Frame, Geometry, half_pixel_offset
from ..ir.module import RenderState
from ..ir.rewrite import takes_derivatives
from .assemble import rasterize_draw
from .coverage import Quads
from .cube import texture_sampler
from .cube_bounds import bounded_texture_fn
from .merge import DEPTH_TESTS, Target, _pick, _sorted_rounds, blend, to_bytes, unit
from .pipeline import (
    FRAGMENT_CHUNK_QUADS,
    _fragment_inputs,
    _rgba,
    _varying_table,
    _width,
    flat_columns,
    sprite_semantics,
)
from .points import point_sizes

F32 = np.float32
INTERP_REL = 2.0 ** -17
BLEND_LSB = 1


@dataclass
class BoundedImage:
    """What `render_bounded` returns; every per-pixel array has row 0 at the top of the screen."""

    image: np.ndarray  # (H, W, 4) uint8: the reference image
    bound: np.ndarray  # (H, W, 4) int32 LSB
    ambiguous: np.ndarray  # (H, W) bool
    src: np.ndarray  # (H, W, 4) int32 label of the bound's largest source (-1: none)
    amp: np.ndarray  # (H, W, 4) int32 label of its largest amplifier (-1: none)
    gain: np.ndarray  # (H, W, 4) float32 that amplifier's factor
    labels: Labels
    drawn: np.ndarray  # (H, W) bool: a fragment was written there (exact, unlike coverage read from two clears)


class _BoundTarget:
    """Beside the reference Target: bound in LSB, ambiguity and provenance per pixel (GL row order)."""

    def __init__(self, target: Target):
        n = target.width * target.height
        self.bound = np.zeros((n, 4), dtype=np.int32)
        self.ambiguous = np.zeros(n, dtype=bool)
        self.src = np.full((n, 4), NO_LABEL, dtype=np.int32)
        self.amp = np.full((n, 4), NO_LABEL, dtype=np.int32)
        self.gain = np.ones((n, 4), dtype=F32)
        self.drawn = np.zeros(n, dtype=bool)

    def flipped(self, a: np.ndarray, width: int, height: int) -> np.ndarray:
        return a.reshape(height, width, *a.shape[1:])[::-1].copy()


def render_bounded(frame: Frame) -> BoundedImage:
    """Draw `frame` with bounds (every primitive kind the interpreter draws)."""
    target = Target(frame.width, frame.height, frame.clear_color)
    bt = _BoundTarget(target)
    labels = Labels()
    rounding_label = labels.add("the 8-bit rounding of the stored colour")
    for call in frame.draws:
        for draw in call.passes:
            _draw(frame, call.geometry, draw, target, bt, labels, rounding_label)
    w, h = frame.width, frame.height
    return BoundedImage(target.image(), bt.flipped(bt.bound, w, h), bt.flipped(bt.ambiguous, w, h),
                        bt.flipped(bt.src, w, h), bt.flipped(bt.amp, w, h), bt.flipped(bt.gain, w, h), labels,
                        bt.flipped(bt.drawn, w, h))


def _draw(frame: Frame, geometry: Geometry, draw: DrawPass, target: Target, bt: _BoundTarget, labels: Labels,
          rounding_label: int) -> None:
    """One pass as `InterpBackend._draw` draws it, every varying with an error column beside it."""
    pass_ = draw.pass_
    if pass_.vertex is None or pass_.fragment is None:
        raise UsageError(f"pass '{pass_.name}' has no vertex or fragment program")
    vprog, fprog = compile_bounded(pass_.vertex, labels), compile_bounded(pass_.fragment, labels)
    vsamplers = {s.name: bounded_texture_fn(texture_sampler(draw.samplers.get(s.name)), False)
                 for s in pass_.vertex.samplers}
    res = evaluate_bounded(vprog, geometry.attributes, draw.uniforms, vsamplers, count=geometry.vertex_count)
    if "POSITION0" not in res.outputs:
        raise UsageError(f"vertex program of pass '{pass_.name}' writes no POSITION")
    pos = res.outputs["POSITION0"].v.astype(F32)
    ox, oy = half_pixel_offset(frame)
    pos[:, 0] = pos[:, 0] + ox * pos[:, 3]
    pos[:, 1] = pos[:, 1] + oy * pos[:, 3]
    table, layout = _varying_table({sem: b.v for sem, b in res.outputs.items()}, pass_.fragment.inputs)
    errors, column_src = _error_columns(res.outputs, layout, labels)
    k = table.shape[1]
    wide = np.concatenate([table, errors], axis=1)
    # The error of field SEM sits in columns k.. as the field "bound SEM"; it is interpolated as the value is.
    wide_layout = [*layout, *((f"bound {sem}", k + col, shape) for sem, col, shape in layout)]
    flat = flat_columns(layout, k, pass_.render)
    sizes = None
    if geometry.primitive == POINTS:
        psize = res.outputs.get("PSIZE0")
        sizes = point_sizes(None if psize is None else psize.v, pass_.render, geometry.vertex_count)
    raster = rasterize_draw(geometry, pass_.render, pos, wide, frame.size, np.concatenate([flat, flat]), sizes)
    quads = raster.quads
    samplers = {s.name: texture_sampler(draw.samplers.get(s.name)) for s in pass_.fragment.samplers}
    helpers = any(s.needs_derivatives for s in samplers.values()) or takes_derivatives(pass_.fragment)
    fsamplers = {name: bounded_texture_fn(s, helpers) for name, s in samplers.items()}
    reads_vpos = any(v.semantic == "VPOS0" for v in pass_.fragment.inputs)
    sprite_inputs = sprite_semantics(pass_.fragment, raster)
    frags = []
    for start in range(0, quads.count, FRAGMENT_CHUNK_QUADS):
        part = Quads(*(a[start:start + FRAGMENT_CHUNK_QUADS] for a in (quads.tri, quads.x, quads.y, quads.mask)))
        tri, px, py, depth, inputs, covered = _fragment_inputs(frame, raster, wide_layout, part, helpers,
                                                               reads_vpos, sprite_inputs)
        bounded_inputs = {}
        for sem, col, shape in layout:
            e = np.abs(inputs[f"bound {sem}"]).astype(F32)
            # The other side's interpolation rounds relative to the primitive's largest corner, wherever
            # the pixel lies (a value interpolated to about 0 between corners 0 and 1 may come out -1e-9).
            width = _width(shape)
            corners = np.abs(raster.planes.corners[:, col:col + width][:, :, tri]).max(axis=0).T
            e = e + (F32(INTERP_REL) * corners).reshape(e.shape)
            # A varying that is not finite at a corner leaves no finite bound (interpolation orders differ).
            e = np.where(np.isfinite(e) & np.isfinite(inputs[sem]), e, np.inf).astype(F32)
            if sem in sprite_inputs:  # point-sprite coordinates: computed from the pixel, as exact as VPOS
                e = np.zeros_like(e)
            src = np.array(np.broadcast_to(column_src[col:col + _width(shape)].reshape(shape), e.shape))
            bounded_inputs[sem] = Bounded(inputs[sem], e, src, np.full(e.shape, NO_LABEL, dtype=np.int32),
                                          np.ones(e.shape, dtype=F32))
        if "VPOS0" in inputs:
            bounded_inputs["VPOS0"] = Bounded.exact(inputs["VPOS0"])
        fres = evaluate_bounded(fprog, bounded_inputs, draw.uniforms, fsamplers, tri.size, helpers)
        live = np.ones(tri.size, dtype=bool) if covered is None else covered.copy()
        maybe = np.zeros(tri.size, dtype=bool)
        if fres.kill_ambiguous is not None:
            maybe = live & fres.kill_ambiguous
        if fres.killed is not None:
            live &= ~fres.killed
        amb = maybe.copy()
        if fres.ambiguous_samples is not None:
            amb |= fres.ambiguous_samples
        out = fres.outputs.get("COLOR0")
        color = _rgba(None if out is None else out.v, tri.size)
        bc = _rgba_bound(out, tri.size)
        keep = np.flatnonzero(live | maybe)
        frags.append(tuple(np.take(c, keep, axis=0) for c in
                           (py * frame.width + px, tri, depth, color, *bc, amb, maybe & ~live, maybe & live)))
    if frags:
        cols = [np.concatenate(c) for c in zip(*frags, strict=True)]
        _merge_bounded(target, bt, *cols, pass_.render, rounding_label,
                       labels.add(f"blending (pass '{pass_.name}')"))


def _error_columns(outputs: dict[str, Bounded], layout, labels: Labels) -> tuple[np.ndarray, np.ndarray]:
    """(V, K) bounds beside the varying table: each field's bound at the vertex (inf where the value is not
    finite); and each column's provenance label, that of its worst vertex (or its interpolation)."""
    errors, column_src = [], []
    for sem, _, _ in layout:
        b = outputs[sem]
        n = b.v.shape[0]
        e = np.broadcast_to(b.e, b.v.shape).reshape(n, -1).astype(np.float64)
        mag = np.abs(b.v.astype(np.float64)).reshape(n, -1)
        errors.append(np.where(np.isfinite(mag), e, np.inf))
        src = np.broadcast_to(b.src, b.v.shape).reshape(n, -1)
        interp_label = labels.add(f"the interpolation of {sem}")
        worst = np.argmax(e, axis=0) if n else np.zeros(e.shape[1], dtype=np.intp)
        for c in range(e.shape[1]):
            carried = n and e[worst[c], c] > INTERP_REL * np.abs(mag[:, c]).max()
            column_src.append(int(src[worst[c], c]) if carried else interp_label)
    n = next(iter(outputs.values())).v.shape[0] if outputs else 0
    table = np.concatenate(errors, axis=1).astype(F32) if errors else np.zeros((n, 0), dtype=F32)
    return table, np.array(column_src, dtype=np.int32)


def _rgba_bound(out: Bounded | None, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The colour's bound and provenance as (n, 4), shaped as `_rgba` shapes the value (alpha 1 is exact)."""
    if out is None:
        z = np.zeros((n, 4), dtype=F32)
        lab = np.full((n, 4), NO_LABEL, dtype=np.int32)
        return z, lab, lab, np.ones((n, 4), dtype=F32)
    parts = []
    for a, fill, dtype in ((out.e, 0, F32), (out.src, NO_LABEL, np.int32), (out.amp, NO_LABEL, np.int32),
                           (out.gain, 1, F32)):
        c = np.broadcast_to(a, out.v.shape).astype(dtype).reshape(n, -1)
        if c.shape[1] == 1:
            c = np.repeat(c, 3, axis=1)
        if c.shape[1] < 4:
            c = np.concatenate([c, np.full((n, 4 - c.shape[1]), fill, dtype=dtype)], axis=1)
        parts.append(c[:, :4])
    return tuple(parts)  # type: ignore[return-value]


def _lsb(e: np.ndarray) -> np.ndarray:
    """A float bound as stored LSB: floor(255 e) + 1, the +1 for the 8-bit rounding; inf as 255."""
    with np.errstate(all="ignore"):
        lsb = np.floor(np.minimum(np.nan_to_num(e.astype(np.float64), nan=np.inf), 1.0) * 255.0 + 1e-6) + 1
    return np.minimum(lsb, 255).astype(np.int32)


def _corners(fn, s: np.ndarray, es: np.ndarray, d: np.ndarray, ed: np.ndarray, ref: np.ndarray) -> np.ndarray:
    """max |fn(s', d') - ref| over the corners of s +- es and d +- ed, with colour and alpha of each moved
    on their own (blending is monotone in each of the four separately)."""
    worst = np.zeros(ref.shape, dtype=F32)
    rgb = np.array([1, 1, 1, 0], dtype=F32)
    a = np.array([0, 0, 0, 1], dtype=F32)
    for sc in (-1, 1):
        for sa in (-1, 1):
            s2 = unit((s + es * (sc * rgb + sa * a)).astype(F32))
            for dc in (-1, 1):
                for da in (-1, 1):
                    d2 = np.clip(d + ed * (dc * rgb + da * a), 0, 1).astype(F32)
                    worst = np.maximum(worst, np.abs(fn(s2, d2).astype(np.float64) - ref).astype(F32))
    return worst


def _merge_bounded(target: Target, bt: _BoundTarget, pixel, prim, depth, color, ce, csrc, camp, cgain, amb,
                   maybe_dead, maybe_live, state: RenderState, rounding_label: int, blend_label: int) -> None:
    """The output merger of merge.merge, with each stored colour's bound: the same rounds and depth tests;
    fragments whose discard was ambiguous widen their pixel's bound to cover drawn and not drawn."""
    if pixel.size == 0:
        return
    drawn = ~maybe_dead
    order, rounds = _sorted_rounds(target, pixel, prim)
    cols = [_pick(c, order) for c in (pixel, depth, color, ce, csrc, camp, cgain, amb, drawn, maybe_live)]
    pixel, depth, color, ce, csrc, camp, cgain, amb, drawn, maybe_live = cols
    test = DEPTH_TESTS[state.z_func] if state.z_enable else None
    write_depth = state.z_enable and state.z_write
    mask = np.array([(state.color_write >> c) & 1 for c in range(4)], dtype=bool)
    for sel in rounds:
        p, d = _pick(pixel, sel), _pick(depth, sel)
        rows = np.arange(pixel.size) if sel is None else sel
        if test is not None:
            passed = test(d, target.depth[p])
            rows, p, d = rows[passed], p[passed], d[passed]
        live = drawn[rows]
        if write_depth:
            target.depth[p[live]] = d[live]
        if not mask.any() or p.size == 0:
            continue
        s = unit(color[rows].astype(F32, copy=False))
        es = ce[rows]
        old_bytes = np.take(target.color, p, axis=0)
        dst = old_bytes.astype(F32) / F32(255)
        ed = bt.bound[p].astype(F32) / F32(255)
        if state.alpha_blend:
            def fn(src, dstv):
                return blend(src, dstv, state)
            new = fn(s, dst)
            e = _corners(fn, s, es, dst, ed, new.astype(np.float64))
            new_bytes = to_bytes(new)
            lsb = _lsb(e) + BLEND_LSB
            from_dst = ed * 255 >= es * 255  # the destination's bound dominates: it keeps its provenance
        else:
            new_bytes = to_bytes(color[rows])
            e = _corners(lambda src, dstv: src, s, es, dst, ed, s.astype(np.float64))
            lsb = _lsb(e)
            from_dst = np.zeros(es.shape, dtype=bool)
        lsb = np.minimum(lsb, 255)
        src = np.where(from_dst, bt.src[p], np.where(e > 0, csrc[rows], rounding_label))
        amp = np.where(from_dst, bt.amp[p], np.where(e > 0, camp[rows], NO_LABEL))
        gain = np.where(from_dst, bt.gain[p], np.where(e > 0, cgain[rows], 1.0))
        if state.alpha_blend:
            src = np.where(from_dst | (e > 0), src, blend_label)
        new_bytes = np.where(mask[None, :], new_bytes, old_bytes)
        lsb = np.where(mask[None, :], lsb, bt.bound[p])
        # A fragment that may or may not have been discarded: its pixel may hold either outcome.
        either = ~live | maybe_live[rows]
        if either.any():
            gap = np.abs(new_bytes.astype(np.int32) - old_bytes.astype(np.int32))
            old_lsb = bt.bound[p]
            kept_lsb = np.where(live[:, None], lsb, old_lsb)
            other_lsb = np.where(live[:, None], old_lsb, lsb)
            lsb = np.where(either[:, None], np.maximum(kept_lsb, np.minimum(gap + other_lsb, 255)), lsb)
        final_bytes = np.where(live[:, None], new_bytes, old_bytes)
        target.color[p] = final_bytes
        changed = live[:, None] | either[:, None]
        bt.bound[p] = np.where(changed, lsb, bt.bound[p])
        bt.src[p] = np.where(changed, src, bt.src[p])
        bt.amp[p] = np.where(changed, amp, bt.amp[p])
        bt.gain[p] = np.where(changed, gain, bt.gain[p])
        bt.ambiguous[p] |= amb[rows] & (live | either)
        bt.drawn[p] |= live
