"""Compile and link GLSL programs, cached by their source text (llvmpipe compiles lazily and slowly)."""

from __future__ import annotations

from typing import Any

from ..diagnostics import FfpipeError


class ShaderCompileError(FfpipeError):
    """The driver rejected generated GLSL: a bug in ffpipe's translation, so the message carries the
    driver log and both sources with line numbers."""

    def __init__(self, log: str, vertex: str, fragment: str) -> None:
        super().__init__("the GL driver rejected the generated GLSL:\n" + log.strip(),
                         notes=[f"vertex shader:\n{numbered(vertex)}",
                                f"fragment shader:\n{numbered(fragment)}"])
        self.log = log
        self.vertex = vertex
        self.fragment = fragment


def numbered(source: str) -> str:
    """The source with physical line numbers (driver messages after `#line` use effect lines instead)."""
    return "\n".join(f"{i:4d} | {line}" for i, line in enumerate(source.splitlines(), start=1))


class ProgramCache:
    def __init__(self, ctx: Any) -> None:
        self.ctx = ctx
        self._programs: dict[tuple[str, str], Any] = {}

    def get(self, vertex: str, fragment: str) -> Any:
        key = (vertex, fragment)
        program = self._programs.get(key)
        if program is None:
            try:
                program = self.ctx.program(vertex_shader=vertex, fragment_shader=fragment)
            except Exception as e:  # moderngl.Error carries the compile or link log
                raise ShaderCompileError(str(e), vertex, fragment) from None
            self._programs[key] = program
        return program

    def __len__(self) -> int:
        return len(self._programs)
