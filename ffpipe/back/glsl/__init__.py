"""GLSL back end: print IR programs as GLSL 3.30 core / GLSL ES 3.00 through the templates in templates/.

All Direct3D-to-GL conventions are in `conventions`; the shader skeletons are jinja2 templates; the
expression and statement printers are Python.
"""

from .emit import GlslPass, GlslStage, emit_pass, emit_program
from .glslang import glslang_available, glslang_validate
from .targets import TARGETS

__all__ = ["TARGETS", "GlslPass", "GlslStage", "emit_pass", "emit_program", "glslang_available",
           "glslang_validate"]
