"""The `ffpipe` command as a user meets it: outputs, exit codes, located errors, no tracebacks."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from ffpipe.cli import main
from ffpipe.imageio import load_png, save_png
from tests.environment import require_gl


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_compile_writes_shaders_and_info_per_pass_and_prints_the_paths(capsys, tmp_path, velvet_path):
    code, out, err = run(capsys, "compile", velvet_path, "-o", tmp_path)
    assert code == 0, err
    paths = out.split()
    names = sorted(p.rsplit("/", 1)[-1] for p in paths)
    assert names == sorted(f"velvet.{t}.P0.{ext}" for t in ("SteelVelvet", "ColorOnly", "AlphaOnly")
                           for ext in ("vert", "frag", "json"))
    frag = (tmp_path / "velvet.SteelVelvet.P0.frag").read_text()
    assert frag.startswith("#version 330 core")
    assert "MODULATE4X" in frag.upper()
    assert "#line" in frag and "#line" in (tmp_path / "velvet.SteelVelvet.P0.vert").read_text()


def test_compile_for_gles(capsys, tmp_path, velvet_path):
    code, out, _ = run(capsys, "compile", velvet_path, "--technique", "ColorOnly", "--target", "glsl300es",
                       "-o", tmp_path)
    assert code == 0
    assert (tmp_path / "velvet.ColorOnly.P0.vert").read_text().startswith("#version 300 es")
    assert len(out.split()) == 3  # .vert, .frag and the pass's .json


def test_a_syntax_error_is_located_with_a_caret_and_exit_code_2(capsys, tmp_path):
    bad = tmp_path / "bad.fx"
    bad.write_text("float4x4 M : WORLDVIEWPROJECTION;\ntechnique T { pass P { CullMode = None } }\n")
    code, out, err = run(capsys, "compile", bad, "-o", tmp_path)
    assert code == 2
    assert f"{bad}:2:" in err and ": error: " in err
    assert "^" in err and "Traceback" not in err
    assert not list(tmp_path.glob("*.vert"))


def test_a_misspelt_state_suggests_the_right_one(capsys, tmp_path):
    bad = tmp_path / "typo.fx"
    bad.write_text("technique T { pass P { ColourOp[0] = Modulate; } }\n")
    code, _, err = run(capsys, "compile", bad, "-o", tmp_path)
    assert code == 2
    assert f"{bad}:1:24: error:" in err
    assert "ColorOp" in err


def test_unknown_technique_names_the_ones_there_are(capsys, tmp_path, velvet_path):
    code, _, err = run(capsys, "render", velvet_path, "--technique", "Nope", "--backend", "interp",
                       "-o", tmp_path / "x.png")
    assert code == 2
    assert "SteelVelvet" in err and "Traceback" not in err
    assert not (tmp_path / "x.png").exists()


def test_an_unbound_parameter_is_named_with_how_to_bind_it(capsys, tmp_path):
    fx = tmp_path / "unbound.fx"
    fx.write_text(
        "float4x4 WVP : WORLDVIEWPROJECTION;\nfloat4 Tint;\n"
        "float4 VS(float4 p : POSITION, out float4 c : COLOR0) : POSITION { c = Tint; return mul(p, WVP); }\n"
        "technique T { pass P { VertexShader = compile vs_2_0 VS(); PixelShader = NULL;"
        " ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse; } }\n")
    code, _, err = run(capsys, "render", fx, "--mesh", "quad", "--backend", "interp", "-o", tmp_path / "u.png")
    assert code == 2
    assert "Tint" in err and "--set" in err
    code, _, err = run(capsys, "render", fx, "--mesh", "quad", "--backend", "interp", "--size", "8x8",
                       "--set", "Tint=0xff336699", "-o", tmp_path / "u.png")
    assert code == 0, err
    # D3DCOLOR 0xAARRGGBB: RR=0x33, GG=0x66, BB=0x99, AA=0xff
    assert tuple(load_png(tmp_path / "u.png")[4, 4]) == (0x33, 0x66, 0x99, 0xFF)


def test_render_interp_writes_the_png(capsys, tmp_path, velvet_path):
    out_png = tmp_path / "velvet.png"
    code, out, err = run(capsys, "render", velvet_path, "--backend", "interp", "--size", "96x64",
                         "--mesh", "sphere", "-o", out_png)
    assert code == 0, err
    image = load_png(out_png)
    assert image.shape == (64, 96, 4)
    assert image[32, 48, :3].max() > 0  # the sphere covers the centre


def test_verify_json_reports_the_comparison(capsys, tmp_path, velvet_path):
    require_gl()
    code, out, err = run(capsys, "verify", velvet_path, "--technique", "SteelVelvet", "--size", "128x128",
                         "--json", "--report", tmp_path / "rep")
    doc = json.loads(out)
    assert code == 0, err
    assert doc["verdict"] in ("pass", "quality_warning")
    for key in ("renderer", "size", "max_abs_diff", "mean_abs_diff", "histogram", "pixels_over_threshold",
                "coverage_mismatch", "threshold", "threshold_reason"):
        assert key in doc
    for name in ("gpu.png", "interp.png", "error_mask.png", "compare.png", "report.json"):
        assert (tmp_path / "rep" / name).is_file()


def test_compare_fails_on_an_altered_image_and_marks_the_pixels(capsys, tmp_path):
    a = np.zeros((32, 32, 4), np.uint8)
    a[..., 3] = 255
    a[8:24, 8:24, :3] = 120
    b = a.copy()
    b[15, 15, 0] += 40  # one interior pixel, 40 LSB off in red
    save_png(a, tmp_path / "a.png")
    save_png(b, tmp_path / "b.png")
    code, out, _ = run(capsys, "compare", tmp_path / "a.png", tmp_path / "b.png", "--json",
                       "--report", tmp_path / "rep")
    doc = json.loads(out)
    assert code == 1
    assert doc["verdict"] == "fail"
    assert doc["max_abs_diff"]["r"] == 40
    mask = load_png(tmp_path / "rep" / "error_mask.png")
    differing = np.argwhere(np.any(mask[..., :3] != mask[0, 0, :3], axis=-1))
    assert differing.tolist() == [[15, 15]]


def test_compare_of_identical_images_passes(capsys, tmp_path):
    a = np.full((16, 16, 4), 77, np.uint8)
    save_png(a, tmp_path / "a.png")
    code, out, _ = run(capsys, "compare", tmp_path / "a.png", tmp_path / "a.png", "--json")
    assert code == 0
    assert json.loads(out)["verdict"] == "pass"


def test_the_console_script_runs_without_a_traceback(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "ffpipe.cli", "compile", str(tmp_path / "missing.fx")],
                          capture_output=True, text=True)
    assert proc.returncode == 2
    assert "missing.fx" in proc.stderr and "Traceback" not in proc.stderr


@pytest.mark.parametrize("argv", [["render", "x.fx", "--size", "12"], ["render", "x.fx", "--backend", "vulkan"]])
def test_bad_options_exit_2(argv):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2


def test_render_opaque_writes_rgb_as_a_display_shows_it(capsys, tmp_path, velvet_path):
    from PIL import Image

    rgba, rgb = tmp_path / "rgba.png", tmp_path / "rgb.png"
    for out, extra in ((rgba, []), (rgb, ["--opaque"])):
        code, _, err = run(capsys, "render", velvet_path, "--backend", "interp", "--size", "32x32", "--mesh", "quad",
                           "--set", "LightDir=1,0,0", "--set", "EyePos=0,0,-10", "-o", out, *extra)
        assert code == 0, err
    with Image.open(rgba) as a, Image.open(rgb) as b:
        assert (a.mode, b.mode) == ("RGBA", "RGB")
        # the render target's alpha is the lookup's 64 (N.L = 0, off the diagonal); RGB is the same either way
        assert a.getpixel((16, 16))[3] == 64
        assert a.getpixel((16, 16))[:3] == b.getpixel((16, 16))
