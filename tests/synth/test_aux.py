"""Auxiliary samples: key steps, part-state judgement, manual-part alignment; schema, balance, determinism."""

from __future__ import annotations

import copy
import random
from collections import Counter
from functools import lru_cache
from typing import Any

from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.library.variants import build_instance
from mage_cli.plan.action import Action
from mage_cli.schemas import validator
from mage_cli.synth.aux import ALIGNMENT_KINDS, KINDS, aux_samples
from mage_cli.synth.inject import Injector
from mage_cli.synth.plans import SynthConfig, tasks_for_hag


@lru_cache(maxsize=None)
def _data(category: str, index: int = 0) -> tuple[Hag, list[dict[str, Any]], list[dict[str, Any]]]:
    hag = load_hag_dict(build_instance(category, index))
    tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=8))
    injector = Injector(hag)
    loops = [r for t in tasks for r in injector.records(t, random.Random(0))]
    return hag, tasks, loops


def _samples(category: str, seed: int = 0) -> list[dict[str, Any]]:
    hag, tasks, loops = _data(category)
    return aux_samples(hag, copy.deepcopy(tasks), copy.deepcopy(loops), random.Random(seed))


def test_records_validate_and_ids_are_unique() -> None:
    check = validator("aux")
    for category in ("microwave", "washing_machine", "rice_cooker", "toaster"):
        records = _samples(category)
        assert records, category
        for record in records:
            check.validate(record)
            assert record["kind"] in KINDS and record["appliance"] == f"{category}_00000"
        assert len({r["id"] for r in records}) == len(records)


def test_same_rng_same_samples_other_rng_other_draws() -> None:
    assert _samples("washing_machine", 3) == _samples("washing_machine", 3)
    assert _samples("washing_machine", 3) != _samples("washing_machine", 4)


def test_key_steps_answer_the_plan() -> None:
    _, tasks, _ = _data("washing_machine")
    by_id = {t["id"]: t for t in tasks}
    records = _samples("washing_machine")
    kinds = Counter(r["kind"] for r in records)
    assert kinds["next_step"] and kinds["remaining_steps"] and kinds["press_count"] and kinds["rotation"]
    for record in records:
        task = by_id.get(record["source"])
        if record["kind"] == "next_step":
            lines = task["plan_text"].splitlines()
            done = record["question"].count("\n") - 2  # task line, header, steps..., question
            assert record["answer"] == lines[max(done, 0)]
            assert Action.from_json(task["plan"][lines.index(record["answer"])]).name in ("press", "rotate")
        elif record["kind"] == "remaining_steps":
            assert task["plan_text"].endswith(record["answer"])
        elif record["kind"] == "press_count":
            assert record["question"].startswith(("The ", "How many times must the "))
            assert "pressed" in record["question"] and record["answer"].isdigit()
        elif record["kind"] == "rotation":
            assert "By how many degrees and in which direction should the " in record["question"]
            direction, degrees = record["answer"].split()
            assert direction in ("clockwise", "counterclockwise") and degrees.endswith("°")
            assert record["answer"] in task["plan_text"]


def test_part_state_answers_are_labels_and_yes_no_is_balanced() -> None:
    hag, _, _ = _data("microwave")
    labels = {p.name: {n.id: n.label for n in p.nodes} for p in hag.parts}
    records = _samples("microwave")
    yes_no = Counter()
    for record in records:
        if record["kind"] == "part_state":
            name = record["question"].removeprefix("What state is the ").removesuffix(" in?")
            part = next(p for p in hag.parts if p.name == name)
            assert record["answer"] == labels[name][record["state"][part.id]]
        elif record["kind"] == "part_state_yes_no":
            assert record["answer"] in ("yes", "no") and record["question"].startswith("Is the ")
            yes_no[record["answer"]] += 1
    assert yes_no["yes"] and yes_no["no"] and abs(yes_no["yes"] - yes_no["no"]) <= 1


def test_disturbed_part_is_asked_about() -> None:
    _, _, loops = _data("microwave")
    flipped = [r for r in loops if r["disturbance"]["kind"] == "binary_flip"]
    assert flipped
    records = _samples("microwave")
    checked = 0
    for loop in flipped:
        asked = [r["question"] for r in records if r["kind"] == "part_state" and r["source"] == loop["id"]]
        if asked:  # a state seen before (e.g. as a task state) is not asked about again
            assert asked[0] == f"What state is the {loop['disturbance']['part']} in?"
            checked += 1
    assert checked


def test_no_boxes_no_alignment_samples() -> None:
    assert not [r for r in _samples("microwave") if r["kind"] in ALIGNMENT_KINDS]


def test_alignment_from_hand_filled_boxes() -> None:
    data = build_instance("microwave", 0)
    data["parts"][0]["boxes"] = {"front": {"box": [10, 20, 111, 221]}, "top": {"hidden": True}}
    data["parts"][1]["boxes"] = {"front": {"box": [300.5, 40, 340, 80.25]}}
    hag = load_hag_dict(data)
    records = [r for r in aux_samples(hag, [], [], random.Random(0)) if r["kind"] in ALIGNMENT_KINDS]
    check = validator("aux")
    for record in records:
        check.validate(record)
        assert record["image"] == "front" and record["source"] == hag.id
    door, knob = hag.parts[0].name, hag.parts[1].name
    qa = [(r["kind"], r["question"], r["answer"]) for r in records]
    assert qa == [
        ("box_to_name", "In the front view, which part is inside the box [10, 20, 111, 221]?", door),
        ("point_to_name", "In the front view, which part is at the point (61, 121)?", door),
        ("name_to_point", f"In the front view, where is the {door}? Answer with a point (x, y).", "(61, 121)"),
        ("box_to_name", "In the front view, which part is inside the box [300.5, 40, 340, 80.25]?", knob),
        ("point_to_name", "In the front view, which part is at the point (320, 60)?", knob),
        ("name_to_point", f"In the front view, where is the {knob}? Answer with a point (x, y).", "(320, 60)"),
    ]


def test_other_appliances_records_are_skipped() -> None:
    hag, tasks, loops = _data("microwave")
    _, other_tasks, other_loops = _data("toaster")
    mixed = aux_samples(hag, tasks + other_tasks, loops + other_loops, random.Random(0))
    assert mixed == aux_samples(hag, tasks, loops, random.Random(0))
