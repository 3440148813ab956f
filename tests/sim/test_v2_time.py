"""HAG v2 programs and time: computed durations, a clock in the state, stages, delayed start, keep-warm,
infinite runs, timers, and the v2 planner's waits (shortest in presses, checked by brute force)."""

from __future__ import annotations

import copy
import heapq
import itertools
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mage_cli.errors import HagError, SearchLimitError
from mage_cli.fileio import read_yaml_with_lines
from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.numeric_search import presses
from mage_cli.sim.symbolic.search import shortest_plan

FIXTURES = Path(__file__).parent.parent / "fixtures"
TIME = FIXTURES / "v2_time.yaml"
OVEN = FIXTURES / "tiny_oven.yaml"


def fixture() -> dict[str, Any]:
    data, _ = read_yaml_with_lines(TIME)
    return data


def sim_of(data: dict[str, Any]) -> Simulator:
    return Simulator(load_hag_dict(data))


def run(sim: Simulator, *actions: str, state: tuple | None = None) -> tuple:
    path = sim.trajectory(sim.initial_state() if state is None else state, actions)
    assert path.ok, path.refusal
    return path.end


def get(sim: Simulator, state: tuple, comp: str) -> Any:
    return state[sim.index[comp]]


# ----- computed durations
def test_sum_of_hour_and_minute_fields() -> None:
    sim = Simulator(load_hag(TIME))
    state = sim.from_dict({"hours": 3600, "minutes": 1200})
    assert sim.program_duration(state) == 20 * 60 + 3600 + 1200  # soak (white: 20 min) + cook (1 h 20 min)


def test_table_by_one_key_and_by_two_keys() -> None:
    data = fixture()
    sim = sim_of(data)
    assert sim.program_duration(sim.from_dict({"menu": "quick", "minutes": 0})) == 5 * 60
    data["logic"]["program"]["stages"][1]["duration"] = {
        "table": {"by": ["menu", "size"], "values": {"white": {"small": "40min", "large": "1h"},
                                                     "quick": {"small": "20min", "large": "30min"}}}}
    sim = sim_of(data)
    assert sim.program_duration(sim.from_dict({"menu": "white", "size": "large"})) == 20 * 60 + 3600
    assert sim.program_duration(sim.from_dict({"menu": "quick", "size": "small"})) == 5 * 60 + 20 * 60


def test_table_default_covers_unlisted_values() -> None:
    data = fixture()
    data["logic"]["program"]["stages"][0]["duration"] = {"table": {"by": "menu", "values": {"quick": "5min"},
                                                                   "default": "15min"}}
    sim = sim_of(data)
    assert sim.program_duration(sim.from_dict({"menu": "white", "minutes": 0})) == 15 * 60


def test_one_stage_program_with_a_plain_duration() -> None:
    data = fixture()
    program = data["logic"]["program"]
    for key in ("stages", "stage"):
        program.pop(key)
    program["duration"] = "45min"
    sim = sim_of(data)
    assert sim.hag.program.duration == {"value": "45min"}
    running = run(sim, "press(start, 1)")
    assert sim.time_left(running) == 45 * 60 and sim.program_duration(running) == 45 * 60
    assert get(sim, run(sim, "wait(45min)", state=running), "status") == "keep_warm"


def test_duration_by_weight() -> None:
    data = fixture()
    data["variables"].append({"id": "weight", "name": "weight", "type": "number", "min": 100, "max": 2000,
                              "step": 100, "unit": "g", "initial": 500})
    data["logic"]["program"]["stages"][1]["duration"] = {"sum": [
        {"value": "5min"}, {"per": {"variable": "weight", "each": "100 g", "takes": "2min"}}]}
    sim = sim_of(data)
    assert sim.program_duration(sim.from_dict({"weight": 500})) == 20 * 60 + 5 * 60 + 10 * 60
    assert sim.program_duration(sim.from_dict({"weight": 1500})) == 20 * 60 + 5 * 60 + 30 * 60


# ----- the clock: partial waits, stages, remaining time
def test_partial_wait_leaves_the_program_running_with_less_left() -> None:
    sim = Simulator(load_hag(TIME))
    running = run(sim, "press(start, 1)")
    assert get(sim, running, "status") == "running" and get(sim, running, "stage") == "soak"
    assert sim.time_left(running) == 20 * 60 and get(sim, running, "time_left") == 20 * 60
    later = run(sim, "wait(7min)", state=running)
    assert get(sim, later, "status") == "running" and sim.time_left(later) == 13 * 60
    assert get(sim, later, "time_left") == 13 * 60  # the countdown a display shows
    # two partial waits are one wait of their sum
    assert run(sim, "wait(3min)", "wait(4min)", state=running) == later


