"""Assemble the Frame of a command without a scene file: the mesh, its camera, and one fully bound DrawPass
per pass of a technique; and the pieces every draw needs (missing vertex elements, binding), which scene
files share.

This is where user input meets the effect, so every mistake here (technique, `--set`, `--texture`, mesh,
size) becomes a UsageError before any back end runs.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..diagnostics import Diagnostics, EffectError, Span, UsageError
from ..ffp.device import DEFAULT_DEVICE
from ..ffp.states import MISSING_VERTEX_COLORS
from ..frame import PIXEL_CENTER_MODES, Draw, DrawPass, Frame, Geometry
from ..ir.module import Effect, Pass, Technique
from .bind import Override, UniformBinder, check_binds, parse_overrides
from .camera import SceneMatrices
from .lowering import lowered_passes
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


# What a vertex element a vertex program reads and the vertices lack reads as: the colours D3D9 defines
# (white diffuse, specular (0, 0, 0, 1)); any other element (NORMAL, TEXCOORDn, TANGENT, ...) reads
# (0, 0, 0, 1), GL's current-attribute default and the value D3D9 drivers give an unbound input, cut to the
# width the program reads (a NORMAL is (0, 0, 0)). A missing position is an error instead.
MISSING_ELEMENT = (0.0, 0.0, 0.0, 1.0)


def missing_element_value(semantic: str) -> tuple[float, float, float, float] | None:
    """The constant a vertex program reads for an element the vertices lack, or None for a position."""
    if semantic.startswith("POSITION"):
        return None
    return MISSING_VERTEX_COLORS.get(semantic, MISSING_ELEMENT)


def with_default_elements(geometry: Geometry, passes: Iterable[Pass]) -> Geometry:
    """The geometry with a constant attribute for each vertex element a pass reads and the geometry lacks
    (`missing_element_value`). The geometry itself is not changed."""
    wanted = {v.semantic: v.type.size for p in passes if p.vertex is not None for v in p.vertex.inputs}
    missing = sorted(s for s in wanted if s not in geometry.attributes and missing_element_value(s) is not None)
    if not missing:
        return geometry
    count = geometry.vertex_count
    attributes = dict(geometry.attributes)
    for semantic in missing:
        value = np.array(missing_element_value(semantic)[: max(1, min(4, wanted[semantic]))], np.float32)
        attributes[semantic] = np.tile(value, (count, 1))
    return replace(geometry, attributes=attributes)


def check_attributes(pass_: Pass, geometry: Geometry, what: str) -> None:
    """Every vertex input of the pass must be an attribute of the geometry (after `with_default_elements`)."""
    program = pass_.vertex
    inputs = program.inputs if program else []
    missing = [v.semantic for v in inputs if v.semantic not in geometry.attributes]
    if missing:
        raise UsageError(f"pass '{pass_.name}' reads {', '.join(str(m) for m in missing)}, which {what} "
                         f"lacks (it has {', '.join(sorted(geometry.attributes))})")


def bind_draw(effect: Effect, passes: list[Pass], geometry: Geometry, binder: UniformBinder,
              textures: Mapping[str, str | Path] | None, what: str, diagnostics: Diagnostics | None = None) -> Draw:
    """One Draw: lowered `passes` over `geometry` (missing elements supplied), every uniform and sampler bound;
    `what` names the geometry in messages; warnings (a texture that reads the placeholder) go to
    `diagnostics`."""
    geometry = with_default_elements(geometry, passes)
    bound = []
    for pass_ in passes:
        check_attributes(pass_, geometry, what)
        samplers = resolve_textures(effect, pass_, textures, uniforms_for=binder.program, diagnostics=diagnostics)
        bound.append(DrawPass(pass_, binder.pass_(pass_), samplers))
    return Draw(geometry, bound)


def check_size(size: tuple[int, int]) -> tuple[int, int]:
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
                scene: SceneMatrices | None = None, passes: list[Pass] | None = None,
                diagnostics: Diagnostics | None = None, binds: Mapping[str, str] | None = None) -> Frame:
    """A Frame for a technique (by name, the first when None, or the Technique itself) drawn on `mesh_spec`
    at `size` = (width, height) on D3D9's default device state.

    The passes are lowered again (cached) for the mesh's vertex format. `sets` maps parameter names to `--set`
    text (or numbers), `textures` texture names to image files; `scene` replaces the mesh's default camera;
    relative mesh paths start at `base_dir`; `passes` draws only those passes (of the technique, in the order
    given) instead of all of them; warnings of the lowering and of the textures go to `diagnostics`; `binds`
    gives parameters a semantic (`--bind WVP=WORLDVIEWPROJECTION`).
    """
    check_pixel_center(pixel_center)
    w, h = check_size(size)
    technique = technique_name if isinstance(technique_name, Technique) else \
        pick_technique(effect, technique_name)
    overrides = parse_overrides(effect, sets)
    check_texture_overrides(effect, textures)
    geometry = make_mesh(mesh_spec, base_dir)
    matrices = scene if scene is not None else scene_for(mesh_spec, geometry, (w, h))
    binder = UniformBinder(effect, SceneContext(matrices, float(time), (w, h)), overrides,
                           check_binds(effect, binds))
    device = DEFAULT_DEVICE.with_vertex_format(geometry.attributes)
    lowered = lowered_passes(effect, technique, passes, device, diagnostics)
    draw = bind_draw(effect, lowered, geometry, binder, textures, f"mesh '{mesh_spec}'", diagnostics)
    return Frame((w, h), [draw], check_clear_color(clear_color), pixel_center)


def check_pixel_center(mode: str) -> str:
    if mode not in PIXEL_CENTER_MODES:
        raise UsageError(f"pixel centre mode must be one of {', '.join(PIXEL_CENTER_MODES)}, got '{mode}'")
    return mode


def check_clear_color(clear_color: Iterable[float]) -> tuple[float, float, float, float]:
    color = tuple(float(c) for c in clear_color)
    if len(color) != 4:
        raise UsageError(f"clear colour must have 4 components (RGBA), got {len(color)}")
    return color  # type: ignore[return-value]
