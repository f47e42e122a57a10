"""Texture images for a pass: image files (found next to the effect, in the -I folders or the current
folder; read by ffpipe.imageio), texture shaders baked by the NumPy evaluator, the placeholder a texture
without an image reads, and the sampler bindings a DrawPass carries.

A texture shader (`texture T < string function = "Fn"; >`) runs once per texel at the texel centre
uv = ((i + 0.5) / W, (j + 0.5) / H), row j = 0 being the top of the image, and is stored as RGBA8
round(clamp(v, 0, 1) * 255). Both back ends then sample the same texels.
"""

from __future__ import annotations

import itertools
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..diagnostics import Diagnostics, EffectError, Span, UsageError, suggest
from ..ffp.states import ENUMS, MAX_SAMPLERS
from ..frame import BoundSampler, TextureImage
from ..ir.module import Effect, ParamRef, Pass, TextureDecl
from ..ir.nodes import Program

TEXF_NONE = ENUMS["TEXF"]["NONE"]  # a MipFilter of NONE needs no mip chain
_STAGE_VAR = re.compile(r"ffp_stage(\d+)")  # the texture stages' sampler variables (ffp.samplers.STAGE_SAMPLER)
PLACEHOLDER_SIZE = 8
PLACEHOLDER_COLORS = {"even": (255, 0, 255, 255), "odd": (0, 0, 0, 255), "top_left": (255, 255, 255, 255),
                      "top_right": (0, 255, 0, 255)}
PLACEHOLDER_TEXT = ("an 8x8 magenta and black checker, white texel at the top-left, green at the top-right")

UniformsFor = Callable[[Program], dict[str, np.ndarray]]

# Baked texture shaders, keyed by (effect path, texture name, size, mips, uniform values).
_BAKED: dict[tuple, TextureImage] = {}


def clear_texture_cache() -> None:
    _BAKED.clear()


def with_mips(level0: np.ndarray) -> list[np.ndarray]:
    """The full chain [level0, level1, ...] from the sampler module's box filter."""
    from ..raster.sampler import build_mips

    levels = list(build_mips(level0))
    if not levels or levels[0].shape != level0.shape:
        levels = [level0, *levels]
    return levels


def load_texture_image(path: str | Path, mips: bool = False) -> TextureImage:
    """A texture file in the frame's layout (kind "2d", "cube" or "volume"), with the mip levels the file
    stores when `mips`; a file that stores only its top level gets the box-filtered chain. UsageError naming
    the file when it is missing or unusable."""
    from ..imageio import load_texture_file

    texture = load_texture_file(path)
    levels = texture.levels if mips else texture.levels[:1]
    if mips and len(levels) == 1:
        if texture.kind == "2d":
            levels = with_mips(levels[0])
        else:  # each face or slice filtered on its own (volume depth is not halved)
            chains = [with_mips(layer) for layer in levels[0]]
            levels = [np.stack([c[i] for c in chains]) for i in range(len(chains[0]))]
    return TextureImage(list(levels), texture.kind)


def first_layer(image: TextureImage) -> TextureImage:
    """A cube map's first face (+X) or a volume's first slice, as a 2D image with the same mip levels."""
    if image.kind == "2d":
        return image
    return TextureImage([np.ascontiguousarray(level[0]) for level in image.levels])


def as_cube(image: TextureImage, what: str, sampler: str, span: Span | None, diag: Diagnostics) -> TextureImage:
    """The image a cube sampler reads: a cube map as it is; a 2D image (or a volume's first slice) on all six
    faces, with a warning, since D3D9 would not bind it to a cube sampler."""
    if image.kind == "cube":
        return image
    diag.warn(f"{what} is not a cube map; cube sampler '{sampler}' reads it on all six faces", span)
    flat = first_layer(image)
    return TextureImage([np.stack([level] * 6) for level in flat.levels], "cube")


def as_volume(image: TextureImage, what: str, sampler: str, span: Span | None, diag: Diagnostics) -> TextureImage:
    """The image a volume sampler reads: a volume with the mip levels its file stores (a chain built slice by
    slice keeps the depth, which is no volume level, and is dropped); a 2D image (or a cube map's +X face) as a
    volume one slice deep, with a warning, since D3D9 would not bind it to a volume sampler."""
    if image.kind == "volume":
        levels = [image.levels[0]]
        for level in image.levels[1:]:
            if level.shape[0] != max(1, levels[0].shape[0] >> len(levels)):
                break
            levels.append(level)
        return TextureImage(levels, "volume")
    diag.warn(f"{what} is not a volume texture; volume sampler '{sampler}' reads it as one slice", span)
    return TextureImage([level[None] for level in first_layer(image).levels], "volume")


