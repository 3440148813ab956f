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


# ----- labels as real panels print them: quoted where a bare argument would not read back

PANEL_PLAN = """press(Start/+30 sec, 1)
set(program, "Cottons, 40 °C")
rotate(oven knob, 180 °C, clockwise 90°)
set(size, "Pizza (12\\")")
place(1/2 cup, "tray (top)")
hold(timer + power, 3s)
press(12" pizza, 2)"""


def test_panel_labels_round_trip_and_quote_only_where_needed() -> None:
    actions = parse_plan(PANEL_PLAN)
    assert actions[1] == Action("set", ("program", "Cottons, 40 °C"))
    assert actions[3] == Action("set", ("size", 'Pizza (12")'))
    assert actions[4].args == ("1/2 cup", "tray (top)")
    assert actions[5] == Action("hold", ("timer + power", 3))  # a chord name stays one bare argument
    assert actions[6].args == ('12" pizza', 2)  # a quote inside a bare argument is an ordinary character
    assert format_plan(actions) == PANEL_PLAN


@pytest.mark.parametrize("label, text", [
    ("a, b", '"a, b"'), ("(x)", '"(x)"'), (" lead", '" lead"'), ("trail ", '"trail "'),
    ('"quoted"', '"\\"quoted\\""'), ('back\\slash, x', '"back\\\\slash, x"'), ("two\nlines", '"two\\nlines"'),
    ("a\u2028b", '"a\\u2028b"'), ('say "hi"', 'say "hi"'), ("back\\slash", "back\\slash"), ("°C 1/2 +:", "°C 1/2 +:"),
])
def test_argument_quoting(label: str, text: str) -> None:
    action = Action("open", (label,))
    assert str(action) == f"open({text})"
    assert parse_action(str(action)) == action
    assert len(format_plan([action, action]).splitlines()) == 2  # an escaped line break keeps one action a line


@pytest.mark.parametrize("line, words", [
    ('open("door)', "no closing quote"),
    ('open("door" now)', "text after a quoted argument"),
    ('open("do\\xor")', "bad escape"),
    ('press("start", "x")', "bad press count"),
    ('open("")', "empty argument"),
])
def test_malformed_quotes_name_the_line(line: str, words: str) -> None:
    with pytest.raises(PlanSyntaxError) as info:
        parse_plan(f"open(door)\n{line}", source="plan.txt")
    assert info.value.one_line().startswith("plan.txt:2: ")
    assert words in info.value.one_line()


def test_quoted_typed_arguments_read_as_bare_ones() -> None:
    assert parse_action('wait("2min")') == parse_action("wait(2min)")
    assert parse_action('press("start button", 2)') == Action("press", ("start button", 2))


_labels = st.text(st.characters(blacklist_categories=("Cs",)), min_size=1, max_size=24).filter(
    lambda s: s.isprintable())


@settings(max_examples=400, derandomize=True, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(["press", "set", "place", "rotate", "open"]), _labels, _labels),
                min_size=1, max_size=6))
def test_round_trip_property_printable_labels(items: list[tuple[str, str, str]]) -> None:
    plan = []
    for name, first, second in items:
        args = {"press": (first, 3), "set": (first, second), "place": (first, second),
                "rotate": (first, second, Rotation("counterclockwise", 45.0)), "open": (first,)}[name]
        plan.append(Action(name, args))
    text = format_plan(plan)
    assert parse_plan(text) == plan
    assert format_plan(parse_plan(text)) == text
    assert len(text.splitlines()) == len(plan)
    for action, (found_name, found_args) in zip(plan, find_actions(text)):  # the lenient reader agrees
        assert found_name == action.name
        assert found_args == [str(a).lower() if isinstance(a, str) else found_args[i]
                              for i, a in enumerate(action.args)]


@settings(max_examples=400, derandomize=True, deadline=None)
@given(st.text(alphabet=st.sampled_from(list("ab_ ,()\n\\1")), max_size=30))
def test_quote_aware_reader_matches_the_plain_one_on_bare_text(text: str) -> None:
    """The quote-aware readers (used when a `"` is present) read quote-free text exactly as the plain
    patterns do: a bare argument is never read differently because some other argument is quoted."""
    from mage_cli.eval.metrics import _AUTHORS_ACTION, authors_actions
    from mage_cli.plan.text import _ANYWHERE

    quoted = 'x("q, (r)") '  # a quoted argument first: the rest is read by the quote-aware readers
    plain = [(m.group(1), [a.strip() for a in m.group(2).strip().split(",")] if m.group(2).strip() else [])
             for m in _ANYWHERE.finditer(text)]
    assert find_actions(quoted + text) == [("x", ["q, (r)"]), *plain]
    authors = [(n, [a.strip() for a in b.split(",") if a.strip()]) for n, b in _AUTHORS_ACTION.findall(text)]
    assert authors_actions(quoted + text) == [("x", ["q, (r)"]), *authors]


def test_library_plan_texts_round_trip_byte_identically() -> None:
    """Every plan the shipped examples synthesize reads back to the same actions and the same bytes."""
    from pathlib import Path

    from mage_cli.hag.io import load_hag
    from mage_cli.synth.plans import SynthConfig, tasks_for_hag

    folder = Path(__file__).parent.parent.parent / "examples" / "hag"
    count = 0
    for path in sorted(folder.glob("*.yaml")):
        for record in tasks_for_hag(load_hag(path), SynthConfig(tasks_per_appliance=4)):
            actions = parse_plan(record["plan_text"])
            assert format_plan(actions) == record["plan_text"]
            assert [a.to_json() for a in actions] == record["plan"]
            assert '"' not in record["plan_text"]  # library labels need no quotes: the v1 text is unchanged
            count += 1
    assert count >= 60
