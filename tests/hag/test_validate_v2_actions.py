"""HAG v2 actions (focus, hold-to-repeat, chords, events): every misuse gets `file:line: message` with the
fix, and the schema refuses the constructs in a v1 file."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.hag.io import load_hag, problems_in_file

EXAMPLE = Path(__file__).parent.parent.parent / "examples" / "hag_v2" / "dehumidifier_actions.yaml"

# kind -> (text to replace, replacement, words expected in the first problem); the expected line is the
# line where the replaced text starts.
BROKEN = {
    "focus field unknown": ("fields: [timer_hours, timer_minutes]", "fields: [timer_hours, timer_mins]",
                            "focus field 'timer_mins' is not a variable of this HAG"),
    "focus field not editable": ("fields: [timer_hours, timer_minutes]", "fields: [timer_hours, power]",
                                 "focus field 'power' is a enum variable; a focus points at numeric variables"),
    "focus field twice": ("fields: [timer_hours, timer_minutes]", "fields: [timer_hours, timer_hours]",
                          "focus field 'timer_hours' is listed twice"),
    "focus initial not a field": ("type: focus, fields: [timer_hours, timer_minutes], initial: none",
                                  "type: focus, fields: [timer_hours, timer_minutes], initial: humidity",
                                  "initial focus 'humidity' is not one of its fields"),
    "focus condition names no field": ("when: {timer_field: none}, requires: {power: \"on\"}, effects: {inc: humidity}}",
                                       "when: {timer_field: seconds}, requires: {power: \"on\"}, effects: {inc: humidity}}",
                                       "'timer_field' has no value 'seconds'"),
    "@ names no focus": ("effects: {inc: \"@timer_field\"}}", "effects: {inc: \"@humidity\"}}",
                         "'humidity' is not a focus variable"),
    "@ names an unknown variable": ("effects: {dec: \"@timer_field\"}}", "effects: {dec: \"@timer_feld\"}}",
                                    "'timer_feld' is an unknown component"),
    "typing into a field without a keypad": ("effects: {dec: \"@timer_field\"}}",
                                             "effects: {append: {\"@timer_field\": \"1\"}}}",
                                             "types digits into field 'timer_hours', which has no keypad `entry`"),
    "next on a non-focus": ("effects: {next: timer_field}", "effects: {next: power}",
                            "next moves a focus; 'power' is not a focus variable"),
    "repeat on a press edge": ("{action: press, effects: {dec: \"@timer_field\"}}",
                               "{action: press, repeat: {every: 1s}, effects: {dec: \"@timer_field\"}}",
                               "repeat is for hold edges"),
    "repeat without a numeric effect": ("{action: hold, duration: 3s, effects: {set: {timer_hours: 0",
                                        "{action: hold, duration: 3s, repeat: {every: 1s}, effects: {set: {timer_hours: 0",
                                        "repeat without a numeric effect"),
    "hold shorter than the repeat interval": ("{action: hold, duration: 1s, repeat: {every: 0.5s}, effects",
                                              "{action: hold, duration: 1s, repeat: {every: 2s}, effects",
                                              "hold duration 1s is shorter than the repeat interval 2s"),
    "repeat every zero": ("{action: hold, duration: 1s, repeat: {every: 0.5s}, effects",
                          "{action: hold, duration: 1s, repeat: {every: 0s}, effects",
                          "repeat every must be longer than 0s"),
    "repeat in a v1-style stateful part": ("{from: out, to: in, action: push}",
                                           "{from: out, to: in, action: hold, duration: 2s, repeat: {every: 1s}, "
                                           "effects: {inc: humidity}}",
                                           "repeat needs a momentary key"),
    "chord on an unknown key": ("keys: [timer_key, power_key]", "keys: [timer_key, fan_key]",
                                "chord names unknown key 'fan_key'"),
    "chord on a part that is not momentary": ("keys: [timer_key, power_key]", "keys: [timer_key, bucket]",
                                              "chord key 'bucket' is a binary part; a chord presses momentary keys"),
    "chord on a display": ("keys: [timer_key, power_key]", "keys: [timer_key, display]",
                           "chord key 'display' is a display part"),
    "chord on one key twice": ("keys: [timer_key, power_key]", "keys: [timer_key, timer_key]",
                               "chord names key 'timer_key' twice"),
    "chord named like a part": ("name: timer + power", "name: bucket", "chord name 'bucket' is also the name of part"),
    "chord id taken": ("- id: lock_chord", "- id: plus", "chord id 'plus' is already used"),
    "chord turned": ("{action: hold, duration: 3s, when: {child_lock: \"off\"}",
                     "{action: pull, duration: 3s, when: {child_lock: \"off\"}", "a chord is pressed or held, not 'pull'"),
    "held chord without duration": ("{action: hold, duration: 3s, when: {child_lock: \"off\"}",
                                    "{action: hold, when: {child_lock: \"off\"}", "a held chord needs a duration"),
    "chord effect on an unknown variable": ("effects: {set: {child_lock: \"on\"}}", "effects: {set: {childlock: \"on\"}}",
                                            "unknown component 'childlock'"),
    "event with no effects": ("effects: {set: {bucket_state: full, power: \"off\", timer_field: none}}",
                              "effects: {}", "event 'bucket_full' has no effects"),
    "event on an unknown component": ("when: {power: \"on\", bucket_state: empty, bucket: in}",
                                      "when: {power: \"on\", tank: empty}", "unknown component 'tank'"),
    "event id taken": ("- id: bucket_full", "- id: humidity", "event id 'humidity' is already used"),
}


@pytest.fixture
def example_text() -> str:
    return EXAMPLE.read_text(encoding="utf-8")


def test_example_is_valid() -> None:
    assert problems_in_file(EXAMPLE) == []
    hag = load_hag(EXAMPLE)
    assert hag.variable("timer_field").fields == ("timer_hours", "timer_minutes")
    assert [c.name for c in hag.chords] == ["timer + power"] and [e.id for e in hag.events] == ["bucket_full"]
    repeat = next(e for e in hag.part("plus").edges if e.repeat is not None).repeat
    assert repeat.every_ms == 500


@pytest.mark.parametrize("kind", sorted(BROKEN))
def test_misuse_gets_file_and_line(kind: str, example_text: str, tmp_path: Path) -> None:
    old, new, words = BROKEN[kind]
    assert example_text.count(old) >= 1, "the mutation must apply to the example"
    line = example_text[:example_text.index(old)].count("\n") + 1
    path = tmp_path / "broken.yaml"
    path.write_text(example_text.replace(old, new, 1), encoding="utf-8")
    problems = problems_in_file(path)
    assert problems, f"{kind}: not detected"
    hits = [p for p in problems if words in p]
    assert hits, problems
    assert hits[0].startswith(f"{path}:{line}: "), hits[0]
    assert "\n" not in hits[0]


@pytest.mark.parametrize("construct, old, new", [
    ("a focus variable", "schema_version: 2", "schema_version: 1"),
])
def test_v1_refuses_focus(construct: str, old: str, new: str, example_text: str, tmp_path: Path) -> None:
    path = tmp_path / "v1.yaml"
    path.write_text(example_text.replace(old, new, 1), encoding="utf-8")
    problems = problems_in_file(path)
    assert problems, construct
    assert any("is not one of ['enum', 'digits']" in p for p in problems), problems


def _v1_text(example_text: str) -> str:
    """The example as v1 without its numeric and focus variables, keys or the display."""
    head = example_text[:example_text.index("parts:")].replace("schema_version: 2", "schema_version: 1")
    head = "\n".join(line for line in head.splitlines() if "type: number" not in line and "type: focus" not in line)
    return head + """
