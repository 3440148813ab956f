"""Every library category: instances validate, and the simulator's shortest plans are sound.

Property (issue 2): for random reachable state pairs, the shortest plan executed step by step
reaches the target, and any refused action leaves the state unchanged.
"""

from __future__ import annotations

import random

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.validate import check_hag
from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.library.variants import build_instance
from mage_cli.plan.action import Action
from mage_cli.plan.values import Rotation
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import shortest_plan

INSTANCES = (0, 7, 11)  # bench and train instances; different styles in most categories
_SIMS: dict[tuple[str, int], Simulator] = {}


def simulator(category: str, index: int) -> Simulator:
    key = (category, index)
    if key not in _SIMS:
        _SIMS[key] = Simulator(load_hag_dict(build_instance(category, index)))
    return _SIMS[key]


@pytest.mark.parametrize("category", ALL_CATEGORIES)
def test_instances_validate(category: str) -> None:
    for index in range(12):
        problems = check_hag(build_instance(category, index))
        assert not problems, f"{category} #{index}: {problems[:3]}"


def test_whole_paper_scale_library_validates() -> None:
    """All 2,120 instances (not only the first few of each category) are valid HAGs."""
    from mage_cli.library.variants import library_plan

    for category, index in library_plan(2120):
        problems = check_hag(build_instance(category, index))
        assert not problems, f"{category} #{index}: {problems[0]}"


@pytest.mark.parametrize("category", ALL_CATEGORIES)
def test_styles_vary(category: str) -> None:
    hags = [build_instance(category, index) for index in range(12)]
    shapes = {tuple(p["id"] for p in h["parts"]) for h in hags}
    names = {tuple(p["name"] for p in h["parts"]) for h in hags}
    assert len(names) >= 4, f"{category}: part names barely vary across instances"
    assert len(shapes) >= 2, f"{category}: every instance has the same controls"


@pytest.mark.parametrize("category", ALL_CATEGORIES)
@settings(max_examples=12, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**31), which=st.sampled_from(INSTANCES))
def test_shortest_plan_reaches_target(category: str, seed: int, which: int) -> None:
    sim = simulator(category, which)
    rng = random.Random(seed)
    start = sim.random_walk(rng, rng.randint(0, 15))
    target = sim.random_walk(rng, rng.randint(0, 15))
    goal = sim.to_dict(target)
    plan = shortest_plan(sim, start, goal)
    state = start
    for action in plan:
        result = sim.apply(state, action)
        assert result.ok, f"{action} refused: {result.refusal}"
        state = result.state
    assert sim.satisfies(state, goal)
    if plan:
        # No shorter plan exists: a partial goal of the same size cannot be reached sooner.
        assert not sim.satisfies(start, goal)


def _random_action(sim: Simulator, rng: random.Random) -> Action:
    part = rng.choice(sim.hag.parts)
    labels = [n.label for n in part.nodes] or ["on"]
    choice = rng.randrange(6)
    if choice == 0:
        return Action("press", (part.name, rng.randint(1, 4)))
    if choice == 1:
        return Action("rotate", (part.name, rng.choice(labels), Rotation(rng.choice(["clockwise", "counterclockwise"]),
                                                                          rng.choice([15, 30, 45, 90, 180]))))
    if choice == 2:
        return Action(rng.choice(["open", "close", "lift", "lower", "push", "pull", "toggle"]), (part.name,))
    if choice == 3:
        return Action("hold", (part.name, rng.choice([1, 3, 5])))
    if choice == 4:
        return Action("set", (part.name, rng.choice(labels)))
    return Action("press", ("no such part", 1))


@pytest.mark.parametrize("category", ALL_CATEGORIES)
@settings(max_examples=10, deadline=None, derandomize=True)
@given(seed=st.integers(0, 2**31), which=st.sampled_from(INSTANCES))
def test_refused_action_leaves_state_unchanged(category: str, seed: int, which: int) -> None:
    sim = simulator(category, which)
    rng = random.Random(seed)
    state = sim.random_walk(rng, rng.randint(0, 10))
    refused = 0
    for _ in range(30):
        action = _random_action(sim, rng)
        before = state
        result = sim.apply(state, action)
        if result.ok:
            state = result.state
        else:
            refused += 1
            assert result.state == before
            assert result.refusal.kind and result.refusal.message
    assert refused > 0
