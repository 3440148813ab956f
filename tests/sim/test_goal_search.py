"""Planning extended goals: shortest plans over (state x goal monitor), checked against brute-force
breadth-first search over every action with an independent reading of the ordering semantics, and the
worked cases of docs/hag-format.md (the soup inside before the start, the power set before the start)."""

from __future__ import annotations

from collections import deque
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mage_cli.errors import SearchLimitError
from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.plan.action import Action
from mage_cli.plan.goal import Goal, matches, parse_goal
from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.sim.symbolic.goal_search import plan_for_goal
from mage_cli.sim.symbolic.numeric_search import presses
from mage_cli.sim.symbolic.search import shortest_plan
from sim_testkit import press_key

ROOT = Path(__file__).parent.parent.parent
MICROWAVE_V1 = ROOT / "examples" / "hag" / "microwave.yaml"
MICROWAVE_V2 = ROOT / "examples" / "hag_v2" / "keypad_microwave.yaml"


# ----- an independent reading of the semantics, for the brute force
def _holds(sim: Simulator, conds: dict[str, Any], state: State) -> bool:
    return all(matches(state[sim.index[c]], s) for c, s in conds.items())


def _flags(sim: Simulator, goal: Goal, flags: tuple, state: State) -> tuple:
    """Per alternative, per constraint: None until B first holds, then whether A held there."""
    out = []
    for alt, alt_flags in zip(goal.alternatives, flags):
        out.append(tuple(f if f is not None else (_holds(sim, o.holds, state) if _holds(sim, o.before, state) else None)
                         for o, f in zip(alt.order, alt_flags)))
    return tuple(out)


def _met(sim: Simulator, goal: Goal, flags: tuple, state: State) -> bool:
    return any(all(f is True for f in fl) and _holds(sim, alt.conditions, state)
               for alt, fl in zip(goal.alternatives, flags))


def _singles(sim: Simulator, state: State, action: Action) -> list[State]:
    """The states one action passes through (each press of press(key, N))."""
    if action.name != "press":
        return [sim.apply(state, action).state]
    out = []
    for _ in range(int(action.args[1])):
        state = sim.apply(state, Action("press", (action.args[0], 1))).state
        out.append(state)
    return out


def brute_force(sim: Simulator, goal: Goal, actions_of, cost_of) -> int | None:
    """Cheapest cost (all costs 1 per unit: BFS over unit steps) of a trajectory meeting `goal`."""
    start = sim.initial_state()
    first = _flags(sim, goal, tuple((None,) * len(a.order) for a in goal.alternatives), start)
    seen = {(start, first): 0}
    queue = deque([(start, first)])
    best = None
    while queue:
        state, flags = queue.popleft()
        cost = seen[(state, flags)]
        if best is not None and cost >= best:
            continue
        if _met(sim, goal, flags, state):
            best = cost
            continue
        for action in actions_of(state):
            result = sim.apply(state, action)
            if not result.ok:
                continue
            nxt_flags = flags
            for here in _singles(sim, state, action):
                nxt_flags = _flags(sim, goal, nxt_flags, here)
            node = (result.state, nxt_flags)
            if node not in seen:
                seen[node] = cost + cost_of(action)
                queue.append(node)
    return best


# ----- v1: lines, on the library's microwave
def _clause(sim: Simulator, draw: st.DrawFn) -> tuple[str, Any]:
    comp = draw(st.sampled_from(sim.components))
    return comp, draw(st.sampled_from(sim.domain(comp)))


@st.composite
def v1_goals(draw: st.DrawFn, sim: Simulator) -> Goal:
    """A goal with one or two alternatives, each with end conditions and up to two orderings."""
    alternatives = []
    for _ in range(draw(st.integers(1, 2))):
        conds = dict(_clause(sim, draw) for _ in range(draw(st.integers(0, 2))))
        order = []
        for _ in range(draw(st.integers(0 if conds else 1, 2))):
            a, b = _clause(sim, draw), _clause(sim, draw)
            order.append({"holds": dict([a]), "before": dict([b])})
        alternatives.append({"all": conds, "order": order})
    return Goal.from_json({"$goal": 2, "any_of": alternatives})


