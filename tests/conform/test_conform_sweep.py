"""The conformance sweep: its design covers what it claims, batching is faithful, and it catches a bad GPU."""

from __future__ import annotations

import dataclasses
import itertools
import os

import numpy as np

from ffpipe import api
from ffpipe.conform import cases as C
from ffpipe.conform.batch import TILE, build_batch
from ffpipe.conform.pairwise import all_pairs
from ffpipe.conform.run import run_sweep
from ffpipe.conform.scene import effect_text
from ffpipe.diagnostics import Diagnostics
from ffpipe.load import load_text
from ffpipe.scene.frame_builder import build_frame
from tests.environment import require_gl


def test_all_pairs_covers_every_pair_of_every_two_parameters():
    params = [range(5), "abc", (True, False), range(7)]
    rows = all_pairs(params, seed=3)
    for i, j in itertools.combinations(range(len(params)), 2):
        assert {(r[i], r[j]) for r in rows} == set(itertools.product(params[i], params[j]))
    assert len(rows) < 5 * 3 * 2 * 7  # far fewer than the full product


def test_chains_cover_every_pair_of_stage_ops():
    chains = C.chain_cases()
    pairs = set()
    for case in chains:
        ops = dict(s.rstrip(";").split(" = ") for s in case.states if s.startswith("ColorOp["))
        pairs.add((ops["ColorOp[0]"], ops["ColorOp[1]"]))
    assert pairs == set(itertools.product(C.OPS, C.OPS))


def test_every_op_meets_every_argument_in_every_role_it_reads():
    single = C.single_op_cases()
    modulate = [c for c in single if c.group == "ColorOp MODULATE"]
    assert len(modulate) == 2 * 28
    lerp = [c for c in single if c.group == "AlphaOp LERP"]
    assert len(lerp) == 3 * 28
    for role in (0, 1, 2):
        args = {s.split(" = ")[1].rstrip(";") for c in lerp for s in c.states if s.startswith(f"AlphaArg{role}[2]")}
        assert args == set(C.ARGUMENTS)
    assert {c.group for c in single} >= {f"ColorOp {op}" for op in C.OPS}


def _case(name: str) -> C.Case:
    return next(c for c in C.single_op_cases() if c.name == name)


def test_a_case_by_hand_modulate_tfactor_by_current():
    # Stage 1: CURRENT = TEXTURE1 * (1 - DIFFUSE). TEXCOORD1 = (0.625, 0.125) is texel (2, 0) of grid 1:
    # frac((0.71, 0.23, 0.53, 0.41) + 2 * (0.19, 0.31, 0.07, 0.13)) = (0.09, 0.85, 0.67, 0.67) -> (23, 217, 171, 171)
    # 1 - DIFFUSE = (255 - (204, 77, 140)) / 255 = (51, 178, 115) / 255
    # CURRENT.rgb = (23*51, 217*178, 171*115) / 255^2 = (0.018039, 0.594018, 0.302422)
    # Stage 2: MODULATE(TFACTOR, CURRENT), TFACTOR = (89, 191, 128) / 255:
    # (0.006296, 0.444930, 0.151802) * 255 = (1.61, 113.46, 38.71) -> (2, 113, 39)
    # Alpha: SELECTARG1(TEXTURE2) at TEXCOORD2 = (0.125, 0.875), texel (0, 3) of grid 2:
    # frac(0.59 + 3 * 0.41) = 0.82 -> 209.1 -> 209
    case = _case("color-modulate-arg1=tfactor")
    batch = build_batch([case], Diagnostics())
    image = api.backend("interp").render(batch.frame)
    assert np.all(batch.tile(image, 0) == (2, 113, 39, 209))


def test_a_batched_case_draws_what_the_case_alone_draws():
    picks = [_case(n) for n in ("color-lerp-arg0=temp|complement", "alpha-dotproduct3-arg2=specular",
                                "color-blendcurrentalpha-arg1=constant|alphareplicate",
                                "color-addsigned2x-arg2=diffuse")]
    batch = build_batch(picks, Diagnostics())
    merged = api.backend("interp").render(batch.frame)
    for k, case in enumerate(picks):
        effect = load_text(effect_text(list(case.states), case.name), f"<{case.name}>")
        frame = build_frame(effect, "Case", "quad", (TILE, TILE))
        alone = api.backend("interp").render(frame)
        assert np.array_equal(batch.tile(merged, k), alone), case.name


def test_the_quick_sweep_passes_on_llvmpipe():
    require_gl()
    sweep = run_sweep(C.default_sweep(quick=True), api.backend("gpu"), api.backend("interp"), progress=False)
    assert len(sweep.results) > 400
    assert not sweep.failed, [(r.case.name, r.gpu, r.interp) for r in sweep.failed[:5]]


def test_the_sweep_catches_a_gpu_that_complements_wrongly(monkeypatch, tmp_path, capsys):
    require_gl()
    import ffpipe.gpu.backend as gpu_backend

    real_emit = gpu_backend.emit_pass

    def bad_complement(pass_, target, *primitive):
        glsl = real_emit(pass_, target, *primitive)
        return dataclasses.replace(glsl, fragment=glsl.fragment.replace("= 1.0 - ", "= 0.9 - "))

    monkeypatch.setattr(gpu_backend, "emit_pass", bad_complement)
    picks = [c for c in C.single_op_cases() if c.group == "ColorOp SELECTARG1"]
    sweep = run_sweep(picks, api.backend("gpu"), api.backend("interp"), progress=False, out_dir=tmp_path)
    failed = {r.case.name for r in sweep.failed}
    complemented = {c.name for c in picks if "|complement" in c.name}
    assert complemented <= failed  # 0.1 off is 25 LSB
    assert "color-selectarg1-arg1=tfactor" not in failed
    first = sweep.to_dict()["failures"][0]
    assert first["command"].startswith("ffpipe verify ") and os.path.isfile(first["file"])
    from ffpipe.cli import main

    assert main(first["command"].split()[1:]) == 1  # the reproduction fails the same way
    capsys.readouterr()
