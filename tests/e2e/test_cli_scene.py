"""`--scene FILE` on render, verify and bench, as a user meets it: outputs, exit codes and located errors."""

from __future__ import annotations

import json
from pathlib import Path

from ffpipe.cli import main
from ffpipe.imageio import load_png
from tests.environment import require_gl

SCENES = Path(__file__).parent / "scenes"
EFFECT_STATES = SCENES / "effect_states.scene.yaml"


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out = capsys.readouterr()
    return code, out.out, out.err


def test_render_a_scene_alone(capsys, tmp_path):
    code, out, err = run(capsys, "render", "--scene", EFFECT_STATES, "--backend", "interp", "-o", tmp_path / "s.png")
    assert code == 0, err
    image = load_png(tmp_path / "s.png")
    assert image.shape == (480, 640, 4)
    assert tuple(image[200, 200]) == (0, 255, 0, 255) and tuple(image[200, 450]) == (0, 0, 255, 255)


def test_size_and_clear_replace_the_scenes(capsys, tmp_path):
    code, _, err = run(capsys, "render", "--scene", EFFECT_STATES, "--backend", "interp", "--size", "64x32",
                       "--clear", "0xff102030", "-o", tmp_path / "s.png")
    assert code == 0, err
    image = load_png(tmp_path / "s.png")
    assert image.shape == (32, 64, 4) and tuple(image[31, 63]) == (0x10, 0x20, 0x30, 0xFF)


def test_the_command_effect_draws_where_the_scene_names_none(capsys, tmp_path):
    # The second quad of effect_states names no effect: with tfactor.fx on the command line it turns green too.
    code, _, err = run(capsys, "render", SCENES / "tfactor.fx", "--scene", EFFECT_STATES, "--backend", "interp",
                       "-o", tmp_path / "s.png")
    assert code == 0, err
    assert tuple(load_png(tmp_path / "s.png")[200, 450]) == (0, 255, 0, 255)


def test_verify_and_bench_take_a_scene(capsys):
    require_gl()
    code, out, err = run(capsys, "verify", "--scene", SCENES / "lit_point.scene.yaml", "--json")
    assert code == 0, err
    doc = json.loads(out)
    assert doc["verdict"] == "pass" and doc["scene"].endswith("lit_point.scene.yaml") and doc["draws"] == 1
    code, out, err = run(capsys, "bench", "--scene", SCENES / "depth_test.scene.yaml", "--frames", "1")
    assert code == 0, err
    assert "depth_test.scene.yaml 640x480, 7 primitives, median of 1 frames" in out


def test_scene_mistakes_exit_2_with_the_location(capsys, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("size: [64, 64]\ndevice:\n  CullMode: Sideways\ndraws: [{mesh: quad}]\n")
    code, _, err = run(capsys, "render", "--scene", bad, "--backend", "interp", "-o", tmp_path / "x.png")
    assert code == 2
    assert err.startswith(f"{bad}:3:13: error: 'Sideways' is not a valid value for CullMode; expected one of "
                          "NONE, CW, CCW\n      CullMode: Sideways\n                ^~~~~~~~")
    code, _, err = run(capsys, "render", "--scene", bad, "--mesh", "quad")
    assert code == 2 and "--mesh does not go with --scene" in err
    code, _, err = run(capsys, "render")
    assert code == 2 and "give an effect file, a scene (--scene FILE), or both" in err
