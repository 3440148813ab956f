"""Display parts: the format (schema + semantic checks), what a display reads out, and that nothing
operates one (simulator, search, synthesis, injection, aux samples, manual text)."""

from __future__ import annotations

import copy
import random
from pathlib import Path

import pytest
import yaml

from mage_cli.hag.display import clock, digits_seconds, display_lines
from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.validate import check_hag
from mage_cli.library.manual.text import page_texts
from mage_cli.library.registry import BENCHMARK_CATEGORIES
from mage_cli.library.variants import build_instance
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import ILLEGAL_TRANSITION, Simulator
from mage_cli.synth.aux import aux_samples
from mage_cli.synth.inject import Injector
from mage_cli.synth.plans import SynthConfig, tasks_for_hag

DISPLAY = {"id": "display", "name": "time display", "kind": "display", "pages": [2, 3],
           "layout": {"face": "front", "x": 0.7, "y": 0.05, "w": 0.2, "h": 0.1},
           "provenance": {"page": 3, "status": "verified", "by": "test"},
           "shows": ["timer", "status"], "states": {"type": "display"}}


@pytest.fixture
def oven_data(tiny_oven_path: Path) -> dict:
    data = yaml.safe_load(tiny_oven_path.read_text(encoding="utf-8"))
    data["parts"].append(copy.deepcopy(DISPLAY))
    return data


def _messages(data: dict) -> list[str]:
    return [f"{'.'.join(map(str, p.path))}: {p.message}" for p in check_hag(data)]


def test_a_display_part_is_valid(oven_data: dict) -> None:
    assert check_hag(oven_data) == []
    hag = load_hag_dict(oven_data)
    part = hag.part("display")
    assert part.is_display and not part.stateful and part.shows == ("timer", "status") and not part.edges
    assert "display" not in Simulator(hag).components


@pytest.mark.parametrize("change, words", [
    (lambda d: d["parts"][-1].update(shows=["grill"]), "display shows unknown component 'grill'"),
    (lambda d: d["parts"][-1].update(shows=["tray"]), "display shows unknown component 'tray'"),
    (lambda d: d["parts"][-1].update(shows=["display"]), "cannot show itself"),
    (lambda d: d["parts"][-1].update(shows=["timer", "timer"]), "names a component twice"),
    (lambda d: d["parts"][-1].update(lit={"door": "ajar"}), "'door' has no value 'ajar'"),
    (lambda d: d["parts"][-1]["states"].update(edges=[{"action": "press"}]), "a display has no edges"),
    (lambda d: d["parts"][-1].pop("shows"), "'shows' is a required property"),
    (lambda d: d["parts"][-1]["states"].update(type="momentary"), "'display' was expected"),
    (lambda d: d["parts"][0].update(shows=["timer"]), "only display parts have it"),
    (lambda d: d["parts"][0]["states"].update(type="display"), "only display parts use it"),
    (lambda d: d["logic"].setdefault("interlocks", []).append(
        {"id": "lock", "when": {"status": "running"}, "blocks": {"parts": ["display"]}}), "interlock blocks display"),
    (lambda d: d["logic"]["rules"][0]["when"].update(display="on"), "unknown component 'display'"),
    (lambda d: d["variables"][0].update(display={"cooking": "COOK"}), "'cooking', which is not a value"),
])
def test_broken_displays_are_reported(oven_data: dict, change, words: str) -> None:
    change(oven_data)
    messages = _messages(oven_data)
    assert any(words in m for m in messages), messages


def test_display_lines_follow_the_state(oven_data: dict) -> None:
    oven_data["parts"][-1]["lit"] = {"door": "closed"}
    oven_data["variables"][0]["display"] = {"finished": "DONE"}
    hag = load_hag_dict(oven_data)
    part = hag.part("display")
    assert display_lines(hag, part, {}) == ("0:00", "")
    assert display_lines(hag, part, {"timer": "t10", "status": "running"}) == ("10:00", "RUN")
    assert display_lines(hag, part, {"timer": "t5", "status": "finished"}) == ("5:00", "DONE")
    assert display_lines(hag, part, {"timer": "t5", "door": "open"}) == ("", "")  # dark unless lit


