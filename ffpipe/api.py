"""The public operations behind the CLI: compile, render, verify, bench (each takes a loaded Effect, a Scene in
RenderOptions, or both), and preprocess (a file's text after the preprocessor)."""

from __future__ import annotations

import statistics
import time
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from .diagnostics import Diagnostics, UsageError
from .frame import Backend, Frame
from .ir.module import Effect, Pass, Technique
from .scene.frame_builder import pick_technique, technique_label
from .scene.model import Scene
from .verify.compare import DEFAULT_THRESHOLD, DEFAULT_THRESHOLD_REASON, compare_images, coverage_from_two_clears

BACKENDS = ("gpu", "interp")
TARGETS = ("glsl330", "glsl300es")
# A second clear colour unlikely to be drawn: pixels equal to the clear colour in both renders are uncovered.
PROBE_CLEAR = (1.0, 0.0, 1.0, 0.0)
RASTERIZER_MODEL = ("integer edge functions, 8 subpixel bits, round-half-even snapping, left/bottom owning "
                    "edges (llvmpipe's rule)")


@dataclass
class RenderOptions:
    """Everything that picks and binds what is drawn (the CLI's shared render options).

    With a `scene`, the scene gives the size, clear colour, camera, device state and geometry (`mesh`,
    `size` and `clear_color` are not used); the effect, when one is given, is drawn by the scene's draws that
    name none, with `technique`, `pass_name`, `sets` and `textures`.
    """

    technique: str | None = None
    pass_name: str | None = None
    mesh: str = "torus"
    size: tuple[int, int] = (512, 512)
    sets: dict[str, str] = field(default_factory=dict)
    textures: dict[str, str] = field(default_factory=dict)
    pixel_center: str = "d3d9"
    clear_color: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0)
    time: float = 0.0
    binds: dict[str, str] = field(default_factory=dict)  # --bind PARAM=SEMANTIC
    scene: Scene | None = None


def preprocess_file(path: str | Path, *, defines: Mapping[str, str] | None = None,
                    include_dirs: Sequence[str | Path] = (), diagnostics: Diagnostics | None = None) -> str:
    """The text of the .fx file at `path` after the preprocessor, with `#line` markers where the file changes."""
    from .front.preprocess import preprocess, read_source

    if str(path).lower().endswith((".yaml", ".yml")):
        raise UsageError(f"{path}: preprocess takes .fx files (a YAML effect's code is preprocessed when loaded)")
    return preprocess(read_source(path, diagnostics), defines, include_dirs, diagnostics).expanded_text()


def pass_label(technique: Technique, pass_: Pass) -> str:
    return pass_.name or f"pass{technique.passes.index(pass_)}"


def select(effect: Effect, technique: str | None, pass_name: str | None) -> Iterator[tuple[Technique, list[Pass]]]:
    """The techniques (the one named, or all valid ones) and their passes (one, or all) a command works on."""
    first = pick_technique(effect, technique)  # the error for a missing or invalid technique
    for tech in [t for t in effect.techniques if t.error is None] if technique is None else [first]:
        passes = tech.passes
        if pass_name is not None:
            passes = [p for p in tech.passes if pass_label(tech, p) == pass_name]
            if not passes:
                have = ", ".join(pass_label(tech, p) for p in tech.passes)
                raise UsageError(f"technique '{technique_label(effect, tech)}' has no pass '{pass_name}'; "
                                 f"it has: {have}")
        yield tech, passes


Target = tuple[Technique | None, list[Pass] | None]


def targets(effect: Effect | None, options: RenderOptions) -> Iterator[Target]:
    """What render, verify and bench draw: each selected technique of the effect (in the scene, when one is
    given), or the scene alone (technique None)."""
    scene = options.scene
    if effect is None:
        if scene is None:
            raise UsageError("nothing to draw: give an effect file, a scene (--scene FILE), or both")
        used = [flag for flag, value in (("--technique", options.technique), ("--pass", options.pass_name),
                                         ("--set", options.sets), ("--texture", options.textures),
                                         ("--bind", options.binds)) if value]
        if used:
            raise UsageError(f"{used[0]} applies to an effect, and none is given (the scene's draws name theirs)")
        yield None, None
        return
    if scene is not None and not scene.uses_command_effect:
        raise UsageError(f"every draw of scene '{scene.path or '<scene>'}' names its own effect (or 'effect: "
                         "null'), so the effect given is not drawn; leave it out, or drop 'effect:' from a draw")
    yield from select(effect, options.technique, options.pass_name)


