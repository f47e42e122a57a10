"""Scene files: YAML (composed with SafeLoader, every value kept with its line and column) into a checked
`Scene`. Every mistake is an EffectError at the key or value that made it; paths are relative to the file.

    size: [640, 480]
    clear: 0xff000000
    camera: {eye: [0, 0, -3], at: [0, 0, 0], up: [0, 1, 0], fov: 60, near: 0.1, far: 100}
    device: {Lighting: true, LightType[0]: Directional, ...}
    draws:
      - effect: lit.fx
        technique: T
        parameters: {Tint: 0xff336699}
        textures: {BaseTex: base.png}
        states: {CullMode: None}
        primitive: trianglelist
        vertices: {format: [POSITION, COLOR0], data: [[-1, -1, 0.5, 0xffff0000], ...]}
        indices: [0, 1, 2]
      - mesh: torus
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from ..diagnostics import Diagnostics, EffectError, FfpipeError, Source, UsageError, suggest
from ..ir.module import Effect, TextureDecl
from .meshes import BUILTIN_MESHES
from .model import Camera, Scene, SceneDraw, Vertices
from .primitives import PRIMITIVE_TYPES, primitive_list
from .vertex_formats import parse_format, vertex_attributes
from .yaml_nodes import Located, compose, fail, from_python, mapping, number, sequence, string, whole
from .yaml_values import colour, device_states

TOP_KEYS = ("size", "clear", "camera", "device", "draws")
CAMERA_KEYS = ("eye", "at", "up", "fov", "near", "far")
DRAW_KEYS = ("effect", "technique", "parameters", "textures", "states", "primitive", "vertices", "indices",
             "mesh")
VERTEX_KEYS = ("format", "data")
MAX_SIZE = 8192


class _Reader:
    """Reads one scene: paths start at `base_dir`; effects are loaded once per file."""

    def __init__(self, base_dir: Path, diagnostics: Diagnostics, defines: Mapping[str, str] | None,
                 include_dirs: Sequence[str | Path]):
        self.base_dir = base_dir
        self.diagnostics = diagnostics
        self.defines = defines
        self.include_dirs = include_dirs
        self._effects: dict[Path, Effect] = {}

    def file(self, v: Located, what: str, missing: str = "does not exist") -> Path:
        """An existing file named relative to the scene."""
        written = string(v, what)
        path = Path(written).expanduser()
        path = path if path.is_absolute() else self.base_dir / path
        if not path.is_file():
            raise fail(f"{what} '{written}' {missing} (looked for {path})", v, what)
        return path

    def texture_file(self, v: Located) -> TextureDecl:
        path = self.file(v, "texture image")
        return TextureDecl(f"scene texture {path}", resource=str(path), span=v.span)

    def effect(self, v: Located) -> Effect:
        if isinstance(v.value, Effect):  # built in code
            return v.value
        from ..load import load, report_invalid_techniques

        path = self.file(v, "effect file").resolve()
        if path not in self._effects:
            effect = load(path, diagnostics=self.diagnostics, defines=self.defines, include_dirs=self.include_dirs)
            report_invalid_techniques(effect, self.diagnostics)
            self._effects[path] = effect
        return self._effects[path]

    # ---- the parts of a scene

    def scene(self, root: Located, path: Path | None) -> Scene:
        top = mapping(root, "the scene", TOP_KEYS)
        scene = Scene(base_dir=self.base_dir, path=path)
        if "size" in top:
            scene.size = self.size(top["size"])
        if "clear" in top:
            scene.clear = self.clear(top["clear"])
        if "camera" in top:
            scene.camera = self.camera(top["camera"])
        if "device" in top:
            scene.device = device_states(top["device"], "device", self.texture_file)
        if "draws" not in top:
            raise EffectError("a scene needs 'draws', a list of draw calls", root.span)
        draws = sequence(top["draws"], "draws")
        if not draws:
            raise fail("'draws' is empty; a scene draws at least once", top["draws"], "draws")
        scene.draws = [self.draw(d, i) for i, d in enumerate(draws)]
        return scene

    def size(self, v: Located) -> tuple[int, int]:
        items = sequence(v, "size")
        if len(items) != 2:
            raise fail(f"size is [width, height], got {len(items)} numbers", v, "size")
        w, h = (whole(x, "size", 1, MAX_SIZE) for x in items)
        return w, h

    def clear(self, v: Located) -> tuple[float, float, float, float]:
        rgba = colour(v, "clear")
        if any(not 0.0 <= c <= 1.0 for c in rgba):
            raise fail("clear: colour components lie in [0, 1]", v, "clear")
        return rgba  # type: ignore[return-value]

    def camera(self, v: Located) -> Camera:
        fields = mapping(v, "the camera", CAMERA_KEYS)
        camera = Camera()
        values: dict[str, object] = {}
        for key in ("eye", "at", "up"):
            if key in fields:
                items = [number(x, f"camera {key}") for x in sequence(fields[key], f"camera {key}")]
                if len(items) != 3:
                    raise fail(f"camera {key} is [x, y, z], got {len(items)} numbers", fields[key], key)
                values[key] = tuple(items)
        for key in ("fov", "near", "far"):
            if key in fields:
                values[key] = number(fields[key], f"camera {key}")
        camera = Camera(**{**camera.__dict__, **values})  # type: ignore[arg-type]
        if not 0.0 < camera.fov < 180.0:
            raise fail("camera fov is the vertical field of view in degrees, in (0, 180)", fields.get("fov", v),
                       "camera fov")
        if not 0.0 < camera.near < camera.far:
            raise fail("the camera needs 0 < near < far", fields.get("near", v), "camera near")
        try:
            camera.view()
        except ValueError:
            raise fail("the camera's eye, at and up give no view: eye equals at, or up is parallel to the view "
                       "direction", v, "camera") from None
        return camera

    def draw(self, v: Located, i: int) -> SceneDraw:
        what = f"draw {i}"
        fields = mapping(v, what, DRAW_KEYS)
        draw = SceneDraw(span=v.span, where={k: v.key_span(k) for k in fields})
        if "effect" in fields:
            if fields["effect"].is_null:
                draw.fixed_function = True
            else:
                draw.effect = self.effect(fields["effect"])
        if "technique" in fields:
            if draw.fixed_function:
                raise fail("a draw with 'effect: null' has no technique", fields["technique"], what)
            draw.technique = string(fields["technique"], "technique")
            draw.where["technique"] = fields["technique"].span
        if "parameters" in fields and not fields["parameters"].is_null:
            draw.parameters = mapping(fields["parameters"], f"the parameters of {what}")
            draw.where.update({f"parameters.{k}": fields["parameters"].key_span(k) for k in draw.parameters})
        if "textures" in fields and not fields["textures"].is_null:
            textures = mapping(fields["textures"], f"the textures of {what}")
            draw.textures = {k: self.file(t, "texture image") for k, t in textures.items()}
            draw.where.update({f"textures.{k}": fields["textures"].key_span(k) for k in textures})
        if draw.fixed_function and draw.parameters:
            raise EffectError("a draw with 'effect: null' has no parameters: it draws with the device state "
                              "alone", v.key_span("parameters"))
        if draw.fixed_function and draw.textures:
            raise EffectError("a draw with 'effect: null' has no effect textures; bind images with the device "
                              "state (Texture[0]: FILE)", v.key_span("textures"))
        if "states" in fields:
            draw.states = device_states(fields["states"], f"the states of {what}", self.texture_file)
        self.geometry(draw, fields, v, what)
        return draw

    def geometry(self, draw: SceneDraw, fields: dict[str, Located], v: Located, what: str) -> None:
        if ("vertices" in fields) == ("mesh" in fields):
            raise fail("a draw gives either 'vertices' (with an optional 'primitive' and 'indices') or 'mesh'",
                       v, what)
        if "mesh" in fields:
            for key in ("primitive", "indices"):
                if key in fields:
                    raise EffectError(f"'{key}' goes with 'vertices'; a mesh is a triangle list of its own",
                                      v.key_span(key))
            draw.mesh = self.mesh(fields["mesh"])
            return
        verts = mapping(fields["vertices"], "vertices", VERTEX_KEYS)
        for key in VERTEX_KEYS:
            if key not in verts:
                raise fail(f"vertices need '{key}'", fields["vertices"], "vertices")
        elements = parse_format(verts["format"])
        draw.vertices = Vertices(elements, vertex_attributes(elements, verts["data"]))
        if "primitive" in fields:
            draw.primitive = self.primitive(fields["primitive"])
        if "indices" in fields:
            draw.indices = self.indices(fields["indices"], draw.vertices.count)
        try:
            primitive_list(draw.primitive, draw.vertices.count, draw.indices)
        except FfpipeError as err:
            key = "indices" if draw.indices is not None else "primitive" if "primitive" in fields else "vertices"
            place = fields[key] if key != "vertices" else verts["data"]
            raise fail(err.message, place, what) from None

    def mesh(self, v: Located) -> str:
        spec = string(v, "mesh")
        if spec.strip().lower() in BUILTIN_MESHES:
            return spec
        return str(self.file(v, "mesh", f"is neither a built-in mesh ({', '.join(BUILTIN_MESHES)}) nor a file"))

    def primitive(self, v: Located) -> str:
        name = string(v, "primitive")
        key = name.lower().removeprefix("d3dpt_")
        if key not in PRIMITIVE_TYPES:
            raise fail(f"unknown primitive type '{name}'" + suggest(key, PRIMITIVE_TYPES)
                       + f" (one of: {', '.join(PRIMITIVE_TYPES)})", v, "primitive")
        return key

    def indices(self, v: Located, vertex_count: int) -> np.ndarray:
        items = sequence(v, "indices")
        values = [whole(item, "an index", 0) for item in items]
        for item, index in zip(items, values, strict=True):
            if index >= vertex_count:
                raise fail(f"index {index} is out of range: the draw has {vertex_count} vertices "
                           f"(0..{vertex_count - 1})", item, "indices")
        return np.array(values, dtype=np.int64)


def scene_from_text(text: str, path: str | Path = "<scene>", *, diagnostics: Diagnostics | None = None,
                    defines: Mapping[str, str] | None = None, include_dirs: Sequence[str | Path] = (),
                    base_dir: str | Path | None = None) -> Scene:
    """A scene from YAML text; `path` names it in messages and (unless `base_dir`) anchors relative paths."""
    source = Source(str(path), text)
    anchor = Path(base_dir) if base_dir is not None else Path(path).resolve().parent
    reader = _Reader(anchor, diagnostics or Diagnostics(), defines, include_dirs)
    return reader.scene(compose(text, source), Path(path))


def load_scene(path: str | Path, *, diagnostics: Diagnostics | None = None,
               defines: Mapping[str, str] | None = None, include_dirs: Sequence[str | Path] = ()) -> Scene:
    """The scene file at `path`."""
    file = Path(path)
    if not file.is_file():
        raise UsageError(f"no such scene file: {file}")
    try:
        text = file.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise UsageError(f"cannot read scene file {file}: {exc}") from None
    return scene_from_text(text, file, diagnostics=diagnostics, defines=defines, include_dirs=include_dirs)


def scene_from_dict(data: Mapping[str, object], base_dir: str | Path | None = None, *,
                    diagnostics: Diagnostics | None = None) -> Scene:
    """A scene built in code with the structure of a scene file (see `Scene.from_dict`)."""
    anchor = Path(base_dir) if base_dir is not None else Path.cwd()
    reader = _Reader(anchor, diagnostics or Diagnostics(), None, ())
    return reader.scene(from_python(data), None)

