from __future__ import annotations

import pytest
from gpu_kit import gpu_backend


@pytest.fixture(scope="session")
def gpu():
    return gpu_backend()
