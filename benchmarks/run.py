"""The numbers docs/performance.md quotes, measured in one run on one machine.

    .venv/bin/python benchmarks/run.py [--frames N] [--json out.json]

1. velvet.fx at 512x512 on the torus: GPU (llvmpipe) vs interpreter frame time, with the interpreter's parts.
2. every shipped effect at 256x256 on the torus.
3. velvet on meshes of growing triangle count (quad, sphere, torus).
4. the conformance sweep's throughput (the quick sweep, cases per second).
"""

from __future__ import annotations

import argparse
import json
import platform
import time

from ffpipe import api
from ffpipe.load import load
from ffpipe.resources import effects_dir


def frame_times(effect_name: str, size: tuple[int, int], mesh: str, frames: int,
                technique: str | None = None) -> dict:
    effect = load(effects_dir() / effect_name)
    return api.bench(effect, api.RenderOptions(technique=technique, mesh=mesh, size=size), frames=frames)


def conform_rate() -> dict:
    from ffpipe.conform.cases import default_sweep
    from ffpipe.conform.run import run_sweep

    cases = default_sweep(quick=True)
    start = time.perf_counter()
    sweep = run_sweep(cases, api.backend("gpu"), api.backend("interp"), progress=False)
    seconds = time.perf_counter() - start
    return {"cases": len(cases), "failed": len(sweep.failed), "seconds": round(seconds, 2),
            "cases_per_second": round(len(cases) / seconds, 1)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=7)
    parser.add_argument("--json", help="also write the results here")
    args = parser.parse_args()
    results: dict = {"machine": f"{platform.machine()}, Python {platform.python_version()}"}
    results["velvet_512"] = frame_times("velvet.fx", (512, 512), "torus", args.frames, "SteelVelvet")
    results["effects_256"] = [frame_times(p.name, (256, 256), "torus", args.frames)
                              for p in sorted(effects_dir().glob("*.fx"))]
    results["meshes_512"] = [frame_times("velvet.fx", (512, 512), mesh, args.frames, "SteelVelvet")
                             for mesh in ("quad", "sphere", "torus")]
    results["conform_quick"] = conform_rate()
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    print_tables(results)


def print_tables(results: dict) -> None:
    print(f"machine: {results['machine']}, GPU back end: {results['velvet_512']['renderer']}")
    print("\n| effect | technique | size | mesh | triangles | gpu ms | interp ms | ratio | interp parts (ms) |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in [results["velvet_512"], *results["effects_256"], *results["meshes_512"]]:
        parts = ", ".join(f"{k} {v:.1f}" for k, v in r.get("interp_parts_ms", {}).items())
        print(f"| {r['effect'].rsplit('/', 1)[-1]} | {r['technique']} | {r['size'][0]}x{r['size'][1]} | "
              f"{r['mesh']} | {r['triangles']} | {r['gpu_frame_ms']:.1f} | {r['interp_frame_ms']:.1f} | "
              f"{r['ratio']:.2f} | {parts} |")
    c = results["conform_quick"]
    print(f"\nconform --quick: {c['cases']} cases in {c['seconds']} s = {c['cases_per_second']} cases/s, "
          f"{c['failed']} failed")


if __name__ == "__main__":
    main()
