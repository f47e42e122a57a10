"""The parameter semantics ffpipe binds from the scene: one table, names to values.

Each matrix semantic comes in four variants (plain, INVERSE, TRANSPOSE, INVERSETRANSPOSE) and the short
spellings FX Composer and the DirectX SDK samples use (WorldI, WorldT, WorldIT, ViewI ...). Matching is
case-insensitive, and an explicit index 0 (`WORLD0`) is accepted, as canonical_semantic() writes one.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .camera import SceneMatrices


@dataclass(frozen=True)
class SceneContext:
    """Everything a semantic can read: the frame's matrices, the time in seconds, and the render target's
    size in pixels (width, height), which pre-transformed (POSITIONT) vertices are mapped by."""

    matrices: SceneMatrices
    time: float = 0.0
    viewport: tuple[int, int] = (1, 1)


Getter = Callable[[SceneContext], np.ndarray]

# The matrix products, each under every spelling of its stem.
_PRODUCTS: dict[tuple[str, ...], Callable[[SceneMatrices], np.ndarray]] = {
    ("WORLD",): lambda m: m.world,
    ("VIEW",): lambda m: m.view,
    ("PROJECTION", "PROJ"): lambda m: m.projection,
    ("WORLDVIEW",): lambda m: m.world @ m.view,
    ("VIEWPROJECTION", "VIEWPROJ"): lambda m: m.view @ m.projection,
    ("WORLDVIEWPROJECTION", "WORLDVIEWPROJ"): lambda m: m.world @ m.view @ m.projection,
}

_VARIANTS: dict[tuple[str, ...], Callable[[np.ndarray], np.ndarray]] = {
    ("",): lambda a: a,
    ("INVERSE", "I"): np.linalg.inv,
    ("TRANSPOSE", "T"): np.transpose,
    ("INVERSETRANSPOSE", "IT"): lambda a: np.linalg.inv(a).T,
}


def _matrix_getter(product, variant) -> Getter:
    def get(ctx: SceneContext) -> np.ndarray:
        m = ctx.matrices
        f64 = SceneMatrices(*(x.astype(np.float64) for x in (m.world, m.view, m.projection)))
        return variant(product(f64)).astype(np.float32)
    return get


def _eye(ctx: SceneContext) -> np.ndarray:
    return np.append(ctx.matrices.eye, np.float32(1.0)).astype(np.float32)


def _time(ctx: SceneContext) -> np.ndarray:
    return np.float32(ctx.time).reshape(())


def _viewport(ctx: SceneContext) -> np.ndarray:
    return np.array(ctx.viewport, dtype=np.float32)


def _build_table() -> dict[str, Getter]:
    table: dict[str, Getter] = {}
    for stems, product in _PRODUCTS.items():
        for suffixes, variant in _VARIANTS.items():
            getter = _matrix_getter(product, variant)
            for stem in stems:
                for suffix in suffixes:
                    table[stem + suffix] = getter
    table.update({"CAMERAPOSITION": _eye, "VIEWPOSITION": _eye, "TIME": _time, "VIEWPORTPIXELSIZE": _viewport})
    return table


# Semantic (upper case) -> value from the scene: float4x4 matrices, float4 (x, y, z, 1) eye, scalar time,
# float2 (width, height) of the render target in pixels.
SEMANTICS: dict[str, Getter] = _build_table()


def semantic_key(semantic: str | None) -> str | None:
    """The SEMANTICS key a written semantic denotes (case-insensitive, `WORLD0` = WORLD), or None."""
    if not semantic:
        return None
    s = semantic.strip().upper()
    if s in SEMANTICS:
        return s
    stem = s.rstrip("0123456789")
    digits = s[len(stem):]
    if stem in SEMANTICS and digits and int(digits) == 0:
        return stem
    return None


def semantic_value(semantic: str | None, ctx: SceneContext) -> np.ndarray | None:
    """The scene's value for a semantic, or None when ffpipe does not bind that semantic."""
    key = semantic_key(semantic)
    return None if key is None else SEMANTICS[key](ctx)
