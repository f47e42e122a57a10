"""A program under construction, shared by the fixed-function vertex program, the stage-chain lowering and
the fog / alpha-test code appended after a compiled pixel shader."""

from __future__ import annotations

from dataclasses import replace

from ..ir.module import ParamRef
from ..ir.nodes import FRAGMENT, INPUT, LOCAL, OUTPUT, SAMPLER, UNIFORM, Assign, Expr, Program, Stmt, Var
from ..ir.types import FLOAT, SAMPLER2D, Type
from .host_values import HostValue

# What a uniform's value is: numbers, an effect parameter, or a value the binder computes (host_values.py).
UniformValue = tuple[float, ...] | ParamRef | HostValue


class ProgramBuilder:
    """A program under construction: declares each input/output/uniform/sampler/local once, on first use.

    Inputs are named `<input_prefix><semantic>` (lower case), outputs `out_<semantic>`. `extending` starts
    from a copy of a compiled program, whose statements run first; its inputs and uniforms are reused by
    semantic / name, and new names never clash with its own.
    """

    def __init__(self, name: str, constants: dict[str, UniformValue], stage: str = FRAGMENT,
                 input_prefix: str = ""):
        self.program = Program(stage, name)
        self.constants = constants
        self.input_prefix = input_prefix
        self.prologue: list[Stmt] = []
        self.body: list[Stmt] = []
        self._vars: dict[tuple[str, str], Var] = {}
        self._base: list[Stmt] = []
        self._taken: set[str] = set()

    @classmethod
    def extending(cls, program: Program, constants: dict[str, UniformValue]) -> ProgramBuilder:
        f = cls(program.name, constants, program.stage)
        f.program = replace(program, inputs=list(program.inputs), outputs=list(program.outputs),
                            uniforms=list(program.uniforms), samplers=list(program.samplers),
                            locals=list(program.locals), body=[])
        f._base = list(program.body)
        every = f.program.inputs + f.program.outputs + f.program.uniforms + f.program.samplers + f.program.locals
        f._taken = {v.name for v in every}
        for v in f.program.inputs:
            f._vars.setdefault((INPUT, v.semantic or v.name), v)
        for v in f.program.uniforms:
            f._vars.setdefault((UNIFORM, v.name), v)
        return f

    def _declare(self, kind: str, name: str, type_: Type, semantic: str | None, bucket: list[Var]) -> Var:
        key = (kind, semantic or name)
        var = self._vars.get(key)
        if var is None:
            fresh, k = name, 1
            while fresh in self._taken:
                fresh, k = f"{name}_{k}", k + 1
            var = Var(fresh, type_, kind, semantic)
            self._taken.add(fresh)
            self._vars[key] = var
            bucket.append(var)
        return var

    def input(self, semantic: str, type_: Type) -> Var:
        return self._declare(INPUT, f"{self.input_prefix}{semantic.lower()}", type_, semantic,
                             self.program.inputs)

    def output(self, semantic: str, type_: Type) -> Var:
        return self._declare(OUTPUT, f"out_{semantic.lower()}", type_, semantic, self.program.outputs)

    def uniform(self, name: str, type_: Type, value: UniformValue) -> Var:
        """A uniform whose value goes into the pass's constants."""
        self.constants[name] = value
        return self._declare(UNIFORM, name, type_, None, self.program.uniforms)

    def scalar_uniform(self, name: str, value: float | ParamRef) -> Var:
        """A float uniform for a float state: its value, or the parameter it names."""
        return self.uniform(name, FLOAT, value if isinstance(value, ParamRef) else (value,))

    def bound_uniform(self, name: str, type_: Type, semantic: str) -> Var:
        """A uniform the binder fills by `semantic` (WORLDVIEWPROJECTION, ...), so not a constant."""
        return self._declare(UNIFORM, name, type_, semantic, self.program.uniforms)

    def sampler(self, name: str) -> Var:
        return self._declare(SAMPLER, name, SAMPLER2D, None, self.program.samplers)

    def local(self, name: str, type_: Type, init: Expr | None = None) -> Var:
        fresh = (LOCAL, name) not in self._vars
        var = self._declare(LOCAL, name, type_, None, self.program.locals)
        if fresh and init is not None:
            self.prologue.append(Assign(var, init))
        return var

    def emit(self, stmt: Stmt) -> None:
        self.body.append(stmt)

    def finish(self) -> Program:
        self.program.body = self._base + self.prologue + self.body
        return self.program
