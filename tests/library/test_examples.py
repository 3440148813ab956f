"""The shipped examples are valid and are exactly what the generator makes (no stale copies)."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.hag.io import problems_in_file
from mage_cli.fileio import dump_yaml
from mage_cli.library.examples import example_instance
from mage_cli.library.registry import ALL_CATEGORIES

EXAMPLES = Path(__file__).resolve().parents[2] / "examples" / "hag"


@pytest.mark.parametrize("category", ALL_CATEGORIES)
def test_example_is_current_and_valid(category: str) -> None:
    path = EXAMPLES / f"{category}.yaml"
    assert problems_in_file(path) == []
    assert path.read_text(encoding="utf-8") == dump_yaml(example_instance(category)), \
        "run `python scripts/make_examples.py`"
