"""The GLSL dialects the back end writes: desktop GLSL 3.30 core and GLSL ES 3.00."""

from __future__ import annotations

from dataclasses import dataclass

from ...diagnostics import UsageError


@dataclass(frozen=True)
class Target:
    name: str
    version: str  # the text after `#version`
    es: bool  # ES needs default precision qualifiers


TARGETS: dict[str, Target] = {
    "glsl330": Target("glsl330", "330 core", es=False),
    "glsl300es": Target("glsl300es", "300 es", es=True),
}


def target(name: str) -> Target:
    try:
        return TARGETS[name]
    except KeyError:
        raise UsageError(f"unknown GLSL target '{name}'; choose one of {', '.join(TARGETS)}") from None
