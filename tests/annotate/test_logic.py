"""mage_cli.annotate.logic: conditions, effects, guards, momentary edges, interlocks, rules, the program and
objects read from sentences, in the draft's own vocabulary."""

from __future__ import annotations

from typing import Any

from mage_cli.annotate.logic import apply_logic, read_logic
from mage_cli.annotate.sections import fold, part_sections
from mage_cli.annotate.vocabulary import find_vocabulary, page_sentences, parse_condition, parse_effects


def _parts() -> list[dict[str, Any]]:
    return [
        {"id": "door", "name": "door", "states": {"type": "binary", "initial": "closed", "nodes": [
            {"id": "closed", "label": "closed"}, {"id": "open", "label": "open"}], "edges": [
            {"from": "closed", "to": "open", "action": "open"}, {"from": "open", "to": "closed", "action": "close"}]}},
        {"id": "programme_dial", "name": "programme dial", "states": {"type": "discrete", "initial": "off", "nodes": [
            {"id": "off", "label": "Off"}, {"id": "eco", "label": "Eco"}, {"id": "quick", "label": "Quick"}], "edges": [
            {"from": "off", "to": "eco", "action": "rotate", "direction": "clockwise", "angle": 30},
            {"from": "eco", "to": "quick", "action": "rotate", "direction": "clockwise", "angle": 30}]}},
        {"id": "start_button", "name": "start button", "states": {"type": "momentary"}},
    ]


PAGE = """Using the dishwasher
Start button
Press the start button while washing is neither in progress nor paused: washing starts. This only works when
the door is closed. If nothing happens: close the door first.
If you press the start button while washing is in progress, washing pauses.
Programme dial
Eco 3 hours
Quick 30 minutes
How long washing lasts depends on the setting of the programme dial.
When the time is up, the programme dial returns to Off.
Safety
If the door is opened while washing is in progress, washing pauses.
The dishwasher will not start with the door open.
While the child lock is on, every control except the door does not respond.
Loading
The basket can only be reached when the door is open. Take the cups from the cupboard. Place the cups in the
basket inside the appliance.
"""


def _draft() -> tuple[list[dict[str, Any]], dict[str, Any]]:
    parts = _parts()
    names = [(p["name"], p["id"]) for p in parts]
    sections = part_sections([PAGE], ["operating_instructions"], [4], names)
    logic = read_logic(parts, sections, [PAGE], ["operating_instructions"], [4])
    return parts, apply_logic(parts, logic, [PAGE], "test")


def test_conditions_and_effects_in_the_drafts_vocabulary() -> None:
    vocab = find_vocabulary(_parts(), [PAGE])
    assert vocab.activity == "washing"
    assert parse_condition("the door is closed and washing is neither in progress nor paused", vocab) == {
        "door": "closed", "status": {"not": ["running", "paused"]}}
    assert parse_condition("the programme dial is not at Off", vocab) == {"programme_dial": {"not": "off"}}
    assert parse_condition("the door is ajar", vocab) is None  # a label the part lacks: not understood
    # clauses listed with commas, and a setting list with commas inside one clause
    assert parse_condition("the door is closed, the programme dial is not at Off and washing is not in progress", vocab) == {
        "door": "closed", "programme_dial": {"not": "off"}, "status": {"not": "running"}}
    assert parse_condition("the programme dial is at Eco, Quick or Off and the door is closed", vocab) == {
        "programme_dial": ["eco", "quick", "off"], "door": "closed"}
    assert parse_condition("the door is closed, the programme dial is at Max", vocab) is None  # one clause not understood
    assert parse_effects("washing starts and the programme dial returns to Off", vocab) == {
        "status": "running", "programme_dial": "off"}


def test_a_momentary_button_gets_its_edges_guards_and_message() -> None:
    parts, _ = _draft()
    edges = parts[2]["states"]["edges"]
    assert [(e["action"], e.get("when"), e["effects"]) for e in edges] == [
        ("press", {"status": {"not": ["running", "paused"]}}, {"set": {"status": "running"}}),
        ("press", {"status": "running"}, {"set": {"status": "paused"}})]
    assert edges[0]["requires"] == {"door": "closed"} and edges[0]["message"] == "close the door first"
    assert "requires" not in edges[1]  # 'This only works when' follows the first sentence only
    prov = edges[0]["provenance"]
    assert PAGE[prov["span"][0]:prov["span"][1]].replace("\n", " ") == prov["quote"]


