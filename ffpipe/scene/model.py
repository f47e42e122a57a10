"""A scene: what a D3D9 application does around its effects. A render target of a size, a clear, a camera,
the device state it sets before drawing, and draws in order, each an effect (or none) over vertices or a mesh.

`Scene.load(path)` reads a scene file (scene_file.py); `Scene.from_dict` takes the same structure built in
code. Everything here is checked: the frame builder (scene_frame.py) reads it without re-checking.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..diagnostics import Diagnostics, Span
from ..ffp.read import Key
from ..ir.module import Effect, StateValue
from .camera import look_at_lh, perspective_fov_lh
from .vertex_formats import VertexElement
from .yaml_nodes import Located

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class Camera:
    """D3DXMatrixLookAtLH(eye, at, up) and D3DXMatrixPerspectiveFovLH(fov in degrees, vertical; the target's
    aspect; near, far)."""

    eye: Vec3 = (0.0, 0.0, -3.0)
    at: Vec3 = (0.0, 0.0, 0.0)
    up: Vec3 = (0.0, 1.0, 0.0)
    fov: float = 60.0
    near: float = 0.1
    far: float = 100.0

    def view(self) -> np.ndarray:
        return look_at_lh(self.eye, self.at, self.up)

    def projection(self, aspect: float) -> np.ndarray:
        return perspective_fov_lh(math.radians(self.fov), aspect, self.near, self.far)


@dataclass
class Vertices:
    """Inline vertices: the format as written and float32 attributes by canonical semantic."""

    format: list[VertexElement]
    attributes: dict[str, np.ndarray]

    @property
    def count(self) -> int:
        return next(iter(self.attributes.values())).shape[0]


@dataclass
class SceneDraw:
    """One draw call. `effect` None: the command's effect when it names one, else device state alone;
    `fixed_function` (`effect: null`): device state alone in any case. `states` are set on the device before
    the draw and stay set for later draws. Geometry: `vertices` drawn as `primitive` (a D3DPT_ name) through
    `indices`, or a built-in mesh / mesh file `mesh`. `parameters` keep their written values (they are read
    by the parameter's type when the effect is known); `where` holds the span of each key."""

    effect: Effect | None = None
    fixed_function: bool = False
    technique: str | None = None
    parameters: dict[str, Located] = field(default_factory=dict)
    textures: dict[str, Path] = field(default_factory=dict)
    states: dict[Key, StateValue] = field(default_factory=dict)
    primitive: str = "trianglelist"
    vertices: Vertices | None = None
    indices: np.ndarray | None = None
    mesh: str | None = None
    span: Span | None = None
    where: dict[str, Span | None] = field(default_factory=dict)


@dataclass
class Scene:
    """A render target of `size` (width, height) cleared to `clear` (RGBA; depth to 1), `camera` (None: the
    built-in camera of the first mesh drawn, or identity), the `device` state set before the draws, and the
    `draws` in order. `base_dir` anchors relative mesh paths; `path` is the scene file (None when built in
    code)."""

    size: tuple[int, int] = (640, 480)
    clear: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    camera: Camera | None = None
    device: dict[Key, StateValue] = field(default_factory=dict)
    draws: list[SceneDraw] = field(default_factory=list)
    base_dir: Path = field(default_factory=Path.cwd)
    path: Path | None = None

    @property
    def uses_command_effect(self) -> bool:
        """Whether a draw takes the effect the command names (it names none and is not `effect: null`)."""
        return any(d.effect is None and not d.fixed_function for d in self.draws)

    @classmethod
    def load(cls, path: str | Path, *, diagnostics: Diagnostics | None = None,
             defines: Mapping[str, str] | None = None, include_dirs: Sequence[str | Path] = ()) -> Scene:
        """A scene file; effects it names are loaded relative to it (with the preprocessor options given)."""
        from .scene_file import load_scene

        return load_scene(path, diagnostics=diagnostics, defines=defines, include_dirs=include_dirs)

    @classmethod
    def from_dict(cls, data: Mapping[str, object], base_dir: str | Path | None = None, *,
                  diagnostics: Diagnostics | None = None) -> Scene:
        """The structure of a scene file built in code (an effect may be a loaded `Effect`, vertex data a
        NumPy array); relative paths start at `base_dir` (the working directory by default)."""
        from .scene_file import scene_from_dict

        return scene_from_dict(data, base_dir, diagnostics=diagnostics)
