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
