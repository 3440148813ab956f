"""Plan text in the paper's format: one parser, one formatter, exact round trip, clear errors."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mage_cli.errors import PlanSyntaxError
from mage_cli.plan.action import Action
from mage_cli.plan.text import find_actions, format_plan, parse_action, parse_plan
from mage_cli.plan.values import Rotation, format_duration, parse_duration, parse_rotation
from mage_cli.plan.vocabulary import VOCABULARY, action_schema
from mage_cli.schemas import SCHEMA_DIR, validator

PAPER_PLAN = """open(door)
pick(popcorn bag)
move(popcorn bag, counter, turntable)
place(popcorn bag, turntable)
close(door)
rotate(power knob, MidHigh, clockwise 135°)
rotate(time knob, 2min, clockwise 40°)
press(start button, 1)
wait(2min)
hold(stop button, 3s)"""


def test_paper_plan_round_trips_exactly() -> None:
    actions = parse_plan(PAPER_PLAN)
    assert len(actions) == 10
    assert format_plan(actions) == PAPER_PLAN
    assert actions[5] == Action("rotate", ("power knob", "MidHigh", Rotation("clockwise", 135)))
    assert actions[8].args == (120,)


@pytest.mark.parametrize("text, canonical", [
    ("Press( start button , 2 )", "press(start button, 2)"),
    ("rotate(power knob, MidHigh, rotate clockwise 135°)", "rotate(power knob, MidHigh, clockwise 135°)"),
    ("rotate(time knob, 10min, cw 60)", "rotate(time knob, 10min, clockwise 60°)"),
    ("rotate(time knob, 0min, -30°)", "rotate(time knob, 0min, counterclockwise 30°)"),
    ("wait(90s)", "wait(1min30s)"),
    ("wait(2 minutes)", "wait(2min)"),
    ("hold(lock key, 3 seconds)", "hold(lock key, 3s)"),
])
def test_lenient_input_formats_canonically(text: str, canonical: str) -> None:
    assert str(parse_action(text)) == canonical
    assert str(parse_action(canonical)) == canonical


@pytest.mark.parametrize("line, words", [
    ("open door", "not an action"),
    ("kick(door)", "unknown action 'kick'"),
    ("press(start button)", "press takes 2 argument(s), got 1"),
    ("press(start button, twice)", "bad press count"),
    ("press(start button, 0)", "bad press count"),
    ("open(door, now)", "open takes 1 argument(s), got 2"),
    ("rotate(knob, 5, sideways 30°)", "rotation"),
    ("wait(soon)", "duration"),
    ("open()", "open takes 1 argument(s), got 0"),
])
def test_malformed_lines_name_the_line(line: str, words: str) -> None:
    with pytest.raises(PlanSyntaxError) as info:
        parse_plan(f"open(door)\n\n{line}\nclose(door)", source="plan.txt")
    message = info.value.one_line()
    assert message.startswith("plan.txt:3: ")
    assert words in message
    assert "fix:" in message


_names = st.text(alphabet="abcdefghijklmnopqrstuvwxyz 0123456789/+-%", min_size=1, max_size=16).map(
    lambda s: " ".join(s.split()) or "x")


@st.composite
def actions(draw: st.DrawFn) -> Action:
    spec = draw(st.sampled_from(list(VOCABULARY.values())))
    values = {
        "part": _names, "object": _names, "location": _names, "state": _names,
        "count": st.integers(1, 20), "duration": st.integers(0, 4 * 3600),
        "rotation": st.builds(Rotation, st.sampled_from(["clockwise", "counterclockwise"]),
                              st.integers(1, 720).map(float)),
    }
    return Action(spec.name, tuple(draw(values[t]) for _, t in spec.params))


@settings(max_examples=300, derandomize=True, deadline=None)
@given(st.lists(actions(), min_size=0, max_size=12))
def test_round_trip_property(plan: list[Action]) -> None:
    text = format_plan(plan)
    assert parse_plan(text) == plan
    assert format_plan(parse_plan(text)) == text
    for action in plan:
        assert Action.from_json(json.loads(json.dumps(action.to_json()))) == action
        assert not list(validator("action").iter_errors(action.to_json()))


def test_durations_and_rotations() -> None:
    assert parse_duration("1h30min") == 5400
    assert format_duration(5400) == "90min"
    assert format_duration(7200) == "2h"
    assert format_duration(150) == "2min30s"
    assert format_duration(45) == "45s"
    assert parse_rotation("rotate counterclockwise 90°") == Rotation("counterclockwise", 90)


def test_authors_lenient_extraction() -> None:
    found = find_actions("Sure! Steps: Open(Door) then press(start button, 1).")
    assert found == [("open", ["door"]), ("press", ["start button", "1"])]


def test_shipped_action_schema_matches_vocabulary() -> None:
    shipped = json.loads((SCHEMA_DIR / "action.schema.json").read_text(encoding="utf-8"))
    assert shipped == action_schema(), "regenerate schemas/action.schema.json with `mage actions --schema`"
