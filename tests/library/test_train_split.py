"""`--split train`: a small library with training instances of every category (issue 11: the
quickstart's 44 appliances put every benchmark-category instance in the bench split)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from mage_cli.errors import ResolveError
from mage_cli.library.build import BuildConfig, LibraryError, iter_build
from mage_cli.library.registry import ALL_CATEGORIES, BENCHMARK_CATEGORIES
from mage_cli.library.variants import first_index, library_plan, split_of


def test_default_plan_is_unchanged() -> None:
    """`all` still starts at index 0, round-robin, so existing libraries keep their bytes."""
    plan = list(library_plan(44))
    assert plan == [(cat, k) for k in range(2) for cat in ALL_CATEGORIES]
    assert list(library_plan(44, split="all")) == plan


def test_train_plan_has_train_instances_of_every_category() -> None:
    plan = list(library_plan(44, split="train"))
    assert len(plan) == 44 and {cat for cat, _ in plan} == set(ALL_CATEGORIES)
    assert all(split_of(cat, index) == "train" for cat, index in plan)
    for cat in BENCHMARK_CATEGORIES:  # the first train instance comes right after the held-out ones
        assert split_of(cat, first_index(cat, "train") - 1) == "bench"


def test_paper_scale_train_plan_stays_disjoint_from_the_bench() -> None:
    plan = list(library_plan(2120, split="train"))
    assert len(set(plan)) == 2120 and all(split_of(cat, index) == "train" for cat, index in plan)


def test_unknown_split_is_a_typed_error_and_writes_nothing(tmp_path: Path) -> None:
    with pytest.raises(ResolveError):
        list(library_plan(4, split="bogus"))
    with pytest.raises(LibraryError):
        list(iter_build(BuildConfig(out=tmp_path / "lib", count=2, split="bogus")))
    assert not (tmp_path / "lib").exists()


def test_train_library_records_its_split_and_default_manifest_does_not(tmp_path: Path) -> None:
    config = BuildConfig(out=tmp_path / "lib", count=2, categories=("toaster",), manuals=False, split="train")
    records = list(iter_build(config))
    assert [(r.id, r.split) for r in records] == [("toaster_00007", "train"), ("toaster_00008", "train")]
    manifest = json.loads((tmp_path / "lib" / "library.json").read_text(encoding="utf-8"))
    assert manifest["config"]["split"] == "train"
    assert "split" not in BuildConfig(out=tmp_path / "other").identity()
