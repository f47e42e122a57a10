"""`ffpipe preprocess`, and `-D`/`-I` on the commands that load an effect."""

from __future__ import annotations

from ffpipe.cli import main
from ffpipe.imageio import load_png

TFACTOR_EFFECT = """\
#ifndef TINT
#define TINT 0xff0000ff
#endif
technique T { pass P {
    ColorOp[0] = SelectArg1; ColorArg1[0] = TFactor;
    AlphaOp[0] = SelectArg1; AlphaArg1[0] = TFactor;
    TextureFactor = TINT;
#ifdef BRIGHT
    ColorOp[1] = Modulate4X; ColorArg1[1] = Current; ColorArg2[1] = Diffuse;
#endif
} }
"""


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_preprocess_prints_the_expanded_text_with_line_markers(capsys, tmp_path):
    (tmp_path / "inc").mkdir()
    (tmp_path / "inc" / "stage.fxh").write_text("#define STAGE(s, op) ColorOp[s] = op;\n// helpers\nfloat h;\n")
    effect = tmp_path / "e.fx"
    effect.write_text('#include "stage.fxh"\n#ifdef FANCY\nfloat fancy;\n#endif\n'
                      "technique T { pass P { STAGE(0, MODE) } }\n")
    code, out, err = run(capsys, "preprocess", effect, "-I", tmp_path / "inc", "-D", "FANCY", "-DMODE=Add")
    assert (code, err) == (0, "")
    assert out == (f'#line 3 "{tmp_path / "inc" / "stage.fxh"}"\n'
                   "float h;\n"
                   f'#line 3 "{effect}"\n'
                   "float fancy;\n"
                   "\n"
                   "technique T { pass P { ColorOp[0] = Add; } }\n")


def test_preprocess_writes_a_file_with_o(capsys, tmp_path):
    effect = tmp_path / "e.fx"
    effect.write_text("#define N 3\nfloat a = N;\n")
    code, out, _ = run(capsys, "preprocess", effect, "-o", tmp_path / "out.fx")
    assert code == 0 and out == f"{tmp_path / 'out.fx'}\n"
    assert (tmp_path / "out.fx").read_text() == f'#line 2 "{effect}"\nfloat a = 3;\n'


def test_preprocess_reports_errors_with_exit_2(capsys, tmp_path):
    effect = tmp_path / "e.fx"
    effect.write_text("#ifndef NEEDED\n#error define NEEDED\n#endif\n")
    code, _, err = run(capsys, "preprocess", effect)
    assert code == 2
    assert err == f"{effect}:2:1: error: #error define NEEDED\n    #error define NEEDED\n    ^~~~~~\n"
    assert run(capsys, "preprocess", effect, "-D", "NEEDED")[0] == 0


def test_bad_define_is_a_usage_error(capsys, tmp_path):
    effect = tmp_path / "e.fx"
    effect.write_text("float a;\n")
    code, _, err = run(capsys, "compile", effect, "-D", "1X=2", "-o", tmp_path)
    assert code == 2
    assert err == "ffpipe: error: -D expects NAME or NAME=VALUE with NAME a C identifier, got '1X'\n"


def test_preprocess_refuses_yaml(capsys, tmp_path):
    effect = tmp_path / "e.yaml"
    effect.write_text("code: |\n  float a;\n")
    code, _, err = run(capsys, "preprocess", effect)
    assert code == 2 and "preprocess takes .fx files" in err


def test_define_changes_what_compiles(capsys, tmp_path):
    effect = tmp_path / "tint.fx"
    effect.write_text(TFACTOR_EFFECT)
    plain, bright = tmp_path / "plain", tmp_path / "bright"
    assert run(capsys, "compile", effect, "-o", plain)[0] == 0
    assert run(capsys, "compile", effect, "-D", "BRIGHT", "-o", bright)[0] == 0
    # The generated comments name each stage's op: stage 1 exists only with BRIGHT.
    assert "MODULATE4X" not in (plain / "tint.T.P.frag").read_text().upper()
    assert "MODULATE4X" in (bright / "tint.T.P.frag").read_text().upper()


def test_define_changes_what_renders(capsys, tmp_path):
    effect = tmp_path / "tint.fx"
    effect.write_text(TFACTOR_EFFECT)
    images = {}
    for label, extra in (("default", []), ("green", ["-D", "TINT=0xff00ff00"])):
        out = tmp_path / f"{label}.png"
        code, _, err = run(capsys, "render", effect, *extra, "--backend", "interp", "--mesh", "quad", "--size",
                           "8x8", "-o", out)
        assert code == 0, err
        images[label] = load_png(out)
    # SELECTARG1 of TFactor: the D3DCOLOR 0xAARRGGBB itself, 0xff0000ff = blue and 0xff00ff00 = green.
    assert images["default"][4, 4].tolist() == [0, 0, 255, 255]
    assert images["green"][4, 4].tolist() == [0, 255, 0, 255]


def test_preprocess_output_on_a_terminal_that_cannot_show_it_is_escaped(tmp_path):
    import subprocess
    import sys

    effect = tmp_path / "e.fx"
    effect.write_text('string Name = "テクスチャ";\n', encoding="utf-8")
    run = subprocess.run([sys.executable, "-m", "ffpipe.cli", "preprocess", str(effect)], capture_output=True,
                         env={"PYTHONIOENCODING": "latin-1", "PATH": ""}, text=True, encoding="latin-1")
    assert (run.returncode, run.stderr) == (0, "")
    assert run.stdout.splitlines()[1] == 'string Name = "\\u30c6\\u30af\\u30b9\\u30c1\\u30e3";'
