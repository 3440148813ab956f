"""The HAG v2 dev set (issue #12): every `examples/hag_v2/*.yaml` validates and stays a hand-sized file
(<= 300 lines), and every `expect: plan` task of `bench/devset_tasks.yaml` gets a plan from the planner
that, replayed in the simulator from the initial state, ends in a state meeting the goal."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import pytest
import yaml

from mage_cli.hag.io import load_hag, problems_in_file
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import shortest_plan

ROOT = Path(__file__).resolve().parent.parent.parent
EXAMPLES = sorted((ROOT / "examples" / "hag_v2").glob("*.yaml"))
TASKS_FILE = ROOT / "bench" / "devset_tasks.yaml"
MAX_LINES = 300
BUDGET = 200_000  # expanded states: generous, so a slow search shows as time, not as a failure


def _tasks() -> list[dict[str, Any]]:
    return yaml.safe_load(TASKS_FILE.read_text(encoding="utf-8"))


def _task_id(task: dict[str, Any]) -> str:
    return f"{Path(task['hag']).stem}:{'&'.join(task['goal'])}"


@lru_cache(maxsize=None)
def _simulator(hag: str) -> Simulator:
    return Simulator(load_hag(ROOT / hag))


def test_dev_set_is_there() -> None:
    names = {path.stem for path in EXAMPLES}
    assert {"delonghi_esam3300", "zanussi_zdln5521", "microwave_dw395hcg", "samsung_sw75v9w",
            "rice_cooker_hr_min", "keypad_microwave", "bread_maker"} <= names


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.stem)
def test_example_validates_and_is_hand_sized(path: Path) -> None:
    assert problems_in_file(path) == []
    lines = path.read_text(encoding="utf-8").count("\n")
    assert lines <= MAX_LINES, f"{path.name} has {lines} lines"
    assert load_hag(path).schema_version == 2


def test_tasks_are_well_formed() -> None:
    tasks = _tasks()
    per_hag: dict[str, list[str]] = {}
    for task in tasks:
        assert {"hag", "goal", "expect", "why"} <= set(task), task
        assert task["expect"] in ("plan", "unreachable"), task
        assert isinstance(task["goal"], list) and task["goal"], task
        assert task["why"].strip(), task
        sim = _simulator(task["hag"])
        for clause in task["goal"]:
            sim.resolve_condition(clause)  # raises on an unknown name or a value out of range
        per_hag.setdefault(task["hag"], []).append(task["expect"])
    for path in EXAMPLES:
        expects = per_hag.get(str(path.relative_to(ROOT)), [])
        assert 6 <= len(expects) <= 10, f"{path.name}: {len(expects)} tasks"
        assert "unreachable" in expects, f"{path.name}: no unreachable task"


@pytest.mark.parametrize("task", [t for t in _tasks() if t["expect"] == "plan"], ids=_task_id)
def test_plan_reaches_the_goal(task: dict[str, Any]) -> None:
    sim = _simulator(task["hag"])
    goal = dict(sim.resolve_condition(clause) for clause in task["goal"])
    start = sim.initial_state()
    plan = shortest_plan(sim, start, goal, max_expansions=BUDGET)
    assert plan, "the initial state already meets the goal: the task tests nothing"
    end, steps, refusal = sim.run(start, plan)
    assert refusal is None, refusal
    assert steps == len(plan)
    assert sim.satisfies(end, goal), sim.diff(start, end)
