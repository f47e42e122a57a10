"""Proof that `verify` can fail: known faults injected into the GLSL, the GPU's states or the interpreter,
each of which must turn a passing effect into a FAIL (`ffpipe verify --self-test`).

A fault that does not apply to an effect (no MODULATE4X to drop the x4 of) is *not applicable*. A fault that
applies but moves no byte of the faulty side's image by more than 1 LSB, nor by more than the two unmodified
back ends already differ (a wrong address mode on coordinates that never leave [0, 1], a dropped clamp the
framebuffer clamps anyway, (v, u) for (u, v) on a symmetric texture), is *invisible*: no comparison of
images could tell it from a correct render, and it is reported as such, not counted.
"""

from __future__ import annotations

import contextlib
import dataclasses
import re
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from ..ffp.states import ENUMS
from ..frame import Draw, DrawPass, Frame

TADDRESS, CULL = ENUMS["TADDRESS"], ENUMS["CULL"]
# A fault that moves no byte of its side's image by more than this, nor by more than the two unmodified
# back ends already differ, is below what any comparison can resolve.
INVISIBLE_LSB = 1


def _calls(text: str, name: str) -> Iterator[tuple[int, int, list[str]]]:
    """(start, end, arguments) of each call `name(...)` in GLSL text, arguments split at top-level commas."""
    for m in re.finditer(rf"\b{name}\(", text):
        depth, args, begin = 1, [], m.end()
        for i in range(m.end(), len(text)):
            ch = text[i]
            if ch == "(":
                depth += 1
            elif ch == ")":
                depth -= 1
                if depth == 0:
                    args.append(text[begin:i].strip())
                    yield m.start(), i + 1, args
                    break
            elif ch == "," and depth == 1:
                args.append(text[begin:i].strip())
                begin = i + 1


def _rewrite_calls(text: str, name: str, fn: Callable[[list[str]], str | None]) -> str:
    """`text` with each call `name(args)` replaced by fn(args) (None keeps it); innermost edits are not nested."""
    out, last = [], 0
    for start, end, args in _calls(text, name):
        if start < last:
            continue
        new = fn(args)
        if new is not None:
            out += [text[last:start], new]
            last = end
    return "".join(out) + text[last:]


def drop_scale(glsl: str) -> str:
    return re.sub(r"\b[24]\.0 \* \(", "(", glsl)


def swap_coordinates(glsl: str) -> str:
    return _rewrite_calls(glsl, "texture", lambda a: f"texture({a[0]}, ({a[1]}).yx{''.join(', ' + x for x in a[2:])})")


def drop_clamp(glsl: str) -> str:
    return _rewrite_calls(glsl, "clamp", lambda a: f"({a[0]})" if a[1:] == ["0.0", "1.0"] else None)


def half_texel_offset(glsl: str) -> str:
    return _rewrite_calls(glsl, "texture", lambda a: f"texture({a[0]}, ({a[1]}) + 0.5 / vec2(textureSize({a[0]}, 0))"
                                                     f"{''.join(', ' + x for x in a[2:])})")


GLSL_FAULTS: dict[str, tuple[str, Callable[[str], str]]] = {
    "dropped x4/x2": ("the GLSL loses the scale of MODULATE4X/2X (and ADDSIGNED2X, DOTPRODUCT3)", drop_scale),
    "swapped argument": ("each texture read takes (v, u) for (u, v)", swap_coordinates),
    "missing clamp": ("the GLSL drops its saturate clamps", drop_clamp),
    "half-texel offset": ("each texture read is moved by half a texel", half_texel_offset),
}

_WRONG_ADDRESS = {TADDRESS["WRAP"]: TADDRESS["CLAMP"], TADDRESS["MIRROR"]: TADDRESS["WRAP"],
                  TADDRESS["CLAMP"]: TADDRESS["WRAP"], TADDRESS["BORDER"]: TADDRESS["CLAMP"],
                  TADDRESS["MIRRORONCE"]: TADDRESS["WRAP"]}
_FLIPPED_CULL = {CULL["NONE"]: CULL["CCW"], CULL["CW"]: CULL["CCW"], CULL["CCW"]: CULL["CW"]}


def _map_passes(frame: Frame, fn: Callable[[DrawPass], DrawPass]) -> Frame:
    return dataclasses.replace(frame, draws=[Draw(d.geometry, [fn(p) for p in d.passes]) for d in frame.draws])


def wrong_address(frame: Frame) -> Frame:
    def fn(p: DrawPass) -> DrawPass:
        samplers = {name: dataclasses.replace(b, state=dataclasses.replace(
            b.state, address_u=_WRONG_ADDRESS[b.state.address_u], address_v=_WRONG_ADDRESS[b.state.address_v]))
            for name, b in p.samplers.items()}
        return dataclasses.replace(p, samplers=samplers)

    return _map_passes(frame, fn)


