"""Shared test configuration: hypothesis profiles and data paths.

``HYPOTHESIS_PROFILE=ci`` (set by scripts/test) runs derandomised, so CI is reproducible;
``dev`` (default) draws fresh examples each run; ``random`` does too, for a bounded number
of examples (the second property-test run of scripts/test).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile(
    "ci",
    derandomize=True,
    max_examples=60,
    deadline=None,
    print_blob=True,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("dev", max_examples=40, deadline=None)
# fresh random draws, bounded: scripts/test runs the property tests under it too, so that the
# derandomised ci profile cannot hide a failure behind a fixed seed
settings.register_profile(
    "random",
    max_examples=int(os.environ.get("HYPOTHESIS_MAX_EXAMPLES", "15")),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "dev"))

DATA = Path(__file__).resolve().parents[1] / "python" / "rubbertrac_rs" / "data"


@pytest.fixture(scope="session")
def data_dir() -> Path:
    """The data bundled with the package (copied from the shared data with their licences)."""
    return DATA
