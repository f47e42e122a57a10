"""NumPy back end: evaluates any IR Program on arrays of invocations (the interpreter's shader core)."""

from .compile import CompiledProgram, SampleFn, clear_cache, compile_program
from .evaluate import EvalResult, evaluate

__all__ = ["CompiledProgram", "EvalResult", "SampleFn", "clear_cache", "compile_program", "evaluate"]
