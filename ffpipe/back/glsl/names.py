"""GLSL identifiers for IR variables: prefixed by role, so no HLSL name can hit a GLSL keyword or `gl_`.

IR variables are identified by object, not name (inlining can leave two locals called `t`), so the table
maps each Var to a name that is unique within the shader.
"""

from __future__ import annotations

import re

from ...ir.nodes import Var

# Role prefixes: attribute, varying, uniform, sampler, local, input copy, output.
ATTRIBUTE, VARYING, UNIFORM, SAMPLER, LOCAL, INPUT_COPY, OUTPUT = "a_", "v_", "u_", "s_", "l_", "i_", "o_"


def sanitize(name: str) -> str:
    """Letters, digits and single underscores only: GLSL reserves identifiers containing `__`."""
    clean = re.sub(r"[^A-Za-z0-9_]", "_", name)
    clean = re.sub(r"_{2,}", "_", clean).strip("_")
    return clean or "x"


class NameTable:
    """Hands out unique identifiers; `bind` ties a Var to one."""

    def __init__(self, reserved: tuple[str, ...] = ()) -> None:
        self._taken: set[str] = set(reserved)
        self._by_var: dict[int, str] = {}

    def fresh(self, prefix: str, name: str) -> str:
        base = prefix + sanitize(name)
        candidate, n = base, 1
        while candidate in self._taken:
            candidate = f"{base}_{n}"
            n += 1
        self._taken.add(candidate)
        return candidate

    def reserve(self, glsl_name: str) -> str:
        """Claim a fixed name (attributes and varyings are named by semantic, the same in every stage)."""
        self._taken.add(glsl_name)
        return glsl_name

    def bind(self, var: Var, glsl_name: str) -> str:
        self._by_var[id(var)] = glsl_name
        self._taken.add(glsl_name)
        return glsl_name

    def get(self, var: Var) -> str | None:
        return self._by_var.get(id(var))

    def __getitem__(self, var: Var) -> str:
        return self._by_var[id(var)]

    def __contains__(self, var: Var) -> bool:
        return id(var) in self._by_var