_V1 = Simulator(load_hag(MICROWAVE_V1))


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(v1_goals(_V1))
def test_v1_plans_are_shortest_against_brute_force(goal: Goal) -> None:
    sim = _V1
    expected = brute_force(sim, goal, lambda s: list(sim.candidate_actions(s)), lambda a: 1)
    if expected is None:
        with pytest.raises(SearchLimitError):
            plan_for_goal(sim, sim.initial_state(), goal, max_expansions=20_000)
        return
    plan = plan_for_goal(sim, sim.initial_state(), goal)
    path = sim.trajectory(sim.initial_state(), plan)
    assert path.ok and goal.met_by(sim, path)
    assert len(plan) == expected, plan


# ----- v2: presses, on small random panels
_key = press_key


@st.composite
def v2_panels(draw: st.DrawFn) -> tuple[dict[str, Any], dict[str, Any]]:
    """A panel with a numeric x (+/- keys), a start key guarded on x, a stop key; a goal with an
    ordering on the start (the setting must be there when it starts) and maybe alternatives."""
    count = draw(st.integers(3, 10))
    at_end = draw(st.sampled_from(["clamp", "wrap"]))
    var = {"id": "x", "name": "x", "type": "number", "min": 0, "max": count - 1, "at_end": at_end,
           "initial": draw(st.integers(0, count - 1))}
    parts = [_key("up", {"inc": {"x": draw(st.integers(1, 2))}}), _key("down", {"dec": "x"}),
             _key("go", {"set": {"status": "running"}}, {"x": {"ge": draw(st.integers(0, count - 1))}}),
             _key("stop", {"set": {"status": "idle"}})]
    if draw(st.booleans()):  # changing x stops a running program, so order matters
        parts[0]["states"]["edges"][0]["effects"]["set"] = {"status": "idle"}
    target = draw(st.integers(0, count - 1))
    later = draw(st.integers(0, count - 1))
    alt: dict[str, Any] = {"all": {}, "order": [{"holds": {"x": target}, "before": {"status": "running"}}]}
    if draw(st.booleans()):
        alt["all"]["x"] = {"ge": later} if draw(st.booleans()) else later
    goal: dict[str, Any] = {"$goal": 2, "any_of": [alt]}
    if draw(st.booleans()):
        goal["any_of"].append({"all": {"x": [draw(st.integers(0, count - 1)), draw(st.integers(0, count - 1))],
                                       "status": "running"}})
    hag = {"schema_version": 2, "id": "random_panel", "category": "oven", "split": "train",
           "document": {"id": "m", "brand": "T", "model": "T", "language": "en", "source": "test", "page_count": 1},
           "pages": [{"number": 1, "type": "cover"}], "parts": parts,
           "variables": [{"id": "status", "name": "status", "type": "enum", "values": ["idle", "running"]}, var]}
    return hag, goal


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(v2_panels())
def test_v2_plans_are_shortest_in_presses_against_brute_force(panel: tuple[dict[str, Any], dict[str, Any]]) -> None:
    data, raw = panel
    sim = Simulator(load_hag_dict(data))
    goal = Goal.from_json(raw)
    singles = [Action("press", (p.name, 1)) for p in sim.hag.parts]
    expected = brute_force(sim, goal, lambda s: singles, lambda a: 1)
    if expected is None:
        with pytest.raises(SearchLimitError):
            plan_for_goal(sim, sim.initial_state(), goal)
        return
    plan = plan_for_goal(sim, sim.initial_state(), goal)
    path = sim.trajectory(sim.initial_state(), plan)
    assert path.ok and goal.met_by(sim, path)
    assert sum(presses(a) for a in plan) == expected, plan


# ----- plain goals and alternatives
def test_plain_goals_plan_exactly_as_shortest_plan() -> None:
    for path, goal in ((MICROWAVE_V1, {"door": "closed", "status": "running"}),
                       (MICROWAVE_V2, {"status": "running", "power": 7, "cook_time": {"eq": 90}})):
        sim = Simulator(load_hag(path))
        start = sim.initial_state()
        assert plan_for_goal(sim, start, goal) == shortest_plan(sim, start, goal)
        assert plan_for_goal(sim, start, Goal.of(goal)) == shortest_plan(sim, start, goal)


