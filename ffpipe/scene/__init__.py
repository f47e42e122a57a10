"""Scene: the host application around an effect. Meshes, the D3DX camera, uniform binding by semantic,
textures, scene files (device state and draws), and Frame assembly."""

from .bind import UniformBinder, bind_pass, parse_overrides
from .camera import SceneMatrices, look_at_lh, perspective_fov_lh
from .frame_builder import build_frame
from .meshes import BUILTIN_MESHES, make_mesh, scene_for
from .model import Camera, Scene, SceneDraw
from .scene_frame import build_scene_frame
from .semantics import SEMANTICS, SceneContext
from .textures import bake_texture, load_texture_image, resolve_textures
from .values import parse_value, split_assignment

__all__ = [
    "BUILTIN_MESHES", "SEMANTICS", "Camera", "Scene", "SceneContext", "SceneDraw", "SceneMatrices",
    "UniformBinder", "bake_texture", "bind_pass", "build_frame", "build_scene_frame", "load_texture_image",
    "look_at_lh", "make_mesh", "parse_overrides", "parse_value", "perspective_fov_lh", "resolve_textures",
    "scene_for", "split_assignment",
]
