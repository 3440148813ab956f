"""Brute-force search for the planner property tests: the ground truth the planners are checked against."""

from __future__ import annotations

from collections import deque
from typing import Any, Callable, Iterable

from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import Simulator, State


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
