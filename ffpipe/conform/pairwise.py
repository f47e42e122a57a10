"""A greedy all-pairs covering design: every value pair of every two parameters appears in some case."""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np


def all_pairs(parameters: Sequence[Sequence[object]], seed: int = 0, candidates: int = 8) -> list[tuple]:
    """Rows covering every (parameter i = a, parameter j = b) pair at least once.

    Greedy in the AETG style: each new row starts from the first uncovered pair, the other parameters are
    chosen one at a time for the most uncovered pairs they complete, best of `candidates` random orders.
    `uncovered[i][j]` is a boolean matrix over the values of parameters i and j (i != j, both directions
    kept in step). Deterministic for a given seed.
    """
    rng = np.random.default_rng(seed)
    sizes = [len(p) for p in parameters]
    n = len(sizes)
    uncovered = {(i, j): np.ones((sizes[i], sizes[j]), bool) for i in range(n) for j in range(n) if i != j}
    rows: list[list[int]] = []
    while True:
        start = next(((i, j) for i, j in itertools.combinations(range(n), 2) if uncovered[i, j].any()), None)
        if start is None:
            break
        i, j = start
        a, b = map(int, np.argwhere(uncovered[i, j])[0])
        best, best_score = None, -1
        for _ in range(candidates):
            row = [-1] * n
            row[i], row[j] = a, b
            for k in rng.permutation(n):
                if row[k] >= 0:
                    continue
                gain = np.zeros(sizes[k], int)
                for m in range(n):
                    if row[m] >= 0:
                        gain += uncovered[k, m][:, row[m]]
                best_values = np.flatnonzero(gain == gain.max())
                row[k] = int(rng.choice(best_values))
            score = sum(int(uncovered[p, q][row[p], row[q]]) for p, q in itertools.combinations(range(n), 2))
            if score > best_score:
                best, best_score = row, score
        assert best is not None
        for p, q in itertools.permutations(range(n), 2):
            uncovered[p, q][best[p], best[q]] = False
        rows.append(best)
    return [tuple(parameters[k][v] for k, v in enumerate(row)) for row in rows]
