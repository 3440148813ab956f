"""ShareGPT/LLaVA export: layout, one <image> placeholder per image, atomic JSON list."""

from __future__ import annotations

import json
import random
from functools import lru_cache
from pathlib import Path
from typing import Any

import pytest

from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.library.variants import build_instance
from mage_cli.plan.vocabulary import VOCABULARY
from mage_cli.synth.aux import aux_samples
from mage_cli.synth.export import (IMAGE, export_sharegpt, sharegpt_aux, sharegpt_closed_loop, sharegpt_open_loop,
                                   to_sharegpt)
from mage_cli.synth.inject import Injector
from mage_cli.synth.plans import SynthConfig, tasks_for_hag

PAGES = ["lib/microwave_00000/pages/page-03.png", "lib/microwave_00000/pages/page-05.png"]


@lru_cache(maxsize=None)
def _data() -> tuple[Hag, list[dict[str, Any]], list[dict[str, Any]], list[dict[str, Any]]]:
    data = build_instance("microwave", 0)
    data["parts"][0]["boxes"] = {"front": {"box": [10, 20, 110, 220]}}
    hag = load_hag_dict(data)
    tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=4))
    injector = Injector(hag)
    loops = [r for t in tasks for r in injector.records(t, random.Random(0))]
    return hag, tasks, loops, aux_samples(hag, tasks, loops, random.Random(0))


def _check_layout(sample: dict[str, Any]) -> None:
    assert set(sample) == {"id", "image", "conversations"}
    human, gpt = sample["conversations"]
    assert human["from"] == "human" and gpt["from"] == "gpt" and gpt["value"]
    assert human["value"].count(IMAGE) == len(sample["image"])
    assert IMAGE not in gpt["value"]


def test_open_loop_has_pages_instruction_actions_and_plan() -> None:
    _, tasks, _, _ = _data()
    sample = sharegpt_open_loop(tasks[0], PAGES)
    _check_layout(sample)
    human = sample["conversations"][0]["value"]
    assert sample["image"] == PAGES and human.startswith(f"{IMAGE}\n{IMAGE}\n")
    assert tasks[0]["instruction"] in human and all(f"- {name}(" in human for name in VOCABULARY)
    assert sample["conversations"][1]["value"] == tasks[0]["plan_text"]
    assert sharegpt_open_loop(tasks[0], [])["conversations"][0]["value"].count(IMAGE) == 0


def test_closed_loop_observation_image_or_state_text() -> None:
    hag, _, loops, _ = _data()
    record = loops[0]
    text = sharegpt_closed_loop(record, PAGES, hag=hag)
    _check_layout(text)
    human = text["conversations"][0]["value"]
    assert len(text["image"]) == 2 and "Current state: " in human and "microwave door: " in human
    assert record["reference_plan"] in human and all(step in human for step in record["history"])
    assert text["conversations"][1]["value"] == record["corrective_text"]
    with_image = sharegpt_closed_loop({**record, "image": "obs/0001.png"}, PAGES)
    _check_layout(with_image)
    assert with_image["image"] == [*PAGES, "obs/0001.png"]
    assert f"Current observation: {IMAGE}" in with_image["conversations"][0]["value"]


def test_aux_samples_export_with_view_images() -> None:
    hag, _, _, aux = _data()
    kinds = set()
    for record in aux:
        sample = sharegpt_aux(record, images={"front": "views/front.png"}, hag=hag)
        _check_layout(sample)
        kinds.add(record["kind"])
        if record["image"]:
            assert sample["image"] == ["views/front.png"]
        assert sample["conversations"][1]["value"] == record["answer"]
    assert {"box_to_name", "part_state", "next_step"} <= kinds


def test_export_writes_a_json_list(tmp_path: Path) -> None:
    _, tasks, loops, aux = _data()
    out = tmp_path / "out" / "sharegpt.json"
    records = [*tasks, *loops, *aux]
    count = export_sharegpt(iter(records), out, pages_for=lambda r: PAGES)
    data = json.loads(out.read_text(encoding="utf-8"))
    assert count == len(data) == len(records)
    for sample in data:
        _check_layout(sample)
    assert [s["id"] for s in data] == [r["id"] for r in records]
    assert not list(out.parent.glob("*.tmp"))
    again = tmp_path / "again.json"
    export_sharegpt(data, again)  # ShareGPT samples pass through unchanged
    assert json.loads(again.read_text(encoding="utf-8")) == data


def test_placeholder_mismatch_is_refused() -> None:
    bad = {"id": "x", "image": ["a.png"], "conversations": [{"from": "human", "value": "no image"},
                                                            {"from": "gpt", "value": "y"}]}
    with pytest.raises(ValueError, match="placeholder"):
        to_sharegpt(bad)
    with pytest.raises(ValueError, match="not a task"):
        to_sharegpt({"id": "x"})