def test_alternatives_take_the_shortest() -> None:
    sim = Simulator(load_hag(MICROWAVE_V1))
    start = sim.initial_state()
    long, short = {"soup": "turntable", "door": "closed"}, {"door": "open"}
    goal = parse_goal(sim, ["soup=turntable; door=closed || door=open"])
    plan = plan_for_goal(sim, start, goal)
    assert len(plan) == min(len(shortest_plan(sim, start, long)), len(shortest_plan(sim, start, short))) == 1
    assert [str(a) for a in plan] == ["open(microwave door)"]


def test_value_list_and_free_component() -> None:
    sim = Simulator(load_hag(MICROWAVE_V1))
    goal = parse_goal(sim, ["power knob=med|high", "door=*"])
    plan = plan_for_goal(sim, sim.initial_state(), goal)
    end = sim.trajectory(sim.initial_state(), plan).end
    assert end[sim.index["power_knob"]] in ("med", "high")
    assert len(plan) == min(len(shortest_plan(sim, sim.initial_state(), {"power_knob": v})) for v in ("med", "high"))


# ----- the worked cases
def test_soup_inside_before_the_start() -> None:
    sim = Simulator(load_hag(MICROWAVE_V2))
    start = sim.initial_state()
    goal = parse_goal(sim, ["soup=turntable before status=running"])
    plan = plan_for_goal(sim, start, goal)
    assert [str(a) for a in plan] == ["pick(bowl of soup)", "open(door)", "move(bowl of soup, counter, turntable)",
                                      "place(bowl of soup, turntable)", "close(door)", "press(start/+30 sec, 1)"]
    path = sim.trajectory(start, plan)
    assert goal.met_by(sim, path)
    # starting first and loading after is not the same goal: the first running state had no soup
    late = sim.trajectory(start, ["press(start/+30 sec, 1)", "pick(bowl of soup)", "open(door)",
                                  "move(bowl of soup, counter, turntable)", "place(bowl of soup, turntable)",
                                  "close(door)", "press(start/+30 sec, 1)"])
    assert late.ok and not goal.met_by(sim, late)


def test_power_set_before_the_start_not_after_it_finishes() -> None:
    sim = Simulator(load_hag(MICROWAVE_V2))
    start = sim.initial_state()
    goal = parse_goal(sim, ["power=7 before status=running", "status=finished"])
    plan = plan_for_goal(sim, start, goal)
    assert [str(a) for a in plan] == ["press(power level, 3)", "press(start/+30 sec, 1)", "wait(30s)"]
    # the end state alone cannot tell: setting the power once the program has finished also ends at power 7
    after = sim.trajectory(start, ["press(start/+30 sec, 1)", "wait(30s)", "press(power level, 3)"])
    assert after.ok and after.end[sim.index["power"]] == 7 and after.end[sim.index["status"]] == "finished"
    assert not goal.met_by(sim, after)
    assert "held first without" in goal.explain(sim, after)


def test_cook_time_before_the_start_needs_the_keypad() -> None:
    """+30 sec presses after the start reach 1:30 in 3 presses, but the first running state had 0:30;
    the time must be typed before the start."""
    sim = Simulator(load_hag(MICROWAVE_V2))
    start = sim.initial_state()
    plain = shortest_plan(sim, start, {"status": "running", "cook_time": {"eq": 90}})
    assert [str(a) for a in plain] == ["press(start/+30 sec, 3)"]
    goal = parse_goal(sim, ["cook time=1min30s before status=running"])
    plan = plan_for_goal(sim, start, goal)
    assert [str(a) for a in plan] == ["press(time cook, 1)", "press(digit 1, 1)", "press(digit 3, 1)",
                                      "press(digit 0, 1)", "press(start/+30 sec, 1)"]
    assert not goal.met_by(sim, sim.trajectory(start, plain))


def test_an_impossible_order_finds_no_plan() -> None:
    """Start needs the door closed (and an open door pauses cooking), so the door is never open when
    cooking starts."""
    sim = Simulator(load_hag(MICROWAVE_V2))
    goal = parse_goal(sim, ["door=open before status=running"])  # the door must be closed to start
    with pytest.raises(SearchLimitError):
        plan_for_goal(sim, sim.initial_state(), goal, max_expansions=5_000)
