"""`ffpipe demo`: the figures of NVIDIA's "Anisotropic Lighting using HLSL" from effects/velvet.fx; the final
figure is drawn from the scene file effects/velvet.scene.yaml."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from . import api
from .diagnostics import Diagnostics
from .imageio import save_png
from .resources import effects_dir
from .scene.model import Scene

LOOKUP_TEXTURE = "VelvetLookup"
DEMO_SCENE = "velvet.scene.yaml"
DEMO_MESH = "torus"
# (file, technique, caption) for each figure rendered from the effect, in the order of the report.
FIGURES = (
    ("color_only.png", "ColorOnly", "Figure 2 (left): colour lookup only"),
    ("alpha_only.png", "AlphaOnly", "Figure 2 (right): alpha lookup only"),
)
FINAL = ("final.png", "Figure 4: (Color.rgb * Color.aaa) * 4, steel velvet")


def lookup_figure(texels: np.ndarray) -> np.ndarray:
    """Figure 1: the lookup texture's colour channels on the left and its alpha on the right (opaque)."""
    color = texels.copy()
    color[..., 3] = 255
    alpha = np.repeat(texels[..., 3:4], 4, axis=2)
    alpha[..., 3] = 255
    return np.concatenate([color, alpha], axis=1)


def contact_sheet(panels: list[tuple[np.ndarray, str]], title: str, panel: int = 360) -> np.ndarray:
    """The figures side by side on a dark background, each fitted into a square with its caption below."""
    font = ImageFont.load_default(size=15)
    title_font = ImageFont.load_default(size=20)
    pad, caption_h, title_h = 16, 40, 44
    width = pad + len(panels) * (panel + pad)
    sheet = Image.new("RGB", (width, title_h + panel + caption_h + pad), (24, 24, 28))
    draw = ImageDraw.Draw(sheet)
    draw.text((pad, 12), title, fill=(235, 235, 235), font=title_font)
    for i, (image, caption) in enumerate(panels):
        img = Image.fromarray(image, "RGBA").convert("RGB")
        scale = panel / max(img.size)
        img = img.resize((round(img.width * scale), round(img.height * scale)), Image.Resampling.LANCZOS)
        x = pad + i * (panel + pad)
        sheet.paste(img, (x + (panel - img.width) // 2, title_h + (panel - img.height) // 2))
        _draw_caption(draw, (x, title_h + panel + 6), caption, font, panel)
    return np.asarray(sheet.convert("RGBA"))


def _draw_caption(draw: ImageDraw.ImageDraw, origin: tuple[int, int], text: str,
                  font: ImageFont.FreeTypeFont | ImageFont.ImageFont, width: int) -> None:
    from .verify.report import wrap_lines

    x, y = origin
    for i, text_line in enumerate(wrap_lines(draw, text, font, width)):
        draw.text((x, y + i * 18), text_line, fill=(210, 210, 210), font=font)


def demo_scene(size: tuple[int, int], mesh: str = DEMO_MESH, diagnostics: Diagnostics | None = None) -> Scene:
    """The final figure's scene at `size`; another mesh than the torus gets its own built-in camera (the
    scene's camera and tilt are the torus's)."""
    scene = Scene.load(effects_dir() / DEMO_SCENE, diagnostics=diagnostics)
    scene.size = size
    if mesh.strip().lower() != DEMO_MESH:
        spec = str(Path(mesh).resolve()) if Path(mesh).is_file() else mesh
        scene.camera = None
        scene.device = {key: sv for key, sv in scene.device.items() if key[0] != "WorldTransform"}
        for draw in scene.draws:
            draw.mesh = spec
    return scene


def run_demo(out_dir: Path, *, backend_name: str = "gpu", size: tuple[int, int] = (512, 512),
             mesh: str = "torus", diagnostics: Diagnostics | None = None) -> list[Path]:
    """Write lookup.png, the three figures, sheet.png and (with the GPU back end) verify/; return paths."""
    from .load import load
    from .scene.textures import bake_texture
    from .verify.report import REPORT_FILES, summary_text, write_report

    effect = load(effects_dir() / "velvet.fx", diagnostics=diagnostics)
    lookup = lookup_figure(bake_texture(effect.textures[LOOKUP_TEXTURE]).levels[0])
    scene = demo_scene(size, mesh, diagnostics)
    options = api.RenderOptions(mesh=mesh, size=size, clear_color=scene.clear)
    figures = []
    for file, technique, caption in FIGURES:
        image = api.render(effect, replace(options, technique=technique), backend_name)
        figures.append((file, image, caption))
    final = api.RenderOptions(scene=scene)
    figures.append((FINAL[0], api.render(None, final, backend_name, diagnostics=diagnostics), FINAL[1]))

    written = [save_png(lookup, out_dir / "lookup.png")]
    written += [save_png(image, out_dir / file, opaque=True) for file, image, _ in figures]
    panels = [(lookup, "Figure 1: lookup texture, colour | alpha")] + [(img, cap) for _, img, cap in figures]
    title = f"ffpipe: Anisotropic Lighting using HLSL (NVIDIA 2004), velvet.fx on the {backend_name} back end"
    written.append(save_png(contact_sheet(panels, title), out_dir / "sheet.png"))

    if backend_name == "gpu":
        result = api.verify(None, final, diagnostics=diagnostics)[0]
        report_dir = out_dir / "verify"
        write_report(report_dir, result.comparison, result.gpu, result.interp, result.meta)
        print(summary_text(result.comparison, result.meta))
        written += [report_dir / name for name in REPORT_FILES]
    return written
