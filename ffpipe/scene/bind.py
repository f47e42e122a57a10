"""Give every uniform of a pass a value: from `--set`, the scene (by semantic), the initializer, or the
lowering's internal constants.

Precedence for an effect parameter: a `--set` value wins; else a semantic ffpipe binds (the scene is
authoritative, as in FX Composer, even over an initializer); else the initializer; else an error that says
how to bind it. Internal `ffp_*` uniforms take `pass_.constants` (numbers, or a ParamRef resolved by the
same rules, or a product of matrices the binder computes: `ffp.host_values`) or, when the lowering gave them
a semantic, the scene value.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ..diagnostics import EffectError, UsageError, suggest
from ..ffp.host_values import MatrixProduct, TransformedVector, evaluate_host_value
from ..ffp.program_builder import UniformValue
from ..ir.module import Effect, Parameter, ParamRef, Pass
from ..ir.nodes import Program, Var
from ..ir.types import Type
from .semantics import SEMANTICS, SceneContext, semantic_key, semantic_value
from .values import parse_value

BOUND_SEMANTICS = ("WORLD", "VIEW", "PROJECTION", "WORLDVIEW", "VIEWPROJECTION", "WORLDVIEWPROJECTION",
                   "CAMERAPOSITION", "VIEWPOSITION", "TIME")

Override = str | np.ndarray | tuple | list | float | int


def parse_overrides(effect: Effect, sets: Mapping[str, Override] | None) -> dict[str, np.ndarray]:
    """Check every `--set` name against the effect's parameters and parse its value for that type."""
    out: dict[str, np.ndarray] = {}
    for name, raw in (sets or {}).items():
        param = effect.parameters.get(name)
        if param is None:
            if name in effect.textures or name in effect.samplers:
                raise UsageError(f"--set {name}: {name} is a texture or sampler; use --texture {name}=FILE")
            raise UsageError(f"--set {name}: the effect has no parameter '{name}'"
                             + suggest(name, effect.parameters))
        if isinstance(raw, str):
            out[name] = parse_value(raw, param.type, name)
        else:
            value = np.asarray(raw, dtype=np.float32)
            if value.size != param.type.size:
                raise UsageError(f"--set {name}: a {param.type} takes {param.type.size} number(s), "
                                 f"got {value.size}")
            out[name] = value.reshape(param.type.value_shape)
    return out


def check_binds(effect: Effect, binds: Mapping[str, str] | None) -> dict[str, str]:
    """Check every `--bind PARAM=SEMANTIC`: PARAM a parameter of the effect, SEMANTIC one ffpipe binds."""
    out: dict[str, str] = {}
    for name, semantic in (binds or {}).items():
        if name not in effect.parameters:
            raise UsageError(f"--bind {name}: the effect has no parameter '{name}'" + suggest(name, effect.parameters))
        if semantic_key(semantic) is None:
            raise UsageError(f"--bind {name}={semantic}: '{semantic}' is not a semantic ffpipe binds"
                             + suggest(semantic, SEMANTICS), notes=[f"ffpipe binds {', '.join(BOUND_SEMANTICS)} "
                                                                    "and their INVERSE/TRANSPOSE variants"])
        out[name] = semantic
    return out


def fit_value(value: np.ndarray, type_: Type, what: str) -> np.ndarray:
    """Cast a value to a variable's shape as HLSL does: a vector keeps its first components, a matrix its
    upper-left block, a scalar fills everything; a value too small for the variable is an error."""
    value = np.asarray(value, dtype=np.float32)
    target = type_.value_shape
    if value.shape == target:
        return value.copy()
    if value.ndim == 0:
        return np.full(target, value, dtype=np.float32)
    if len(target) == 0:
        return value.reshape(-1)[:1].reshape(())
    if len(target) == value.ndim and all(t <= s for t, s in zip(target, value.shape, strict=True)):
        return value[tuple(slice(0, t) for t in target)].copy()
    if value.size == type_.size:
        return value.reshape(target)
    raise UsageError(f"{what} gives a value of shape {value.shape}, which cannot fill a {type_}")


def _initializer(param: Parameter) -> np.ndarray:
    values = np.asarray(param.value, dtype=np.float32)
    if values.size == 1:
        return np.full(param.type.value_shape, values.reshape(()), dtype=np.float32)
    if values.size != param.type.size:
        raise EffectError(f"parameter '{param.name}' ({param.type}) has an initializer of {values.size} "
                          f"number(s); it needs {param.type.size}", param.span)
    return values.reshape(param.type.value_shape)


