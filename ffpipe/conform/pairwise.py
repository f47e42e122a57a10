"""A greedy all-pairs covering design: every value pair of every two parameters appears in some case."""

from __future__ import annotations

import itertools
import random
from collections.abc import Sequence


def all_pairs(parameters: Sequence[Sequence[object]], seed: int = 0, candidates: int = 24) -> list[tuple]:
    """Rows covering every (parameter i = a, parameter j = b) pair at least once.

    Greedy in the AETG style: each new row is the best of `candidates` random completions of an uncovered
    pair, scored by how many uncovered pairs it covers. Deterministic for a given seed.
    """
    rng = random.Random(seed)
    n = len(parameters)
    uncovered = {(i, a, j, b)
                 for i, j in itertools.combinations(range(n), 2)
                 for a in range(len(parameters[i])) for b in range(len(parameters[j]))}
    rows: list[tuple[int, ...]] = []
    while uncovered:
        i, a, j, b = min(uncovered)
        best, best_score = None, -1
        for _ in range(candidates):
            row = [rng.randrange(len(p)) for p in parameters]
            row[i], row[j] = a, b
            for k in rng.sample(range(n), n):  # improve one parameter at a time
                if k in (i, j):
                    continue
                row[k] = max(range(len(parameters[k])), key=lambda v, k=k: _gain(row, k, v, uncovered))
            score = _covered(row, uncovered)
            if score > best_score:
                best, best_score = row, score
        assert best is not None
        rows.append(tuple(best))
        uncovered -= _pairs(best)
    return [tuple(parameters[k][v] for k, v in enumerate(row)) for row in rows]


def _pairs(row: Sequence[int]) -> set[tuple[int, int, int, int]]:
    return {(i, row[i], j, row[j]) for i, j in itertools.combinations(range(len(row)), 2)}


def _covered(row: Sequence[int], uncovered: set) -> int:
    return len(_pairs(row) & uncovered)


def _gain(row: list[int], k: int, v: int, uncovered: set) -> int:
    return sum(((min(k, m), row[m] if m < k else v, max(k, m), v if m < k else row[m]) in uncovered)
               for m in range(len(row)) if m != k)
