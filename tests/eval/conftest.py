"""mage-bench built once for the evaluation tests (about 20 s)."""

from __future__ import annotations

import pytest

from mage_cli.eval.bench import Bench, build_bench, load_bench


@pytest.fixture(scope="session")
def bench(tmp_path_factory: pytest.TempPathFactory) -> Bench:
    """The full benchmark, built into a temporary folder and loaded (checked against the lock)."""
    root = tmp_path_factory.mktemp("bench")
    build_bench(root)
    return load_bench(root)
