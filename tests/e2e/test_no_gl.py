"""Without GL: the interpreter still renders, and verify says why it cannot run (exit 3), never comparing the
interpreter with itself."""

from __future__ import annotations

import subprocess
import sys
import textwrap

from ffpipe.cli import main
from ffpipe.imageio import load_png
from ffpipe.resources import effects_dir

BLOCK_MODERNGL = textwrap.dedent("""
    import sys
    sys.modules["moderngl"] = None  # any `import moderngl` now raises ImportError
    from ffpipe.cli import main
    sys.exit(main(sys.argv[1:]))
""")


def _run_without_moderngl(*argv: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", BLOCK_MODERNGL, *argv], capture_output=True, text=True)


def test_render_with_the_interpreter_needs_no_moderngl(tmp_path):
    out = tmp_path / "velvet.png"
    proc = _run_without_moderngl("render", str(effects_dir() / "velvet.fx"), "--backend", "interp",
                                 "--mesh", "sphere", "--size", "48x32", "-o", str(out))
    assert proc.returncode == 0, proc.stderr
    assert load_png(out).shape == (32, 48, 4)


def test_verify_without_moderngl_exits_3_and_points_at_the_interpreter():
    proc = _run_without_moderngl("verify", str(effects_dir() / "velvet.fx"), "--size", "16x16")
    assert proc.returncode == 3
    assert "--backend interp" in proc.stderr and "Traceback" not in proc.stderr


def test_verify_without_an_egl_context_exits_3(monkeypatch, capsys):
    import moderngl

    import ffpipe.api as api
    import ffpipe.gpu.backend as gpu_backend
    import ffpipe.gpu.context as context

    def no_egl(**kwargs):
        raise Exception("eglInitialize failed")  # what glcontext raises on a machine without EGL

    monkeypatch.setattr(moderngl, "create_context", no_egl)
    monkeypatch.setattr(context, "_context", None)
    monkeypatch.setattr(context, "_gl", None)
    monkeypatch.setattr(gpu_backend, "_runtime", None)
    monkeypatch.setattr(api, "_backends", {})
    code = main(["verify", str(effects_dir() / "velvet.fx"), "--size", "16x16", "--json"])
    err = capsys.readouterr().err
    assert code == 3
    assert "eglInitialize failed" in err and "--backend interp" in err
