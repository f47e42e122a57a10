"""Draw many conformance cases at once: one effect text, one merged program pair, one frame.

Every case is lowered by the real pipeline (front end, ffp lowering, validation); the merged program is each
case's own fragment program under `if (case id == k)`, the id coming from a vertex attribute that is constant
over case k's tile. One program per batch keeps llvmpipe's per-program compile cost off each case.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..diagnostics import Diagnostics, FfpipeError
from ..ffp.program_builder import UniformValue
from ..frame import DrawPass, Frame, Geometry
from ..ir import nodes as ir
from ..ir import validate
from ..ir.module import Pass
from ..ir.rewrite import substitute
from ..ir.types import BOOL, FLOAT, FLOAT2
from ..load import load_text
from ..scene.bind import UniformBinder
from ..scene.camera import SceneMatrices
from ..scene.semantics import SceneContext
from ..scene.textures import resolve_textures
from . import scene, vertex_scene
from .cases import STAGES_PART, VERTEX_PART, Case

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


def grid(count: int) -> tuple[int, int]:
    """(columns, rows) of the tiles of `count` cases."""
    columns = math.ceil(math.sqrt(count))
    return columns, math.ceil(count / columns)


def tile_states(case: Case, k: int, columns: int, rows: int) -> list[str]:
    """The states that place case k's tile: for a vertex case, the projection onto its pixels."""
    if case.part == STAGES_PART:
        return []
    width, height = columns * TILE, rows * TILE
    col, row = k % columns, k // columns
    centre = (2 * (col + 0.5) * TILE / width - 1, 1 - 2 * (row + 0.5) * TILE / height)
    return [vertex_scene.tile_projection(case.projection, (2 * TILE / width, 2 * TILE / height), centre)]


def case_states(cases: list[Case], k: int) -> list[str]:
    """Every state of case k's pass in a batch of `cases`: the scene's, the case's, its tile's."""
    shared = scene.scene_states() if cases[0].part == STAGES_PART else vertex_scene.scene_states()
    return shared + list(cases[k].states) + tile_states(cases[k], k, *grid(len(cases)))


def batch_effect_text(cases: list[Case]) -> str:
    """One effect with a technique per case (named by its index) over the shared scene of the cases' part."""
    body = [scene.prelude() if cases[0].part == STAGES_PART else vertex_scene.prelude()]
    for k in range(len(cases)):
        states = "\n".join(f"        {s}" for s in case_states(cases, k))
        body.append(f"technique Case{k}\n{{\n    pass P0\n    {{\n{states}\n    }}\n}}\n")
    return "\n".join(body)


def _case_selector(case_id: ir.Var, k: int) -> ir.Expr:
    x = ir.Swizzle(ir.Ref(case_id), (0,), FLOAT)
    distance = ir.Call("abs", (ir.Binary("-", x, ir.Const(FLOAT, (float(k),)), FLOAT),), FLOAT)
    return ir.Binary("<", distance, ir.Const(FLOAT, (0.5,)), BOOL)


