"""The strict GLSL check: run Khronos' glslangValidator over a shader (Mesa accepts more than the spec)."""

from __future__ import annotations

import shutil
import subprocess
import tempfile
from pathlib import Path

from ...diagnostics import EnvironmentUnavailable, UsageError

TOOL = "glslangValidator"
_SUFFIX = {"vertex": ".vert", "fragment": ".frag", "vert": ".vert", "frag": ".frag"}


def glslang_available() -> bool:
    return shutil.which(TOOL) is not None


def glslang_validate(source: str, stage: str) -> str | None:
    """None when `source` compiles for `stage` ("vertex"/"vert" or "fragment"/"frag"), else the tool's log.

    Raises EnvironmentUnavailable when the tool is not installed (Debian package glslang-tools).
    """
    if stage not in _SUFFIX:
        raise UsageError(f"unknown shader stage '{stage}'; choose vertex or fragment")
    exe = shutil.which(TOOL)
    if exe is None:
        raise EnvironmentUnavailable(f"{TOOL} is not installed",
                                     notes=["install the Debian package glslang-tools"])
    with tempfile.TemporaryDirectory(prefix="ffpipe-glslang-") as folder:
        path = Path(folder) / f"shader{_SUFFIX[stage]}"
        path.write_text(source)
        result = subprocess.run([exe, str(path)], capture_output=True, text=True, timeout=60)
    if result.returncode == 0:
        return None
    log = (result.stdout + result.stderr).replace(str(path), f"<{stage}>")
    return log.strip() or f"{TOOL} exited with status {result.returncode}"
