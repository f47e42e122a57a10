"""Vertex and index buffers for the attributes a vertex shader reads, looked up by semantic."""

from __future__ import annotations

from typing import Any

import numpy as np

from ..back.glsl import GlslPass
from ..diagnostics import FfpipeError, UsageError
from ..frame import PRIMITIVE_VERTICES, Geometry


class MeshBuffers:
    """The buffers of one geometry for one frame; `release` frees them."""

    def __init__(self, ctx: Any, geometry: Geometry) -> None:
        self.ctx = ctx
        self.geometry = geometry
        self._vbos: dict[str, tuple[Any, int]] = {}
        self._objects: list[Any] = []
        indices = np.asarray(geometry.indices)
        per = PRIMITIVE_VERTICES.get(geometry.primitive)
        if per is None or indices.ndim != 2 or indices.shape[1] != per:
            raise UsageError(f"geometry indices of {geometry.primitive} must be (N, {per}), not {indices.shape}")
        counts = {np.asarray(a).shape[0] for a in geometry.attributes.values()}
        if len(counts) > 1:
            raise UsageError(f"geometry attributes have different vertex counts: {sorted(counts)}")
        vertices = counts.pop() if counts else 0
        if indices.size and (indices.min() < 0 or indices.max() >= vertices):
            raise UsageError(f"geometry indices must lie in [0, {vertices}), "
                             f"found {indices.min()}..{indices.max()}")
        self.index_count = indices.size
        self.ibo = self._keep(ctx.buffer(np.ascontiguousarray(indices, dtype=np.int32).tobytes()))

    def _keep(self, obj: Any) -> Any:
        self._objects.append(obj)
        return obj

    def _vbo(self, semantic: str) -> tuple[Any, int]:
        if semantic not in self._vbos:
            data = np.asarray(self.geometry.attributes[semantic], dtype=np.float32)
            data = data.reshape(data.shape[0], -1)
            if data.shape[1] > 4:
                raise UsageError(f"attribute {semantic} has {data.shape[1]} components (at most 4)")
            self._vbos[semantic] = (self._keep(self.ctx.buffer(np.ascontiguousarray(data).tobytes())),
                                    data.shape[1])
        return self._vbos[semantic]

    def vertex_array(self, program: Any, glsl: GlslPass, program_name: str = "") -> Any:
        """A VAO feeding `program`; missing attributes are an error that names them. Components the
        mesh lacks read GL's (and D3D's) defaults (0, 0, 0, 1)."""
        content = []
        for semantic, name in glsl.attributes.items():
            if semantic not in self.geometry.attributes:
                have = ", ".join(sorted(self.geometry.attributes)) or "none"
                raise UsageError(f"the mesh has no {semantic} attribute, which vertex program "
                                 f"'{program_name}' reads (the mesh has: {have})")
            if program.get(name, None) is None:  # the driver dropped it
                continue
            vbo, have = self._vbo(semantic)
            need = glsl.attribute_types[semantic].size
            fmt = f"{min(have, need)}f" + (f" {4 * (have - need)}x" if have > need else "")
            content.append((vbo, fmt, name))
        try:
            vao = self.ctx.vertex_array(program, content, index_buffer=self.ibo, index_element_size=4)
        except Exception as e:
            raise FfpipeError(f"cannot bind the mesh to vertex program '{program_name}': {e}") from None
        return self._keep(vao)

    def release(self) -> None:
        for obj in reversed(self._objects):
            obj.release()
        self._objects.clear()
        self._vbos.clear()
