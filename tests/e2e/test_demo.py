"""`ffpipe demo` writes the seed's figures, opaque as a display shows them, and their verify report."""

from __future__ import annotations

import json

import numpy as np
from PIL import Image

from ffpipe import api
from ffpipe.cli import main
from ffpipe.demo import demo_scene
from ffpipe.load import load
from ffpipe.resources import effects_dir
from tests.environment import require_gl

FIGURES = ("lookup.png", "color_only.png", "alpha_only.png", "final.png", "sheet.png")


def test_demo_writes_the_figures_and_the_verify_report(tmp_path, capsys):
    require_gl()
    assert main(["demo", "-o", str(tmp_path), "--size", "96x96"]) == 0
    printed = capsys.readouterr().out
    for name in FIGURES:
        assert str(tmp_path / name) in printed
        with Image.open(tmp_path / name) as img:
            pixels = np.asarray(img.convert("RGBA"))
        assert np.all(pixels[..., 3] == 255), f"{name} must be opaque"
    with Image.open(tmp_path / "lookup.png") as img:
        assert img.size == (512, 256)  # colour | alpha of the 256x256 lookup texture
    with Image.open(tmp_path / "final.png") as img:
        assert img.size == (96, 96)
    report = json.loads((tmp_path / "verify" / "report.json").read_text())
    assert report["verdict"] == "pass" and report["technique"] == "SteelVelvet"
    for name in ("gpu.png", "interp.png", "error_mask.png", "compare.png"):
        assert (tmp_path / "verify" / name).is_file()


def test_demo_on_the_interpreter_needs_no_gpu(tmp_path):
    assert main(["demo", "-o", str(tmp_path), "--size", "64x64", "--backend", "interp"]) == 0
    assert all((tmp_path / name).is_file() for name in FIGURES)
    assert not (tmp_path / "verify").exists()  # verify needs both back ends


def test_the_demo_scene_spells_out_the_built_in_camera_and_tilt():
    # velvet.scene.yaml writes the torus's framing camera (eye 3.2 x radius 1.4 = 4.48 away, 45 degrees,
    # near/far 0.1/100 scaled by 1.4) and its D3DXMatrixRotationX(-60 degrees) as WorldTransform[0]; drawn on
    # the interpreter it must give the very image of `render velvet.fx -t SteelVelvet` on the built-in torus.
    scene = demo_scene((64, 64))
    from_scene = api.render(None, api.RenderOptions(scene=scene), "interp")
    built_in = api.render(load(effects_dir() / "velvet.fx"),
                          api.RenderOptions(technique="SteelVelvet", size=(64, 64), clear_color=scene.clear), "interp")
    np.testing.assert_array_equal(from_scene, built_in)