class UniformBinder:
    """Binds uniforms for one frame; parameter values are resolved once and shared by all passes."""

    def __init__(self, effect: Effect, ctx: SceneContext, overrides: Mapping[str, np.ndarray] | None = None,
                 binds: Mapping[str, str] | None = None):
        self.effect = effect
        self.ctx = ctx
        self.overrides = dict(overrides or {})
        self.binds = dict(binds or {})  # parameter -> semantic, from --bind (checked by check_binds)
        self._params: dict[str, np.ndarray] = {}

    def parameter(self, name: str) -> np.ndarray:
        """The value of an effect parameter (in its own type) by the module's precedence."""
        if name in self._params:
            return self._params[name]
        param = self.effect.parameters.get(name)
        if param is None:
            raise EffectError(f"'{name}' is not a parameter of the effect"
                              + suggest(name, self.effect.parameters))
        if name in self.overrides:
            value = fit_value(self.overrides[name], param.type, f"--set {name}")
        elif (scene := semantic_value(semantic := self.binds.get(name, param.semantic), self.ctx)) is not None:
            value = fit_value(scene, param.type, f"semantic {semantic} of '{name}'")
        elif param.value is not None:
            value = _initializer(param)
        else:
            raise self._unbound(param)
        self._params[name] = value
        return value

    def _unbound(self, param: Parameter) -> UsageError:
        size = param.type.size
        example = ",".join(["0"] * size) if size <= 4 else f"<{size} numbers>"
        how = f"bind it with --set {param.name}={example}, with --bind {param.name}=SEMANTIC, give it an " \
              "initializer, or give it a semantic ffpipe binds (WORLDVIEWPROJECTION, CAMERAPOSITION, TIME, ...)"
        if param.semantic and semantic_key(param.semantic) is None:
            why = f"its semantic '{param.semantic}' is not one ffpipe binds" + suggest(param.semantic,
                                                                                       BOUND_SEMANTICS)
        else:
            why = "it has no semantic and no initializer"
        return UsageError(f"parameter '{param.name}' ({param.type}) has no value: {why}", param.span,
                          notes=[how])

    def uniform(self, var: Var, constants: Mapping[str, UniformValue]) -> np.ndarray:
        """The value of one uniform variable of a program, in the variable's type."""
        if var.name in self.effect.parameters:
            return fit_value(self.parameter(var.name), var.type, f"parameter '{var.name}'")
        if var.name in constants:
            const = constants[var.name]
            if isinstance(const, ParamRef):
                return fit_value(self.parameter(const.name), var.type, f"parameter '{const.name}'")
            if isinstance(const, (MatrixProduct, TransformedVector)):
                return fit_value(evaluate_host_value(const, self._lookup), var.type, f"constant '{var.name}'")
            return fit_value(np.asarray(const, dtype=np.float32), var.type, f"constant '{var.name}'")
        scene = semantic_value(var.semantic, self.ctx)
        if scene is not None:
            return fit_value(scene, var.type, f"semantic {var.semantic} of '{var.name}'")
        raise EffectError(f"uniform '{var.name}' ({var.type}) is neither an effect parameter nor an internal "
                          "constant of the pass, and has no semantic ffpipe binds", var.span)

    def _lookup(self, factor: ParamRef | str) -> np.ndarray:
        """A host value's input: an effect parameter, or the scene's value for a semantic (WORLD, VIEW, ...)."""
        if isinstance(factor, ParamRef):
            return self.parameter(factor.name)
        value = semantic_value(factor, self.ctx)
        assert value is not None, factor
        return value

    def program(self, program: Program | None,
                constants: Mapping[str, UniformValue] | None = None) -> dict[str, np.ndarray]:
        if program is None:
            return {}
        return {v.name: self.uniform(v, constants or {}) for v in program.uniforms}

    def pass_(self, pass_: Pass) -> dict[str, np.ndarray]:
        """Uniforms of the pass's vertex and fragment programs (a name shared by both binds once)."""
        out = self.program(pass_.vertex, pass_.constants)
        out.update(self.program(pass_.fragment, pass_.constants))
        return out


def bind_pass(effect: Effect, pass_: Pass, ctx: SceneContext,
              sets: Mapping[str, Override] | None = None) -> dict[str, np.ndarray]:
    """dict uniform name -> float32 array of the variable's HLSL shape for one lowered pass."""
    return UniformBinder(effect, ctx, parse_overrides(effect, sets)).pass_(pass_)
