"""Assemble a shader, lower it for a pass with given states, and run it in the NumPy evaluator.

States are written as in an effect pass (`"PixelShaderConstant[0]": (0.5, 0.5, 0.5, 1.0)`, `"BumpEnvMat00[1]":
0.5`); samplers are functions of the coordinate, so a test can read back the address a texture read used.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ffpipe.back.numpy import evaluate
from ffpipe.diagnostics import Diagnostics, EffectError, Source, Span
from ffpipe.ffp.read import PassStates
from ffpipe.ffp.samplers import STAGE_SAMPLER
from ffpipe.ffp.states import lookup_state
from ffpipe.front.asm import AsmShader, assemble_block
from ffpipe.ir.module import Effect, Parameter, ParamRef, Pass, StateValue
from ffpipe.ir.nodes import FRAGMENT, VERTEX, Program
from ffpipe.ir.validate import validate_program

PATH = "t.fx"


def assemble(text: str, stage: str = FRAGMENT) -> AsmShader:
    source = Source(PATH, text)
    return assemble_block(text, lambda line, col, n: Span(source, line, col, n), Span(source, 1, 1, 1), stage, "t")


def error(text: str, stage: str = FRAGMENT, states: dict | None = None) -> str:
    """The rendered message of the located error that assembling (and lowering) `text` raises."""
    try:
        lower(text, stage, states)
    except EffectError as e:
        return e.render()
    raise AssertionError("no error")


def make_pass(states: dict | None) -> Pass:
    pass_ = Pass("P")
    for key, value in (states or {}).items():
        name, _, rest = key.partition("[")
        d = lookup_state(name)
        assert d is not None, name
        pass_.states[(d.name, int(rest[:-1]) if rest else None)] = StateValue(value, None)
    return pass_


def lower(text: str, stage: str = FRAGMENT, states: dict | None = None, params: dict | None = None,
          diagnostics: Diagnostics | None = None) -> tuple[Program, dict, Effect]:
    shader = assemble(text, stage)
    effect = Effect(Source(PATH, text))
    for name, (type_, value) in (params or {}).items():
        effect.parameters[name] = Parameter(name, type_, value=tuple(float(v) for v in value))
    constants: dict = {}
    program = shader.program_for(PassStates(effect, make_pass(states), diagnostics or Diagnostics()), constants)
    validate_program(program)
    return program, constants, effect


Sampler = Callable[[np.ndarray, str], np.ndarray]


def echo(coord: np.ndarray, mode: str) -> np.ndarray:
    """A texture whose texel at (u, v) is (u, v, 0, 1): reading it shows the address that was read."""
    uv = coord[:, :2] / coord[:, 3:4] if mode == "proj" else coord[:, :2]
    out = np.zeros((coord.shape[0], 4), dtype=np.float32)
    out[:, :2] = uv
    out[:, 3] = 1.0
    return out


def texel(*rgba: float) -> Sampler:
    """A texture of one colour."""
    return lambda coord, mode: np.tile(np.asarray(rgba, dtype=np.float32), (coord.shape[0], 1))


def run(text: str, stage: str = FRAGMENT, inputs: dict | None = None, states: dict | None = None,
        params: dict | None = None, samplers: dict[int, Sampler] | None = None, count: int | None = None,
        diagnostics: Diagnostics | None = None):
    """Outputs by semantic (and the killed mask) of `text` run for the given inputs."""
    program, constants, effect = lower(text, stage, states, params, diagnostics)
    uniforms = {}
    for var in program.uniforms:
        value = constants[var.name]
        if isinstance(value, ParamRef):
            param = effect.parameters[value.name]
            value = np.asarray(param.value, dtype=np.float32).reshape(param.type.value_shape)
        uniforms[var.name] = np.asarray(value, dtype=np.float32)
    fns = {STAGE_SAMPLER.format(n): fn for n, fn in (samplers or {}).items()}
    result = evaluate(program, {k: np.asarray(v, dtype=np.float32) for k, v in (inputs or {}).items()},
                      uniforms, fns, count)
    return result


def vs(body: str, profile: str = "vs_2_0", **inputs) -> np.ndarray:
    """oT0 of a vertex shader that reads v1 (TEXCOORD0) and v2 (TEXCOORD1) and computes r0 with `body`."""
    text = (f"{profile}\ndcl_position v0\ndcl_texcoord0 v1\ndcl_texcoord1 v2\nmov oPos, v0\n{body}\n"
            "mov oT0, r0\n")
    result = run(text, VERTEX, inputs={"TEXCOORD0": inputs.get("v1", A), "TEXCOORD1": inputs.get("v2", B)})
    return result.outputs["TEXCOORD0"][0]


def ps(body: str, profile: str = "ps_1_1", **kwargs) -> np.ndarray:
    """COLOR0 of a pixel shader `profile` + `body` (one invocation)."""
    result = run(f"{profile}\n{body}\n", FRAGMENT, **kwargs)
    return result.outputs["COLOR0"][0]


A = (0.5, -2.0, 3.0, 4.0)
B = (2.0, 0.25, -1.0, 0.5)
