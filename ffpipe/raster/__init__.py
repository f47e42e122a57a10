"""The reference pipeline: clipping, setup, coverage, interpolation, sampling and output merging in NumPy."""

from .pipeline import InterpBackend

__all__ = ["InterpBackend"]
