"""Invalid techniques through the real command (a subprocess): reported and skipped, and an error with exit
code 2 only when the user names one."""

from __future__ import annotations

import subprocess
import sys

FX = (
    "float4x4 WVP : WORLDVIEWPROJECTION;\n"
    "float4 VS(float4 p : POSITION) : POSITION { return mul(p, WVP); }\n"
    "technique Best { pass P { VertexShader = compile vs_3_0 VSX(); } }\n"
    "technique Fallback { pass P { VertexShader = compile vs_2_0 VS(); } }\n"
)
BEST_ERROR = (
    "fb.fx:3:57: error: unknown function 'VSX' in compile (did you mean 'VS'?)\n"
    "    technique Best { pass P { VertexShader = compile vs_3_0 VSX(); } }\n"
    "                                                            ^~~\n"
)


def _ffpipe(cwd, *argv: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "ffpipe.cli", *argv], cwd=cwd, capture_output=True, text=True)


def test_render_skips_the_invalid_first_technique_and_says_so(tmp_path):
    (tmp_path / "fb.fx").write_text(FX)
    proc = _ffpipe(tmp_path, "render", "fb.fx", "--backend", "interp", "--size", "8x8", "-o", "o.png")
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == "o.png\n"
    assert proc.stderr == "fb.fx: warning: technique 'Best' is invalid: " + BEST_ERROR
    assert (tmp_path / "o.png").is_file()


def test_naming_the_invalid_technique_is_its_error_with_exit_code_2(tmp_path):
    (tmp_path / "fb.fx").write_text(FX)
    proc = _ffpipe(tmp_path, "render", "fb.fx", "-t", "Best", "--backend", "interp", "--size", "8x8")
    assert proc.returncode == 2
    assert proc.stderr == BEST_ERROR
    assert not (tmp_path / "out.png").exists()


def test_compile_over_all_techniques_writes_the_valid_ones_and_exits_0(tmp_path):
    (tmp_path / "fb.fx").write_text(FX)
    proc = _ffpipe(tmp_path, "compile", "fb.fx", "-o", "glsl")
    assert proc.returncode == 0, proc.stderr
    assert "fb.fx: warning: technique 'Best' is invalid: fb.fx:3:57:" in proc.stderr
    assert sorted(p.name for p in (tmp_path / "glsl").iterdir()) == [
        "fb.Fallback.P.frag", "fb.Fallback.P.json", "fb.Fallback.P.vert"]
    assert _ffpipe(tmp_path, "compile", "fb.fx", "-t", "Best", "-o", "glsl").returncode == 2


def test_strict_makes_an_invalid_technique_an_error(tmp_path):
    (tmp_path / "fb.fx").write_text(FX)
    proc = _ffpipe(tmp_path, "render", "fb.fx", "--strict", "--backend", "interp", "--size", "8x8")
    assert proc.returncode == 2
    assert proc.stderr == BEST_ERROR
