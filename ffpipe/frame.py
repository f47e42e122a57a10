"""What a back end is asked to draw: one fully bound frame. Both back ends take a Frame and return RGBA8.

Everything here is resolved data (arrays, typed states, IR programs), so a back end needs no effect file,
no scene logic and no other back end.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from .ir.module import Pass, SamplerState

# Primitive kinds a Geometry holds, and the vertices each primitive has. Strips and fans are turned into
# lists by the scene, which keeps D3D9's provoking (first) vertex first in every primitive.
TRIANGLES, LINES, POINTS = "triangles", "lines", "points"
PRIMITIVE_VERTICES = {TRIANGLES: 3, LINES: 2, POINTS: 1}


@dataclass
class Geometry:
    """An indexed primitive list; `attributes` maps canonical semantics (POSITION0, NORMAL0, TEXCOORD0,
    COLOR0, ...) to float32 arrays of shape (V, n); `indices` is int32 (N, k) with k the vertices of one
    `primitive` (3 triangles, 2 lines, 1 points). A primitive's first index is its provoking vertex."""

    attributes: dict[str, np.ndarray]
    indices: np.ndarray
    primitive: str = TRIANGLES

    @property
    def vertex_count(self) -> int:
        """V, the rows of every attribute (0 without attributes)."""
        return next(iter(self.attributes.values())).shape[0] if self.attributes else 0


TEXTURE_KINDS = ("2d", "cube", "volume")


@dataclass
class TextureImage:
    """RGBA8 texels exactly as uploaded: `levels[0]` is (H, W, 4) uint8, row 0 the top of the image;
    further levels are the mip chain (stored in the file, or box-filtered; present only when a sampler asks
    for mipmaps).

    `kind` "cube" and "volume" hold a cube map's six faces or a volume's slices: each level is (6, H, W, 4),
    faces in D3D9 order +X, -X, +Y, -Y, +Z, -Z, or (D, H, W, 4), slice 0 nearest w = 0. Cube samplers read
    "cube" images, volume samplers "volume" ones; the scene gives 2D samplers a "2d" image (the first face
    or slice).
    """

    levels: list[np.ndarray]
    kind: str = "2d"

    @property
    def width(self) -> int:
        return self.levels[0].shape[-2]

    @property
    def height(self) -> int:
        return self.levels[0].shape[-3]


@dataclass
class BoundSampler:
    """A program's sampler variable bound to an image (None: nothing bound, reads give (0, 0, 0, 1))."""

    image: TextureImage | None
    state: SamplerState


@dataclass
class DrawPass:
    """One pass with every uniform and sampler of its programs given a value.

    `uniforms` maps uniform variable names to float32 arrays of the variable's HLSL shape (matrices
    row-major, D3DXMATRIX convention); `samplers` maps sampler variable names to bound samplers.
    """

    pass_: Pass
    uniforms: dict[str, np.ndarray]
    samplers: dict[str, BoundSampler]


@dataclass
class Draw:
    """One draw call: its passes drawn in order over one geometry."""

    geometry: Geometry
    passes: list[DrawPass]


PIXEL_CENTER_MODES = ("d3d9", "gl")


@dataclass
class Frame:
    """Draws, in order, into one RGBA8 target with a depth buffer (cleared to 1)."""

    size: tuple[int, int]  # (width, height)
    draws: list[Draw]
    clear_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    pixel_center: str = "d3d9"

    @classmethod
    def single(cls, size: tuple[int, int], geometry: Geometry, passes: list[DrawPass],
               clear_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0),
               pixel_center: str = "d3d9") -> Frame:
        """A frame of one draw (what `ffpipe render` draws without a scene file)."""
        return cls(size, [Draw(geometry, passes)], clear_color, pixel_center)

    @property
    def width(self) -> int:
        return self.size[0]

    @property
    def height(self) -> int:
        return self.size[1]


# D3D9 owns top edges that pass through pixel centres, GL (llvmpipe) owns bottom ones, and the y flip between
# the two windows swaps them. Moving y down by one subpixel (1/256 px) less than half a pixel gives such
# edges the D3D9 owner (a full-screen quad covers row 0); left edges own in both, so x moves by exactly half.
_Y_SHIFT_PIXELS = 0.5 - 1.0 / 256.0


def half_pixel_offset(frame: Frame) -> tuple[np.float32, np.float32]:
    """Clip-space offset per unit w that moves D3D9 pixel centres onto GL's, or zero in "gl" mode.

    x moves right by half a pixel (+1/W in clip units) and y (up in GL) by -(127/256) px; both back ends
    add `offset * w` to clip x and y with these float32 values.
    """
    if frame.pixel_center == "gl":
        return np.float32(0.0), np.float32(0.0)
    ox = np.float32(1.0) / np.float32(frame.width)
    oy = np.float32(-2.0 * _Y_SHIFT_PIXELS) / np.float32(frame.height)
    return ox, oy


@dataclass
class Timings:
    """Seconds spent per part of the last frame (the interpreter fills vertex/raster/fragment)."""

    parts: dict[str, float] = field(default_factory=dict)


class Backend(Protocol):
    """A renderer: `render` returns (H, W, 4) uint8 with row 0 the top of the screen."""

    name: str

    def render(self, frame: Frame) -> np.ndarray: ...
