"""The vertex-pipeline part of the conformance sweep: what its design covers, that a tile lights the same
wherever it is drawn, and that it catches a GPU that lights wrongly."""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np

from ffpipe import api
from ffpipe.conform import vertex_cases as V
from ffpipe.conform.batch import build_batch
from ffpipe.conform.cases import default_sweep
from ffpipe.conform.run import run_sweep
from ffpipe.diagnostics import Diagnostics
from tests.environment import require_gl


def _value(case, prefix: str) -> str:
    found = [s.split(" = ")[1].rstrip(";") for s in case.states if s.startswith(prefix)]
    return found[0] if found else "unset"


def test_each_design_meets_every_pair_of_light_type_colour_source_fog_and_texgen():
    for seed in range(V.DESIGNS):
        cases = V.design_cases(seed)
        features = {
            "type0": [_value(c, "LightType[0]") for c in cases],
            "diffuse": [_value(c, "DiffuseMaterialSource") for c in cases],
            "specular_src": [_value(c, "SpecularMaterialSource") for c in cases],
            "fog": [(_value(c, "FogTableMode"), _value(c, "FogVertexMode")) for c in cases],
            "texgen": [_value(c, "TexCoordIndex[1]") for c in cases],
            "local": [_value(c, "LocalViewer") for c in cases],
            "projection": [c.projection for c in cases],
        }
        for a, b in itertools.combinations(features, 2):
            pairs = set(zip(features[a], features[b], strict=True))
            assert len(pairs) == len(set(features[a])) * len(set(features[b])), (seed, a, b)
    assert {_value(c, "LightType[5]") for c in V.vertex_cases()} == {"unset", "DIRECTIONAL", "POINT", "SPOT"}
    assert len(V.vertex_cases()) > 200
    quick = [c for c in default_sweep(quick=True) if c.part == V.PART]
    assert 30 < len(quick) < len(V.vertex_cases())


def test_a_tile_lights_the_same_alone_and_in_a_batch():
    cases = [c for c in V.vertex_cases() if c.projection == "PERSPECTIVE"][:12]
    batch = build_batch(cases, Diagnostics())
    merged = api.backend("interp").render(batch.frame)
    for k in (0, 5, 11):
        alone = build_batch([cases[k]], Diagnostics())
        assert np.array_equal(alone.tile(api.backend("interp").render(alone.frame), 0), batch.tile(merged, k))
    # ... and tiles do differ from case to case (the comparison above is not between constant pictures).
    assert len({batch.tile(merged, k).tobytes() for k in range(12)}) == 12


def test_the_quick_vertex_sweep_passes_on_llvmpipe():
    require_gl()
    cases = [c for c in default_sweep(quick=True) if c.part == V.PART]
    sweep = run_sweep(cases, api.backend("gpu"), api.backend("interp"), progress=False)
    assert not sweep.failed, [(r.case.name, r.gpu, r.interp) for r in sweep.failed[:5]]


def test_a_vertex_case_written_out_draws_its_tile_as_the_batch_does(tmp_path):
    from ffpipe.conform.run import reproduce_command, write_case
    from ffpipe.scene.model import Scene

    case = next(c for c in V.vertex_cases() if _value(c, "LightType[0]") == "SPOT"
                and c.projection == "PERSPECTIVE" and _value(c, "FogTableMode") != "unset")
    path = write_case(case, tmp_path)
    assert reproduce_command(path) == f"ffpipe verify --scene {path} --threshold 1"
    scene = Scene.load(str(path), diagnostics=Diagnostics())
    image = api.render(None, api.RenderOptions(scene=scene, size=scene.size, clear_color=scene.clear), "interp")
    batch = build_batch([case], Diagnostics())
    assert np.array_equal(image, batch.tile(api.backend("interp").render(batch.frame), 0))


def test_the_vertex_sweep_catches_a_gpu_that_ignores_the_spot_falloff(monkeypatch):
    require_gl()
    import ffpipe.gpu.backend as gpu_backend

    real_emit = gpu_backend.emit_pass

    def hard_cone(pass_, target, *rest):
        glsl = real_emit(pass_, target, *rest)
        # pow(ramp, falloff) -> ramp: a falloff exponent of 1 everywhere.
        return dataclasses.replace(glsl, vertex=glsl.vertex.replace("pow(clamp(", "(1.0 * clamp("))

    monkeypatch.setattr(gpu_backend, "emit_pass", hard_cone)
    spots = [c for c in V.vertex_cases() if _value(c, "LightType[0]") == "SPOT"
             and _value(c, "LightFalloff[0]") == "2.5" and _value(c, "Lighting") == "TRUE"][:8]
    sweep = run_sweep(spots, api.backend("gpu"), api.backend("interp"), progress=False)
    assert len(sweep.failed) >= len(spots) // 2, [(r.case.name, r.max_diff) for r in sweep.results]
