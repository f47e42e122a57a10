"""What the shader-constant states put into the constant registers an assembly shader reads.

`VertexShaderConstant[n]` (also `...F[n]` and `...1[n]`..`...4[n]`) and `PixelShaderConstant[n]` fill float
registers from n on: numbers four per register, a vector parameter one register, a matrix parameter one
register per column (D3DX keeps a matrix parameter column-major, so `m4x4 oPos, v0, c0` with
`VertexShaderConstant4[0] = <WorldViewProj>` computes `mul(v0, WorldViewProj)`). `...I[n]` fills integer
registers (four numbers each) and `...B[n]` boolean ones (one each). The states are read as the pass sees
them: its own, else what the device holds (the host, or an earlier pass of the technique). A shader's own
`def` wins over both; a register nothing sets reads 0, with a warning.
"""

from __future__ import annotations

from ...diagnostics import EffectError, Span
from ...ffp import build as b
from ...ffp.program_builder import ProgramBuilder, UniformValue
from ...ffp.read import PassStates
from ...ir.module import Parameter, ParamRef, StateValue
from ...ir.nodes import VERTEX, ArrayIndex, Const, Expr, Index
from ...ir.types import FLOAT4, INT, mat, vec
from .assemble import Shader

FLOAT_SUFFIXES = ("", "F", "1", "2", "3", "4")
# How far below a register a state that fills it may start (a 16-register list fills c<n>..c<n+15>).
_REACH = 64


def state_stem(stage: str) -> str:
    return "VertexShaderConstant" if stage == VERTEX else "PixelShaderConstant"


class Registers:
    """The constant registers of one stage as one pass's states set them."""

    def __init__(self, states: PassStates, stage: str):
        self.states = states
        self.stage = stage
        self.stem = state_stem(stage)

    def _covering(self, n: int, suffixes: tuple[str, ...], per_register: int) -> tuple[StateValue, int] | None:
        """The state that sets register n and n's place in its value (the pass's own states first)."""
        for lookup in (self.states.own, self.states.get):
            for start in range(n, max(-1, n - _REACH), -1):
                for suffix in suffixes:
                    sv = lookup(self.stem + suffix, start)
                    if sv is not None and n - start < self._registers(sv.value, per_register):
                        return sv, n - start
        return None

    def _registers(self, value: object, per_register: int) -> int:
        if isinstance(value, ParamRef):
            param = self.states.effect.parameters.get(value.name)
            if param is None:
                return 0
            if per_register == 1:
                return param.type.size
            return _per_element(param) * (param.type.length or 1)
        if isinstance(value, tuple):
            return -(-len(value) // per_register)
        return 0

    def set_numbers(self) -> set[int]:
        """The float registers any state the pass sees sets (for sizing a relatively addressed file)."""
        keys = list(self.states.pass_.states) + list(getattr(self.states.device, "states", {}) or {})
        found: set[int] = set()
        for name, index in keys:
            if index is not None and name in {self.stem + s for s in FLOAT_SUFFIXES}:
                sv = self.states.get(name, index)
                if sv is not None:
                    found.update(range(index, index + self._registers(sv.value, 4)))
        return found

    def float_register(self, n: int, f: ProgramBuilder, constants: dict[str, UniformValue]) -> Expr | None:
        """c<n> as the states set it (a uniform), or None."""
        found = self._covering(n, FLOAT_SUFFIXES, 4)
        if found is None:
            return None
        sv, k = found
        if isinstance(sv.value, ParamRef):
            return _parameter_register(self.states.effect.parameters[sv.value.name], k, f)
        assert isinstance(sv.value, tuple)
        numbers = (tuple(sv.value[4 * k: 4 * k + 4]) + (0.0,) * 4)[:4]
        return b.ref(f.uniform(f"{'vs' if self.stage == VERTEX else 'ps'}_c{n}", FLOAT4, numbers))

    def integer(self, shader: Shader, n: int, span: Span) -> tuple[int, int, int]:
        """i<n> as (count, start, step) for rep and loop."""
        value = shader.ints.get(n)
        if value is None:
            found = self._covering(n, ("I",), 4)
            if found is not None:
                numbers = self._numbers(found[0], "I")
                value = tuple(int(x) for x in (numbers[4 * found[1]: 4 * found[1] + 4] + (0.0,) * 4)[:4])
        if value is None:
            self.states.diagnostics.warn(f"i{n} is read but neither defi nor {self.stem}I[{n}] sets it; "
                                         "it reads 0", span)
            value = (0, 0, 0, 0)
        count, start, step = value[:3]
        if not 0 <= count <= 255:
            raise EffectError(f"i{n}.x = {count} is not a loop count (0..255)", span)
        return count, start, step

    def boolean(self, shader: Shader, n: int, span: Span) -> bool:
        if n in shader.bools:
            return shader.bools[n]
        found = self._covering(n, ("B",), 1)
        if found is None:
            self.states.diagnostics.warn(f"b{n} is read but neither defb nor {self.stem}B[{n}] sets it; "
                                         "it reads false", span)
            return False
        return self._numbers(found[0], "B")[found[1]] != 0

    def _numbers(self, sv: StateValue, suffix: str) -> tuple[float, ...]:
        """An integer or boolean state's numbers (a parameter gives its initializer: these registers decide
        the shader's flow, which is fixed when the pass is compiled)."""
        if isinstance(sv.value, ParamRef):
            return tuple(self.states.parameter_value(sv.value, f"{self.stem}{suffix}"))
        assert isinstance(sv.value, tuple)
        return sv.value


def _per_element(param: Parameter) -> int:
    """Registers one value (one element of an array) of a parameter fills: a matrix one per column."""
    return param.type.cols if param.type.element.is_matrix else 1


def _parameter_register(param: Parameter, k: int, f: ProgramBuilder) -> Expr:
    """Register k of a parameter: a matrix's column k, or the vector / scalar itself, padded with 0; of an
    array parameter, that register of element k // (registers per element)."""
    var = f.uniform(param.name, param.type, ParamRef(param.name))
    value: Expr = b.ref(var)
    element = param.type.element
    if param.type.is_array:
        value = ArrayIndex(var, Const(INT, (float(k // _per_element(param)),)))
        k %= _per_element(param)
    if element.is_matrix:
        columns = b.call("transpose", value, type_=mat(element.cols, element.rows))
        value = Index(columns, k, vec(element.rows))
    size = value.type.size
    return value if size == 4 else b.float4(value, *([0.0] * (4 - size)))