def test_clock_and_typed_times() -> None:
    assert [clock(s) for s in (0, 45, 90, 720, 3600, 5400)] == ["0:00", "0:45", "1:30", "12:00", "1:00", "1:30"]
    assert digits_seconds("130", "mmss") == 90 and digits_seconds("5", "mmss") == 5
    assert digits_seconds("45", "minutes") == 2700 and digits_seconds("", "mmss") == 0


def _keypad_microwave() -> dict:
    for index in range(30):
        raw = build_instance("microwave", index)
        if raw["instance"]["style"] == "keypad":
            return raw
    raise AssertionError("no keypad microwave in 30 instances")


def test_keypad_microwave_display_reads_the_typed_time() -> None:
    hag = load_hag_dict(_keypad_microwave())
    sim = Simulator(hag)
    state = sim.initial_state()
    for key in ("number 1 key", "number 3 key", "number 0 key"):
        state = sim.apply(state, Action("press", (hag.part(f"key_{key.split()[1]}").name, 1))).state
    main, detail = display_lines(hag, hag.part("display"), sim.to_dict(state))
    assert main == "1:30" and detail.endswith("%")  # the power level; idle status and lock off stay dark
    state = sim.apply(state, Action("press", (hag.part("start_button").name, 1))).state
    assert display_lines(hag, hag.part("display"), sim.to_dict(state))[1].endswith("RUN")


def test_every_action_on_a_display_is_refused_and_changes_nothing(oven_data: dict) -> None:
    sim = Simulator(load_hag_dict(oven_data))
    state = sim.initial_state()
    for text in ("press(time display, 1)", "open(time display)", "hold(time display, 3s)", "set(time display, on)",
                 "rotate(time display, 5min, clockwise 30°)"):
        result = sim.apply(state, text)
        assert result.refusal is not None and result.refusal.kind == ILLEGAL_TRANSITION, text
        assert "nothing operates it" in result.refusal.message and result.state == state
    assert all(action.target != "time display" for action in sim.candidate_actions(state))


@pytest.mark.parametrize("category", sorted(BENCHMARK_CATEGORIES))
def test_synthesis_never_acts_on_a_display(category: str) -> None:
    """Over instances with a display: no plan step, correction or key-step sample targets it."""
    for index in range(14):
        raw = build_instance(category, index)
        hag = load_hag_dict(raw)
        names = {p.name for p in hag.parts if p.is_display}
        if not names:
            continue
        tasks = tasks_for_hag(hag, SynthConfig(tasks_per_appliance=6))
        injector = Injector(hag)
        steps = [s for t in tasks for s in injector.records(t, random.Random(t["id"]))]
        targets = {Action.from_json(a).target for t in tasks for a in t["plan"]}
        targets |= {Action.from_json(s["corrective_action"]).target for s in steps}
        assert not targets & names
        assert all(s["disturbance"].get("part") not in names for s in steps)
        for sample in aux_samples(hag, tasks, steps, random.Random(0)):
            for name in names:
                assert f"({name}" not in sample["answer"], sample  # no step on the display
                assert not (sample["kind"].startswith("part_state") and f"the {name} " in sample["question"])
        texts = page_texts(raw)
        overview = next(p["number"] for p in raw["pages"] if p["type"] == "product_overview")
        for part in (p for p in raw["parts"] if p["kind"] == "display"):
            assert part["name"] in texts[overview - 1]  # the overview's numbered legend names it
            operating = texts[part["pages"][1] - 1]  # its section on an operating page
            assert part["name"] in operating
            assert "it is not a control" in operating or "has no buttons of its own" in operating
        return
    pytest.skip(f"no {category} instance with a display among the first 14")


# ----- schema_version 2: numeric variables on a display

V2_FIXTURE = Path(__file__).parent.parent / "fixtures" / "tiny_v2.yaml"
V2_EXAMPLES = Path(__file__).parent.parent.parent / "examples" / "hag_v2"