def effect_info(effect: Effect, target: str = "glsl330") -> dict:
    """What `ffpipe info --json` prints (ffpipe.info documents the shape)."""
    from .info import effect_info as info

    return info(effect, target)


def compile_effect(effect: Effect, out_dir: str | Path, *, technique: str | None = None,
                   pass_name: str | None = None, target: str = "glsl330", pass_info: bool = False) -> list[Path]:
    """Write `<effect>.<technique>.<pass>.vert/.frag` for each selected pass, and with `pass_info` a `.json`
    beside them (the pass's states, samplers and GLSL interface, see ffpipe.info); return the paths written."""
    import json

    from .back.glsl import emit_pass
    from .info import pass_file_info

    out = Path(out_dir)
    stem = Path(effect.path).stem
    shaders: list[tuple[Path, str]] = []
    for tech, passes in select(effect, technique, pass_name):
        for p in passes:
            glsl = emit_pass(p, target)
            base = out / f"{stem}.{technique_label(effect, tech)}.{pass_label(tech, p)}"
            vert, frag = base.with_name(base.name + ".vert"), base.with_name(base.name + ".frag")
            shaders += [(vert, glsl.vertex), (frag, glsl.fragment)]
            if pass_info:
                info = pass_file_info(effect, tech, p, target, (vert, frag))
                shaders.append((base.with_name(base.name + ".json"), json.dumps(info, indent=2) + "\n"))
    out.mkdir(parents=True, exist_ok=True)
    for path, text in shaders:
        path.write_text(text)
    return [path for path, _ in shaders]


_backends: dict[str, Backend] = {}


def backend(name: str) -> Backend:
    """One back end instance per process (the GPU one owns the GL context); imported lazily."""
    if name not in BACKENDS:
        raise UsageError(f"unknown back end '{name}'; choose one of: {', '.join(BACKENDS)}")
    if name not in _backends:
        if name == "gpu":
            from .gpu import GpuBackend

            _backends[name] = GpuBackend()
        else:
            from .raster import InterpBackend

            _backends[name] = InterpBackend()
    return _backends[name]


def build(effect: Effect | None, options: RenderOptions, technique: Technique | None,
          passes: list[Pass] | None, diagnostics: Diagnostics | None = None) -> Frame:
    """The frame of one target (see `targets`)."""
    from .scene.frame_builder import build_frame
    from .scene.scene_frame import CommandEffect, build_scene_frame

    if options.scene is not None:
        command = None if effect is None else CommandEffect(effect, technique, passes, options.sets,
                                                            options.textures, options.binds)
        return build_scene_frame(options.scene, command, pixel_center=options.pixel_center, time=options.time,
                                 diagnostics=diagnostics)
    assert effect is not None
    return build_frame(effect, technique, options.mesh, options.size, options.sets, options.textures,
                       pixel_center=options.pixel_center, clear_color=options.clear_color, time=options.time,
                       base_dir=Path.cwd(), passes=passes, diagnostics=diagnostics, binds=options.binds)


def render(effect: Effect | None, options: RenderOptions, backend_name: str = "gpu", *,
           diagnostics: Diagnostics | None = None) -> np.ndarray:
    """The image of one technique (the first unless options.technique names one), or of the scene when only
    a scene is given, (H, W, 4) uint8; warnings of lowering go to `diagnostics`."""
    tech, passes = next(targets(effect, options))
    return backend(backend_name).render(build(effect, options, tech, passes, diagnostics))


def _labels(effect: Effect | None, options: RenderOptions, tech: Technique | None,
            passes: list[Pass] | None) -> dict:
    """What a report says was drawn."""
    out: dict = {"effect": str(effect.path) if effect is not None else None,
                 "technique": technique_label(effect, tech) if effect is not None and tech is not None else None,
                 "passes": [pass_label(tech, p) for p in passes] if tech is not None and passes else []}
    if options.scene is not None and effect is None:  # the techniques the scene's own effects draw
        names = [technique_label(d.effect, pick_technique(d.effect, d.technique))
                 for d in options.scene.draws if d.effect is not None]
        out["technique"] = ", ".join(dict.fromkeys(names)) or None
    if options.scene is not None:
        out["scene"] = str(options.scene.path) if options.scene.path else "<scene>"
        out["draws"] = len(options.scene.draws)
    else:
        out["mesh"] = options.mesh
    return out