def placeholder_texels() -> np.ndarray:
    """The image a texture without one reads: PLACEHOLDER_SIZE^2 texels of a magenta and black checker
    (magenta where row + column is even), the top-left texel white and the top-right green, so flips and
    transposes show; each texel is one flat colour, so its centre and edges are visible when magnified."""
    n = PLACEHOLDER_SIZE
    rows, cols = np.indices((n, n))
    texels = np.where(((rows + cols) % 2 == 0)[..., None], PLACEHOLDER_COLORS["even"],
                      PLACEHOLDER_COLORS["odd"]).astype(np.uint8)
    texels[0, 0] = PLACEHOLDER_COLORS["top_left"]
    texels[0, n - 1] = PLACEHOLDER_COLORS["top_right"]
    return texels


def find_image(name: str, effect: Effect) -> tuple[Path | None, list[Path]]:
    """The file a texture annotation names, and the folders searched: the effect's folder, each -I folder,
    then the current folder (an absolute name is taken as it is). Backslashes separate folders, as in
    Windows paths, and a name that differs from the file only in case is found, as on Windows."""
    relative = Path(name.replace("\\", "/"))
    if relative.is_absolute():
        return _existing(relative), [relative.parent]
    folders = [] if effect.path.startswith("<") else [Path(effect.path).parent]
    folders += [Path(d) for d in effect.include_dirs] + [Path.cwd()]
    seen: list[Path] = []
    for folder in folders:
        if folder.resolve() in [f.resolve() for f in seen]:
            continue
        seen.append(folder)
        found = _existing(folder / relative)
        if found is not None:
            return found, seen
    return None, seen


def _existing(path: Path) -> Path | None:
    """`path` if it is a file, else the file whose path differs from it only in letter case, else None."""
    if path.is_file():
        return path
    parts = path.parts
    current = Path(parts[0])
    for part in parts[1:]:
        if (current / part).exists():
            current = current / part
            continue
        try:
            matches = [c for c in current.iterdir() if c.name.lower() == part.lower()]
        except OSError:
            return None
        if not matches:
            return None
        current = matches[0]
    return current if current.is_file() else None


def texel_inputs(program: Program, width: int, height: int) -> dict[str, np.ndarray]:
    """Evaluator inputs of a texture shader: POSITION0 = texel-centre uv (row-major, top row first) and
    PSIZE0 = (1/W, 1/H), each shaped for its input variable."""
    i = (np.arange(width, dtype=np.float32) + np.float32(0.5)) / np.float32(width)
    j = (np.arange(height, dtype=np.float32) + np.float32(0.5)) / np.float32(height)
    vv, uu = np.meshgrid(j, i, indexing="ij")
    uv = np.stack([uu.ravel(), vv.ravel()], axis=1)
    texel = np.array([[1.0 / width, 1.0 / height]], dtype=np.float32)
    out: dict[str, np.ndarray] = {}
    for var in program.inputs:
        if var.semantic == "POSITION0":
            out[var.semantic] = _fit_rows(uv, var.type.shape)
        elif var.semantic == "PSIZE0":
            out[var.semantic] = _fit_rows(texel, var.type.shape)
        else:
            raise EffectError(f"texture shader '{program.name}' reads {var.semantic}; a texture shader gets "
                              "only POSITION (texel-centre uv) and PSIZE (texel size)", var.span)
    return out


def _fit_rows(a: np.ndarray, shape: tuple[int, ...]) -> np.ndarray:
    """(N, 2) rows cut or zero-padded to (N, *shape): float uv -> u, float3 uv -> (u, v, 0)."""
    n = shape[0] if shape else 1
    if n <= a.shape[1]:
        cut = a[:, :n]
    else:
        cut = np.concatenate([a, np.zeros((len(a), n - a.shape[1]), dtype=np.float32)], axis=1)
    return cut.reshape(len(a), *shape).astype(np.float32)


def to_rgba8(color: np.ndarray) -> np.ndarray:
    """float colour rows (N,), (N, 3) or (N, 4) -> RGBA8 by round(clamp(v, 0, 1) * 255); alpha 1 if absent."""
    c = np.asarray(color, dtype=np.float32)
    if c.ndim == 1:
        c = np.repeat(c[:, None], 4, axis=1)
    elif c.shape[1] == 3:
        c = np.concatenate([c, np.ones((len(c), 1), dtype=np.float32)], axis=1)
    elif c.shape[1] != 4:
        raise ValueError(f"colour rows of width {c.shape[1]}")
    return np.rint(np.clip(c, 0.0, 1.0) * np.float32(255.0)).astype(np.uint8)


