"""Simulator semantics of HAG v2 numeric variables: steps, wrap and clamp, keypad entry, comparisons."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.errors import ResolveError
from mage_cli.hag.display import display_lines
from mage_cli.hag.io import load_hag
from mage_cli.hag.numeric import NumericValueError, numeric_from_dict
from mage_cli.sim.symbolic.engine import BAD_PARAMETER, GUARD_VIOLATED, Simulator

FIXTURES = Path(__file__).parent.parent / "fixtures"
MICROWAVE = Path(__file__).parent.parent.parent / "examples" / "hag_v2" / "keypad_microwave.yaml"


@pytest.fixture(scope="module")
def sim() -> Simulator:
    return Simulator(load_hag(FIXTURES / "tiny_v2.yaml"))


def value(sim: Simulator, state: tuple, comp: str):
    return sim.to_dict(state)[comp]


def run(sim: Simulator, *actions: str) -> tuple:
    path = sim.trajectory(sim.initial_state(), actions)
    assert path.ok, path.refusal
    return path.end


def test_clamp_at_both_ends(sim: Simulator) -> None:
    assert value(sim, run(sim, "press(plus, 1)"), "cook_time") == 10
    assert value(sim, run(sim, "press(plus, 100)"), "cook_time") == 600  # 10 min is the top
    assert value(sim, run(sim, "press(minus, 3)"), "cook_time") == 0
    assert value(sim, run(sim, "press(add a minute, 12)"), "cook_time") == 600


def test_wrap_both_ways() -> None:
    spec = numeric_from_dict({"type": "number", "min": 100, "max": 200, "step": 10, "at_end": "wrap"})
    assert spec.shift(200, 1) == 100 and spec.shift(100, -1) == 200
    assert spec.shift(190, 3) == 110 and spec.shift(110, -3) == 190
    assert spec.shift(150, 11) == 150  # once round the ring of 11 values
    clock = numeric_from_dict({"type": "time", "min": "1:00", "max": "12:59", "step": "1min", "at_end": "wrap"})
    assert clock.add(12 * 3600, 3600) == 3600  # 12:00 + 1 h is 1:00 on a 12-hour clock
    assert clock.add(3600, -60) == 12 * 3600 + 59 * 60


def test_wrap_in_the_simulator(sim: Simulator) -> None:
    assert value(sim, run(sim, "press(temperature up, 3)"), "temp") == 100  # 150, 170, 190, then 200 wraps to 100
    assert value(sim, run(sim, "press(hour, 1)"), "clock") == 3600


def test_decimal_steps_do_not_drift() -> None:
    spec = numeric_from_dict({"type": "number", "min": 0, "max": 1, "step": 0.1})
    value_ = 0
    for _ in range(7):
        value_ = spec.shift(value_, 1)
    assert value_ == 0.7
    assert spec.shift(0.9, 5) == 1


def test_keypad_leading_zero_does_not_matter() -> None:
    clock = numeric_from_dict({"type": "time", "min": "0:00", "max": "23:59", "step": "1min", "entry": "hhmm"})
    for digits in ("800", "0800"):
        field = 0
        for d in digits:
            field = clock.type_digits(field, d)
        assert field == 8 * 3600
    assert clock.type_digits(0, "8") == 8 * 60  # 0:08 so far
    assert clock.type_digits(8 * 60, "0") == "80"  # 0:80 is no time yet, but 800 will be
    assert clock.display_text("80") == "0:80"
    with pytest.raises(NumericValueError):
        clock.type_digits(clock.type_digits(0, "9"), "9")  # 99, 990, 9900: nothing in range


def test_keypad_in_the_simulator(sim: Simulator) -> None:
    state = run(sim, "press(digit 1, 1)", "press(digit 1, 1)")
    assert value(sim, state, "cook_time") == 11
    state = run(sim, "press(digit 1, 3)")
    assert value(sim, state, "cook_time") == 71  # 1:11
    refused = sim.apply(state, "press(digit 1, 1)")  # 11:11 is above the 10 min maximum
    assert refused.refusal is not None and refused.refusal.kind == BAD_PARAMETER
    assert "cook time does not take 1" in refused.refusal.message
    assert value(sim, sim.apply(state, "press(clear, 1)").state, "cook_time") == 0


def test_partial_entry_meets_no_numeric_condition() -> None:
    sim = Simulator(load_hag(MICROWAVE))
    state = sim.trajectory(sim.initial_state(), ["press(clock, 1)", "press(digit 8, 1)", "press(digit 0, 1)"]).end
    assert value(sim, state, "clock") == "80"
    refused = sim.apply(state, "press(clock, 1)")  # confirming needs a time of at least 1:00
    assert refused.refusal is not None and refused.refusal.kind == GUARD_VIOLATED
    assert not sim.satisfies(state, {"clock": {"ge": 0}})
    done = sim.trajectory(state, ["press(digit 0, 1)", "press(clock, 1)"])
    assert done.ok and value(sim, done.end, "clock") == 8 * 3600


def test_guard_compares_numbers(sim: Simulator) -> None:
    refused = sim.apply(sim.initial_state(), "press(start, 1)")
    assert refused.refusal is not None and refused.refusal.kind == GUARD_VIOLATED
    assert refused.refusal.needs == ("cook_time", {"ge": 10})
    assert value(sim, run(sim, "press(plus, 1)", "press(start, 1)"), "status") == "running"
    assert value(sim, run(sim, "press(temperature up, 1)", "press(plus, 1)", "press(start, 1)"), "temp") == 170
    assert not sim.apply(run(sim, "press(plus, 1)", "press(start, 1)"), "press(temperature up, 1)").ok


def test_goals_compare_numbers(sim: Simulator) -> None:
    assert sim.resolve_condition("cook time>=1min") == ("cook_time", {"ge": 60})
    assert sim.resolve_condition("temperature=150..180") == ("temp", {"ge": 150, "le": 180})
    assert sim.resolve_condition("temp<200") == ("temp", {"lt": 200})
    assert sim.resolve_condition("cook time=1min30s") == ("cook_time", 90)
    assert sim.resolve_condition("clock=8:00") == ("clock", 8 * 3600)
    state = run(sim, "press(add a minute, 2)")
    assert sim.satisfies(state, {"cook_time": {"ge": 60, "le": 120}})
    assert not sim.satisfies(state, {"cook_time": {"gt": 120}})
    assert sim.goal_progress(state, {"cook_time": {"ge": 60}, "temp": 160}) == 0.5
    with pytest.raises(ResolveError, match="not a numeric variable"):
        sim.resolve_condition("status>=1")
    with pytest.raises(ResolveError, match="has no unit"):
        sim.resolve_condition("cook time=90")
    with pytest.raises(ResolveError, match="cannot hold"):
        sim.from_dict({"cook_time": 605})


def test_display_reads_numbers() -> None:
    hag = load_hag(MICROWAVE)
    display = hag.part("display")
    assert display_lines(hag, display, {"cook_time": 90, "power": 7, "status": "running"}) == ("1:30", "7  RUN")


def test_program_runs_for_a_duration_variable() -> None:
    sim = Simulator(load_hag(MICROWAVE))
    state = sim.trajectory(sim.initial_state(), ["press(time cook, 1)", "press(digit 4, 1)", "press(digit 5, 1)",
                                                 "press(start/+30 sec, 1)"]).end
    assert sim.program_duration(state) == 45
    running = sim.apply(state, "press(start/+30 sec, 1)").state  # +30 s while cooking
    assert sim.program_duration(running) == 75
    done = sim.apply(running, "wait(75s)").state
    assert value(sim, done, "status") == "finished" and value(sim, done, "cook_time") == 0
