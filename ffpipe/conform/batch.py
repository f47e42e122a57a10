"""Draw many conformance cases at once: one effect text, one merged fragment program, one frame.

Every case is lowered by the real pipeline (front end, ffp lowering, validation); the merged program is each
case's own fragment program under `if (case id == k)`, the id coming from a vertex attribute that is constant
over case k's tile. One program per batch keeps llvmpipe's per-program compile cost off each case.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..diagnostics import Diagnostics, FfpipeError
from ..frame import DrawPass, Frame, Geometry
from ..ir import nodes as ir
from ..ir.module import Pass
from ..ir.rewrite import substitute
from ..ir.types import BOOL, FLOAT, FLOAT2
from ..load import load_text
from ..scene.bind import UniformBinder
from ..scene.camera import SceneMatrices
from ..scene.semantics import SceneContext
from ..scene.textures import resolve_textures
from . import scene
from .cases import Case

TILE = 4  # pixels per side of one case's tile
CASE_ID_SEMANTIC = "TEXCOORD7"


@dataclass
class Batch:
    cases: list[Case]
    frame: Frame
    columns: int

    def tile(self, image: np.ndarray, k: int) -> np.ndarray:
        row, col = divmod(k, self.columns)
        return image[row * TILE:(row + 1) * TILE, col * TILE:(col + 1) * TILE]


def batch_effect_text(cases: list[Case]) -> str:
    """One effect with a technique per case (named by its index) over the shared conformance scene."""
    body = [scene.prelude()]
    for k, case in enumerate(cases):
        states = "\n".join(f"        {s}" for s in scene.scene_states() + list(case.states))
        body.append(f"technique Case{k}\n{{\n    pass P0\n    {{\n{states}\n    }}\n}}\n")
    return "\n".join(body)


def _case_selector(case_id: ir.Var, k: int) -> ir.Expr:
    x = ir.Swizzle(ir.Ref(case_id), (0,), FLOAT)
    distance = ir.Call("abs", (ir.Binary("-", x, ir.Const(FLOAT, (float(k),)), FLOAT),), FLOAT)
    return ir.Binary("<", distance, ir.Const(FLOAT, (0.5,)), BOOL)


def merge_fragments(passes: list[Pass]) -> tuple[ir.Program, ir.Var]:
    """One fragment program running pass k's program where the case-id input is k."""
    shared: dict[tuple[str, str], ir.Var] = {}

    def share(var: ir.Var) -> ir.Var:
        key = (var.kind, var.semantic if var.kind in (ir.INPUT, ir.OUTPUT) else var.name)
        first = shared.setdefault(key, ir.Var(var.name, var.type, var.kind, var.semantic))
        if first.type != var.type:
            raise FfpipeError(f"conform: cases disagree on the type of {key[1]} ({first.type} vs {var.type})")
        return first

    case_id = ir.Var("ffp_case_id", FLOAT2, ir.INPUT, CASE_ID_SEMANTIC)
    merged = ir.Program(ir.FRAGMENT, "conform_batch", inputs=[case_id])
    for k, pass_ in enumerate(passes):
        program = pass_.fragment
        mapping = {v: share(v) for v in (*program.inputs, *program.outputs, *program.uniforms, *program.samplers)}
        merged.locals += program.locals
        merged.body.append(ir.If(_case_selector(case_id, k), substitute(program.body, mapping)))
    for var in shared.values():
        {ir.INPUT: merged.inputs, ir.OUTPUT: merged.outputs, ir.UNIFORM: merged.uniforms,
         ir.SAMPLER: merged.samplers}[var.kind].append(var)
    return merged, case_id


def _with_case_id(vertex: ir.Program) -> ir.Program:
    """The shared vertex program, also passing the case id attribute through."""
    id_in = ir.Var("case_id", FLOAT2, ir.INPUT, CASE_ID_SEMANTIC)
    id_out = ir.Var("case_id_out", FLOAT2, ir.OUTPUT, CASE_ID_SEMANTIC)
    return ir.Program(vertex.stage, vertex.name, [*vertex.inputs, id_in], [*vertex.outputs, id_out],
                      vertex.uniforms, vertex.samplers, vertex.locals,
                      [*vertex.body, ir.Assign(id_out, ir.Ref(id_in))], vertex.span)


def tiles_geometry(count: int, columns: int, rows: int) -> Geometry:
    """Two triangles per case, clockwise on the D3D screen, edges between pixel centres."""
    width, height = columns * TILE, rows * TILE
    k = np.arange(count)
    x0, y0 = (k % columns) * TILE - 0.5, (k // columns) * TILE - 0.5  # D3D window, pixel centres at integers
    corners = [(x0, y0), (x0 + TILE, y0), (x0 + TILE, y0 + TILE), (x0, y0 + TILE)]
    xy = np.stack([np.stack([2 * x / width - 1, 1 - 2 * y / height], -1) for x, y in corners], 1)  # (K, 4, 2)
    positions = np.concatenate([xy, np.full((count, 4, 1), 0.5), np.ones((count, 4, 1))], -1)
    ids = np.stack([np.repeat(k[:, None], 4, 1), np.zeros((count, 4))], -1)
    base = (k * 4)[:, None]
    indices = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]]).astype(np.int32)
    return Geometry({"POSITION0": positions.reshape(-1, 4).astype(np.float32),
                     CASE_ID_SEMANTIC: ids.reshape(-1, 2).astype(np.float32)}, indices)


def build_batch(cases: list[Case], diagnostics: Diagnostics | None = None) -> Batch:
    """Lower every case of a batch (they must share a batch key) and bind one frame that draws them all."""
    effect = load_text(batch_effect_text(cases), "<conform>",
                       diagnostics=diagnostics or Diagnostics()).require_valid_techniques()
    passes = [t.passes[0] for t in effect.techniques]
    fragment, _ = merge_fragments(passes)
    first = passes[0]
    merged = Pass("conform", vertex=_with_case_id(first.vertex), fragment=fragment, render=first.render,
                  samplers={}, constants={})
    for p in passes:
        for name, value in p.constants.items():
            if merged.constants.setdefault(name, value) != value:
                raise FfpipeError(f"conform: cases of one batch disagree on {name}")
        for name, binding in p.samplers.items():
            if merged.samplers.setdefault(name, binding).texture != binding.texture:
                raise FfpipeError(f"conform: cases of one batch bind different textures to {name}")
    columns = math.ceil(math.sqrt(len(cases)))
    rows = math.ceil(len(cases) / columns)
    matrices = SceneMatrices()
    binder = UniformBinder(effect, SceneContext(matrices, 0.0))
    draw = DrawPass(merged, binder.pass_(merged), resolve_textures(effect, merged, uniforms_for=binder.program))
    frame = Frame.single((columns * TILE, rows * TILE), tiles_geometry(len(cases), columns, rows), [draw],
                  clear_color=(0.0, 0.0, 0.0, 0.0), pixel_center="d3d9")
    return Batch(cases, frame, columns)


