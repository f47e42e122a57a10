"""The context is created lazily; without GL the back end says so, with the way out (no GPU needed)."""

from __future__ import annotations

import subprocess
import sys

import pytest
from gpu_kit import const, fragment_program, frame, make_pass

from ffpipe.diagnostics import EnvironmentUnavailable, FfpipeError


@pytest.fixture
def fresh_context(monkeypatch):
    """Forget the process's context for one test (monkeypatch restores it afterwards)."""
    from ffpipe.gpu import backend, context

    monkeypatch.setattr(context, "_context", None)
    monkeypatch.setattr(context, "_gl", None)
    monkeypatch.setattr(backend, "_runtime", None)


def test_a_context_failure_raises_environment_unavailable_with_the_hint(monkeypatch, fresh_context):
    moderngl = pytest.importorskip("moderngl")

    def no_egl(**_kwargs):
        raise Exception("eglGetDisplay failed")  # what glcontext raises: a bare Exception

    monkeypatch.setattr(moderngl, "create_context", no_egl)
    from ffpipe.gpu import GpuBackend

    with pytest.raises(EnvironmentUnavailable) as info:
        GpuBackend().render(frame(make_pass(fragment_program(const(1, 1, 1, 1))), (2, 2)))
    text = str(info.value)
    assert "eglGetDisplay failed" in text and "--backend interp" in text
    assert info.value.exit_code == 3


def test_missing_moderngl_raises_environment_unavailable(monkeypatch, fresh_context):
    monkeypatch.setitem(sys.modules, "moderngl", None)  # import moderngl now raises ImportError
    from ffpipe.gpu import GpuBackend

    with pytest.raises(EnvironmentUnavailable, match="moderngl"):
        _ = GpuBackend().renderer


def test_ffpipe_imports_without_moderngl():
    code = ("import sys; sys.modules['moderngl'] = None\n"
            "import ffpipe.gpu, ffpipe.back.glsl\n"
            "print(ffpipe.gpu.GpuBackend.name)\n")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "gpu"


def test_a_shader_the_driver_rejects_carries_its_log_and_numbered_source(gpu):
    from ffpipe.gpu.backend import runtime
    from ffpipe.gpu.programs import ProgramCache

    bad = "#version 330 core\nvoid main() {\n    gl_Position = vec4(undeclared_thing);\n}\n"
    good = "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"
    with pytest.raises(FfpipeError) as info:
        ProgramCache(runtime().ctx).get(bad, good)
    text = str(info.value)
    assert "undeclared_thing" in text  # the driver log
    assert "   3 |     gl_Position = vec4(undeclared_thing);" in text  # the numbered source