@dataclass
class VerifyResult:
    technique: str
    passes: list[str]
    comparison: object
    gpu: np.ndarray
    interp: np.ndarray
    meta: dict


def threshold_and_reason(threshold: int | None) -> tuple[int, str]:
    """The threshold a comparison uses (DEFAULT_THRESHOLD unless the user set one) and why, for the report."""
    if threshold is None:
        return DEFAULT_THRESHOLD, DEFAULT_THRESHOLD_REASON
    return threshold, "set with --threshold"


def verify(effect: Effect | None, options: RenderOptions, threshold: int | None = None, *,
           diagnostics: Diagnostics | None = None) -> list[VerifyResult]:
    """Render every selected technique (or the scene's whole frame) on both back ends and compare them.

    Each back end draws twice, with the user's clear colour and with PROBE_CLEAR, so that coverage is known
    exactly; neither back end ever stands in for the other. Without `threshold` the interpreter's image
    comes from the bounded interpreter (the same bytes), whose per-pixel bounds decide the verdict.
    """
    from .raster.bounded import render_bounded
    from .verify.provenance import explain, largest_bound

    gpu, interp = backend("gpu"), backend("interp")
    renderer = getattr(gpu, "renderer", "unknown")
    exact = "llvmpipe" in renderer.lower()
    flat = threshold
    threshold, reason = threshold_and_reason(threshold)
    results = []
    for tech, passes in targets(effect, options):
        frame = build(effect, options, tech, passes, diagnostics)
        probe = replace(frame, clear_color=PROBE_CLEAR)
        bounded = render_bounded(frame) if flat is None else None
        images = {"gpu": (gpu.render(frame), gpu.render(probe)),
                  "interp": (interp.render(frame) if bounded is None else bounded.image, interp.render(probe))}
        cov = {name: coverage_from_two_clears(img, img_probe, frame.clear_color, PROBE_CLEAR)
               for name, (img, img_probe) in images.items()}
        comparison = compare_images(images["gpu"][0], images["interp"][0], threshold=threshold,
                                    coverage_gpu=cov["gpu"], coverage_interp=cov["interp"],
                                    exact_coverage=exact,
                                    threshold_reason=reason if bounded is None else explain(bounded),
                                    bound=None if bounded is None else bounded.bound,
                                    ambiguous=None if bounded is None else bounded.ambiguous,
                                    drawn_interp=None if bounded is None else bounded.drawn)
        meta = {**_labels(effect, options, tech, passes), "renderer": renderer,
                "rasterizer_model": RASTERIZER_MODEL, "pixel_center": options.pixel_center}
        if bounded is not None:
            meta["largest_bound"] = largest_bound(bounded)
        results.append(VerifyResult(meta["technique"] or "scene", meta["passes"], comparison,
                                    images["gpu"][0], images["interp"][0], meta))
    return results


def bench(effect: Effect | None, options: RenderOptions, frames: int = 5, *,
          diagnostics: Diagnostics | None = None) -> dict:
    """Median frame times of both back ends after one warm-up frame, and the interpreter's parts."""
    tech, passes = next(targets(effect, options))
    frame = build(effect, options, tech, passes, diagnostics)
    result: dict = {**_labels(effect, options, tech, passes), "size": list(frame.size), "frames": frames,
                    "primitives": sum(int(len(d.geometry.indices)) for d in frame.draws)}
    for name in BACKENDS:
        b = backend(name)
        b.render(frame)
        times, parts = [], []
        for _ in range(frames):
            start = time.perf_counter()
            b.render(frame)
            times.append(time.perf_counter() - start)
            parts.append(dict(getattr(b, "timings", {}) or {}))
        result[f"{name}_frame_ms"] = round(statistics.median(times) * 1000, 3)
        if name == "interp":
            keys = parts[0].keys() if parts else ()
            result["interp_parts_ms"] = {k: round(statistics.median(p[k] for p in parts) * 1000, 3)
                                         for k in keys}
        else:
            result["renderer"] = getattr(b, "renderer", "unknown")
    result["ratio"] = round(result["interp_frame_ms"] / max(result["gpu_frame_ms"], 1e-9), 2)
    return result