def test_stages_advance_in_order() -> None:
    sim = Simulator(load_hag(TIME))
    running = run(sim, "press(start, 1)")
    cooking = run(sim, "wait(20min)", state=running)
    assert get(sim, cooking, "stage") == "cook" and sim.time_left(cooking) == 30 * 60
    assert run(sim, "wait(25min)", state=running) == run(sim, "wait(5min)", state=cooking)


def test_keep_warm_after_finishing_then_off() -> None:
    sim = Simulator(load_hag(TIME))
    running = run(sim, "press(start, 1)")
    warm = run(sim, "wait(50min)", state=running)
    assert get(sim, warm, "status") == "keep_warm" and get(sim, warm, "stage") == "none"
    assert sim.time_left(warm) == 12 * 3600
    off = run(sim, "wait(12h)", state=warm)
    assert get(sim, off, "status") == "idle" and sim.time_left(off) is None
    # one long wait processes every event in time order: soak, cook, keep-warm, off
    assert run(sim, "wait(13h)", state=running) == off


def test_pause_freezes_and_resume_continues() -> None:
    sim = Simulator(load_hag(TIME))
    part_done = run(sim, "press(start, 1)", "wait(30min)")  # 10 min into cooking
    paused = run(sim, "open(lid)", state=part_done)
    assert get(sim, paused, "status") == "paused"
    assert run(sim, "wait(1h)", state=paused) == paused  # nothing counts while paused
    resumed = run(sim, "close(lid)", "press(start, 1)", state=paused)
    assert get(sim, resumed, "status") == "running" and get(sim, resumed, "stage") == "cook"
    assert sim.time_left(resumed) == 20 * 60


def test_stop_resets_the_clock() -> None:
    sim = Simulator(load_hag(TIME))
    stopped = run(sim, "press(start, 1)", "wait(30min)", "press(start, 1)")
    assert get(sim, stopped, "status") == "idle" and get(sim, stopped, "program:elapsed") == 0
    assert get(sim, stopped, "stage") == "none"
    restarted = run(sim, "press(start, 1)", state=stopped)
    assert get(sim, restarted, "stage") == "soak" and sim.time_left(restarted) == 20 * 60


def test_delayed_start_counts_down_first() -> None:
    sim = Simulator(load_hag(TIME))
    delayed = run(sim, "press(plus, 2)", "press(start, 1)")
    assert get(sim, delayed, "status") == "delayed" and sim.time_left(delayed) == 2 * 3600
    almost = run(sim, "wait(1h59min)", state=delayed)
    assert get(sim, almost, "status") == "delayed" and get(sim, almost, "time_left") == 60
    started = run(sim, "wait(2h)", state=delayed)
    assert get(sim, started, "status") == "running" and get(sim, started, "stage") == "soak"
    assert sim.time_left(started) == 20 * 60


def test_delay_until_end_counts_the_program_in() -> None:
    data = fixture()
    data["logic"]["program"]["delay"]["until"] = "end"
    sim = sim_of(data)
    delayed = run(sim, "press(plus, 2)", "press(start, 1)")  # bread ready in 2 h; the program takes 50 min
    assert get(sim, delayed, "status") == "delayed" and sim.time_left(delayed) == 70 * 60
    done = run(sim, "wait(2h)", state=delayed)
    assert get(sim, done, "status") == "keep_warm"


def test_infinite_run_stays_on() -> None:
    data = fixture()
    program = data["logic"]["program"]
    for key in ("stages", "stage", "keep_warm", "remaining"):
        program.pop(key)
    program["duration"] = {"infinite": True}
    sim = sim_of(data)
    on = run(sim, "press(start, 1)")
    assert run(sim, "wait(100h)", state=on) == on and sim.time_left(on) is None
    assert not any(a.name == "wait" for a in sim.candidate_actions(on))
    assert sim.program_duration(on) is None


# ----- timers
def test_idle_timeout_moves_on_and_confirms() -> None:
    sim = Simulator(load_hag(TIME))
    editing = run(sim, "press(timer key, 1)")
    assert get(sim, editing, "mode") == "set_hour" and get(sim, editing, "timer:hour_moves_on") == 0
    assert get(sim, run(sim, "wait(4s)", state=editing), "mode") == "set_hour"
    minutes = run(sim, "wait(5s)", state=editing)  # the minutes flash after 5 s without a key
    assert get(sim, minutes, "mode") == "set_minute"
    # both timeouts inside one wait, in time order: minutes at 5 s, confirmed at 10 s
    assert get(sim, run(sim, "wait(9s)", state=editing), "mode") == "set_minute"
    assert get(sim, run(sim, "wait(10s)", state=editing), "mode") == "normal"


