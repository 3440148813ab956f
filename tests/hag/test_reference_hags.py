"""The reference HAGs of `examples/reference/` (complete, hand-written HAGs of the four real manuals, the
truth an automatic annotator's drafts are scored against): each validates as a finished v2 HAG, every
part names its pages and carries hand-verified provenance, names are unique, nothing is quoted from the
manual, a handful of goals per HAG plan and replay, and the dev-set tasks of the matching
`examples/hag_v2` HAG still plan on the reference. The manuals themselves are not needed here
(`scripts/check_reference_hags.py` checks the names against them)."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Any, Iterator

import pytest
import yaml

from mage_cli.hag.io import load_hag, problems_in_file
from mage_cli.plan.goal import parse_goal
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.goal_search import plan_for_goal
from mage_cli.sim.symbolic.search import GoalUnreachableError

ROOT = Path(__file__).resolve().parent.parent.parent
REFERENCE = ROOT / "examples" / "reference"
TASKS_FILE = ROOT / "bench" / "devset_tasks.yaml"
BUDGET = 200_000  # expanded states, as in test_devset.py
# parts per reference HAG, as examples/reference/README.md counts them (a part lost by an edit shows here)
PART_COUNTS = {"delonghi_esam3300": 39, "zanussi_zdln5521": 30, "microwave_dw395hcg": 18, "samsung_sw75v9w": 28}
# goals that plan (mostly on parts the dev-set HAGs lack) and goals proved unreachable, per HAG
GOALS: dict[str, list[tuple[list[str], str]]] = {
    "delonghi_esam3300": [
        (["infuser alarm=cleared"], "plan"),                                  # infuser left out: the 1CUP + 2CUPS chord
        (["Removable Steam Nozzle=removed"], "plan"),                         # the frother body comes off first
        (["power cable=unplugged", "water tank=removed"], "plan"),
        (["status=running", "delivery=coffee", "coffee spout=lowered"], "plan"),
        (["infuser=removed", "status=idle"], "unreachable"),                  # no warm-up without the infuser
    ],
    "zanussi_zdln5521": [
        (["flat filter=removed"], "plan"),                                    # filter (B) comes out first
        (["Detergent dispenser=open"], "plan"),
        (["selector of the released quantity=1"], "plan"),
        (["salt level=full", "programme=eco", "status=running"], "plan"),
        (["filters=installed", "flat filter=removed"], "unreachable"),
        (["lower basket=pulled out", "status=running"], "unreachable"),      # the door shuts with the baskets in
    ],
    "microwave_dw395hcg": [
        (["shaft=removed", "door=closed"], "plan"),                           # the glass tray comes out first
        (["mode=eco", "field=none"], "plan"),
        (["metal rack=in the oven", "mode=grill", "status=running", "cook time=1min"], "plan"),
        (["glass tray=in place", "roller ring=removed"], "unreachable"),
    ],
    "samsung_sw75v9w": [
        (["air-turbo button=15 Min", "status=running"], "plan"),
        (["water level button=Mid", "status=running"], "plan"),
        (["filter=removed", "lid=closed"], "plan"),
        (["filter warning=on"], "plan"),                                      # a whole wash, then the lamp
        (["air-turbo button=30 Min", "program select button=Wool"], "unreachable"),
    ],
}
# dev-set goals whose wording changed on the reference (the regulator now has the figure's clicks 1-7)
RENAMED = {"grinding coarseness regulator=coarser": "grinding coarseness regulator=5"}
# dev-set tasks left to test_devset.py: the `slow:` ones, and one that takes 15-20 s on 2 cores on both
SLOW_HERE = {("microwave_dw395hcg", "clock hours=20"): "the 24 h clock from 1:00 to 20:30 (39 presses) takes 15-20 s"}


def _paths() -> list[Path]:
    return sorted(REFERENCE.glob("*.yaml"))


@lru_cache(maxsize=None)
def _simulator(stem: str) -> Simulator:
    return Simulator(load_hag(REFERENCE / f"{stem}.yaml"))


def _raw(path: Path) -> dict[str, Any]:
    return yaml.safe_load(path.read_text(encoding="utf-8"))


def _keys(node: Any) -> Iterator[str]:
    """Every mapping key anywhere in a parsed YAML document."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield str(key)
            yield from _keys(value)
    elif isinstance(node, list):
        for item in node:
            yield from _keys(item)


def _fold(name: str) -> str:
    return " ".join(name.lower().split())


def test_the_four_references_are_there() -> None:
    assert {path.stem for path in _paths()} == set(PART_COUNTS)
    for stem in PART_COUNTS:
        assert (ROOT / "examples" / "hag_v2" / f"{stem}.yaml").is_file(), f"{stem}: no dev-set HAG of that name"


