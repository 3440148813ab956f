"""The variant generator: deterministic, stable ids, a train/bench split that never overlaps."""

from __future__ import annotations

from collections import Counter

from mage_cli.fileio import dump_yaml
from mage_cli.library.registry import ALL_CATEGORIES, BENCHMARK_CATEGORIES
from mage_cli.library.variants import build_instance, instance_id, library_plan, split_of


def test_same_seed_same_bytes_other_seed_other_instance() -> None:
    a = dump_yaml(build_instance("microwave", 5, seed=0))
    assert a == dump_yaml(build_instance("microwave", 5, seed=0))
    assert a != dump_yaml(build_instance("microwave", 5, seed=1))
    assert a != dump_yaml(build_instance("microwave", 6, seed=0))


def test_stable_ids() -> None:
    hag = build_instance("microwave", 17)
    assert hag["id"] == instance_id("microwave", 17) == "microwave_00017"
    assert hag["document"]["id"] == "manual_microwave_00017"


def test_paper_scale_plan_and_split() -> None:
    plan = list(library_plan(2120))
    assert len(plan) == len(set(plan)) == 2120
    per_category = Counter(cat for cat, _ in plan)
    assert set(per_category) == set(ALL_CATEGORIES)
    assert max(per_category.values()) - min(per_category.values()) <= 1
    bench = [(cat, i) for cat, i in plan if split_of(cat, i) == "bench"]
    assert len(bench) == 100  # as RealAppliance-Bench
    assert {cat for cat, _ in bench} == set(BENCHMARK_CATEGORIES)


def test_split_depends_only_on_category_and_index() -> None:
    for cat in ("oven", "dishwasher"):
        for index in range(12):
            expected = split_of(cat, index)
            assert build_instance(cat, index, seed=0)["split"] == expected
            assert build_instance(cat, index, seed=3)["split"] == expected
    assert split_of("dishwasher", 0) == "train"  # extra categories are never benchmark instances