def bake_texture(decl: TextureDecl, uniforms: Mapping[str, np.ndarray] | None = None,
                 mips: bool = False) -> TextureImage:
    """Evaluate a texture shader at every texel centre into an RGBA8 image (plus mips when asked)."""
    from ..back.numpy import evaluate

    program = decl.function
    if program is None:
        raise ValueError(f"texture '{decl.name}' has no function to bake")
    if decl.width <= 0 or decl.height <= 0:
        raise EffectError(f"texture '{decl.name}' has size {decl.width}x{decl.height}", decl.span)
    missing = [v.name for v in program.uniforms if v.name not in (uniforms or {})]
    if missing:
        raise EffectError(f"texture shader '{program.name}' of '{decl.name}' reads {', '.join(missing)}, "
                          "which has no value", decl.span)
    w, h = decl.width, decl.height
    result = evaluate(program, texel_inputs(program, w, h), dict(uniforms or {}), None, w * h)
    color = result.outputs.get("COLOR0")
    if color is None:
        raise EffectError(f"texture shader '{program.name}' of '{decl.name}' writes no COLOR output",
                          decl.span)
    level0 = to_rgba8(np.broadcast_to(color, (w * h, *np.shape(color)[1:]))).reshape(h, w, 4)
    return TextureImage(with_mips(level0) if mips else [level0])


@dataclass
class ImageSource:
    """Where a texture's image comes from: `kind` "file" (found at `path`), "missing" (the annotation names
    `name`, found in none of `searched`), "shader" (the texture shader `function`) or "none" (no annotation
    gives one); the last two without a file are bound to the placeholder."""

    kind: str
    name: str | None = None
    path: Path | None = None
    searched: list[Path] = field(default_factory=list)
    function: str | None = None


def image_source(effect: Effect, texture: str) -> ImageSource:
    """Where the image of the effect's texture `texture` comes from (before any --texture)."""
    decl = effect.textures[texture]
    if decl.resource:
        path, searched = find_image(decl.resource, effect)
        return ImageSource("file" if path else "missing", decl.resource, path, searched)
    if decl.function is not None:
        return ImageSource("shader", function=decl.function.name)
    return ImageSource("none")


def _placeholder(decl: TextureDecl, source: ImageSource, mips: bool, diag: Diagnostics) -> TextureImage:
    if source.kind == "missing":
        where = ", ".join(str(p) for p in source.searched)
        why = f"its image '{source.name}' is not in {where}"
    else:
        why = "it names no file (ResourceName) and no texture shader (function)"
    diag.warn(f"texture '{decl.name}' has no image: {why}; it reads ffpipe's placeholder ({PLACEHOLDER_TEXT}); "
              f"bind an image with --texture {decl.name}=FILE", decl.span)
    texels = placeholder_texels()
    return TextureImage(with_mips(texels) if mips else [texels])


def sampler_indices(effect: Effect, pass_: Pass) -> dict[str, int]:
    """Sampler variable -> sampler index (what `--texture N=FILE` names) for a lowered pass: stage n for the
    texture stages (`ffp_stage<n>`), else the index `Sampler[n] = (S)` puts S at, else S's `register(sN)`,
    else the lowest free index in the order the effect declares its samplers (as the HLSL compiler assigns
    them)."""
    out: dict[str, int] = {}
    for name in pass_.samplers:
        match = _STAGE_VAR.fullmatch(name)
        if match:
            out[name] = int(match.group(1))
    for n in range(MAX_SAMPLERS):
        sv = pass_.state("Sampler", n)
        if sv is not None and isinstance(sv.value, ParamRef) and sv.value.name in pass_.samplers:
            out.setdefault(sv.value.name, n)
    for name in pass_.samplers:
        register = getattr(effect.samplers.get(name), "register", None)
        if name not in out and register and register[1:].isdigit():
            out[name] = int(register[1:])
    order = {n: i for i, n in enumerate(effect.samplers)}
    taken = set(out.values())
    free = (i for i in itertools.count() if i not in taken)
    for name in sorted((n for n in pass_.samplers if n not in out), key=lambda n: order.get(n, len(order))):
        out[name] = next(free)
    return out


