"""Shared fixtures: the hand-written tiny HAG and a CLI runner."""

from __future__ import annotations

from pathlib import Path

import pytest

FIXTURES = Path(__file__).parent / "fixtures"


@pytest.fixture
def tiny_oven_text() -> str:
    """YAML text of the hand-written tiny oven HAG."""
    return (FIXTURES / "tiny_oven.yaml").read_text(encoding="utf-8")


@pytest.fixture
def tiny_oven_path() -> Path:
    """Path of the hand-written tiny oven HAG."""
    return FIXTURES / "tiny_oven.yaml"


@pytest.fixture(scope="session")
def ray_runtime():
    """One local Ray runtime (2 CPUs) for the tests marked xdist_group("ray"); executors made while it is
    up use it and leave it running."""
    import ray

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield ray
    ray.shutdown()