def test_a_key_press_restarts_idle_timers() -> None:
    sim = Simulator(load_hag(TIME))
    state = run(sim, "press(timer key, 1)", "wait(4s)", "press(plus, 1)", "wait(4s)")
    assert get(sim, state, "mode") == "set_hour" and get(sim, state, "hours") == 3600
    assert get(sim, run(sim, "wait(1s)", state=state), "mode") == "set_minute"


def test_restart_none_counts_from_when_the_condition_became_true() -> None:
    data = fixture()
    data["logic"]["timers"][0]["restart"] = "none"
    sim = sim_of(data)
    state = run(sim, "press(timer key, 1)", "wait(4s)", "press(plus, 1)", "wait(1s)")
    assert get(sim, state, "mode") == "set_minute"


def test_restart_by_named_parts_only() -> None:
    data = fixture()
    data["logic"]["timers"][0]["restart"] = {"parts": ["timer_key"]}
    sim = sim_of(data)
    assert get(sim, run(sim, "press(timer key, 1)", "wait(4s)", "press(plus, 1)", "wait(1s)"), "mode") == "set_minute"


def test_timed_shutdown_with_an_off_timer() -> None:
    data = fixture()
    program = data["logic"]["program"]
    for key in ("stages", "stage", "keep_warm", "remaining", "delay"):
        program.pop(key)
    program["duration"] = {"infinite": True}
    data["logic"]["timers"].append({"id": "off_timer", "when": {"status": "running", "delay": {"ge": "1h"}},
                                    "after": {"variable": "delay"}, "restart": "none",
                                    "effects": {"set": {"status": "idle", "delay": "0h"}}})
    sim = sim_of(data)
    on = run(sim, "press(plus, 3)", "press(start, 1)")
    assert get(sim, run(sim, "wait(2h59min)", state=on), "status") == "running"
    off = run(sim, "wait(3h)", state=on)
    assert get(sim, off, "status") == "idle" and get(sim, off, "delay") == 0


def test_timers_without_a_program() -> None:
    data = fixture()
    del data["logic"]["program"]
    sim = sim_of(data)
    assert "program:elapsed" not in sim.components and sim.time_left(sim.initial_state()) is None
    assert get(sim, run(sim, "press(timer key, 1)", "wait(10s)"), "mode") == "normal"
    goal = {"mode": "normal", "hours": 7200, "minutes": 0}
    plan = shortest_plan(sim, sim.initial_state(), goal)
    assert sim.satisfies(sim.trajectory(sim.initial_state(), plan).end, goal)
    # timer key, plus x2, (wait 5 s or timer key), plus x3 (30 -> 0 min round the ring), (wait or timer key)
    assert sum(presses(a) for a in plan) == brute_force_presses(sim, goal) == 8


# ----- planning with waits
def test_wait_candidates_are_the_next_events() -> None:
    sim = Simulator(load_hag(TIME))
    running = run(sim, "press(start, 1)")
    waits = [a.args[0] for a in sim.candidate_actions(running) if a.name == "wait"]
    assert waits == [20 * 60, 50 * 60, 50 * 60 + 12 * 3600]  # soak ends, done (keep-warm), off


def test_plan_waits_until_the_rice_is_done() -> None:
    sim = Simulator(load_hag(TIME))
    plan = shortest_plan(sim, sim.initial_state(), {"status": "keep_warm"})
    assert [str(a) for a in plan] == ["press(start, 1)", "wait(50min)"]


def test_plan_sets_the_delay_then_lets_it_start() -> None:
    sim = Simulator(load_hag(TIME))
    goal = {"delay": 2 * 3600, "status": "running"}
    plan = shortest_plan(sim, sim.initial_state(), goal)
    assert [str(a) for a in plan] == ["press(plus, 2)", "press(start, 1)", "wait(2h)"]


def brute_force_presses(sim: Simulator, goal: dict[str, Any], limit: int = 9) -> int | None:
    """Uniform-cost search in presses over every candidate action (single presses and the event waits)."""
    start = sim.initial_state()
    counter = itertools.count()
    best, heap = {start: 0}, [(0, next(counter), start)]
    while heap:
        cost, _, state = heapq.heappop(heap)
        if cost > best.get(state, cost):
            continue
        if sim.satisfies(state, goal):
            return cost
        if cost >= limit:
            continue
        for action in sim.candidate_actions(state):
            result = sim.apply(state, action)
            if result.ok and result.state != state:
                total = cost + presses(action)
                if total < best.get(result.state, total + 1):
                    best[result.state] = total
                    heapq.heappush(heap, (total, next(counter), result.state))
    return None


