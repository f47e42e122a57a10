"""D3D9 shader assembly (`asm { vs_1_1 ... }`, `PixelShader ps = asm { ps_1_4 ... };`) into the one IR.

`syntax` parses the text with the grammar in asm.lark, `assemble` checks it against its model
(`profiles`) and the instruction table (`instructions`), and `lower` gives the IR program of each pass that
uses it: the pass's constant states (`constants`) and bump-mapping states complete it. `AsmShader` is what a
VertexShader / PixelShader state holds until `ffp.lower_pass` asks it for a pass's program.
"""

from __future__ import annotations

from ...diagnostics import Span
from ...ir.module import PassShader
from ...ir.nodes import Program
from .assemble import Shader, assemble
from .constants import state_stem
from .lower import lower_shader
from .syntax import Locate

__all__ = ["AsmShader", "Shader", "assemble_block"]


class AsmShader(PassShader):
    """A checked assembly shader as a state value; its program is built per pass."""

    def __init__(self, shader: Shader):
        self.shader = shader
        self.name = shader.name
        self.span = shader.span
        self.consumes = (state_stem(shader.stage),)

    @property
    def profile(self) -> str:
        return self.shader.profile.name

    def program_for(self, states: object, constants: dict) -> Program:
        return lower_shader(self.shader, states, constants)  # type: ignore[arg-type]

    def __repr__(self) -> str:
        return f"<asm {self.shader.profile.name} {self.name}>"


def assemble_block(text: str, locate: Locate, span: Span, stage: str, name: str) -> AsmShader:
    """Parse and check the text of one `asm { ... }` block (at `span`) as a `stage` shader named `name`."""
    return AsmShader(assemble(text, locate, span, stage, name))
