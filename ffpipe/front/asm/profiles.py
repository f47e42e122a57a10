"""The shader models an assembly block may start with, and the registers each one has.

A model's `family` is what the instruction table lists instructions by: `vs_1`, `vs_2`, `vs_2x`, `vs_3`,
`ps_1_1`, `ps_1_2` (ps_1_2 and ps_1_3), `ps_1_4`, `ps_2`, `ps_2x`, `ps_3`.
"""

from __future__ import annotations

from dataclasses import dataclass

from ...ir.nodes import FRAGMENT, VERTEX


@dataclass(frozen=True)
class Profile:
    """One shader model: its canonical `name`, `stage`, `family` and register file (kind -> count)."""

    name: str
    stage: str
    family: str
    registers: dict[str, int]

    @property
    def pixel1(self) -> bool:
        """ps_1_1 .. ps_1_4, whose registers hold values in [-1, 1]."""
        return self.family.startswith("ps_1")

    @property
    def major(self) -> int:
        return int(self.name[3])

    @property
    def label(self) -> str:
        return "vertex" if self.stage == VERTEX else "pixel"


_VS1 = {"r": 12, "v": 16, "c": 96, "a": 1, "opos": 1, "od": 2, "ot": 8, "ofog": 1, "opts": 1}
_VS2 = {**_VS1, "c": 256, "i": 16, "b": 16, "al": 1}
_VS2X = {**_VS2, "r": 32, "p": 1}
_VS3 = {"r": 32, "v": 16, "c": 256, "a": 1, "i": 16, "b": 16, "al": 1, "p": 1, "o": 12, "s": 4}
_PS11 = {"r": 2, "t": 4, "v": 2, "c": 8}
_PS14 = {"r": 6, "t": 6, "v": 2, "c": 8}
_PS2 = {"r": 12, "t": 8, "v": 2, "c": 32, "s": 16, "oc": 4, "odepth": 1}
_PS2X = {**_PS2, "r": 32, "i": 16, "b": 16, "p": 1, "al": 1}
_PS3 = {"r": 32, "v": 10, "c": 224, "i": 16, "b": 16, "p": 1, "al": 1, "s": 16, "oc": 4, "odepth": 1,
        "vpos": 1, "vface": 1}

PROFILES: dict[str, Profile] = {p.name: p for p in (
    Profile("vs_1_1", VERTEX, "vs_1", _VS1),
    Profile("vs_2_0", VERTEX, "vs_2", _VS2),
    Profile("vs_2_x", VERTEX, "vs_2x", _VS2X),
    Profile("vs_3_0", VERTEX, "vs_3", _VS3),
    Profile("ps_1_1", FRAGMENT, "ps_1_1", _PS11),
    Profile("ps_1_2", FRAGMENT, "ps_1_2", _PS11),
    Profile("ps_1_3", FRAGMENT, "ps_1_2", _PS11),
    Profile("ps_1_4", FRAGMENT, "ps_1_4", _PS14),
    Profile("ps_2_0", FRAGMENT, "ps_2", _PS2),
    Profile("ps_2_x", FRAGMENT, "ps_2x", _PS2X),
    Profile("ps_3_0", FRAGMENT, "ps_3", _PS3),
)}
# Other spellings: DirectX 8's `vs.1.0`, and the software models, which ffpipe runs as their hardware twin.
ALIASES = {"vs_1_0": "vs_1_1", "ps_1_0": "ps_1_1", "vs_2_sw": "vs_2_x", "ps_2_sw": "ps_2_x",
           "vs_3_sw": "vs_3_0", "ps_3_sw": "ps_3_0"}

# Families by group, for the instruction table.
VS = frozenset({"vs_1", "vs_2", "vs_2x", "vs_3"})
VS2 = frozenset({"vs_2", "vs_2x", "vs_3"})
PS1 = frozenset({"ps_1_1", "ps_1_2", "ps_1_4"})
PS2 = frozenset({"ps_2", "ps_2x", "ps_3"})
PS = PS1 | PS2
ALL = VS | PS
FLOW = frozenset({"vs_2", "vs_2x", "vs_3", "ps_2x", "ps_3"})  # static flow control: if b, rep, loop, call
DYNAMIC = frozenset({"vs_2x", "vs_3", "ps_2x", "ps_3"})  # if_comp, break_comp, predication


def lookup_profile(word: str) -> Profile | None:
    """The model a version word names (`vs_1_1`, `vs.1.1`, `ps_2_x`; case-insensitive), or None."""
    key = word.lower().replace(".", "_")
    return PROFILES.get(ALIASES.get(key, key))