parts:
  - id: power_key
    name: power
    kind: button
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, effects: {set: {power: "on"}}}
  - id: timer_key
    name: timer
    kind: button
    provenance: {page: 2, status: verified, by: hand}
    states:
      type: momentary
      edges:
        - {action: press, effects: {set: {power: "off"}}}
"""


def test_v1_base_is_valid(example_text: str, tmp_path: Path) -> None:
    path = tmp_path / "v1.yaml"
    path.write_text(_v1_text(example_text), encoding="utf-8")
    assert problems_in_file(path) == []


@pytest.mark.parametrize("extra, words", [
    ("logic:\n  chords:\n    - {id: c, name: both, keys: [power_key, timer_key], action: press, "
     "effects: {set: {child_lock: \"on\"}}}\n", "need schema_version: 2"),
    ("logic:\n  events:\n    - {id: e, name: fills, effects: {set: {bucket_state: full}}}\n",
     "need schema_version: 2"),
])
def test_v1_refuses_chords_and_events(extra: str, words: str, example_text: str, tmp_path: Path) -> None:
    path = tmp_path / "v1.yaml"
    path.write_text(_v1_text(example_text) + extra, encoding="utf-8")
    problems = problems_in_file(path)
    assert problems and words in problems[0], problems
    path.write_text(_v1_text(example_text).replace("schema_version: 1", "schema_version: 2") + extra, encoding="utf-8")
    assert problems_in_file(path) == []


def test_v1_refuses_repeat(example_text: str, tmp_path: Path) -> None:
    text = _v1_text(example_text).replace('- {action: press, effects: {set: {power: "on"}}}',
                                          '- {action: press, effects: {set: {power: "on"}}}\n'
                                          '        - {action: hold, duration: 2s, repeat: {every: 1s}}')
    path = tmp_path / "v1.yaml"
    path.write_text(text, encoding="utf-8")
    problems = problems_in_file(path)
    assert problems and "need schema_version: 2" in problems[0], problems
