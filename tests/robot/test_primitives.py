"""Each motion primitive, on each part kind of a few library appliances, reaches the HAG state the
symbolic simulator gives for its action: read back from the joints, with no execution noise."""

from __future__ import annotations

from typing import Any, Iterator

import numpy as np
import pytest

pytest.importorskip("pybullet")

from mage_cli.hag.io import load_hag_dict  # noqa: E402
from mage_cli.library.variants import build_instance  # noqa: E402
from mage_cli.plan.action import Action  # noqa: E402
from mage_cli.robot.backend import PandaBackend  # noqa: E402
from mage_cli.robot.primitives import FailureKind  # noqa: E402
from mage_cli.robot.world import Placement  # noqa: E402
from mage_cli.sim.symbolic.search import shortest_plan  # noqa: E402

# (category, touch kind): the library appliance whose part of that kind the primitive operates
CASES = [("kettle", "press"), ("microwave", "rotate"), ("microwave", "hinge"), ("air_fryer", "pull"),
         ("deep_fryer", "switch"), ("waffle_maker", "switch"), ("toaster", "slide"), ("air_purifier", "hold"),
         ("ice_maker", "hinge"), ("waffle_maker", "hinge")]

_BACKENDS: dict[str, PandaBackend] = {}


@pytest.fixture(scope="module")
def backends() -> Iterator[dict[str, PandaBackend]]:
    """One Panda scene per category, made on first use and closed at the end of the module."""
    yield _BACKENDS
    for backend in _BACKENDS.values():
        backend.close()
    _BACKENDS.clear()


def backend_for(backends: dict[str, PandaBackend], category: str) -> PandaBackend:
    if category not in backends:
        backends[category] = PandaBackend(load_hag_dict(build_instance(category, 0), category), observe=False)
    backend = backends[category]
    backend.reset(backend.sim.to_dict(backend.sim.initial_state()))
    return backend


def actions_on(backend: PandaBackend, kind: str) -> list[Action]:
    """A valid action from the initial state on a part of this touch kind, then (for doors, lids and
    switches) the action taking it back."""
    sim, state = backend.sim, backend.state
    touches = backend.world.touches
    for action, after in sim.successors(state):
        part = backend._part(action.target) if action.name not in ("pick", "move", "place", "wait") else None
        if part is None or part.id not in touches:
            continue
        family = "hold" if action.name == "hold" else touches[part.id].kind
        if family != kind:
            continue
        if kind in ("hinge", "switch", "pull"):
            back = next((a for a, s in sim.successors(after) if a.target == action.target and s == state), None)
            return [action] + ([back] if back is not None else [])
        return [action]
    raise AssertionError(f"{backend.hag.id}: no valid {kind} action from the initial state")


@pytest.mark.parametrize(("category", "kind"), CASES, ids=[f"{c}-{k}" for c, k in CASES])
def test_primitive_reaches_the_simulators_state(backends: dict[str, PandaBackend], category: str, kind: str) -> None:
    backend = backend_for(backends, category)
    for action in actions_on(backend, kind):
        result = backend.execute(action)
        assert result.ok, f"{action}: {result.failure}: {result.detail}"
        assert result.state == result.expected
        assert result.registered, "the state changed without the joints registering an action"


def test_pick_move_place_and_wait_run_a_toaster(backends: dict[str, PandaBackend]) -> None:
    backend = backend_for(backends, "toaster")
    sim = backend.sim
    plan = shortest_plan(sim, backend.state, {"muffin": "toaster_slot", "status": "finished"})
    kinds = []
    for action in plan:
        result = backend.execute(action)
        assert result.ok, f"{action}: {result.failure}: {result.detail}"
        kinds.append(result.kind)
    assert {"object", "slide", "wait"} <= set(kinds)
    assert sim.satisfies(backend.state, {"muffin": "toaster_slot", "status": "finished"})
    lever = backend.world.bank.positions()["lever"]
    assert abs(lever) < 0.01, "the toaster's own lever release is driven back up by its joint motor"


def test_a_part_out_of_reach_is_refused_with_its_reason() -> None:
    hag = load_hag_dict(build_instance("kettle", 0), "kettle")
    far = Placement(np.array([0.0, -1.6, -0.6]), np.pi / 2, "front")
    backend = PandaBackend(hag, observe=False, placement=far)
    try:
        assert not any(r.ok for r in backend.world.reach.values())
        backend.reset({})
        before = dict(backend.sim.to_dict(backend.state))
        result = backend.execute(next(a for a, _ in backend.sim.successors(backend.state) if a.name == "press"))
        assert not result.ok and result.failure == FailureKind.OUT_OF_REACH.value
        assert "out of the arm's reach" in result.detail and result.state == before
    finally:
        backend.close()


def test_press_events_are_read_from_the_joint_not_the_command(backends: dict[str, PandaBackend]) -> None:
    backend = backend_for(backends, "kettle")
    action = next(a for a, _ in backend.sim.successors(backend.state) if a.name == "press")
    result = backend.execute(Action("press", (action.args[0], 3)))
    assert [r.split("(")[0] for r in result.registered] == ["press"] * 3
    record: dict[str, Any] = result.to_json(timings=False)
    assert "wall_seconds" not in record and record["primitive"] == "press"
