"""Shared pieces of the planner property tests: small panel parts, brute-force search (the ground truth the
planners are checked against) and the check that a plan is shortest in presses."""

from __future__ import annotations

from collections import deque
from typing import Any, Callable, Iterable

import pytest

from mage_cli.plan.action import Action
from mage_cli.errors import SearchLimitError
from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.sim.symbolic.numeric_search import presses
from mage_cli.sim.symbolic.search import shortest_plan

PROV = {"page": 1, "status": "verified", "by": "test"}


def press_key(pid: str, effects: dict[str, Any], requires: dict[str, Any] | None = None) -> dict[str, Any]:
    """A momentary key with one press edge (its effects, and a guard when given)."""
    edge: dict[str, Any] = {"action": "press", "effects": effects}
    if requires:
        edge["requires"] = requires
    return {"id": pid, "name": pid.replace("_", " "), "kind": "button", "provenance": PROV,
            "states": {"type": "momentary", "edges": [edge]}}


def fewest_actions(sim: Simulator, goal: dict[str, Any], actions: Callable[[State], Iterable[Action]]) -> int | None:
    """Fewest actions, each drawn from `actions(state)`, from the initial state to a state meeting `goal`,
    by breadth-first search over every state reached (None: the goal is never met)."""
    start = sim.initial_state()
    seen, queue = {start: 0}, deque([start])
    while queue:
        state = queue.popleft()
        if sim.satisfies(state, goal):
            return seen[state]
        for action in actions(state):
            result = sim.apply(state, action)
            if result.ok and result.state not in seen:
                seen[result.state] = seen[state] + 1
                queue.append(result.state)
    return None


def fewest_single_presses(sim: Simulator, goal: dict[str, Any]) -> int | None:
    """Fewest single presses (or other one-step actions, such as closing a door) from the initial state to
    the goal (None: unreachable)."""
    return fewest_actions(sim, goal, lambda state: (a for a in sim.candidate_actions(state) if presses(a) == 1))


def assert_shortest_in_presses(sim: Simulator, goal: dict[str, Any], expected: int | None) -> None:
    """The planner's plan reaches `goal` with `expected` presses (the brute-force count), or, when brute
    force finds none, the planner says there is none."""
    if expected is None:
        with pytest.raises(SearchLimitError):
            shortest_plan(sim, sim.initial_state(), goal)
        return
    plan = shortest_plan(sim, sim.initial_state(), goal)
    path = sim.trajectory(sim.initial_state(), plan)
    assert path.ok and sim.satisfies(path.end, goal)
    assert sum(presses(a) for a in plan) == expected, plan
