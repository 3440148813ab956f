"""The pattern-database bound of the v2 search: a lower bound on the presses a real plan needs (checked at
every reachable state of small random panels against exact distances, and on the dev-set HAGs against the
planner's own optimal plans), exact where the per-variable bounds are not (a key that needs another key
between two of its presses), and plans stay shortest in presses when the search uses it from the start."""

from __future__ import annotations

import heapq
import random
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings

from mage_cli.errors import SearchLimitError
from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.sim.symbolic import numeric_search
from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.sim.symbolic.numeric_search import presses
from mage_cli.sim.symbolic.pattern_distances import DEAD, pattern_bound
from mage_cli.sim.symbolic.search import shortest_plan
from sim_testkit import assert_shortest_in_presses, fewest_single_presses
from test_numeric_plan import panels

EXAMPLES = Path(__file__).parent.parent.parent / "examples" / "hag_v2"


def _exact_distances(sim: Simulator, goal: dict[str, Any], limit: int = 3_000) -> dict[State, int]:
    """Fewest presses from every state reachable from the initial one (up to `limit` states) to the goal,
    over the simulator's candidate actions (a press of N counts N): Dijkstra backwards on the reached graph."""
    start = sim.initial_state()
    reverse: dict[State, list[tuple[State, int]]] = {start: []}
    queue = [start]
    for state in queue:
        for action in sim.candidate_actions(state):
            result = sim.apply(state, action)
            if not result.ok:
                continue
            if result.state not in reverse:
                if len(reverse) >= limit:
                    continue
                reverse[result.state] = []
                queue.append(result.state)
            reverse[result.state].append((state, presses(action)))
    dist = {s: 0 for s in reverse if sim.satisfies(s, goal)}
    heap = [(0, i, s) for i, s in enumerate(dist)]
    counter = len(heap)
    while heap:
        d, _, state = heapq.heappop(heap)
        if d > dist.get(state, d):
            continue
        for prev, cost in reverse[state]:
            if d + cost < dist.get(prev, DEAD):
                dist[prev] = d + cost
                counter += 1
                heapq.heappush(heap, (d + cost, counter, prev))
    return dist


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(panels())
def test_bound_is_a_lower_bound_at_every_reachable_state(panel: tuple[dict[str, Any], dict[str, Any]]) -> None:
    data, goal = panel
    sim = Simulator(load_hag_dict(data))
    exact = _exact_distances(sim, goal)
    for clauses in (False, True):  # the whole goal's pattern, and one per clause
        bound = pattern_bound(sim, sim.initial_state(), goal, clauses=clauses)
        if bound is None:
            continue
        for state, presses_left in exact.items():  # DEAD (no abstract plan) only where no real plan exists
            assert bound(state) <= presses_left, (sim.to_dict(state), bound(state), presses_left)


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(panels())
def test_plans_stay_shortest_with_the_bound_from_the_first_expansion(panel: tuple[dict[str, Any], dict[str, Any]],
                                                                     ) -> None:
    data, goal = panel
    sim = Simulator(load_hag_dict(data))
    expected = fewest_single_presses(sim, goal)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(numeric_search, "PATTERN_AFTER", 0)
        patch.setattr(numeric_search, "CLAUSE_PATTERNS_AFTER", 1)
        assert_shortest_in_presses(sim, goal, expected)


def test_a_key_that_toggles_a_program_is_counted_exactly() -> None:
    """The espresso machine's cup keys start a coffee and stop it: 14 grounds from an empty container, one
    cup running at the end, need the switch-on, the preheat wait, and 15 cup presses. The per-variable bound
    sees 7 presses of +2; the pattern bound sees all 17."""
    sim = Simulator(load_hag(EXAMPLES / "delonghi_esam3300.yaml"))
    goal = {"grounds": 14, "cups": 1, "status": "running"}
    bound = pattern_bound(sim, sim.initial_state(), goal)
    assert bound is not None and bound(sim.initial_state()) == 17
    plan = shortest_plan(sim, sim.initial_state(), goal)
    assert sum(presses(a) for a in plan) == 17


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.yaml")), ids=lambda p: p.stem)
def test_bound_never_exceeds_the_optimal_plan_on_the_dev_set(path: Path) -> None:
    """Random numeric goals from random starts on each dev-set HAG (waits, rotations, holds, chords, timers,
    keypads): the bound at the start is at most the presses of the planner's optimal plan, found with the
    bound switched off."""
    hag = load_hag(path)
    sim = Simulator(hag)
    rng = random.Random(f"pattern:{hag.id}")
    checked = 0
    for _ in range(6):
        start = sim.random_steps(rng, rng.randrange(0, 6))
        comp = rng.choice(sorted(hag.numerics))
        goal: dict[str, Any] = {comp: rng.choice(list(hag.numerics[comp].grid()))}
        if "status" in sim.index and rng.random() < 0.5:
            goal["status"] = "running"
        bounds = [b for b in (pattern_bound(sim, start, goal, clauses=c) for c in (False, True)) if b is not None]
        if not bounds:
            continue
        with pytest.MonkeyPatch.context() as patch:
            patch.setattr(numeric_search, "PATTERN_AFTER", 10 ** 9)
            patch.setattr(numeric_search, "CLAUSE_PATTERNS_AFTER", 10 ** 9)
            try:
                plan = shortest_plan(Simulator(hag), start, goal, max_expansions=20_000)
            except SearchLimitError:
                continue
        assert max(b(start) for b in bounds) <= sum(presses(a) for a in plan), (goal, plan)
        checked += 1
    assert checked
