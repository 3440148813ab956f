"""The goal language: JSON and text forms, the ordering semantics on trajectories, and the schema."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path
from typing import Any

import jsonschema
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mage_cli.errors import MageError
from mage_cli.hag.io import load_hag
from mage_cli.plan.goal import Goal, GoalError, parse_goal, split_outside_quotes
from mage_cli.schemas import load_schema
from mage_cli.sim.symbolic.engine import Simulator

ROOT = Path(__file__).parent.parent.parent
MICROWAVE = ROOT / "examples" / "hag_v2" / "keypad_microwave.yaml"
SIM = Simulator(load_hag(MICROWAVE))
START = "press(start/+30 sec, 1)"
LOAD = ["pick(bowl of soup)", "open(door)", "move(bowl of soup, counter, turntable)",
        "place(bowl of soup, turntable)", "close(door)"]


def _goal_schema() -> jsonschema.Draft202012Validator:
    schema = dict(load_schema("task"))
    return jsonschema.Draft202012Validator({"$defs": schema["$defs"], "$ref": "#/$defs/goal"})


# ----- JSON
def test_a_plain_mapping_stays_plain() -> None:
    plain = {"door": "closed", "cook_time": {"ge": 60}}
    goal = Goal.from_json(plain)
    assert goal.plain == plain and goal.to_json() == plain
    assert goal.holds(SIM, SIM.from_dict({"cook_time": 90})) == SIM.satisfies(SIM.from_dict({"cook_time": 90}), plain)


def test_extended_json_round_trips_and_the_schema_accepts_it() -> None:
    texts = [["soup=turntable before status=running"], ["door=open || status=running; power=5|7"],
             ["power=*", "door=closed"], ["status=idle|finished"], ["cook time>=1min", "cook time<=2min"]]
    validator = _goal_schema()
    for text in texts:
        data = parse_goal(SIM, text).to_json()
        assert Goal.from_json(data) == parse_goal(SIM, text)
        validator.validate(data)


@pytest.mark.parametrize("data, words", [
    ({"$goal": 3, "all": {}}, "unknown goal version 3"),
    ({"$goal": 2, "any_of": [], }, "non-empty list"),
    ({"$goal": 2, "any_of": [{"all": {}}], "all": {}}, "cannot be combined"),
    ({"$goal": 2, "all": {}, "then": {}}, "unknown goal key 'then'"),
    ({"$goal": 2, "order": [{"holds": {"a": "b"}}]}, "exactly 'holds' and 'before'"),
    ({"$goal": 2, "order": [{"holds": {}, "before": {"a": "b"}}]}, "both sides"),
    ({"$goal": 2, "all": {"door": "open"}, "free": ["door"]}, "both free and constrained"),
    ({"door": True}, "is not a value"),
    (["door"], "a goal is a JSON object"),
])
def test_bad_json_is_one_clear_error(data: Any, words: str) -> None:
    with pytest.raises(GoalError) as err:
        Goal.from_json(data, where="tasks.jsonl:3")
    assert words in err.value.one_line() and "\n" not in err.value.one_line()
    assert not _goal_schema().is_valid(data) or words == "both free and constrained"


# ----- text
def test_text_forms() -> None:
    goal = parse_goal(SIM, ["power=7 before status=running", "status=finished"])
    assert goal.to_json() == {"$goal": 2, "all": {"status": "finished"},
                              "order": [{"holds": {"power": 7}, "before": {"status": "running"}}]}
    goal = parse_goal(SIM, ["door=open || child lock=on; power=5|7"])
    assert goal.to_json() == {"$goal": 2, "any_of": [{"all": {"door": "open"}},
                                                     {"all": {"child_lock": "on", "power": {"in": [5, 7]}}}]}
    # several --goal values all hold: alternatives distribute
    goal = parse_goal(SIM, ["door=open || door=closed", "status=idle"])
    assert [a.conditions for a in goal.alternatives] == [{"door": "open", "status": "idle"},
                                                         {"door": "closed", "status": "idle"}]
    # two bounds on one numeric variable make a range; a plain goal stays plain
    assert parse_goal(SIM, ["cook time>=1min", "cook time<=2min"]).plain == {"cook_time": {"ge": 60, "le": 120}}


def test_quotes_protect_separators() -> None:
    assert split_outside_quotes('a="x;y"; b=c', ";") == ['a="x;y"', ' b=c']
    assert parse_goal(SIM, ['"door"="open"']).plain == {"door": "open"}


@pytest.mark.parametrize("text, words", [
    ("door=ajar", "door has no position 'ajar'"),
    ("doorr=open", "no stateful part, variable or object called 'doorr'"),
    ("door", "not a condition"),
    ("door=open; door=closed", "two conditions on 'door'"),
    ("door>=1", "not a numeric variable"),
    ("door=* before status=running", "'*' has no place"),
    ("door=open before statuss=running", "cannot read 'door=open before statuss=running'"),
    (" ; ", "empty goal"),
    ("door=*; door=open", "both free and constrained"),
])
def test_bad_text_is_one_clear_error(text: str, words: str) -> None:
    with pytest.raises(MageError) as err:
        parse_goal(SIM, [text])
    line = err.value.one_line()
    assert words in line and "\n" not in line


# ----- semantics
def _path(actions: list[str]):
    return SIM.trajectory(SIM.initial_state(), actions)


def test_before_is_judged_at_the_first_state_where_the_later_side_holds() -> None:
    goal = parse_goal(SIM, ["soup=turntable before status=running"])
    assert goal.met_by(SIM, _path(LOAD + [START]))
    assert not goal.met_by(SIM, _path([START] + LOAD + [START]))  # the first start had no soup
    assert not goal.met_by(SIM, _path(LOAD))  # B never held: not met either
    assert goal.progress(SIM, _path(LOAD)) == 0.0 and goal.progress(SIM, _path(LOAD + [START])) == 1.0


def test_a_state_alone_is_a_one_state_trajectory() -> None:
    goal = parse_goal(SIM, ["soup=turntable before status=running"])
    running_with_soup = SIM.from_dict({"soup": "turntable", "status": "running"})
    assert goal.holds(SIM, running_with_soup)
    assert not goal.holds(SIM, SIM.from_dict({"status": "running"}))


def test_each_press_of_press_n_is_a_state() -> None:
    """`press(power level, 3)` from 10 passes 9 and 8 before 7: `power=8` held on the way (the second
    press), so an ordering on it is judged there; splitting the line into single presses judges the same."""
    goal = parse_goal(SIM, ["door=closed before power=8"])
    assert goal.met_by(SIM, _path(["press(power level, 3)"]))
    assert goal.met_by(SIM, _path(["press(power level, 1)"] * 3))
    assert not parse_goal(SIM, ["door=open before power=8"]).met_by(SIM, _path(["press(power level, 3)"]))
    # A must hold in B's first state itself: power cannot be 9 there
    assert not parse_goal(SIM, ["power=9 before power<=8"]).met_by(SIM, _path(["press(power level, 3)"]))


def test_alternatives_and_free() -> None:
    goal = parse_goal(SIM, ["door=open || power=9", "cook time=*"])
    assert goal.holds(SIM, SIM.from_dict({"door": "open"}))
    assert goal.holds(SIM, SIM.from_dict({"power": 9, "cook_time": 300}))
    assert not goal.holds(SIM, SIM.initial_state())
    assert goal.alternatives[0].free == ("cook_time",)


@settings(max_examples=50, deadline=None)
@given(st.lists(st.sampled_from(["press(power level, 1)", "press(power level, 2)", START, "open(door)",
                                 "close(door)", "press(stop/clear, 1)"]), max_size=6))
def test_a_plain_goal_is_met_exactly_when_satisfies_says(actions: list[str]) -> None:
    path = _path(actions)
    for plain in ({"status": "running"}, {"power": {"le": 8}, "door": "closed"}):
        assert Goal.from_json(plain).met_by(SIM, path) == SIM.satisfies(path.end, plain)
        assert Goal.from_json(plain).progress(SIM, path) == SIM.goal_progress(path.end, plain)


# ----- the command line
def _mage(*args: str, stdin: str | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "mage_cli", *args], capture_output=True, text=True, input=stdin,
                          timeout=300)


def test_mage_plan_and_sim_speak_the_goal_language() -> None:
    goal = ["-g", "power=7 before status=running", "-g", "status=finished"]
    planned = _mage("plan", str(MICROWAVE), *goal)
    assert planned.returncode == 0, planned.stderr
    assert planned.stdout.splitlines() == ["press(power level, 3)", "press(start/+30 sec, 1)", "wait(30s)"]
    assert _mage("sim", str(MICROWAVE), *goal, stdin=planned.stdout).returncode == 0
    late = _mage("sim", str(MICROWAVE), *goal, stdin="press(start/+30 sec, 1)\nwait(30s)\npress(power level, 3)\n")
    assert late.returncode == 1
    assert late.stderr.strip().splitlines()[-1] == ("goal not reached: power=7 before status=running "
                                                     "(the latter held first without the former)")
    bad = _mage("plan", str(MICROWAVE), "-g", "door=open; door=closed")
    assert bad.returncode == 1 and "Traceback" not in bad.stderr
    assert bad.stderr.strip() == ("error: two conditions on 'door': 'open' and 'closed' "
                                  "(fix: state one condition per component (a range is name=a..b))")