@pytest.mark.parametrize("goal", [
    {"status": "keep_warm"},
    {"stage": "cook"},
    {"status": "running", "delay": 3600},
    {"mode": "set_minute", "hours": 3600},
    {"mode": "normal", "minutes": 2400, "status": "running"},
    {"status": "idle", "menu": "quick", "program:elapsed": 0, "delay": 3600, "hours": 7200},
])
def test_plans_are_shortest_in_presses(goal: dict[str, Any]) -> None:
    sim = Simulator(load_hag(TIME))
    plan = shortest_plan(sim, sim.initial_state(), goal)
    end = sim.trajectory(sim.initial_state(), plan)
    assert end.ok and sim.satisfies(end.end, goal)
    assert sum(presses(a) for a in plan) == brute_force_presses(sim, goal)


def test_events_in_one_wait_run_in_time_order() -> None:
    data = fixture()
    # 10 min into the soak a timer switches the menu to quick, whose soak (5 min) is then already over
    data["logic"]["timers"].append({"id": "switch", "when": {"status": "running", "menu": "white"},
                                    "after": "10min", "restart": "none", "effects": {"set": {"menu": "quick"}}})
    sim = sim_of(data)
    running = run(sim, "press(start, 1)")
    later = run(sim, "wait(30min)", state=running)
    assert get(sim, later, "menu") == "quick" and get(sim, later, "stage") == "cook"
    assert sim.time_left(later) == 10 * 60  # the cook stage started at 10 min, not at 20
    assert run(sim, "wait(10min)", "wait(20min)", state=running) == later


@st.composite
def cookers(draw: st.DrawFn) -> tuple[dict[str, Any], dict[str, Any]]:
    """The fixture with random stage lengths, an optional delay and keep-warm, and a random goal."""
    data = fixture()
    program = data["logic"]["program"]
    white, quick = draw(st.integers(1, 4)), draw(st.integers(1, 4))
    program["stages"][0]["duration"] = {"table": {"by": "menu", "values": {"white": f"{white}min",
                                                                          "quick": f"{quick}min"}}}
    warm = draw(st.booleans())
    if not warm:
        program.pop("keep_warm")
    if draw(st.booleans()):
        program["delay"]["until"] = "end"
    # reachable goals only (an unreachable one is a search to exhaustion on both sides: slow, and not
    # what this test is about)
    goal: dict[str, Any] = {}
    goal["status"] = draw(st.sampled_from(["running", "delayed", "keep_warm" if warm else "finished", "idle"]))
    if goal["status"] == "running" and draw(st.booleans()):
        goal["stage"] = draw(st.sampled_from(["soak", "cook"]))
    if draw(st.booleans()):
        goal["menu"] = draw(st.sampled_from(["white", "quick"]))
    if goal["status"] == "delayed" or draw(st.booleans()):
        goal["delay"] = draw(st.sampled_from([3600, 7200] if goal["status"] == "delayed" else [0, 3600, 7200]))
    return data, goal


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cookers())
def test_plans_with_waits_are_shortest_against_brute_force(case: tuple[dict[str, Any], dict[str, Any]]) -> None:
    data, goal = case
    sim = sim_of(data)
    expected = brute_force_presses(sim, goal, limit=8)
    try:
        plan = shortest_plan(sim, sim.initial_state(), goal, max_expansions=5_000)
    except SearchLimitError:
        assert expected is None
        return
    end = sim.trajectory(sim.initial_state(), plan)
    assert end.ok and sim.satisfies(end.end, goal)
    cost = sum(presses(a) for a in plan)
    assert expected is None and cost > 8 or cost == expected


# ----- v1 is unchanged
def test_v1_wait_semantics_unchanged() -> None:
    sim = Simulator(load_hag(OVEN))
    assert not any(c.startswith(("program:", "timer:")) for c in sim.components)
    assert sim.time_left(sim.initial_state()) is None


def test_v1_schema_refuses_v2_program_constructs() -> None:
    data, _ = read_yaml_with_lines(OVEN)
    data = copy.deepcopy(data)
    data.setdefault("logic", {})["timers"] = [{"id": "t", "after": "5s", "effects": {}}]
    with pytest.raises(HagError, match="schema_version 2 only"):
        load_hag_dict(data)


def test_wait_action_text_round_trips() -> None:
    assert str(Action("wait", (3000,))) == "wait(50min)"
