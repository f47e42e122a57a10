"""Assemble a Frame: the mesh, its camera, and one fully bound DrawPass per pass of a technique.

This is where user input meets the effect, so every mistake here (technique, `--set`, `--texture`, mesh,
size) becomes a UsageError before any back end runs.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

import numpy as np

from ..diagnostics import EffectError, Span, UsageError
from ..ffp.states import MISSING_VERTEX_COLORS
from ..frame import PIXEL_CENTER_MODES, DrawPass, Frame, Geometry
from ..ir.module import Effect, Pass, Technique
from .bind import Override, UniformBinder, parse_overrides
from .camera import SceneMatrices
from .meshes import make_mesh, scene_for
from .semantics import SceneContext
from .textures import check_texture_overrides, resolve_textures


def technique_label(effect: Effect, technique: Technique) -> str:
    """The name a user gives for a technique: its own, or `technique<index>` for an unnamed one."""
    return technique.name or f"technique{effect.techniques.index(technique)}"


def pick_technique(effect: Effect, name: str | None) -> Technique:
    """A technique by label (see `technique_label`; the first valid one when None, as D3DX's
    FindNextValidTechnique); UsageError listing the labels, or the located error of an invalid technique."""
    in_file = Span(effect.source, 0, 0)  # the message names the file, with no line of its own
    if not effect.techniques:
        raise UsageError("the effect has no technique", in_file)
    if name is None:
        valid = [t for t in effect.techniques if t.error is None]
        if not valid:
            raise EffectError("the effect has no valid technique", in_file, notes=[
                f"technique '{t.name}' is invalid: {t.error.render().splitlines()[0]}"
                for t in effect.techniques if t.error is not None])
        return valid[0]
    labels = [technique_label(effect, t) for t in effect.techniques]
    if name not in labels:
        raise UsageError(f"no technique '{name}'; available: {', '.join(labels)}", in_file)
    technique = effect.techniques[labels.index(name)]
    if technique.error is not None:
        raise technique.error
    return technique


def with_default_colors(geometry: Geometry, passes: Iterable[Pass]) -> Geometry:
    """The geometry with D3D9's default for each vertex colour (COLOR0, COLOR1) a pass reads and the mesh
    lacks, as a constant attribute: a vertex without a diffuse colour is white, one without a specular
    colour (0, 0, 0, 1) (spec.md section 1). The mesh itself is not changed."""
    wanted = {v.semantic for p in passes if p.vertex is not None for v in p.vertex.inputs}
    missing = sorted(s for s in wanted if s in MISSING_VERTEX_COLORS and s not in geometry.attributes)
    if not missing:
        return geometry
    count = geometry.vertex_count
    attributes = dict(geometry.attributes)
    for semantic in missing:
        attributes[semantic] = np.tile(np.array(MISSING_VERTEX_COLORS[semantic], np.float32), (count, 1))
    return Geometry(attributes, geometry.indices)


def check_attributes(pass_: Pass, geometry: Geometry, mesh_spec: str) -> None:
    """Every vertex input of the pass must be an attribute of the mesh (after `with_default_colors`)."""
    program = pass_.vertex
    inputs = program.inputs if program else []
    missing = [v.semantic for v in inputs if v.semantic not in geometry.attributes]
    if missing:
        raise UsageError(f"pass '{pass_.name}' reads {', '.join(str(m) for m in missing)}, which mesh "
                         f"'{mesh_spec}' does not have (it has {', '.join(sorted(geometry.attributes))})")


def _check_size(size: tuple[int, int]) -> tuple[int, int]:
    try:
        w, h = (int(x) for x in size)
    except (TypeError, ValueError):
        raise UsageError(f"image size must be two integers, got {size!r}") from None
    if w <= 0 or h <= 0 or (w, h) != tuple(size):
        raise UsageError(f"image size must be positive integers, got {size[0]}x{size[1]}")
    return w, h


def build_frame(effect: Effect, technique_name: str | Technique | None, mesh_spec: str, size: tuple[int, int],
                sets: Mapping[str, Override] | None = None, textures: Mapping[str, str | Path] | None = None,
                pixel_center: str = "d3d9",
                clear_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0),
                time: float = 0.0, base_dir: str | Path | None = None,
                scene: SceneMatrices | None = None, passes: list[Pass] | None = None) -> Frame:
    """A Frame for a technique (by name, the first when None, or the Technique itself) drawn on `mesh_spec`
    at `size` = (width, height); its passes must be lowered.

    `sets` maps parameter names to `--set` text (or numbers), `textures` texture names to image files;
    `scene` replaces the mesh's default camera; relative mesh paths start at `base_dir`; `passes` draws
    only those passes (of the technique, in the order given) instead of all of them.
    """
    if pixel_center not in PIXEL_CENTER_MODES:
        raise UsageError(f"pixel centre mode must be one of {', '.join(PIXEL_CENTER_MODES)}, "
                         f"got '{pixel_center}'")
    w, h = _check_size(size)
    technique = technique_name if isinstance(technique_name, Technique) else \
        pick_technique(effect, technique_name)
    overrides = parse_overrides(effect, sets)
    check_texture_overrides(effect, textures)
    geometry = make_mesh(mesh_spec, base_dir)
    matrices = scene if scene is not None else scene_for(mesh_spec, geometry, (w, h))
    binder = UniformBinder(effect, SceneContext(matrices, float(time)), overrides)
    drawn = technique.passes if passes is None else passes
    for pass_ in drawn:
        if pass_.vertex is None or pass_.fragment is None:
            raise EffectError(f"pass '{pass_.name}' of technique '{technique.name}' has no "
                              f"{'vertex' if pass_.vertex is None else 'fragment'} program: "
                              "it must be lowered (ffp.lower_pass) before a frame is built", pass_.span)
    geometry = with_default_colors(geometry, drawn)
    draws = []
    for pass_ in drawn:
        check_attributes(pass_, geometry, mesh_spec)
        samplers = resolve_textures(effect, pass_, textures, uniforms_for=binder.program)
        draws.append(DrawPass(pass_, binder.pass_(pass_), samplers))
    color = tuple(float(c) for c in clear_color)
    if len(color) != 4:
        raise UsageError(f"clear colour must have 4 components (RGBA), got {len(color)}")
    return Frame.single((w, h), geometry, draws, color, pixel_center)
