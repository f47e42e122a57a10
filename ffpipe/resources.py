"""Where the shipped effects and GLSL templates are: inside the wheel, or at the top of a source checkout."""

from __future__ import annotations

from pathlib import Path

_PACKAGE = Path(__file__).resolve().parent


def _data_dir(folder: str) -> Path:
    installed = _PACKAGE / folder  # pip install . maps effects/ and templates/ into the package
    return installed if installed.is_dir() else _PACKAGE.parent / folder


def effects_dir() -> Path:
    """The folder of the effects ffpipe ships (velvet.fx and the other examples)."""
    return _data_dir("effects")


def templates_dir() -> Path:
    """The folder of the jinja2 GLSL templates."""
    return _data_dir("templates")
