"""The `ffpipe` command: argument parsing and printing only; the work is in ffpipe.api and ffpipe.demo."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from . import api
from .diagnostics import Diagnostics, FfpipeError, UsageError
from .frame import PIXEL_CENTER_MODES

if TYPE_CHECKING:
    from .ir.module import Effect

EXIT_OK, EXIT_FAIL, EXIT_USAGE, EXIT_ENV = 0, 1, 2, 3


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected WIDTHxHEIGHT such as 512x512, got '{text}'") from None
    if not (1 <= w <= 8192 and 1 <= h <= 8192):
        raise argparse.ArgumentTypeError(f"size {w}x{h} is outside 1..8192")
    return w, h


def _pairs(items: list[str], flag: str) -> dict[str, str]:
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise UsageError(f"{flag} expects NAME=VALUE, got '{item}'")
        out[name.strip()] = value.strip()
    return out


def _color(text: str) -> tuple[float, float, float, float]:
    from .scene.values import parse_d3dcolor

    try:
        return parse_d3dcolor(text, "clear colour")
    except UsageError as err:
        raise argparse.ArgumentTypeError(err.message) from None


def _color_option(text: str, flag: str) -> tuple[float, float, float, float]:
    try:
        return _color(text)
    except argparse.ArgumentTypeError as err:
        raise UsageError(f"{flag}: {err}") from None


def _add_preprocessor_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("-D", "--define", dest="defines", action="append", default=[], metavar="NAME[=VALUE]",
                   help="define a macro for the preprocessor (VALUE defaults to 1)")
    p.add_argument("-I", "--include-dir", dest="include_dirs", action="append", default=[], metavar="DIR",
                   help="search DIR for #include files, after the including file's folder")


def _defines(args: argparse.Namespace) -> dict[str, str]:
    """-D NAME -> NAME=1, -D NAME=VALUE -> NAME=VALUE (VALUE may be empty), as C compilers read them."""
    out = {}
    for item in args.defines:
        name, sep, value = item.partition("=")
        out[name.strip()] = value if sep else "1"
    return out


DEFAULT_SIZE, DEFAULT_CLEAR = (512, 512), (0.0, 0.0, 0.0, 1.0)


def _add_render_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("effect", nargs="?", help="effect file (.fx or .yaml); optional with --scene")
    p.add_argument("--scene", metavar="FILE", help="a scene file (YAML): size, clear, camera, device state and "
                   "draws; the effect given, if any, is drawn by the draws that name none")
    _add_preprocessor_options(p)
    p.add_argument("--technique", "-t", help="technique name (default: the first; verify: all)")
    p.add_argument("--pass", dest="pass_name", help="draw only this pass")
    p.add_argument("--mesh", help="quad | sphere | torus (default) | a mesh file (OBJ, PLY, glTF, STL); not with "
                   "--scene, whose draws give their geometry")
    p.add_argument("--size", type=_size, help="WIDTHxHEIGHT (default 512x512, or the scene's size)")
    p.add_argument("--set", dest="sets", action="append", default=[], metavar="NAME=VALUE",
                   help="set a parameter: a comma list, 16 numbers for a matrix, or a D3DCOLOR 0xAARRGGBB")
    p.add_argument("--texture", dest="textures", action="append", default=[], metavar="NAME=FILE",
                   help="bind an image file to a texture, a sampler, or a sampler index (0=FILE)")
    p.add_argument("--bind", dest="binds", action="append", default=[], metavar="PARAM=SEMANTIC",
                   help="bind a parameter as if it had a semantic ffpipe binds (WVP=WORLDVIEWPROJECTION)")
    p.add_argument("--pixel-center", choices=PIXEL_CENTER_MODES, default="d3d9",
                   help="d3d9: move pixel centres as Direct3D 9 does (default); gl: leave GL's")
    p.add_argument("--clear", type=_color, metavar="0xAARRGGBB",
                   help="clear colour (default opaque black, or the scene's clear)")
    p.add_argument("--time", type=float, default=0.0, metavar="SECONDS", help="value of the TIME semantic")
    p.add_argument("--strict", action="store_true", help="treat warnings as errors")


def _options(args: argparse.Namespace, diag: Diagnostics) -> api.RenderOptions:
    scene = None
    if args.scene is not None:
        from .scene.model import Scene

        if args.mesh is not None:
            raise UsageError("--mesh does not go with --scene: the scene's draws give their geometry "
                             "(vertices: or mesh:)")
        scene = Scene.load(args.scene, diagnostics=diag, defines=_defines(args), include_dirs=args.include_dirs)
        scene.size = args.size or scene.size
        scene.clear = args.clear or scene.clear
    return api.RenderOptions(technique=args.technique, pass_name=args.pass_name, mesh=args.mesh or "torus",
                             size=args.size or DEFAULT_SIZE, sets=_pairs(args.sets, "--set"),
                             textures=_pairs(args.textures, "--texture"), pixel_center=args.pixel_center,
                             clear_color=args.clear or DEFAULT_CLEAR, time=args.time, scene=scene,
                             binds=_pairs(args.binds, "--bind"))


def _load(args: argparse.Namespace, diag: Diagnostics):
    from .load import load, report_invalid_techniques

    effect = load(args.effect, diagnostics=diag, defines=_defines(args), include_dirs=args.include_dirs)
    report_invalid_techniques(effect, diag, getattr(args, "technique", None))
    return effect


def _drawn(args: argparse.Namespace, diag: Diagnostics) -> tuple[Effect | None, api.RenderOptions]:
    """The effect (None with a scene alone) and the render options of render, verify and bench."""
    if args.effect is None and args.scene is None:
        raise UsageError("give an effect file, a scene (--scene FILE), or both")
    effect = _load(args, diag) if args.effect is not None else None
    return effect, _options(args, diag)


def _save_png(image, path: Path, opaque: bool = False) -> None:
    from .imageio import save_png

    save_png(image, path, opaque=opaque)


def cmd_preprocess(args: argparse.Namespace, diag: Diagnostics) -> int:
    text = api.preprocess_file(args.effect, defines=_defines(args), include_dirs=args.include_dirs,
                               diagnostics=diag)
    if args.output:
        Path(args.output).write_text(text, encoding="utf-8")
        print(args.output)
    else:
        encoding = sys.stdout.encoding or "utf-8"  # a terminal that cannot show a character gets an escape
        sys.stdout.write(text.encode(encoding, "backslashreplace").decode(encoding))
    return EXIT_OK


def cmd_compile(args: argparse.Namespace, diag: Diagnostics) -> int:
    effect = _load(args, diag)
    paths = api.compile_effect(effect, args.output, technique=args.technique, pass_name=args.pass_name,
                               target=args.target, pass_info=True)
    for path in paths:
        print(path)
    return EXIT_OK


def cmd_info(args: argparse.Namespace, diag: Diagnostics) -> int:
    from .info import info_text
    from .load import load

    # Invalid techniques are listed with their errors, so they are not also warned about.
    effect = load(args.effect, diagnostics=diag, defines=_defines(args), include_dirs=args.include_dirs)
    doc = api.effect_info(effect, args.target)
    print(json.dumps(doc, indent=2) if args.json else info_text(doc))
    return EXIT_OK


def cmd_render(args: argparse.Namespace, diag: Diagnostics) -> int:
    effect, options = _drawn(args, diag)
    image = api.render(effect, options, args.backend, diagnostics=diag)
    _save_png(image, Path(args.output), opaque=args.opaque)
    print(args.output)
    return EXIT_OK


def cmd_verify(args: argparse.Namespace, diag: Diagnostics) -> int:
    from .verify.report import summary_text, write_report

    effect, options = _drawn(args, diag)
    if args.self_test:
        return _self_test(effect, options)
    results = api.verify(effect, options, args.threshold, diagnostics=diag)
    for r in results:
        if args.report:
            folder = Path(args.report) if len(results) == 1 else Path(args.report) / r.technique
            write_report(folder, r.comparison, r.gpu, r.interp, r.meta)
    if args.json:
        docs = [{**r.meta, **r.comparison.to_dict()} for r in results]
        print(json.dumps(docs[0] if len(docs) == 1 else {"results": docs,
                                                          "verdict": _overall(results)}, indent=2))
    else:
        for r in results:
            if len(results) > 1:
                print(f"== technique {r.technique} ({', '.join(r.passes)})")
            print(summary_text(r.comparison, r.meta))
    return EXIT_FAIL if _overall(results) == "fail" else EXIT_OK


def _self_test(effect, options: api.RenderOptions) -> int:
    """`verify --self-test`: each known fault injected in turn must make the verdict FAIL."""
    from .verify.mutations import FAULTS, self_test, summary

    if effect is None:
        raise UsageError("--self-test verifies an effect's techniques one by one: give an effect, not a scene")
    clean, faults = self_test(effect, options)
    for r in clean:
        print(f"unmodified {r.technique}: {r.comparison.verdict.upper()}")
    for f in faults:
        print(f"{f.technique}: {f.fault} ({FAULTS[f.fault]}): {f.outcome} (verdict {f.verdict})")
    counts = summary(faults)
    print("faults: " + ", ".join(f"{n} {k}" for k, n in counts.items()))
    bad = counts["missed"] or any(r.comparison.verdict == "fail" for r in clean)
    return EXIT_FAIL if bad else EXIT_OK


def _overall(results: list[api.VerifyResult]) -> str:
    verdicts = [r.comparison.verdict for r in results]
    for v in ("fail", "quality_warning"):
        if v in verdicts:
            return v
    return "pass"


def cmd_compare(args: argparse.Namespace, diag: Diagnostics) -> int:
    from .imageio import load_png
    from .verify.compare import compare_images
    from .verify.report import summary_text, write_report

    a, b = load_png(Path(args.a)), load_png(Path(args.b))
    if a.shape != b.shape:
        raise UsageError(f"the images differ in size: {args.a} is {a.shape[1]}x{a.shape[0]}, "
                         f"{args.b} is {b.shape[1]}x{b.shape[0]}")
    if args.background:
        background = _color_option(args.background, "--background")
    elif np.array_equal(a[0, 0], b[0, 0]):
        background = tuple(float(c) / 255 for c in a[0, 0])  # the corner both images agree on
    else:
        background = None
    threshold, reason = api.threshold_and_reason(args.threshold)
    comparison = compare_images(a, b, threshold=threshold, background=background, exact_coverage=False,
                                threshold_reason=reason)
    meta = {"a": args.a, "b": args.b, "renderer": "images given by the user",
            "labels": [Path(args.a).name, Path(args.b).name]}
    if args.report:
        write_report(Path(args.report), comparison, a, b, meta)
    if args.json:
        print(json.dumps({**meta, **comparison.to_dict()}, indent=2))
    else:
        print(summary_text(comparison, meta))
    return EXIT_FAIL if comparison.verdict == "fail" else EXIT_OK


def cmd_bench(args: argparse.Namespace, diag: Diagnostics) -> int:
    effect, options = _drawn(args, diag)
    result = api.bench(effect, options, frames=args.frames, diagnostics=diag)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        parts = ", ".join(f"{k} {v:.1f} ms" for k, v in result.get("interp_parts_ms", {}).items())
        drawn = " + ".join(x for x in (result["effect"], result.get("scene")) if x)
        technique = f" [{result['technique']}]" if result["technique"] else ""
        print(f"{drawn}{technique} {result['size'][0]}x{result['size'][1]}, "
              f"{result['primitives']} primitives, median of {result['frames']} frames")
        print(f"  gpu    {result['gpu_frame_ms']:9.2f} ms  ({result['renderer']})")
        print(f"  interp {result['interp_frame_ms']:9.2f} ms  ({parts})")
        print(f"  ratio  {result['ratio']:9.2f}x")
    return EXIT_OK


def cmd_conform(args: argparse.Namespace, diag: Diagnostics) -> int:
    from .conform.cases import default_sweep
    from .conform.run import run_sweep, summary_table

    cases = [c for c in default_sweep(quick=args.quick) if args.only is None or args.only.lower() in
             f"{c.group} {c.name}".lower()]
    if not cases:
        raise UsageError(f"no conformance case matches --only '{args.only}'")
    sweep = run_sweep(cases, api.backend("gpu"), api.backend("interp"), progress=not args.json,
                      out_dir=Path(args.output), batch_size=args.batch)
    if args.json:
        print(json.dumps(sweep.to_dict(), indent=2))
    else:
        print(summary_table(sweep))
        for item in sweep.to_dict()["failures"][:20]:
            print(f"FAIL {item['case']}: |diff| {item['max_diff']} (gpu {item['gpu']}, interp {item['interp']})"
                  f"\n     {item['command']}")
    return EXIT_FAIL if sweep.failed else EXIT_OK


def cmd_demo(args: argparse.Namespace, diag: Diagnostics) -> int:
    from .demo import run_demo

    for path in run_demo(Path(args.output), backend_name=args.backend, size=args.size, mesh=args.mesh,
                         diagnostics=diag):
        print(path)
    return EXIT_OK


def parser() -> argparse.ArgumentParser:
    from .conform.run import BATCH_SIZE

    top = argparse.ArgumentParser(prog="ffpipe", description=(
        "Direct3D 9 effects and fixed-function texture stages, compiled to GLSL and checked against a "
        "NumPy reference renderer."))
    sub = top.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("demo", help="reproduce the anisotropic-velvet figures (and their verify report)")
    p.add_argument("-o", "--output", default="out/demo", help="output folder (default out/demo)")
    p.add_argument("--backend", choices=api.BACKENDS, default="gpu")
    p.add_argument("--size", type=_size, default=_size("512x512"))
    p.add_argument("--mesh", default="torus")
    p.set_defaults(run=cmd_demo)

    p = sub.add_parser("compile", help="write the GLSL of each pass")
    p.add_argument("effect")
    _add_preprocessor_options(p)
    p.add_argument("--technique", "-t")
    p.add_argument("--pass", dest="pass_name")
    p.add_argument("--target", choices=api.TARGETS, default="glsl330")
    p.add_argument("-o", "--output", default=".", help="output folder")
    p.add_argument("--strict", action="store_true")
    p.set_defaults(run=cmd_compile)

    p = sub.add_parser("preprocess", help="print an .fx file after the preprocessor (#include, #define, #if)")
    p.add_argument("effect")
    _add_preprocessor_options(p)
    p.add_argument("-o", "--output", help="write the text to this file instead of standard output")
    p.set_defaults(run=cmd_preprocess)

    p = sub.add_parser("info", help="list an effect's parameters, textures, samplers, techniques, passes, "
                       "states and GLSL names")
    p.add_argument("effect")
    _add_preprocessor_options(p)
    p.add_argument("--target", choices=api.TARGETS, default="glsl330", help="the GLSL the names are for")
    p.add_argument("--json", action="store_true", help="print one JSON object (schema in docs/cli.md)")
    p.set_defaults(run=cmd_info)

    p = sub.add_parser("render", help="render an effect to a PNG")
    _add_render_options(p)
    p.add_argument("--backend", choices=api.BACKENDS, default="gpu")
    p.add_argument("-o", "--output", default="out.png")
    p.add_argument("--opaque", action="store_true",
                   help="write RGB, as a display shows the frame (default: RGBA with the render target's alpha)")
    p.set_defaults(run=cmd_render)

    p = sub.add_parser("verify", help="render on both back ends and compare")
    _add_render_options(p)
    p.add_argument("--report", metavar="DIR", help="write gpu.png, interp.png, error_mask.png, compare.png, "
                   "report.json, index.html")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--threshold", type=int, metavar="LSB", help="one flat |diff| that passes for every pixel "
                   "(default: a bound derived per pixel)")
    p.add_argument("--self-test", action="store_true", help="inject known faults one at a time and show that "
                   "each makes the verdict FAIL")
    p.set_defaults(run=cmd_verify)

    p = sub.add_parser("compare", help="compare two images with the verify report")
    p.add_argument("a")
    p.add_argument("b")
    p.add_argument("--report", metavar="DIR")
    p.add_argument("--json", action="store_true")
    p.add_argument("--threshold", type=int, metavar="LSB")
    p.add_argument("--background", metavar="0xAARRGGBB",
                   help="background colour, to tell covered pixels (default: the corner pixel if both agree)")
    p.set_defaults(run=cmd_compare)

    p = sub.add_parser("bench", help="time one frame on each back end")
    _add_render_options(p)
    p.add_argument("--frames", type=int, default=5)
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=cmd_bench)

    p = sub.add_parser("conform", help="sweep texture-stage states on both back ends and compare")
    p.add_argument("--quick", action="store_true", help="a seventh of the single-op cases, a tenth of the chains")
    p.add_argument("--only", metavar="TEXT", help="only cases whose op or name contains TEXT (e.g. LERP)")
    p.add_argument("--json", action="store_true", help="print one JSON object (no progress bar)")
    p.add_argument("-o", "--output", default="out/conform", help="where failing cases are written as .fx")
    p.add_argument("--batch", type=int, default=BATCH_SIZE, help="cases drawn by one merged program")
    p.set_defaults(run=cmd_conform)
    return top


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    diag = Diagnostics(strict=getattr(args, "strict", False))
    try:
        code = args.run(args, diag)
    except FfpipeError as err:
        _print_warnings(diag)
        print(err.render(), file=sys.stderr)
        return err.exit_code
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # the reader (`| head`) left; what was asked is done or moot
        sys.stderr.close()
        return EXIT_OK
    _print_warnings(diag)
    return code


def _print_warnings(diag: Diagnostics) -> None:
    for w in diag.warnings:
        print(w, file=sys.stderr)


if __name__ == "__main__":
    sys.exit(main())