def check_texture_overrides(effect: Effect, user_textures: Mapping[str, str | Path] | None) -> None:
    """Every --texture NAME must be a texture (or a sampler naming one) of the effect, or a sampler index."""
    for name in user_textures or {}:
        if name.isdigit():
            if int(name) >= MAX_SAMPLERS:
                raise UsageError(f"--texture {name}: sampler indices are 0..{MAX_SAMPLERS - 1}")
        elif name not in effect.textures and name not in effect.samplers:
            raise UsageError(f"--texture {name}: the effect has no texture '{name}'"
                             + suggest(name, [*effect.textures, *effect.samplers]))


def _override_for(effect: Effect, texture: str | None, user: Mapping[str, str | Path]) -> str | Path | None:
    if texture is None:
        return None
    if texture in user:
        return user[texture]
    for sname, sdecl in effect.samplers.items():  # --texture may name a sampler for its texture
        if sdecl.texture == texture and sname in user:
            return user[sname]
    return None


def texture_image(effect: Effect, texture: str, user_textures: Mapping[str, str | Path],
                  mips: bool, uniforms_for: UniformsFor | None = None,
                  diagnostics: Diagnostics | None = None) -> TextureImage:
    """The image behind a texture name: --texture override, else the effect's image file (see `find_image`),
    else its texture shader (baked once per effect text, texture and uniform values), else the placeholder,
    with a warning (an error under --strict)."""
    override = _override_for(effect, texture, user_textures)
    if override is not None:
        return load_texture_image(override, mips)
    decl = effect.textures[texture]
    source = image_source(effect, texture)
    if source.kind == "file":
        return load_texture_image(source.path, mips)
    if decl.function is not None:
        uniforms = uniforms_for(decl.function) if uniforms_for else {}
        # The effect's text is in the key: two effects may share a path (text loaded in memory) and a name.
        key = (effect.path, effect.source.text, texture, decl.width, decl.height, mips,
               tuple(sorted((k, v.tobytes()) for k, v in uniforms.items())))
        if key not in _BAKED:
            _BAKED[key] = bake_texture(decl, uniforms, mips)
        return _BAKED[key]
    return _placeholder(decl, source, mips, diagnostics or Diagnostics())


def resolve_textures(effect: Effect, pass_: Pass, user_textures: Mapping[str, str | Path] | None = None,
                     uniforms_for: UniformsFor | None = None,
                     diagnostics: Diagnostics | None = None) -> dict[str, BoundSampler]:
    """Sampler variable name -> BoundSampler for every sampler binding of a lowered pass.

    `user_textures` maps texture names, sampler names or sampler indices ("0", see `sampler_indices`) to
    image files; a name wins over an index. `uniforms_for(program)` supplies the uniforms a texture shader
    reads (None: it reads none); a mip chain is built only for textures a sampler reads with a MipFilter other
    than NONE. A cube sampler reads a cube map, a volume sampler a volume; a 2D sampler given a cube map or
    volume reads its first face or slice, with a warning.
    """
    user = dict(user_textures or {})
    diag = diagnostics or Diagnostics()
    indices = sampler_indices(effect, pass_)
    kinds = {v.name: v.type.base for p in (pass_.vertex, pass_.fragment) if p is not None for v in p.samplers}
    bound: dict[str, BoundSampler] = {}
    for var_name, binding in pass_.samplers.items():
        mips = binding.state.mip_filter != TEXF_NONE
        override = user.get(var_name) or _override_for(effect, binding.texture, user) or \
            user.get(str(indices[var_name]))
        if override is not None:
            image, what = load_texture_image(override, mips), f"image '{override}'"
        elif binding.texture is None:  # nothing bound: reads give (0, 0, 0, 1)
            bound[var_name] = BoundSampler(None, binding.state)
            continue
        else:
            image = texture_image(effect, binding.texture, {}, mips, uniforms_for, diag)
            what = f"texture '{binding.texture}'"
        if kinds.get(var_name) == "samplerCUBE":
            image = as_cube(image, what, var_name, binding.span, diag)
        elif kinds.get(var_name) == "sampler3D":
            image = as_volume(image, what, var_name, binding.span, diag)
        elif image.kind != "2d":
            layer = "face +X" if image.kind == "cube" else "slice 0"
            diag.warn(f"{what} is a {'cube map' if image.kind == 'cube' else 'volume texture'}; 2D sampler "
                      f"'{var_name}' reads its {layer}", binding.span)
            image = first_layer(image)
        bound[var_name] = BoundSampler(image, binding.state)
    return bound