def _v2_with_display() -> dict:
    """tiny_v2 with a display over its numeric fields, a fan percentage, a delay in h:mm and keys 8 and 0
    (8 0 is on the way to 8:00 in m:ss, a partial entry); the parts, like the fixture's, have no layout."""
    data = yaml.safe_load(V2_FIXTURE.read_text(encoding="utf-8"))
    data["variables"] += [
        {"id": "fan", "name": "fan", "type": "number", "min": 0, "max": 100, "step": 10, "unit": "%", "initial": 50},
        {"id": "delay", "name": "delay", "type": "duration", "min": "0s", "max": "13h", "step": "10min",
         "initial": "0s", "format": "hmm"},
        {"id": "weight", "name": "weight", "type": "number", "min": 0.5, "max": 3, "step": 0.5, "unit": "kg",
         "initial": 1.5},
        {"id": "power", "name": "power", "type": "number", "min": 1, "max": 10, "unit": "level", "initial": 10}]
    for digit in ("8", "0"):
        data["parts"].append({"id": f"key_{digit}", "name": f"digit {digit}", "kind": "key",
                              "provenance": {"page": 2, "status": "verified", "by": "test"},
                              "states": {"type": "momentary", "edges": [
                                  {"action": "press", "effects": {"append": {"cook_time": digit}}}]}})
    data["parts"].append({"id": "display", "name": "display", "kind": "display",
                          "provenance": {"page": 2, "status": "verified", "by": "test"},
                          "shows": ["cook_time", "temp", "clock", "fan", "delay", "weight", "power", "status"],
                          "states": {"type": "display"}})
    return data


def test_v2_display_shows_numbers_in_their_format_and_unit() -> None:
    data = _v2_with_display()
    assert check_hag(data) == []
    hag = load_hag_dict(data)
    part = hag.part("display")
    assert display_lines(hag, part, {}) == ("0:00", "150°C  12:00  50%  0:00  1.5kg  10")
    values = {"cook_time": 90, "temp": 180, "clock": 8 * 3600, "fan": 100, "delay": 8 * 3600 + 30 * 60,
              "weight": 0.5, "power": 7, "status": "running"}
    assert display_lines(hag, part, values) == ("1:30", "180°C  8:00  100%  8:30  0.5kg  7  RUN")


def test_v2_display_follows_the_simulator_and_shows_a_partial_entry_as_typed() -> None:
    hag = load_hag_dict(_v2_with_display())
    sim, part = Simulator(hag), hag.part("display")
    shown = []
    state = sim.initial_state()
    for action in ("press(digit 8, 1)", "press(digit 0, 1)", "press(digit 0, 1)", "press(plus, 3)",
                   "press(temperature up, 3)", "press(hour, 2)", "press(clear, 1)"):
        result = sim.apply(state, action)
        assert result.ok, (action, result.refusal)
        state = result.state
        shown.append(display_lines(hag, part, sim.to_dict(state)))
    assert [main for main, _ in shown] == ["0:08", "0:80", "8:00", "8:30", "8:30", "8:30", "0:00"]
    assert sim.to_dict(state)["cook_time"] == 0
    # temperature: 3 presses of 2 steps of 10 from 150, past 200 round to 100 (a ring); the clock: 12:00
    # plus 1 h wraps past 12:59 to 1:00, then 2:00
    assert shown[4][1].startswith("100°C  12:00") and shown[5][1].startswith("100°C  2:00")
    assert shown[6][1].startswith("150°C  2:00")  # Clear restores the temperature, not the clock


@pytest.mark.parametrize("name, values, expected", [
    ("keypad_microwave.yaml", {}, ("0:00", "10")),
    ("keypad_microwave.yaml", {"cook_time": 90, "power": 7, "status": "running"}, ("1:30", "7  RUN")),
    ("bread_maker.yaml", {}, ("0:00", "1")),
    ("bread_maker.yaml", {"delay": 8 * 3600 + 30 * 60, "menu": 5}, ("8:30", "5")),
])
def test_v2_examples_render_their_displays(name: str, values: dict, expected: tuple[str, str]) -> None:
    from mage_cli.hag.io import load_hag

    hag = load_hag(V2_EXAMPLES / name)
    assert display_lines(hag, hag.part("display"), values) == expected