@pytest.mark.parametrize("path", _paths(), ids=lambda p: p.stem)
def test_reference_validates_as_a_finished_v2_hag(path: Path) -> None:
    assert problems_in_file(path) == []
    hag = load_hag(path)
    assert hag.schema_version == 2
    data = _raw(path)
    assert "draft" not in data, "a reference is reviewed, not a draft"
    assert len(data["parts"]) == PART_COUNTS[path.stem]
    assert path.read_text(encoding="utf-8").startswith("# Reference HAG:"), "the header comment says which manual"


@pytest.mark.parametrize("path", _paths(), ids=lambda p: p.stem)
def test_every_part_has_pages_and_hand_verified_provenance(path: Path) -> None:
    data = _raw(path)
    known = {page["number"] for page in data["pages"]}
    for part in data["parts"]:
        assert part.get("pages"), f"{part['id']}: no pages"
        assert set(part["pages"]) <= known, part["id"]
        assert part["pages"] == sorted(set(part["pages"])), f"{part['id']}: pages in order, once each"
        prov = part["provenance"]
        assert prov.get("status") == "verified" and prov.get("by") == "hand", part["id"]
        assert prov.get("page") in part["pages"], f"{part['id']}: provenance page {prov.get('page')} not among its pages"


@pytest.mark.parametrize("path", _paths(), ids=lambda p: p.stem)
def test_names_are_unique_and_nothing_is_quoted(path: Path) -> None:
    data = _raw(path)
    seen: dict[str, str] = {}
    named = [(part["id"], [part["name"], *part.get("aliases", ())]) for part in data["parts"]]
    named += [(var["id"], [var["name"]]) for var in data.get("variables", ())]
    named += [(chord["id"], [chord["name"]]) for chord in data.get("logic", {}).get("chords", ())]
    for ident, names in named:
        for name in names:
            assert _fold(name) not in seen, f"{name!r} names both {seen.get(_fold(name))} and {ident}"
            seen[_fold(name)] = ident
    # the manuals are copyrighted: facts and names only, never a quoted passage
    assert "quote" not in set(_keys(data))


def _goal_cases() -> list[tuple[str, list[str], str]]:
    return [(stem, goal, expect) for stem, cases in GOALS.items() for goal, expect in cases]


@pytest.mark.parametrize("stem, goal, expect", _goal_cases(), ids=lambda v: v if isinstance(v, str) else "&".join(v))
def test_goals_plan_or_are_proved_unreachable(stem: str, goal: list[str], expect: str) -> None:
    _check_goal(_simulator(stem), goal, expect)


def test_each_reference_has_at_least_three_planned_goals() -> None:
    for stem in PART_COUNTS:
        assert sum(expect == "plan" for _, expect in GOALS[stem]) >= 3, stem


def _check_goal(sim: Simulator, goal_text: list[str], expect: str) -> None:
    """Plan `goal_text` from the initial state; a plan must replay without refusal and meet the goal, an
    unreachable goal must be proved so."""
    goal = parse_goal(sim, goal_text)
    start = sim.initial_state()
    if expect == "unreachable":
        with pytest.raises(GoalUnreachableError):
            plan_for_goal(sim, start, goal, max_expansions=BUDGET)
        return
    plan = plan_for_goal(sim, start, goal, max_expansions=BUDGET)
    assert plan, "the initial state already meets the goal: the case tests nothing"
    end, steps, refusal = sim.run(start, plan)
    assert refusal is None, refusal
    assert steps == len(plan)
    trajectory = sim.trajectory(start, plan)
    assert goal.met_by(sim, trajectory), goal.explain(sim, trajectory)


def _devset_tasks() -> list[dict[str, Any]]:
    tasks = yaml.safe_load(TASKS_FILE.read_text(encoding="utf-8"))
    return [task for task in tasks if Path(task["hag"]).stem in PART_COUNTS]


def _devset_id(task: dict[str, Any]) -> str:
    return f"{Path(task['hag']).stem}:{'&'.join(task['goal'])}"


@pytest.mark.parametrize("task", _devset_tasks(), ids=_devset_id)
def test_devset_tasks_still_plan_on_the_reference(task: dict[str, Any]) -> None:
    stem = Path(task["hag"]).stem
    if "slow" in task:
        pytest.skip(f"slow: {task['slow']}")
    for (slow_stem, prefix), why in SLOW_HERE.items():
        if stem == slow_stem and task["goal"][0].startswith(prefix):
            pytest.skip(f"slow: {why}")
    _check_goal(_simulator(stem), [RENAMED.get(g, g) for g in task["goal"]], task["expect"])
