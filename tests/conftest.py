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


# Tests that share an expensive resource run in one xdist worker (`--dist loadgroup`), so the resource is
# made once per run, not once per worker: the built mage-bench (`bench`, about 70 s), the local Ray runtime
# (`ray_runtime`), and each module's module-scoped fixtures (datasets, trained models, collections).
SHARED_GROUP = "bench-and-ray"


def _uses_module_fixture(item: pytest.Item) -> bool:
    """Whether the test asks for a module-scoped fixture (a dataset built or a model trained per module)."""
    info = getattr(item, "_fixtureinfo", None)
    defs = getattr(info, "name2fixturedefs", {}) or {}
    return any(d and d[-1].scope == "module" for d in defs.values())


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """One xdist group for every test that asks for the built bench or the Ray runtime; one per module
    for the tests that share a module-scoped fixture (else both workers would build it)."""
    for item in items:
        if {"bench", "ray_runtime"} & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.xdist_group(SHARED_GROUP))
        elif _uses_module_fixture(item):
            item.add_marker(pytest.mark.xdist_group(item.nodeid.split("::", 1)[0]))


@pytest.fixture(scope="session")
def ray_runtime():
    """One local Ray runtime (2 CPUs) for the tests that ask for it; executors made while it is up use it
    and leave it running. It is shut down at the end of the session, and its idle worker processes are
    few (two CPUs), so it costs the rest of the suite little."""
    import ray

    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield ray
    ray.shutdown()