@dataclass
class _Merger:
    """Merges one program per case into one that runs case k's program where the case-id input is k.

    Inputs, outputs and samplers are shared (by semantic, by name); uniforms are shared by name, or, with
    `constants` given, each case's internal constants get names of their own (`case<k>_<name>`) and their
    values go into `constants`, so cases may disagree on them."""

    stage: str
    constants: dict[str, UniformValue] | None = None
    shared: dict[tuple[str, str], ir.Var] = field(default_factory=dict)

    def share(self, var: ir.Var) -> ir.Var:
        key = (var.kind, var.semantic if var.kind in (ir.INPUT, ir.OUTPUT) else var.name)
        first = self.shared.setdefault(key, ir.Var(var.name, var.type, var.kind, var.semantic))
        if first.type != var.type:
            raise FfpipeError(f"conform: cases disagree on the type of {key[1]} ({first.type} vs {var.type})")
        return first

    def own(self, var: ir.Var, k: int, pass_: Pass) -> ir.Var:
        if self.constants is None or var.name not in pass_.constants:
            return self.share(var)
        name = f"case{k}_{var.name}"
        self.constants[name] = pass_.constants[var.name]
        return self.share(ir.Var(name, var.type, var.kind, var.semantic))

    def merge(self, passes: list[Pass]) -> ir.Program:
        case_id = ir.Var("ffp_case_id", FLOAT2, ir.INPUT, CASE_ID_SEMANTIC)
        merged = ir.Program(self.stage, "conform_batch", inputs=[case_id])
        for k, pass_ in enumerate(passes):
            program = pass_.vertex if self.stage == ir.VERTEX else pass_.fragment
            assert program is not None
            mapping = {v: self.share(v) for v in (*program.inputs, *program.outputs, *program.samplers)}
            mapping.update({v: self.own(v, k, pass_) for v in program.uniforms})
            for v in program.locals:
                mapping[v] = ir.Var(f"case{k}_{v.name}", v.type, v.kind, v.semantic)
                merged.locals.append(mapping[v])
            merged.body.append(ir.If(_case_selector(case_id, k), substitute(program.body, mapping)))
        for var in self.shared.values():
            {ir.INPUT: merged.inputs, ir.OUTPUT: merged.outputs, ir.UNIFORM: merged.uniforms,
             ir.SAMPLER: merged.samplers}[var.kind].append(var)
        if self.stage == ir.VERTEX:
            out = ir.Var("case_id_out", FLOAT2, ir.OUTPUT, CASE_ID_SEMANTIC)
            merged.outputs.append(out)
            merged.body.append(ir.Assign(out, ir.Ref(case_id)))
        return merged


def merge_fragments(passes: list[Pass]) -> tuple[ir.Program, ir.Var]:
    """One fragment program running pass k's program where the case-id input is k (uniforms shared)."""
    program = _Merger(ir.FRAGMENT).merge(passes)
    return program, program.inputs[0]


def _with_case_id(vertex: ir.Program) -> ir.Program:
    """The shared vertex program, also passing the case id attribute through."""
    id_in = ir.Var("case_id", FLOAT2, ir.INPUT, CASE_ID_SEMANTIC)
    id_out = ir.Var("case_id_out", FLOAT2, ir.OUTPUT, CASE_ID_SEMANTIC)
    return ir.Program(vertex.stage, vertex.name, [*vertex.inputs, id_in], [*vertex.outputs, id_out],
                      vertex.uniforms, vertex.samplers, vertex.locals,
                      [*vertex.body, ir.Assign(id_out, ir.Ref(id_in))], vertex.span)


