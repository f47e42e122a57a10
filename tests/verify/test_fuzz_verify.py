"""The verify fuzzer's quick slice: random valid effects (tests/verify/fuzz_kit.py) must all verify.
The long run is `make fuzz-verify`; seeds that once disagreed are kept here as regression cases."""

from __future__ import annotations

import pytest

from tests.environment import require_gl
from tests.verify.fuzz_kit import case, run_case

QUICK_SEEDS = range(0, 12)
# Seeds a long run found; each is fixed or shown covered by its derived bound (docs/verification.md).
REGRESSION_SEEDS = [
    85,  # a 1e30 scale overflows at some vertices: no finite bound where a varying is not finite
    103,  # MAX blending leaves a drawn pixel at the clear colour: coverage from two clears misses it
    728,  # minification at lambda = 0.001 with MinFilter LINEAR, MagFilter POINT: either filter admissible
    749,  # NaN varyings from a 1e30 constant (interpolated 0 * inf)
    1664,  # RevSubtract blending and a colour write mask leave the GPU's pixel at the probe clear colour
    2258,  # frac(u) of a u interpolated to -1e-9 between corners 0 and 1: the allowance follows the corners
    1133,  # alpha test on its threshold: the fragment may or may not be discarded, so coverage differs
]


def test_generator_is_deterministic_and_varied():
    assert case(5).text == case(5).text
    texts = {case(s).text for s in range(20)}
    assert len(texts) == 20
    meshes = {case(s).mesh for s in range(20)}
    assert meshes == {"quad", "sphere", "torus"}


@pytest.mark.parametrize("seed", [*QUICK_SEEDS, *REGRESSION_SEEDS])
def test_random_effect_verifies(seed):
    require_gl()
    c = case(seed)
    verdict, reasons = run_case(c)
    assert verdict != "invalid", reasons
    assert verdict != "fail", (seed, reasons)