def flipped_cull(frame: Frame) -> Frame:
    def fn(p: DrawPass) -> DrawPass:
        render = dataclasses.replace(p.pass_.render, cull_mode=_FLIPPED_CULL[p.pass_.render.cull_mode])
        return dataclasses.replace(p, pass_=dataclasses.replace(p.pass_, render=render))

    return _map_passes(frame, fn)


GPU_FAULTS: dict[str, tuple[str, Callable[[Frame], Frame]]] = {
    "wrong address mode": ("the GPU samples with another address mode (WRAP as CLAMP, ...)", wrong_address),
    "flipped cull": ("the GPU culls the other winding", flipped_cull),
}
INTERP_FAULTS = {"interpreter texel offset": "the interpreter's sampler reads the texel to the right of the one "
                                             "asked for"}
FAULTS = {**{k: v[0] for k, v in GLSL_FAULTS.items()}, **{k: v[0] for k, v in GPU_FAULTS.items()}, **INTERP_FAULTS}


@contextlib.contextmanager
def injected(fault: str) -> Iterator[dict]:
    """Inject `fault` (a key of FAULTS) for the duration; the yielded dict's 'applied' says whether the fault
    changed anything (a GLSL rewrite that matched, a state that changed)."""
    import ffpipe.gpu.backend as gpu_backend
    from ffpipe.raster.sampler import _Level

    seen = {"applied": False}
    with contextlib.ExitStack() as stack:
        if fault in GLSL_FAULTS:
            rewrite = GLSL_FAULTS[fault][1]
            real_emit = gpu_backend.emit_pass

            def emit(*args, **kwargs):
                glsl = real_emit(*args, **kwargs)
                fragment = rewrite(glsl.fragment)
                seen["applied"] |= fragment != glsl.fragment
                return dataclasses.replace(glsl, fragment=fragment)

            stack.enter_context(_patched(gpu_backend, "emit_pass", emit))
        elif fault in GPU_FAULTS:
            change = GPU_FAULTS[fault][1]
            real_render = gpu_backend.GpuBackend.render

            def render(self, frame):
                seen["applied"] = True
                return real_render(self, change(frame))

            stack.enter_context(_patched(gpu_backend.GpuBackend, "render", render))
        elif fault in INTERP_FAULTS:
            real_data = _Level.data.func  # type: ignore[attr-defined]

            def shifted(self):  # texel (i + 1, j) where (i, j) is asked for, on every level
                seen["applied"] = True
                texels = real_data(self).reshape(self.height, self.width, 4)
                return np.roll(texels, -1, axis=1).reshape(-1, 4)

            stack.enter_context(_patched(_Level, "data", property(shifted)))
        else:
            raise KeyError(fault)
        yield seen


@contextlib.contextmanager
def _patched(owner, name: str, value) -> Iterator[None]:
    old = getattr(owner, name)
    setattr(owner, name, value)
    try:
        yield
    finally:
        setattr(owner, name, old)


@dataclass
class FaultResult:
    fault: str
    technique: str
    outcome: str  # "caught", "missed", "not applicable", "invisible"
    verdict: str


def self_test(effect, options) -> tuple[list, list[FaultResult]]:
    """Verify each technique of the effect unmodified, then with each fault; returns (the unmodified
    results, one FaultResult per technique and fault)."""
    from .. import api

    clean_all, results = [], []
    for tech, _ in api.select(effect, options.technique, options.pass_name):
        one = dataclasses.replace(options, technique=api.technique_label(effect, tech))
        clean = api.verify(effect, one)[0]
        clean_all.append(clean)
        for fault in FAULTS:
            with injected(fault) as seen:
                after = api.verify(effect, one)[0]
            interp_side = fault in INTERP_FAULTS
            side, original = (after.interp, clean.interp) if interp_side else (after.gpu, clean.gpu)
            change = int(np.abs(side.astype(np.int16) - original.astype(np.int16)).max())
            if not seen["applied"]:
                outcome = "not applicable"
            elif change <= max(INVISIBLE_LSB, max(clean.comparison.max_abs_diff.values())):
                outcome = "invisible"
            else:
                outcome = "caught" if after.comparison.verdict == "fail" else "missed"
            results.append(FaultResult(fault, clean.technique, outcome, after.comparison.verdict))
    return clean_all, results


def summary(results: list[FaultResult]) -> dict[str, int]:
    """How many faults were caught, missed, invisible, not applicable."""
    out = {k: 0 for k in ("caught", "missed", "invisible", "not applicable")}
    for r in results:
        out[r.outcome] += 1
    return out
