"""Every conformance case (ffpipe conform) against its derived bound instead of the sweep's 1 LSB: each
batch is drawn by the GPU and by the bounded interpreter, and each case's tile compared channel by channel
with its bound. `python -m tests.verify.conform_bounds [--quick]` prints the numbers docs/verification.md
gives."""

from __future__ import annotations

import sys
from collections import Counter

import numpy as np

from ffpipe import api
from ffpipe.conform.batch import build_batch
from ffpipe.conform.cases import default_sweep
from ffpipe.conform.run import batches
from ffpipe.diagnostics import Diagnostics
from ffpipe.raster.bounded import render_bounded


def check(cases) -> tuple[list[str], Counter]:
    """(names of the cases over their bound, histogram of the cases' largest bound)."""
    gpu = api.backend("gpu")
    failed: list[str] = []
    largest: Counter = Counter()
    for group in batches(cases):
        batch = build_batch(group, Diagnostics())
        g_img, b = gpu.render(batch.frame), render_bounded(batch.frame)
        for k, case in enumerate(group):
            g, i, bound = batch.tile(g_img, k), batch.tile(b.image, k), batch.tile(b.bound, k)
            if np.any(np.abs(g.astype(np.int16) - i) > bound):
                failed.append(case.name)
            largest[int(bound.max())] += 1
    return failed, largest


def main(argv: list[str]) -> int:
    cases = default_sweep(quick="--quick" in argv)
    failed, largest = check(cases)
    print(f"{len(cases)} cases, {len(failed)} over their derived bound; largest bound per case (LSB: cases): "
          + ", ".join(f"{k}: {n}" for k, n in sorted(largest.items())))
    for name in failed[:20]:
        print("FAIL", name)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
