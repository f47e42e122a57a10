"""The Frame of a Scene: each draw's device state, its passes lowered on it, its geometry and its uniforms.

Device state follows D3D9. The scene's `device:` block is set first; a draw's `states:` are set before it
and stay set for the draws after it (as SetRenderState does). An effect's own pass states last only for its
draw: D3DX saves the device state when an effect begins and restores it when the effect ends, so a later
draw sees the device as the scene left it. A draw without an effect is one pass with no states of its own on
the device state: the fixed-function pipeline as the device is set up, textures from `Texture[n]`.

Matrices: the camera block gives View and Projection (World the identity); without one, the built-in camera
of the first mesh drawn (what `--mesh` shows), or the identity when every draw gives its own vertices. The
device's `WorldTransform[0]`, `ViewTransform` and `ProjectionTransform` replace them for the draws they
are set for, in the fixed-function stage and in the WORLD/VIEW/PROJECTION semantics alike.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from ..diagnostics import Diagnostics, EffectError, FfpipeError, Source, suggest
from ..ffp.device import DeviceState
from ..ffp.ignored import warn_ignored_states
from ..ffp.lower import FFP_VERTEX
from ..ffp.read import PassStates
from ..frame import Draw, Frame, Geometry
from ..ir.module import Effect, Pass, Technique, TextureDecl
from .bind import Override, UniformBinder, check_binds, parse_overrides
from .camera import SceneMatrices
from .frame_builder import bind_draw, check_pixel_center, pick_technique
from .lowering import lowered_passes
from .meshes import make_mesh, scene_for
from .model import Scene, SceneDraw
from .primitives import primitive_list
from .semantics import SceneContext
from .values import parse_value
from .yaml_nodes import Located, relocate

# The effect of a draw without one: a single pass that sets nothing, so everything comes from the device.
FIXED_FUNCTION = Effect(Source("<device state>", ""), techniques=[Technique("device state", [Pass("device state")])])

# Device transforms and the scene matrix each replaces.
_TRANSFORMS = {("WorldTransform", 0): "world", ("ViewTransform", None): "view",
               ("ProjectionTransform", None): "projection"}


@dataclass
class CommandEffect:
    """The effect a command names (`ffpipe render EFFECT --scene FILE`), for the draws that name none, with
    the command's technique, passes, `--set`, `--texture` and `--bind` values."""

    effect: Effect
    technique: str | Technique | None = None
    passes: list[Pass] | None = None
    sets: Mapping[str, Override] = field(default_factory=dict)
    textures: Mapping[str, str | Path] = field(default_factory=dict)
    binds: Mapping[str, str] = field(default_factory=dict)


def base_matrices(scene: Scene, meshes: dict[str, Geometry] | None = None) -> SceneMatrices:
    """World, View and Projection before any device transform (see the module docstring); `meshes` caches
    the meshes built on the way."""
    w, h = scene.size
    if scene.camera is not None:
        return SceneMatrices(view=scene.camera.view(), projection=scene.camera.projection(w / h))
    for draw in scene.draws:
        if draw.mesh is not None:
            return scene_for(draw.mesh, draw_geometry(scene, draw, {} if meshes is None else meshes), (w, h))
    return SceneMatrices()


def device_matrices(base: SceneMatrices, device: DeviceState) -> SceneMatrices:
    """`base` with each transform the device holds put in its place."""
    changes = {}
    for (name, index), attr in _TRANSFORMS.items():
        sv = device.get(name, index)
        if sv is not None and isinstance(sv.value, tuple) and len(sv.value) == 16:
            changes[attr] = np.asarray(sv.value, dtype=np.float32).reshape(4, 4)
    return replace(base, **changes) if changes else base


def draw_geometry(scene: Scene, draw: SceneDraw, meshes: dict[str, Geometry]) -> Geometry:
    """Inline vertices as the primitive list D3D9 draws them, or the (built-in or file) mesh."""
    if draw.mesh is not None:
        if draw.mesh not in meshes:
            meshes[draw.mesh] = make_mesh(draw.mesh, scene.base_dir)
        return meshes[draw.mesh]
    assert draw.vertices is not None
    kind, indices = primitive_list(draw.primitive, draw.vertices.count, draw.indices)
    return Geometry(dict(draw.vertices.attributes), indices, kind)


def _device_textures(device: DeviceState) -> dict[str, str]:
    """Image files the device binds with `Texture[n]`, by the name their TextureDecl gives the sampler."""
    return {sv.value.name: str(sv.value.resource) for (name, _), sv in device.states.items()
            if name == "Texture" and isinstance(sv.value, TextureDecl) and sv.value.resource}