def tiles_geometry(count: int, columns: int, rows: int, case: Case | None = None) -> Geometry:
    """Two triangles per case, clockwise on the D3D screen, edges between pixel centres. Vertex cases'
    tiles all have vertex_scene's eye-space corners, normals and colours (their projections place them)."""
    width, height = columns * TILE, rows * TILE
    k = np.arange(count)
    base = (k * 4)[:, None]
    indices = np.concatenate([base + [0, 1, 2], base + [0, 2, 3]]).astype(np.int32)
    ids = np.stack([np.repeat(k[:, None], 4, 1), np.zeros((count, 4))], -1).reshape(-1, 2)
    if case is not None and case.part == VERTEX_PART:
        per_corner = {"POSITION0": np.array(vertex_scene.tile_positions(case.projection)),
                      "NORMAL0": np.array(vertex_scene.NORMALS),
                      "COLOR0": np.array(vertex_scene.DIFFUSE) / 255.0,
                      "COLOR1": np.array(vertex_scene.SPECULAR) / 255.0}
        attributes = {sem: np.tile(v, (count, 1)).astype(np.float32) for sem, v in per_corner.items()}
        attributes[CASE_ID_SEMANTIC] = ids.astype(np.float32)
        return Geometry(attributes, indices)
    x0, y0 = (k % columns) * TILE - 0.5, (k // columns) * TILE - 0.5  # D3D window, pixel centres at integers
    corners = [(x0, y0), (x0 + TILE, y0), (x0 + TILE, y0 + TILE), (x0, y0 + TILE)]
    xy = np.stack([np.stack([2 * x / width - 1, 1 - 2 * y / height], -1) for x, y in corners], 1)  # (K, 4, 2)
    positions = np.concatenate([xy, np.full((count, 4, 1), 0.5), np.ones((count, 4, 1))], -1)
    return Geometry({"POSITION0": positions.reshape(-1, 4).astype(np.float32),
                     CASE_ID_SEMANTIC: ids.astype(np.float32)}, indices)


def tile_scene_text(case: Case, effect_file: str) -> str:
    """A scene file that draws a vertex case's tile alone (technique Case0 of `effect_file`), as a batch of
    one case draws it."""
    geometry = tiles_geometry(1, 1, 1, case)
    columns = ("POSITION0", "NORMAL0", "COLOR0", "COLOR1")
    rows = np.concatenate([geometry.attributes[c] for c in columns], axis=1)
    data = "\n".join("      - [" + ", ".join(f"{v:.9g}" for v in row) + "]" for row in rows)
    indices = ", ".join(str(int(i)) for i in geometry.indices.reshape(-1))
    return (f"# {case.name}: the tile of a vertex conformance case, drawn alone\n"
            f"size: [{TILE}, {TILE}]\nclear: 0x00000000\ndraws:\n  - effect: {effect_file}\n"
            f"    technique: Case0\n    vertices:\n"
            f"      format: [POSITION:FLOAT4, NORMAL, COLOR0:FLOAT4, COLOR1:FLOAT4]\n      data:\n{data}\n"
            f"    indices: [{indices}]\n")


def build_batch(cases: list[Case], diagnostics: Diagnostics | None = None) -> Batch:
    """Lower every case of a batch (they must share a batch key) and bind one frame that draws them all.

    Texture-stage cases share the scene's vertex program and their constants; vertex cases each keep
    their own vertex and fragment programs and constants."""
    effect = load_text(batch_effect_text(cases), "<conform>",
                       diagnostics=diagnostics or Diagnostics()).require_valid_techniques()
    passes = [t.passes[0] for t in effect.techniques]
    first = passes[0]
    if cases[0].part == VERTEX_PART:
        constants: dict[str, UniformValue] = {}
        vertex = _Merger(ir.VERTEX, constants).merge(passes)
        fragment = _Merger(ir.FRAGMENT, constants).merge(passes)
    else:
        constants = {}
        for p in passes:
            for name, value in p.constants.items():
                if constants.setdefault(name, value) != value:
                    raise FfpipeError(f"conform: cases of one batch disagree on {name}")
        vertex, (fragment, _) = _with_case_id(first.vertex), merge_fragments(passes)
    merged = Pass("conform", vertex=vertex, fragment=fragment, render=first.render, samplers={},
                  constants=constants)
    for p in passes:
        for name, binding in p.samplers.items():
            if merged.samplers.setdefault(name, binding).texture != binding.texture:
                raise FfpipeError(f"conform: cases of one batch bind different textures to {name}")
    validate.validate_pass(merged)
    columns, rows = grid(len(cases))
    matrices = SceneMatrices()
    binder = UniformBinder(effect, SceneContext(matrices, 0.0))
    draw = DrawPass(merged, binder.pass_(merged), resolve_textures(effect, merged, uniforms_for=binder.program))
    geometry = tiles_geometry(len(cases), columns, rows, cases[0])
    frame = Frame.single((columns * TILE, rows * TILE), geometry, [draw], clear_color=(0.0, 0.0, 0.0, 0.0),
                         pixel_center="d3d9")
    return Batch(cases, frame, columns)
