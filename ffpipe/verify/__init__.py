"""Verify: compare the GPU image with the interpreter's and write a report a reader can judge alone."""

from .compare import Comparison, compare_images, coverage_from_two_clears
from .report import summary_text, write_report

__all__ = ["Comparison", "compare_images", "coverage_from_two_clears", "summary_text", "write_report"]
