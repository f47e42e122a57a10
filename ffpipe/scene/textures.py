"""Texture images for a pass: image files through Pillow, texture shaders baked by the NumPy evaluator,
and the sampler bindings a DrawPass carries.

A texture shader (`texture T < string function = "Fn"; >`) runs once per texel at the texel centre
uv = ((i + 0.5) / W, (j + 0.5) / H), row j = 0 being the top of the image, and is stored as RGBA8
round(clamp(v, 0, 1) * 255) (spec.md sections 1 and 2). Both back ends then sample the same texels.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np

from ..diagnostics import EffectError, UsageError, suggest
from ..ffp.states import ENUMS
from ..frame import BoundSampler, TextureImage
from ..ir.module import Effect, Pass, TextureDecl
from ..ir.nodes import Program

TEXF_NONE = ENUMS["TEXF"]["NONE"]  # a MipFilter of NONE needs no mip chain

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
    """An image file as RGBA8 (row 0 = top of the image); UsageError naming the file when unusable."""
    from PIL import Image, UnidentifiedImageError

    path = Path(path)
    if not path.is_file():
        raise UsageError(f"texture image '{path}' does not exist")
    try:
        with Image.open(path) as img:
            texels = np.asarray(img.convert("RGBA"), dtype=np.uint8).copy()
    except (UnidentifiedImageError, OSError, ValueError) as exc:
        raise UsageError(f"cannot read texture image '{path}': {exc}") from exc
    return TextureImage(with_mips(texels) if mips else [texels])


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


def _effect_dir(effect: Effect) -> Path:
    return Path(effect.path).resolve().parent if effect.path else Path.cwd()


def check_texture_overrides(effect: Effect, user_textures: Mapping[str, str | Path] | None) -> None:
    """Every --texture NAME must be a texture (or a sampler naming one) of the effect."""
    for name in user_textures or {}:
        if name not in effect.textures and name not in effect.samplers:
            raise UsageError(f"--texture {name}: the effect has no texture '{name}'"
                             + suggest(name, [*effect.textures, *effect.samplers]))


def _override_for(effect: Effect, texture: str, user: Mapping[str, str | Path]) -> str | Path | None:
    if texture in user:
        return user[texture]
    for sname, sdecl in effect.samplers.items():  # --texture may name a sampler for its texture
        if sdecl.texture == texture and sname in user:
            return user[sname]
    return None


def texture_image(effect: Effect, texture: str, user_textures: Mapping[str, str | Path],
                  mips: bool, uniforms_for: UniformsFor | None = None) -> TextureImage:
    """The image behind a texture name: --texture override, else the effect's resource file, else its
    texture shader (baked once per effect text, texture and uniform values); UsageError saying how to bind an
    unbound one."""
    override = _override_for(effect, texture, user_textures)
    if override is not None:
        return load_texture_image(override, mips)
    decl = effect.textures.get(texture)
    if decl is not None and decl.resource:
        return load_texture_image(_effect_dir(effect) / decl.resource, mips)
    if decl is not None and decl.function is not None:
        uniforms = uniforms_for(decl.function) if uniforms_for else {}
        # The effect's text is in the key: two effects may share a path (text loaded in memory) and a name.
        key = (effect.path, effect.source.text, texture, decl.width, decl.height, mips,
               tuple(sorted((k, v.tobytes()) for k, v in uniforms.items())))
        if key not in _BAKED:
            _BAKED[key] = bake_texture(decl, uniforms, mips)
        return _BAKED[key]
    span = decl.span if decl is not None else None
    raise UsageError(f"texture '{texture}' has no image: it names no file (ResourceName annotation) and no "
                     "texture shader (function annotation)", span,
                     notes=[f"bind it with --texture {texture}=FILE"])


def resolve_textures(effect: Effect, pass_: Pass, user_textures: Mapping[str, str | Path] | None = None,
                     uniforms_for: UniformsFor | None = None) -> dict[str, BoundSampler]:
    """Sampler variable name -> BoundSampler for every sampler binding of a lowered pass.

    `uniforms_for(program)` supplies the uniforms a texture shader reads (None: it reads none); a mip
    chain is built only for textures a sampler reads with a MipFilter other than NONE.
    """
    user = dict(user_textures or {})
    bound: dict[str, BoundSampler] = {}
    for var_name, binding in pass_.samplers.items():
        mips = binding.state.mip_filter != TEXF_NONE
        if binding.texture is None:  # nothing bound: reads give (0, 0, 0, 1), unless --texture names it
            image = load_texture_image(user[var_name], mips) if var_name in user else None
            bound[var_name] = BoundSampler(image, binding.state)
            continue
        bound[var_name] = BoundSampler(texture_image(effect, binding.texture, user, mips, uniforms_for),
                                       binding.state)
    return bound