def test_interlocks_rules_program_and_objects() -> None:
    _, layers = _draft()
    logic = layers["logic"]
    assert {"when": {"door": "open"}, "blocks": {"parts": ["start_button"]}} in [
        {k: v for k, v in lock.items() if k in ("when", "blocks")} for lock in logic["interlocks"]]
    assert {"when": {"child_lock": "on"}, "blocks": {"all_except": ["door"]}} in [
        {k: v for k, v in lock.items() if k in ("when", "blocks")} for lock in logic["interlocks"]]
    assert [(r["when"], r["set"]) for r in logic["rules"]] == [({"door": "open", "status": "running"}, {"status": "paused"})]
    assert logic["program"] == {"status": "status", "duration": {"part": "programme_dial"},
                                "on_finish": {"set": {"programme_dial": "off"}}}
    assert {v["id"] for v in layers["variables"]} == {"status", "child_lock"}
    assert layers["objects"] == [{"id": "cups", "name": "cups", "initial": "cupboard", "locations": ["cupboard", "basket"]}]
    assert {"id": "basket", "name": "basket", "inside": True, "access": {"door": "open"}} in layers["locations"]


def test_a_settings_table_gives_the_dial_its_durations() -> None:
    parts, _ = _draft()
    dial = parts[1]["states"]
    assert dial["unit"] == "min" and [n.get("value") for n in dial["nodes"]] == [0, 180, 30]  # Off has no row


def test_sentences_keep_page_offsets_and_headings_stand_alone() -> None:
    found = page_sentences(4, PAGE)
    assert found[0].text == "Using the dishwasher" and found[1].text == "Start button"
    for sentence in found:
        assert fold(PAGE)[sentence.start:sentence.end] == sentence.text


def test_a_short_line_broken_mid_sentence_is_no_heading() -> None:
    page = "Loading the basket\nThe basket can only be reached when the\ndoor is open.\n"
    texts = [s.text for s in page_sentences(4, page)]
    assert texts == ["Loading the basket", "The basket can only be reached when the door is open."]


def test_a_proposal_the_validator_rejects_is_dropped_not_the_draft() -> None:
    from mage_cli.annotate.draft import drop_invalid
    from mage_cli.hag.validate import check_hag
    from mage_cli.library.variants import build_instance

    truth = build_instance("microwave", 100)
    draft = {k: v for k, v in truth.items() if k not in ("split",)}
    draft["schema_version"] = 2  # drafts are v2
    draft["draft"] = {"stage": "annotated", "by": "test", "lacks": ["boxes"]}
    draft["variables"] = list(draft["variables"]) + [{"id": "delay", "name": "delay", "type": "number", "min": 0,
                                                     "max": 13, "step": 10, "initial": 0}]  # 13 is no whole step
    draft["logic"] = dict(draft["logic"], rules=list(draft["logic"]["rules"]) + [
        {"id": "bad", "when": {"door": "ajar"}, "set": {"status": "running"}}])
    assert check_hag(draft)
    dropped = drop_invalid(draft)
    assert check_hag(draft) == [] and len(dropped) == 2
    assert "delay" not in {v["id"] for v in draft["variables"]} and "bad" not in {r["id"] for r in draft["logic"]["rules"]}


def test_a_part_whose_every_move_is_dropped_stays_operable() -> None:
    from mage_cli.annotate.draft import drop_invalid
    from mage_cli.hag.validate import check_hag
    from mage_cli.library.variants import build_instance

    draft = {k: v for k, v in build_instance("microwave", 100).items() if k != "split"}
    draft["schema_version"] = 2
    draft["draft"] = {"stage": "annotated", "by": "test", "lacks": ["boxes"]}
    door = next(p for p in draft["parts"] if p["id"] == "door")
    door["states"] = dict(door["states"], edges=door["states"]["edges"][:1])  # one move read, its way back lost
    assert check_hag(draft)
    drop_invalid(draft)
    assert check_hag(draft) == []
    assert {(e["from"], e["to"], e["action"]) for e in door["states"]["edges"]} == {
        ("closed", "open", "set"), ("open", "closed", "set")}


def _oven_parts() -> list[dict[str, Any]]:
    menu = {"type": "discrete", "initial": "fries", "nodes": [{"id": "fries", "label": "fries"}, {"id": "cake", "label": "cake"}],
            "edges": [{"from": "fries", "to": "cake", "action": "press"}, {"from": "cake", "to": "fries", "action": "press"}]}
    return [{"id": "menu_key", "name": "menu key", "states": menu},
            {"id": "up_key", "name": "up key", "states": {"type": "momentary"}},
            {"id": "down_key", "name": "down key", "states": {"type": "momentary"}},
            {"id": "key_1", "name": "number 1 key", "states": {"type": "momentary"}},
            {"id": "stop_key", "name": "stop key", "states": {"type": "momentary"}}]


