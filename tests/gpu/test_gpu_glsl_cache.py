"""The GPU back end emits a pass's GLSL once per program pair, and again for other programs."""

from __future__ import annotations

import ffpipe.gpu.backend as gpu_backend
from ffpipe import api
from ffpipe.load import load_text
from tests.environment import require_gl

FX = """
float4 VS(float4 p : POSITION) : POSITION { return p; }
technique A { pass P { VertexShader = compile vs_2_0 VS(); ColorOp[0] = SelectArg1; ColorArg1[0] = Diffuse; } }
technique B { pass P { VertexShader = compile vs_2_0 VS(); ColorOp[0] = SelectArg1; ColorArg1[0] = TFactor;
                       TextureFactor = 0xff102030; } }
"""


def test_glsl_is_emitted_once_per_program_pair(monkeypatch):
    require_gl()
    calls = []
    real = gpu_backend.emit_pass

    def counting(pass_, target, primitive="triangles"):
        calls.append(pass_.fragment)
        return real(pass_, target, primitive)

    monkeypatch.setattr(gpu_backend, "emit_pass", counting)
    effect = load_text(FX, "cache.fx")
    a = api.RenderOptions(technique="A", mesh="quad", size=(4, 4))
    b = api.RenderOptions(technique="B", mesh="quad", size=(4, 4))
    white = api.render(effect, a, "gpu")
    api.render(effect, a, "gpu")
    assert len(calls) == 1
    tfactor = api.render(effect, b, "gpu")
    assert len(calls) == 2 and calls[0] is not calls[1]
    assert tuple(white[1, 1]) == (255, 255, 255, 255)  # the quad's diffuse is white
    assert tuple(tfactor[1, 1]) == (0x10, 0x20, 0x30, 255)  # TFACTOR 0xff102030, alpha from stage 0's default


def test_points_and_flat_shading_get_their_own_glsl():
    # The same programs drawn as points (gl_PointSize) or under ShadeMode FLAT (flat COLORn) need other GLSL;
    # drawing the triangles again reuses the first emission.
    import dataclasses

    require_gl()
    rt = gpu_backend.runtime()
    p = load_text(FX, "cache.fx").techniques[0].passes[0]
    triangles = rt.glsl_for(p)
    points = rt.glsl_for(p, "points")
    flat = rt.glsl_for(dataclasses.replace(p, render=dataclasses.replace(p.render, flat_shading=True)))
    assert "gl_PointSize" in points.vertex and "gl_PointSize" not in triangles.vertex
    assert "flat in vec4 v_COLOR0" in flat.fragment and "flat" not in triangles.fragment
    assert rt.glsl_for(p) is triangles
