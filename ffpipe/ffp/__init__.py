"""Fixed-function lowering: D3D9 pass states to typed render/sampler state and IR programs."""

from .lower import lower_pass

__all__ = ["lower_pass"]
