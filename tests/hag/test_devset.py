"""The HAG v2 dev set (issue #12): every `examples/hag_v2/*.yaml` validates and stays a hand-sized file
(<= 300 lines), and every `expect: plan` task of `bench/devset_tasks.yaml` gets a plan from the planner
whose replay in the simulator from the initial state meets the goal (end conditions, alternatives `||`,
orderings `A before B`, judged on the states the replay visits, as `mage sim --goal` judges them).
A task may carry `slow: <reason>` (at most 3): it stays in the file, and this test skips it naming the
reason, so the planner's helpers see which searches are too slow for the suite."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any

import pytest
import yaml

from mage_cli.hag.io import load_hag, problems_in_file
from mage_cli.plan.goal import parse_goal
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.goal_search import plan_for_goal

ROOT = Path(__file__).resolve().parent.parent.parent
EXAMPLES = sorted((ROOT / "examples" / "hag_v2").glob("*.yaml"))
TASKS_FILE = ROOT / "bench" / "devset_tasks.yaml"
MAX_LINES = 300
BUDGET = 200_000  # expanded states: generous, so a slow search shows as time, not as a failure
MAX_SLOW = 3      # tasks kept out of the suite with a `slow:` reason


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
        assert "slow" not in task or str(task["slow"]).strip(), task
        parse_goal(_simulator(task["hag"]), task["goal"])  # raises on an unknown name or a value out of range
        per_hag.setdefault(task["hag"], []).append(task["expect"])
    for path in EXAMPLES:
        expects = per_hag.get(str(path.relative_to(ROOT)), [])
        assert 5 <= len(expects) <= 10, f"{path.name}: {len(expects)} tasks"
        assert "unreachable" in expects, f"{path.name}: no unreachable task"
    assert sum("slow" in task for task in tasks) <= MAX_SLOW


@pytest.mark.parametrize("task", [t for t in _tasks() if t["expect"] == "plan"], ids=_task_id)
def test_plan_reaches_the_goal(task: dict[str, Any]) -> None:
    if "slow" in task:
        pytest.skip(f"slow: {task['slow']}")
    sim = _simulator(task["hag"])
    goal = parse_goal(sim, task["goal"])
    start = sim.initial_state()
    plan = plan_for_goal(sim, start, goal, max_expansions=BUDGET)
    assert plan, "the initial state already meets the goal: the task tests nothing"
    trajectory = sim.trajectory(start, plan)
    end, steps, refusal = sim.run(start, plan)
    assert refusal is None, refusal
    assert steps == len(plan)
    assert goal.met_by(sim, trajectory), goal.explain(sim, trajectory)