KEYPAD_PAGE = """Menu key
Each time you press the menu key, the next setting is selected: fries, cake, and then back to fries.
Selecting cake sets the set temperature to 160 °C.
Up key
Press the up key to raise the set temperature by 20 °C (up to 200 °C).
Down key
Each time the down key is pressed, the set temperature goes down by 20 °C (down to 80 °C).
Number 1 key
The cooking time can be set from 0 seconds to 9 minutes 59 seconds. Enter the cooking time as minutes and
seconds (up to 3 digits). Press the number 1 key and the digit 1 is added to the cooking time.
Stop key
Press the stop key: the cooking time is cleared.
"""


def test_numbers_stepped_by_keys_typed_times_and_what_a_setting_sets() -> None:
    parts = _oven_parts()
    names = [(p["name"], p["id"]) for p in parts]
    sections = part_sections([KEYPAD_PAGE], ["operating_instructions"], [5], names)
    logic = read_logic(parts, sections, [KEYPAD_PAGE], ["operating_instructions"], [5])
    layers = apply_logic(parts, logic, [KEYPAD_PAGE], "test")
    variables = {v["id"]: v for v in layers["variables"]}
    assert variables["set_temperature"] == {"id": "set_temperature", "name": "set temperature", "type": "number",
                                            "min": 80, "max": 200, "step": 20, "at_end": "clamp", "initial": 80,
                                            "unit": "°C"}
    timed = variables["cooking_time"]
    assert (timed["type"], timed["min"], timed["max"], timed["entry"], timed["max_digits"]) == (
        "duration", "0s", "9min59s", "mmss", 3)
    by_id = {p["id"]: p["states"] for p in parts}
    assert by_id["up_key"]["edges"][0]["effects"] == {"inc": {"set_temperature": 1}}
    assert by_id["down_key"]["edges"][0]["effects"] == {"dec": {"set_temperature": 1}}
    assert by_id["key_1"]["edges"][0]["effects"] == {"append": {"cooking_time": "1"}}
    assert by_id["stop_key"]["edges"][0]["effects"] == {"clear": ["cooking_time"]}
    into_cake = next(e for e in by_id["menu_key"]["edges"] if e["to"] == "cake")
    assert into_cake["effects"] == {"set": {"set_temperature": 160}}


def test_rules_that_entail_come_before_rules_that_move_the_status() -> None:
    page = ("Programme dial\nIf the programme dial is at Eco, washing starts. When washing has finished and the "
            "programme dial is at Eco, the child lock is switched off.\n")
    parts = _parts()
    names = [(p["name"], p["id"]) for p in parts]
    sections = part_sections([page], ["operating_instructions"], [4], names)
    layers = apply_logic(parts, read_logic(parts, sections, [page], ["operating_instructions"], [4]), [page], "t")
    assert [list(r["set"]) for r in layers["logic"]["rules"]] == [["child_lock"], ["status"]]


def test_a_typed_number_a_typed_time_and_an_enum_switched_off() -> None:
    parts = [{"id": "part_1_pad", "name": "1 pad", "states": {"type": "momentary"}},
             {"id": "stop_key", "name": "stop key", "states": {"type": "momentary"}}]
    page = ("Using the oven\n1 pad - item 6\nThe set temperature can be set from 170°F to 550°F. When you press the "
            "1 pad, the digit 1 is added to the set temperature.\nStop key\nPress the stop key: the motor speed is "
            "switched off. The motor speed changes to low when the oven is idle.\n")
    names = [(p["name"], p["id"]) for p in parts]
    sections = part_sections([page], ["operating_instructions"], [5], names)
    assert sections["part_1_pad"][0].text.startswith("1 pad - item 6")  # a digit-named part's heading
    layers = apply_logic(parts, read_logic(parts, sections, [page], ["operating_instructions"], [5]), [page], "t")
    variables = {v["id"]: v for v in layers["variables"]}
    assert variables["set_temperature"] == {"id": "set_temperature", "name": "set temperature", "type": "number",
                                            "min": 170, "max": 550, "step": 1, "at_end": "clamp", "initial": 0,
                                            "unit": "°F", "entry": "number", "max_digits": 3}
    assert parts[0]["states"]["edges"][0]["effects"] == {"append": {"set_temperature": "1"}}
    assert set(variables["motor_speed"]["values"]) == {"low", "off"}


def test_a_time_typed_in_minutes_and_seconds_after_a_run_in_heading() -> None:
    vocab = find_vocabulary(_parts(), ["The cooking time can be set from 0 seconds to 59 minutes 59 seconds.\n"
                                       "Entering the time The cooking time is typed in minutes and seconds (up to 4 "
                                       "digits)."])
    timed = vocab.variables["cooking_time"]
    assert (timed["max"], timed["entry"], timed["format"], timed["max_digits"]) == ("59min59s", "mmss", "mmss", 4)