def _parameter_overrides(effect: Effect, draw: SceneDraw) -> dict[str, np.ndarray]:
    """A draw's `parameters:`, each read by its parameter's type with the rules of `--set`."""
    out: dict[str, np.ndarray] = {}
    for name, v in draw.parameters.items():
        span = draw.where.get(f"parameters.{name}")
        param = effect.parameters.get(name)
        if param is None:
            raise EffectError(f"the effect has no parameter '{name}'" + suggest(name, effect.parameters), span)
        text = _value_text(v)
        try:
            out[name] = parse_value(text, param.type, name, label=f"parameter {name}")
        except FfpipeError as err:
            raise relocate(err, v.span or span) from None
    return out


def _value_text(v: Located) -> str:
    """A parameter value as `--set` text: a scalar as written, a list as comma-separated numbers."""
    if isinstance(v.value, list):
        return ",".join(_value_text(item) for item in v.value)
    return v.text if v.text is not None else str(v.value)


def _check_textures(effect: Effect, draw: SceneDraw) -> None:
    for name in draw.textures:
        if name not in effect.textures and name not in effect.samplers:
            raise EffectError(f"the effect has no texture '{name}'"
                              + suggest(name, [*effect.textures, *effect.samplers]),
                              draw.where.get(f"textures.{name}"))


class _SceneFrame:
    def __init__(self, scene: Scene, command: CommandEffect | None, time: float, diagnostics: Diagnostics):
        self.scene = scene
        self.command = command
        self.time = time
        self.diagnostics = diagnostics
        self.meshes: dict[str, Geometry] = {}
        self.base = base_matrices(scene, self.meshes)

    def effect_of(self, draw: SceneDraw) -> tuple[Effect | None, CommandEffect | None]:
        if draw.effect is not None:
            return draw.effect, None
        if draw.fixed_function or self.command is None:
            return None, None
        return self.command.effect, self.command

    def passes(self, draw: SceneDraw, effect: Effect | None, command: CommandEffect | None,
               device: DeviceState) -> tuple[Effect, list[Pass]]:
        if effect is None:
            technique = FIXED_FUNCTION.techniques[0]
            return FIXED_FUNCTION, lowered_passes(FIXED_FUNCTION, technique, None, device, self.diagnostics)
        name = draw.technique if draw.technique is not None else command.technique if command else None
        try:
            technique = name if isinstance(name, Technique) else pick_technique(effect, name)
        except FfpipeError as err:
            raise relocate(err, draw.where.get("technique") or draw.span) from None
        subset = command.passes if command is not None and draw.technique is None else None
        return effect, lowered_passes(effect, technique, subset, device, self.diagnostics)

    def draw(self, index: int, draw: SceneDraw, device: DeviceState) -> Draw:
        effect, command = self.effect_of(draw)
        geometry = draw_geometry(self.scene, draw, self.meshes)
        on_device = device.with_vertex_format(geometry.attributes)
        drawn_effect, passes = self.passes(draw, effect, command, on_device)
        fixed_vertex = any(p.vertex is not None and p.vertex.name == FFP_VERTEX for p in passes)
        warn_ignored_states(PassStates(FIXED_FUNCTION, Pass("device", states=dict(device.states)),
                                       self.diagnostics), [], fixed_vertex)
        overrides: dict[str, np.ndarray] = {}
        binds: dict[str, str] = {}
        textures: dict[str, str | Path] = dict(_device_textures(device))
        if effect is not None:
            _check_textures(effect, draw)
            overrides.update(_parameter_overrides(effect, draw))
            textures.update(draw.textures)
        if command is not None:
            overrides.update(parse_overrides(command.effect, command.sets))
            textures.update(command.textures)
            binds = check_binds(command.effect, command.binds)
        w, h = self.scene.size
        ctx = SceneContext(device_matrices(self.base, device), float(self.time), (w, h))
        binder = UniformBinder(drawn_effect, ctx, overrides, binds)
        return bind_draw(drawn_effect, passes, geometry, binder, textures, f"draw {index}", self.diagnostics)

    def frame(self, pixel_center: str) -> Frame:
        device = DeviceState(dict(self.scene.device))
        draws = []
        for i, draw in enumerate(self.scene.draws):
            device = device.with_states(draw.states)  # SetRenderState before the draw: it stays set
            try:
                draws.append(self.draw(i, draw, device))
            except FfpipeError as err:
                raise relocate(err, draw.span) from None
        return Frame(self.scene.size, draws, self.scene.clear, pixel_center)


def build_scene_frame(scene: Scene, command: CommandEffect | None = None, *, pixel_center: str = "d3d9",
                      time: float = 0.0, diagnostics: Diagnostics | None = None) -> Frame:
    """The frame of `scene`; draws that name no effect use `command`'s (when given), else the device state.
    Warnings (of lowering, and for device states ffpipe ignores) go to `diagnostics`."""
    check_pixel_center(pixel_center)
    return _SceneFrame(scene, command, time, diagnostics or Diagnostics()).frame(pixel_center)
