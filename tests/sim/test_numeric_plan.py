"""The v2 planner: shortest in presses, checked against brute-force breadth-first search on small random
panels (range, step, wrap or clamp, +/- keys of several steps, an add key, a keypad, a clear key, a guard,
and a second variable with keys that move or reset both at once)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.numeric_search import presses
from mage_cli.sim.symbolic.search import shortest_plan
from sim_testkit import PROV, assert_shortest_in_presses, fewest_single_presses, press_key

MICROWAVE = Path(__file__).parent.parent.parent / "examples" / "hag_v2" / "keypad_microwave.yaml"


_key = press_key


@st.composite
def panels(draw: st.DrawFn) -> tuple[dict[str, Any], dict[str, Any]]:
    """A random one-variable panel and a goal on it."""
    step = draw(st.sampled_from([1, 2, 5]))
    low = draw(st.integers(0, 3)) * step
    count = draw(st.integers(2, 14))  # values in the range
    high = low + (count - 1) * step
    at_end = draw(st.sampled_from(["clamp", "wrap"]))
    keypad = draw(st.booleans()) and low == 0 and step == 1
    start = draw(st.integers(0, count - 1)) * step + low
    var: dict[str, Any] = {"id": "x", "name": "x", "type": "number", "min": low, "max": high, "step": step,
                           "at_end": at_end, "initial": start}
    parts = [_key("up", {"inc": {"x": draw(st.integers(1, 3))}})]
    if draw(st.booleans()):
        parts.append(_key("down", {"dec": {"x": draw(st.integers(1, 3))}}))
    if draw(st.booleans()):
        parts.append(_key("jump", {"add": {"x": draw(st.sampled_from([-4, -3, 3, 4, 6])) * step}}))
    if draw(st.booleans()):
        parts.append(_key("reset", {"clear": ["x"]}))
    if keypad:
        var.update(entry="number", max_digits=2)
        for digit in draw(st.sets(st.sampled_from("0123"), min_size=1, max_size=3)):
            parts.append(_key(f"key_{digit}", {"append": {"x": digit}}))
    second = draw(st.booleans())
    if second:  # a second variable with its own key, and maybe a key that resets both (the two then interact)
        parts.append(_key("y_up", {"inc": "y"}))
        if draw(st.booleans()):
            parts.append(_key("y_down", {"dec": {"y": 2}}))
        if draw(st.booleans()):
            parts.append(_key("reset_all", {"clear": ["x", "y"]}))
        if draw(st.booleans()):
            parts.append(_key("both_up", {"inc": {"x": 1, "y": 1}}))
    guarded = draw(st.booleans())
    threshold = draw(st.integers(0, count - 1)) * step + low
    if guarded:
        parts.append(_key("go", {"set": {"status": "running"}}, {"x": {"ge": threshold}}))
    target = draw(st.integers(0, count - 1)) * step + low
    kind = draw(st.sampled_from(["value", "range"]))
    goal: dict[str, Any] = {"x": target if kind == "value" else {"ge": min(target, threshold),
                                                                 "le": max(target, threshold)}}
    if guarded and draw(st.booleans()):
        goal["status"] = "running"
    variables = [{"id": "status", "name": "status", "type": "enum", "values": ["idle", "running"]}, var]
    if second:
        size = draw(st.integers(2, 9))
        variables.append({"id": "y", "name": "y", "type": "number", "min": 0, "max": size - 1,
                          "at_end": draw(st.sampled_from(["clamp", "wrap"])), "initial": draw(st.integers(0, size - 1))})
        if draw(st.booleans()):
            goal["y"] = draw(st.integers(0, size - 1))
    hag = {"schema_version": 2, "id": "random_panel", "category": "oven", "split": "train",
           "document": {"id": "m", "brand": "T", "model": "T", "language": "en", "source": "test", "page_count": 1},
           "pages": [{"number": 1, "type": "cover"}], "parts": parts, "variables": variables}
    return hag, goal


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(panels())
def test_plan_is_shortest_in_presses(panel: tuple[dict[str, Any], dict[str, Any]]) -> None:
    data, goal = panel
    sim = Simulator(load_hag_dict(data))
    expected = fewest_single_presses(sim, goal)
    assert_shortest_in_presses(sim, goal, expected)


def test_press_n_is_one_line() -> None:
    """Twenty presses of + come out as one `press(+, 20)` line, not twenty."""
    hag = {"schema_version": 2, "id": "stepper", "category": "oven", "split": "train",
           "document": {"id": "m", "brand": "T", "model": "T", "language": "en", "source": "test", "page_count": 1},
           "pages": [{"number": 1, "type": "cover"}],
           "parts": [_key("plus", {"inc": "t"}), _key("minus", {"dec": "t"})],
           "variables": [{"id": "t", "name": "delay", "type": "duration", "min": "0s", "max": "13h",
                          "step": "10min", "at_end": "wrap"}]}
    sim = Simulator(load_hag_dict(hag))
    assert shortest_plan(sim, sim.initial_state(), {"t": 200 * 60}) == [Action("press", ("plus", 20))]
    # 12 h 50 min is one step below the start going down, round the ring
    assert shortest_plan(sim, sim.initial_state(), {"t": 770 * 60}) == [Action("press", ("minus", 2))]


def test_microwave_numeric_goals() -> None:
    sim = Simulator(load_hag(MICROWAVE))
    goal = dict(sim.resolve_condition(g) for g in ("status=running", "cook time=1min30s", "power=7"))
    plan = shortest_plan(sim, sim.initial_state(), goal)
    assert [str(a) for a in plan] == ["press(power level, 3)", "press(start/+30 sec, 3)"]
    goal = dict(sim.resolve_condition(g) for g in ("status=running", "cook time=2min45s"))
    plan = shortest_plan(sim, sim.initial_state(), goal)
    assert [str(a) for a in plan] == ["press(time cook, 1)", "press(digit 2, 1)", "press(digit 4, 1)",
                                      "press(digit 5, 1)", "press(start/+30 sec, 1)"]
    goal = dict(sim.resolve_condition(g) for g in ("clock=8:00", "entry field=none"))
    plan = shortest_plan(sim, sim.initial_state(), goal)
    assert sum(presses(a) for a in plan) == 5  # clock, 8, 0, 0, clock


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(panels(), st.sampled_from(["reset_all", "both_up"]), st.integers(0, 3))
def test_shared_keys_keep_plans_shortest(panel: tuple[dict[str, Any], dict[str, Any]], shared: str, target: int) -> None:
    """A key that resets or moves two goal variables at once (Stop/Clear) merges their clauses; the merged
    bound (each press charged to one clause, a door closed before Start to none) must stay a lower bound:
    plans stay shortest in presses."""
    data, goal = panel
    if not any(v["id"] == "y" for v in data["variables"]):
        data["variables"].append({"id": "y", "name": "y", "type": "number", "min": 0, "max": 5, "initial": 2})
        data["parts"].append(_key("y_up", {"inc": "y"}))
    if not any(p["id"] == shared for p in data["parts"]):
        effects = {"clear": ["x", "y"]} if shared == "reset_all" else {"inc": {"x": 1, "y": 1}}
        data["parts"].append(_key(shared, effects))
    goal = {**goal, "y": min(target, 5)}
    go = next((p for p in data["parts"] if p["id"] == "go"), None)
    if go is not None and target % 2:  # Start also waits for a door (a guard outside the goal) to be closed
        go["states"]["edges"][0].setdefault("requires", {})["door"] = "closed"
        data["parts"].append({"id": "door", "name": "door", "kind": "door", "provenance": PROV,
                              "states": {"type": "binary", "initial": "open",
                                         "nodes": [{"id": "closed", "label": "closed"}, {"id": "open", "label": "open"}],
                                         "edges": [{"from": "closed", "to": "open", "action": "open"},
                                                   {"from": "open", "to": "closed", "action": "close"}]}})
    sim = Simulator(load_hag_dict(data))
    expected = fewest_single_presses(sim, goal)
    assert_shortest_in_presses(sim, goal, expected)
