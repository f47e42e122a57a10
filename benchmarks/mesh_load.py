"""Mesh file loading: ffpipe's reader against the trimesh path it replaced, measured in one run.

    .venv/bin/python benchmarks/mesh_load.py [--triangles N ...]

Writes grid meshes as OBJ files (positions and faces only, so normals are computed), then times
`load_mesh_file` and, for the smaller sizes, what the loader did before: trimesh with vertex merging and
trimesh's vertex normals (quadratic without scipy).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from ffpipe.scene.mesh_files import load_mesh_file


def write_grid_obj(path: Path, triangles: int) -> int:
    """An n x n grid of quads (2 n^2 triangles, at least `triangles`) with a gentle wave in z."""
    n = int(np.ceil(np.sqrt(triangles / 2)))
    xs = np.linspace(0.0, 1.0, n + 1)
    x, y = np.meshgrid(xs, xs)
    v = np.stack([x.ravel(), y.ravel(), 0.1 * np.sin(6 * x.ravel())], axis=1)
    i = (np.arange(n)[:, None] * (n + 1) + np.arange(n)[None, :]).ravel()
    f = np.concatenate([np.stack([i, i + 1, i + n + 2], 1), np.stack([i, i + n + 2, i + n + 1], 1)]) + 1
    with path.open("w") as out:
        out.write("".join(f"v {a:.6f} {b:.6f} {c:.6f}\n" for a, b, c in v))
        out.write("".join(f"f {a} {b} {c}\n" for a, b, c in f))
    return len(f)


def old_path(path: Path) -> None:
    import logging

    import trimesh

    logging.getLogger("trimesh").setLevel(logging.CRITICAL)
    mesh = trimesh.load(str(path), force="mesh")
    np.asarray(mesh.vertex_normals)


def seconds(fn, *args) -> float:
    start = time.perf_counter()
    fn(*args)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--triangles", type=int, nargs="*", default=[10_000, 100_000, 1_000_000])
    parser.add_argument("--old-up-to", type=int, default=20_000, help="time the old path up to this size")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        print("| triangles | ffpipe s | before (trimesh) s |\n|---:|---:|---:|")
        for count in args.triangles:
            path = Path(tmp) / f"grid{count}.obj"
            actual = write_grid_obj(path, count)
            new = seconds(load_mesh_file, path)
            old = f"{seconds(old_path, path):.2f}" if count <= args.old_up_to else "not run"
            print(f"| {actual:,} | {new:.2f} | {old} |")


if __name__ == "__main__":
    main()
