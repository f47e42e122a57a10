"""IR value types: scalars, vectors and matrices of float/int/bool, samplers (2D, cube, volume), and arrays.

Shapes follow HLSL: a vector is `(n,)`, a matrix `floatRxC` is `(R, C)` (R rows of C columns), a scalar `()`.
An array type (`float4 C[4]`) is its element's base and shape with a `length`; arrays have one dimension and
live only in variables: an expression reads one element (`ir.nodes.ArrayIndex`), never the whole array.
"""

from __future__ import annotations

from dataclasses import dataclass

# "sampler" is a 2D sampler; "samplerCUBE" and "sampler3D" read cube maps and volume textures.
SAMPLER_BASES = ("sampler", "samplerCUBE", "sampler3D")
BASES = ("float", "int", "bool", *SAMPLER_BASES)


@dataclass(frozen=True)
class Type:
    """A value type; `base` is one of BASES and `shape` its HLSL shape (an array's element shape when `length`
    is set)."""

    base: str
    shape: tuple[int, ...] = ()
    length: int | None = None

    @property
    def is_array(self) -> bool:
        return self.length is not None

    @property
    def element(self) -> Type:
        """The element type of an array (the type itself otherwise)."""
        return Type(self.base, self.shape)

    @property
    def value_shape(self) -> tuple[int, ...]:
        """The shape of a whole value as an array of numbers: `(length, *shape)` for an array, else `shape`."""
        return (self.length, *self.shape) if self.length is not None else self.shape

    @property
    def is_scalar(self) -> bool:
        return self.shape == () and self.base != "sampler" and self.length is None

    @property
    def is_vector(self) -> bool:
        return len(self.shape) == 1 and self.length is None

    @property
    def is_matrix(self) -> bool:
        return len(self.shape) == 2 and self.length is None

    @property
    def is_sampler(self) -> bool:
        return self.base in SAMPLER_BASES

    @property
    def size(self) -> int:
        """Number of components (1 for a scalar, R*C for a matrix, length times the element's for an array)."""
        n = 1
        for d in self.value_shape:
            n *= d
        return n

    @property
    def rows(self) -> int:
        return self.shape[0] if self.is_matrix else 1

    @property
    def cols(self) -> int:
        return self.shape[-1] if self.shape else 1

    def with_base(self, base: str) -> Type:
        return Type(base, self.shape, self.length)

    def __str__(self) -> str:
        if self.is_array:
            return f"{self.element}[{self.length}]"
        if self.is_sampler:
            return "sampler2D" if self.base == "sampler" else self.base
        if self.is_vector:
            return f"{self.base}{self.shape[0]}"
        if self.is_matrix:
            return f"{self.base}{self.shape[0]}x{self.shape[1]}"
        return self.base


FLOAT = Type("float")
INT = Type("int")
BOOL = Type("bool")
SAMPLER2D = Type("sampler")
SAMPLERCUBE = Type("samplerCUBE")
SAMPLER3D = Type("sampler3D")
FLOAT2 = Type("float", (2,))
FLOAT3 = Type("float", (3,))
FLOAT4 = Type("float", (4,))
FLOAT4X4 = Type("float", (4, 4))


def vec(n: int, base: str = "float") -> Type:
    """`floatN` (a scalar when n == 1, as HLSL treats float1)."""
    return Type(base, ()) if n == 1 else Type(base, (n,))


def mat(rows: int, cols: int, base: str = "float") -> Type:
    return Type(base, (rows, cols))


def array(element: Type, length: int) -> Type:
    """`element[length]`: an array of scalars, vectors or matrices (not of samplers or arrays)."""
    if element.is_array or element.is_sampler or length < 1:
        raise ValueError(f"no array of {length} {element}")
    return Type(element.base, element.shape, length)


def parse_type_name(name: str) -> Type | None:
    """The type an HLSL spelling names (`float3`, `half4x4`, `bool`, `sampler2D`), or None."""
    if name in ("sampler", "sampler2D", "sampler2d"):
        return SAMPLER2D
    if name == "samplerCUBE":
        return SAMPLERCUBE
    if name == "sampler3D":
        return SAMPLER3D
    for spelling, base in (("float", "float"), ("half", "float"), ("double", "float"), ("int", "int"),
                           ("uint", "int"), ("bool", "bool"), ("dword", "int")):
        if not name.startswith(spelling):
            continue
        rest = name[len(spelling):]
        if rest == "":
            return Type(base)
        if rest.isdigit() and len(rest) == 1 and 1 <= int(rest) <= 4:
            return vec(int(rest), base)
        if len(rest) == 3 and rest[1] == "x" and rest[0].isdigit() and rest[2].isdigit():
            r, c = int(rest[0]), int(rest[2])
            if 1 <= r <= 4 and 1 <= c <= 4:
                return mat(r, c, base)
    return None
