"""Run a conformance sweep on both back ends and report by op; failing cases become .fx files."""

from __future__ import annotations

import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..diagnostics import Diagnostics
from ..frame import Backend
from . import scene
from .batch import TILE, batch_effect_text, build_batch, tile_scene_text
from .cases import STAGES_PART, Case

DEFAULT_THRESHOLD = 1  # every input is an exact byte, so only float rounding may differ
BATCH_SIZE = 96


@dataclass
class CaseResult:
    case: Case
    max_diff: int
    gpu: tuple[int, ...]
    interp: tuple[int, ...]

    @property
    def passed(self) -> bool:
        return self.max_diff <= DEFAULT_THRESHOLD


@dataclass
class SweepResult:
    results: list[CaseResult] = field(default_factory=list)
    seconds: float = 0.0
    renderer: str = ""
    failure_files: dict[str, Path] = field(default_factory=dict)

    @property
    def failed(self) -> list[CaseResult]:
        return [r for r in self.results if not r.passed]

    def by_group(self) -> dict[str, tuple[int, int]]:
        """group -> (cases, failed), in first-seen order."""
        table: dict[str, list[int]] = defaultdict(lambda: [0, 0])
        for r in self.results:
            table[r.case.group][0] += 1
            table[r.case.group][1] += not r.passed
        return {g: (n, f) for g, (n, f) in table.items()}

    def to_dict(self) -> dict:
        return {
            "cases": len(self.results), "failed": len(self.failed), "seconds": round(self.seconds, 2),
            "cases_per_second": round(len(self.results) / max(self.seconds, 1e-9), 1),
            "threshold": DEFAULT_THRESHOLD, "renderer": self.renderer,
            "by_op": {g: {"cases": n, "failed": f} for g, (n, f) in self.by_group().items()},
            "failures": [{"case": r.case.name, "group": r.case.group, "max_diff": r.max_diff,
                          "gpu": list(r.gpu), "interp": list(r.interp),
                          "file": str(self.failure_files.get(r.case.name, "")),
                          "command": reproduce_command(self.failure_files.get(r.case.name))}
                         for r in self.failed],
        }


def reproduce_command(path: Path | None) -> str:
    """The command that draws a written case (an effect on the quad, or a vertex case's scene file)."""
    if path is None:
        return ""
    if path.suffix == ".yaml":
        return f"ffpipe verify --scene {path} --threshold {DEFAULT_THRESHOLD}"
    return f"ffpipe verify {path} --mesh quad --size {TILE}x{TILE} --threshold {DEFAULT_THRESHOLD}"


def batches(cases: list[Case], size: int = BATCH_SIZE) -> list[list[Case]]:
    """Cases grouped by batch key (texture bindings, bump constants), then cut into draws of `size`."""
    groups: dict[tuple[str, ...], list[Case]] = defaultdict(list)
    for case in cases:
        groups[case.batch_key()].append(case)
    return [group[i:i + size] for group in groups.values() for i in range(0, len(group), size)]


def run_sweep(cases: list[Case], gpu: Backend, interp: Backend, *, progress: bool = True,
              out_dir: Path | None = None, batch_size: int = BATCH_SIZE) -> SweepResult:
    """Render every case on both back ends, tile by tile, and compare the tiles."""
    from tqdm import tqdm

    start = time.perf_counter()
    sweep = SweepResult(renderer=str(getattr(gpu, "renderer", "")))
    bar = tqdm(total=len(cases), unit="case", disable=not progress, desc="conform")
    for group in batches(cases, batch_size):
        batch = build_batch(group, Diagnostics())
        gpu_image, interp_image = gpu.render(batch.frame), interp.render(batch.frame)
        for k, case in enumerate(group):
            g, i = batch.tile(gpu_image, k), batch.tile(interp_image, k)
            diff = int(np.abs(g.astype(np.int16) - i).max())
            sweep.results.append(CaseResult(case, diff, tuple(int(c) for c in g[1, 1]),
                                            tuple(int(c) for c in i[1, 1])))
        bar.update(len(group))
    bar.close()
    sweep.seconds = time.perf_counter() - start
    if out_dir is not None:
        for r in sweep.failed:
            sweep.failure_files[r.case.name] = write_case(r.case, out_dir)
    return sweep


def write_case(case: Case, out_dir: Path) -> Path:
    """The case as a standalone effect file, and for a vertex case a scene file that draws its tile alone;
    the path the one-line command in the report renders."""
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{case.name.replace('|', '_').replace('=', '_')}.fx"
    title = f"conform case {case.name} ({case.group})"
    if case.part == STAGES_PART:
        path.write_text(scene.effect_text(list(case.states), title))
        return path
    path.write_text(f"// {title}\n" + batch_effect_text([case]))
    scene_path = path.with_suffix(".scene.yaml")
    scene_path.write_text(tile_scene_text(case, path.name))
    return scene_path


def summary_table(sweep: SweepResult) -> str:
    """A plain-text table of cases and failures per op, then the totals."""
    rows = sweep.by_group()
    width = max(len(g) for g in rows) if rows else 10
    lines = [f"{'op':<{width}}  cases  failed"]
    lines += [f"{g:<{width}}  {n:5d}  {f:6d}" for g, (n, f) in rows.items()]
    total = len(sweep.results)
    lines.append(f"{'total':<{width}}  {total:5d}  {len(sweep.failed):6d}   "
                 f"({sweep.seconds:.1f} s, {total / max(sweep.seconds, 1e-9):.0f} cases/s, {sweep.renderer})")
    return "\n".join(lines)
