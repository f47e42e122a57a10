"""The founding effect end to end through the front end: velvet.fx's three techniques lower as the paper
describes (MODULATE4X of the lookup colour by its replicated alpha; the colour alone; the alpha alone)."""

from __future__ import annotations

import numpy as np
import pytest
from ffp_kit import b255, run_fragment

from ffpipe.diagnostics import Diagnostics
from ffpipe.ffp import lower_pass
from ffpipe.front import parse_file
from ffpipe.ir.module import SamplerState
from ffpipe.ir.nodes import Assign, Comment, Sample
from ffpipe.ir.validate import validate_pass
from ffpipe.resources import effects_dir

# A lookup texel (bytes): colour (60, 120, 30), alpha 100.
TEXEL = b255(60, 120, 30, 100)


@pytest.fixture(scope="module")
def velvet():
    diags = Diagnostics()
    effect = parse_file(str(effects_dir() / "velvet.fx"), diags)
    for technique in effect.techniques:
        for p in technique.passes:
            lower_pass(effect, p, diags)
            validate_pass(p)
    return effect, diags


@pytest.mark.parametrize(("technique", "expected"), [
    # MODULATE4X(T, T.aaa): 4*60*100/255 = 94.12, 4*120*100/255 = 188.24, 4*30*100/255 = 47.06; alpha = T.a
    ("SteelVelvet", (94, 188, 47, 100)),
    ("ColorOnly", (60, 120, 30, 100)),
    ("AlphaOnly", (100, 100, 100, 100)),
])
def test_velvet_techniques_combine_the_lookup_as_written(velvet, technique: str, expected) -> None:
    effect, _ = velvet
    p = effect.technique(technique).passes[0]
    out, killed = run_fragment(effect, p, {0: TEXEL}, {"TEXCOORD0": np.array([[0.3, 0.6]], np.float32)})
    assert tuple(out[0]) == expected and killed is None


def test_velvet_binds_the_lookup_with_the_pass_sampler_states(velvet) -> None:
    effect, diags = velvet
    p = effect.technique("SteelVelvet").passes[0]
    assert set(p.samplers) == {"ffp_stage0"}
    b = p.samplers["ffp_stage0"]
    assert b.texture == "VelvetLookup"
    assert b.state == SamplerState(min_filter=2, mag_filter=2, mip_filter=0, address_u=3, address_v=3)
    assert p.constants == {}
    assert [v.semantic for v in p.fragment.inputs] == ["TEXCOORD0"]
    assert p.vertex.output("COLOR0") is None  # the fragment reads no vertex colour
    assert diags.warnings == []


def test_velvet_statements_name_their_stage_and_point_at_their_state(velvet) -> None:
    effect, _ = velvet
    p = effect.technique("SteelVelvet").passes[0]
    comments = [s for s in p.fragment.body if isinstance(s, Comment)]
    assert comments[0].text == "stage 0: ColorOp = MODULATE4X (Texture, Texture | AlphaReplicate)"
    source = effect.source
    assert source.line_text(comments[0].span.line).strip().startswith("ColorOp[0]")
    sample = next(s for s in p.fragment.body if isinstance(s, Assign) and isinstance(s.value, Sample))
    assert source.line_text(sample.span.line).strip().startswith("Texture[0]")
