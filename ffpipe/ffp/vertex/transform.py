"""World, View and Projection for the fixed-function vertex stage, and the uniforms made from them.

`WorldTransform[0]`, `ViewTransform` and `ProjectionTransform` come from the pass, else from the host's
device state; one that neither sets is the scene's camera matrix (the WORLD, VIEW and PROJECTION
semantics). Their products are computed once per frame on the host (host_values.py), so the program
multiplies each vertex by one matrix: P_eye = P * (World * View), clip = P * (World * View * Projection),
N_eye = N * inverse-transpose(upper 3x3 of World * View).
"""

from __future__ import annotations

from ...ir.module import ParamRef
from ..host_values import MatrixFactor, MatrixProduct, TransformedVector
from ..read import PassStates

# The scene semantic that supplies a transform no state sets.
SCENE = {"WorldTransform": "WORLD", "ViewTransform": "VIEW", "ProjectionTransform": "PROJECTION"}


class Transforms:
    """The matrix factors of one pass: a literal or parameter from a state, or the scene's matrix."""

    def __init__(self, states: PassStates):
        self.states = states

    def _factor(self, name: str, index: int | None = None) -> MatrixFactor:
        value = self.states.matrix_or_ref(name, index)
        return SCENE[name] if value is None else value

    def world(self, n: int = 0) -> MatrixFactor:
        """WorldTransform[n]; an unset one is the scene's World for n = 0 and the identity above."""
        value = self.states.matrix_or_ref("WorldTransform", n)
        if value is None:
            return SCENE["WorldTransform"] if n == 0 else tuple(float(i == j) for i in range(4) for j in range(4))
        return value

    @property
    def view(self) -> MatrixFactor:
        return self._factor("ViewTransform")

    @property
    def projection(self) -> MatrixFactor:
        return self._factor("ProjectionTransform")

    def world_view(self, n: int = 0) -> MatrixProduct:
        return MatrixProduct((self.world(n), self.view))

    def world_view_projection(self) -> MatrixProduct:
        return MatrixProduct((self.world(0), self.view, self.projection))

    def normal_matrix(self, n: int = 0) -> MatrixProduct:
        return MatrixProduct((self.world(n), self.view), normal_matrix=True)

    def eye_vector(self, vector: tuple[float, ...] | ParamRef, w: float, normalize: bool) -> TransformedVector:
        """A world-space light position (w = 1) or direction (w = 0) in eye space: times View only."""
        return TransformedVector(vector, w, MatrixProduct((self.view,)), normalize)

    def is_orthogonal(self) -> bool | None:
        """Whether the projection's last column is (0, 0, 0, 1) (table fog then reads z, else w); None when
        only the binder knows (a parameter without an initializer); the scene's camera is a perspective."""
        value = self.projection
        if isinstance(value, str):
            return False
        if isinstance(value, ParamRef):
            param = self.states.effect.parameters.get(value.name)
            if param is None or param.value is None or len(param.value) != 16:
                return None
            value = tuple(param.value)
        return tuple(value[3::4]) == (0.0, 0.0, 0.0, 1.0)
