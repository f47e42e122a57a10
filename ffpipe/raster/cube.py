"""Cube map sampling for the interpreter: the face and its (u, v) from a direction, then a 2D read of that face.

The face is the direction's major axis (ties go to x, then y). Its coordinates follow D3D9's table (GL's is the
same), with ma the major component, |ma| its size, and (u, v) = (sc / |ma| + 1) / 2, (tc / |ma| + 1) / 2:

    face  major   sc   tc          face  major   sc   tc
    +X    x > 0   -z   -y          -X    x < 0   +z   -y
    +Y    y > 0   +x   +z          -Y    y < 0   +x   -z
    +Z    z > 0   +x   -y          -Z    z < 0   -x   -y

Each face is then read as a 2D image with CLAMP addressing: a filter footprint that crosses a face edge repeats
the edge texels of the face it started on instead of reading the neighbouring face. D3D9 hardware and GL
without seamless cube maps (the GPU path) behave so; GPUs that filter across seams differ there. The level of
detail follows llvmpipe: the quad's coarse direction differences, carried to each pixel's face (u, v).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..back.numpy import SampleFn
from ..ffp.states import ENUMS
from ..frame import BoundSampler, TextureImage
from ..ir.module import SamplerState
from .sampler import UNBOUND, Sampler, bound_sampler, fast_log2
from .volume import VolumeSampler

F32 = np.float32
CLAMP = ENUMS["TADDRESS"]["CLAMP"]


def pick_face(direction: np.ndarray) -> np.ndarray:
    """The face index (N,) of directions (N, 3), in D3D9 order +X, -X, +Y, -Y, +Z, -Z."""
    d = np.asarray(direction, dtype=F32)
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    ax, ay, az = np.abs(x), np.abs(y), np.abs(z)
    on_x = (ax >= ay) & (ax >= az)
    on_y = ~on_x & (ay >= az)
    axis = np.where(on_x, 0, np.where(on_y, 1, 2))
    ma = np.where(on_x, x, np.where(on_y, y, z))
    return axis * 2 + (ma < 0).astype(np.int64)


def face_axes(face: np.ndarray, d: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(sc, tc, |ma|-signed major) of vectors (N, 3) on the given faces: a linear map per face, so it also
    carries derivatives of the direction."""
    x, y, z = d[:, 0], d[:, 1], d[:, 2]
    sc = np.select([face == 0, face == 1, face == 5], [-z, z, -x], x)
    tc = np.select([face == 2, face == 3], [z, -z], -y)
    axis = face // 2
    sign = np.where(face % 2 == 1, F32(-1), F32(1))
    ma = np.select([axis == 0, axis == 1], [x, y], z) * sign  # |ma| for the direction itself
    return sc, tc, ma


def cube_face(direction: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(face index (N,) in D3D9 order +X, -X, +Y, -Y, +Z, -Z; face (u, v) (N, 2) float32) of directions (N, 3)."""
    d = np.asarray(direction, dtype=F32)
    face = pick_face(d)
    sc, tc, size = face_axes(face, d)
    with np.errstate(divide="ignore", invalid="ignore"):
        u = (sc / size + F32(1)) * F32(0.5)
        v = (tc / size + F32(1)) * F32(0.5)
    return face, np.stack([u, v], axis=1).astype(F32)


class CubeSampler:
    """Samples a "cube" TextureImage through one SamplerState: six 2D Samplers, one per face, all CLAMP."""

    def __init__(self, image: TextureImage | None, state: SamplerState):
        face_state = replace(state, address_u=CLAMP, address_v=CLAMP)
        self.state = state
        self.faces = [] if image is None else [
            Sampler(TextureImage([level[f] for level in image.levels]), face_state) for f in range(6)]

    @property
    def needs_derivatives(self) -> bool:
        return bool(self.faces) and self.faces[0].needs_derivatives

    def lod(self, direction: np.ndarray, face: np.ndarray, quads: bool) -> np.ndarray:
        """lambda per invocation: the quad's coarse derivatives of the direction, carried to each pixel's face
        (u, v) by the quotient rule du = (dsc |ma| - sc d|ma|) / (2 ma^2), then as a 2D read's."""
        n = direction.shape[0]
        if not quads or n % 4:
            return np.zeros(n, dtype=F32)
        q = direction.reshape(-1, 4, 3)
        size = F32(self.faces[0].levels[0].width)
        sc, tc, ma = face_axes(face, direction)
        rho2 = np.zeros(n, dtype=F32)
        for other in (1, 2):  # pixel (x+1, y), then (x, y+1), minus pixel (x, y)
            dd = np.repeat(q[:, other] - q[:, 0], 4, axis=0)
            dsc, dtc, dma = face_axes(face, dd)
            with np.errstate(all="ignore"):
                k = F32(0.5) / (ma * ma)
                du = (dsc * ma - sc * dma) * k * size
                dv = (dtc * ma - tc * dma) * k * size
            rho2 = np.maximum(rho2, (du * du + dv * dv).astype(F32))
        return F32(0.5) * fast_log2(rho2)

    def sample(self, coord: np.ndarray, mode: str = "plain", quads: bool = False) -> np.ndarray:
        """RGBA (N, 4) for directions (N, 3) ('plain') or (N, 4): 'proj' reads xyz / w, 'bias' / 'lod' take the
        bias / level in w."""
        coord = np.asarray(coord, dtype=F32)
        n = coord.shape[0]
        if not self.faces:
            return np.broadcast_to(UNBOUND, (n, 4)).copy()
        with np.errstate(divide="ignore", invalid="ignore"):
            direction = coord[:, :3] / coord[:, 3:4] if mode == "proj" else coord[:, :3]
        face, uv = cube_face(direction)
        # Each face reads with an explicit level: the one the whole quad's face (u, v) give (plus the call's
        # bias), or the call's own for 'lod'; the face sampler adds MipLODBias as a 2D read does.
        if mode == "lod":
            lam = coord[:, 3]
        else:
            lam = self.lod(direction, face, quads)
            if mode == "bias":
                lam = lam + coord[:, 3]
        face_coord = np.concatenate([uv, np.zeros((n, 1), F32), lam.reshape(n, 1).astype(F32)], axis=1)
        out = np.empty((n, 4), dtype=F32)
        for f in range(6):
            idx = np.flatnonzero(face == f)
            if idx.size:
                out[idx] = self.faces[f].sample(face_coord[idx], "lod")
        return out


def texture_sampler(bound: BoundSampler | None) -> Sampler | CubeSampler:
    """The sampler of a binding: a CubeSampler for a cube map, a VolumeSampler for a volume, else the 2D
    Sampler."""
    if bound is not None and bound.image is not None and bound.image.kind == "cube":
        return CubeSampler(bound.image, bound.state)
    if bound is not None and bound.image is not None and bound.image.kind == "volume":
        return VolumeSampler(bound.image, bound.state)
    return bound_sampler(bound)


def texture_sample_fn(bound: BoundSampler | None, quads: bool) -> SampleFn:
    sampler = texture_sampler(bound)
    return lambda coord, mode: sampler.sample(coord, mode, quads)
