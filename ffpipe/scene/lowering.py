"""A technique's passes lowered for the device state a draw sits on, cached by (effect, passes, device key).

`load` lowers every pass on D3D9's default device. A draw lowers again on its own device: the scene's states
and the vertex format its vertices carry (the fixed-function stage reads a vertex colour only where there is
one). Lowering is deterministic, so equal keys give equal programs, and reusing the cached `Pass` objects keeps
the back ends' caches (keyed by program identity) warm from frame to frame.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence

from ..diagnostics import Diagnostics
from ..ffp.device import DeviceState, lower_technique
from ..ir.module import Effect, Pass, Technique

CACHE_SIZE = 256

# key -> (effect, technique, passes, lowered): the objects are kept so that their ids stay theirs.
_LOWERED: OrderedDict[tuple, tuple[Effect, Technique, tuple[Pass, ...], list[Pass]]] = OrderedDict()


def clear_lowering_cache() -> None:
    _LOWERED.clear()


def lowered_passes(effect: Effect, technique: Technique, passes: Sequence[Pass] | None, device: DeviceState,
                   diagnostics: Diagnostics | None = None) -> list[Pass]:
    """`passes` of `technique` (all when None, in order) lowered and validated on top of `device`; the
    effect's own passes are not changed. Warnings go to `diagnostics` the first time a key is lowered."""
    chosen = tuple(technique.passes if passes is None else passes)
    key = (id(effect), id(technique), tuple(id(p) for p in chosen), device.key())
    hit = _LOWERED.get(key)
    if hit is not None and hit[0] is effect and hit[1] is technique and all(
            a is b for a, b in zip(hit[2], chosen, strict=True)):
        _LOWERED.move_to_end(key)
        return hit[3]
    lowered = lower_technique(effect, technique, device, diagnostics or Diagnostics(), chosen)
    _LOWERED[key] = (effect, technique, chosen, lowered)
    while len(_LOWERED) > CACHE_SIZE:
        _LOWERED.popitem(last=False)
    return lowered
