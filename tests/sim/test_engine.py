"""The symbolic simulator: typed refusals, logic, goals, and shortest plans that are really shortest."""

from __future__ import annotations

import random
from pathlib import Path

import networkx as nx
import pytest

from mage_cli.errors import ResolveError, SearchLimitError
from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.library.variants import build_instance
from mage_cli.plan.text import parse_action
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import reachable_graph, shortest_plan


@pytest.fixture
def oven(tiny_oven_path: Path) -> Simulator:
    return Simulator(load_hag(tiny_oven_path))


def _keypad_microwave() -> Simulator:
    for index in range(30):
        hag = build_instance("microwave", index)
        if hag["instance"]["style"] == "keypad":
            return Simulator(load_hag_dict(hag))
    raise AssertionError("no keypad microwave in 30 instances")


@pytest.mark.parametrize("text, kind, words", [
    ("press(grill button, 1)", "unknown_part", "no part called 'grill button'"),
    ("close(oven door)", "illegal_transition", "cannot close oven door while it is at closed"),
    ("press(start button, 1)", "guard_violated", "close the door and set a time first"),
    ("rotate(timer knob, 7min, clockwise 30°)", "unknown_state", "has no position '7min'"),
    ("rotate(timer knob, 10min, clockwise 30°)", "bad_parameter", "reaches 5min, not 10min"),
    ("rotate(timer knob, 10min, clockwise 90°)", "bad_parameter", "stops at 10min"),
    ("pick(pizza)", "unknown_object", "no object called 'pizza'"),
    ("place(baking tray, oven rack)", "illegal_transition", "is not held"),
])
def test_typed_refusals_leave_state_unchanged(oven: Simulator, text: str, kind: str, words: str) -> None:
    start = oven.initial_state()
    result = oven.apply(start, text)
    assert not result.ok and result.state == start
    assert result.refusal.kind == kind
    assert words in result.refusal.message


def test_object_not_reachable_behind_closed_door(oven: Simulator) -> None:
    state = oven.apply(oven.initial_state(), "pick(baking tray)").state
    result = oven.apply(state, "move(baking tray, counter, oven rack)")
    assert result.refusal.kind == "not_reachable" and "needs oven door open" in result.refusal.message


def test_program_rules_and_wait(oven: Simulator) -> None:
    state, done, refusal = oven.run(oven.initial_state(), [])
    for text in ("rotate(timer knob, 10min, clockwise 60°)", "press(start button, 1)"):
        state = oven.apply(state, text).state
    assert oven.to_dict(state)["status"] == "running"
    assert oven.to_dict(oven.apply(state, "wait(5min)").state)["status"] == "running"  # not long enough
    finished = oven.apply(state, "wait(10min)").state
    assert oven.to_dict(finished) == {**oven.to_dict(state), "status": "finished", "timer": "t0"}
    stopped = oven.apply(state, "open(door)").state  # the rule: opening the door stops the oven
    assert oven.to_dict(stopped)["status"] == "idle"


def test_trajectory_gives_every_state_visited_and_stops_at_a_refusal(oven: Simulator) -> None:
    start = oven.initial_state()
    plan = ["rotate(timer knob, 10min, clockwise 60°)", "press(start button, 1)", "wait(10min)"]
    path = oven.trajectory(start, plan)
    assert path.ok and path.steps == 3 and len(path.states) == 4 and path.states[0] == start
    expected = [start]
    for text in plan:  # the same as applying step by step
        expected.append(oven.apply(expected[-1], text).state)
    assert list(path.states) == expected and path.end == expected[-1]
    assert path.actions == tuple(parse_action(text) for text in plan)
    assert oven.trajectory(start, [a.to_json() for a in path.actions]) == path  # JSON actions as records store them
    assert oven.run(start, list(path.actions)) == (path.end, 3, None)

    refused = oven.trajectory(start, ["rotate(timer knob, 10min, clockwise 60°)", "press(grill button, 1)",
                                      "press(start button, 1)"])
    assert not refused.ok and refused.steps == 1 and refused.states == path.states[:2]
    assert refused.refusal.kind == "unknown_part" and str(refused.refused) == "press(grill button, 1)"
    assert oven.run(start, ["rotate(timer knob, 10min, clockwise 60°)", "press(grill button, 1)"]) == (
        refused.end, 1, refused.refusal)
    assert oven.trajectory(start, []).states == (start,)


def test_keypad_child_lock_and_hold() -> None:
    sim = _keypad_microwave()
    state = sim.initial_state()
    for text in ("press(number 1 key, 1)", "press(number 3 key, 1)", "press(number 0 key, 2)"):
        state = sim.apply(state, text).state
    assert sim.to_dict(state)["cook_time"] == 780  # 1 3 0 0 is 13:00: the library's keypad is a v2 m:ss field
    stop = next(p.name for p in sim.hag.parts if p.id == "stop_button")
    short = sim.apply(state, f"hold({stop}, 1s)")  # v2: held too briefly for the lock, the touch is a press
    assert short.ok and short.state == sim.apply(state, f"press({stop}, 1)").state
    locked = sim.apply(sim.apply(state, f"press({stop}, 1)").state, f"hold({stop}, 3s)").state
    assert sim.to_dict(locked)["child_lock"] == "on"
    refused = sim.apply(locked, "press(number 5 key, 1)")
    assert refused.refusal.kind == "guard_violated" and "child lock" in refused.refusal.message


def test_partial_and_full_goals(oven: Simulator) -> None:
    start = oven.initial_state()
    assert oven.satisfies(start, {"door": "closed"})
    assert oven.goal_progress(start, {"door": "open", "timer": "t0"}) == 0.5
    with pytest.raises(ResolveError):
        oven.from_dict({"door": "ajar"})
    with pytest.raises(SearchLimitError):
        shortest_plan(oven, start, {"oven_light": "on"})


def _bfs_distance(graph: nx.DiGraph, start: tuple, sim: Simulator, goal: dict) -> int:
    lengths = nx.single_source_shortest_path_length(graph, start)
    return min(d for s, d in lengths.items() if sim.satisfies(s, goal))


@pytest.mark.parametrize("category, index", [("microwave", 0), ("toaster", 3), ("kettle", 1), ("microwave", 2)])
def test_astar_matches_breadth_first_search(category: str, index: int) -> None:
    """Optimality, including the relevance pruning and keypad abstraction: A* = plain BFS over all actions
    (breadth-first up to 12,000 states: every state within the depths it completes keeps its true distance)."""
    sim = Simulator(load_hag_dict(build_instance(category, index)))
    rng = random.Random(index)
    for _ in range(6):
        start = sim.random_walk(rng, rng.randint(0, 8))
        graph = reachable_graph(sim, start, limit=12_000)
        target = rng.choice(list(graph.nodes))
        full = sim.to_dict(target)
        keys = rng.sample(sorted(full), k=min(len(full), rng.randint(1, 3)))
        for goal in (full, {k: full[k] for k in keys}):
            plan = shortest_plan(sim, start, goal)
            assert len(plan) == _bfs_distance(graph, start, sim, goal)
