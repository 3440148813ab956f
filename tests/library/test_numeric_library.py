"""The library's keypads and steppers are HAG v2 numeric fields: valid v2 files, deterministic, planned by
arithmetic, and described by their manuals with the ranges and steps the HAG declares (issue 12)."""

from __future__ import annotations

import re

import pytest

from mage_cli.fileio import dump_yaml
from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.numeric import numeric_from_dict
from mage_cli.hag.validate import check_hag
from mage_cli.library.manual import page_texts
from mage_cli.library.manual.describe import Lexicon
from mage_cli.library.variants import build_instance
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.synth.plans import SynthConfig, tasks_for_hag

# (category, style) -> the numeric variables that style declares
NUMERIC_STYLES = {
    ("microwave", "keypad"): {"cook_time"},
    ("oven", "range_keypad"): {"oven_temp"},
    ("bread_machine", "lcd_keys"): {"delay"},
    ("washing_machine", "dial_off"): {"spin_speed"},
    ("washing_machine", "dial_power"): {"spin_speed"},
}
NUMERIC_TYPES = {"number", "duration", "time"}


def first_of_style(category: str, style: str, *, numeric: bool = True, limit: int = 60) -> dict:
    """The first instance of `category` in `style` (with a numeric variable when `numeric`)."""
    for index in range(limit):
        hag = build_instance(category, index, 0)
        has = any(v.get("type") in NUMERIC_TYPES for v in hag.get("variables", []))
        if hag["instance"]["style"] == style and has == numeric:
            return hag
    raise AssertionError(f"no {category} {style} instance in the first {limit}")


def kettle_with_steppers() -> dict:
    """A variable-temperature kettle whose -/+ keys step a numeric target temperature."""
    return first_of_style("kettle", "base_presets")


@pytest.mark.parametrize("category, style", sorted(NUMERIC_STYLES))
def test_numeric_styles_are_valid_v2_files(category: str, style: str) -> None:
    hag = first_of_style(category, style)
    assert hag["schema_version"] == 2
    assert check_hag(hag) == []
    numeric = {v["id"] for v in hag["variables"] if v["type"] in NUMERIC_TYPES}
    assert numeric == NUMERIC_STYLES[(category, style)]
    assert dump_yaml(build_instance(category, hag["instance"]["index"], 0)) == dump_yaml(hag)  # same seed, same bytes


def test_instances_without_numeric_fields_stay_v1() -> None:
    for category, style in (("microwave", "mechanical"), ("oven", "mechanical"), ("washing_machine", "top_loader"),
                            ("toaster", "digital")):
        hag = first_of_style(category, style, numeric=False)
        assert hag["schema_version"] == 1, (category, style)
        assert not any(v.get("type") in NUMERIC_TYPES for v in hag.get("variables", []))


def test_a_stepper_key_is_one_arithmetic_line_in_a_plan() -> None:
    """A bread maker's delay and a kettle's temperature are reached by press(key, N), N from the distance."""
    bread = load_hag_dict(first_of_style("bread_machine", "lcd_keys"))
    tasks = tasks_for_hag(bread, SynthConfig(tasks_per_appliance=40, seed=1))
    delayed = [t for t in tasks if "delay" in t["goal_conditions"] and t["goal_conditions"]["delay"] != 0]
    assert delayed, "no task asks for a delay"
    sim = Simulator(bread)
    step = sim.numerics["delay"].step
    for task in delayed:
        keys = {p.name for p in bread.parts if p.id in ("timer_up", "timer_down")}
        presses = [a for a in task["plan"] if a["name"] == "press" and a["args"]["part"] in keys]
        assert len(presses) == 1, task["plan_text"]
        start = task["initial"]["delay"]
        assert presses[0]["args"]["count"] == abs(task["goal_conditions"]["delay"] - start) // step
    kettle = load_hag_dict(kettle_with_steppers())
    temps = [t for t in tasks_for_hag(kettle, SynthConfig(tasks_per_appliance=40, seed=1))
             if t["goal_conditions"].get("target_temperature") not in (None, t["initial"]["target_temperature"])]
    assert temps, "no kettle task sets the temperature"
    for task in temps:
        names = {p.name for p in kettle.parts if p.id in ("temp_up", "temp_down")}
        keys = [a for a in task["plan"] if a["name"] == "press" and a["args"]["part"] in names]
        assert len(keys) == 1, task["plan_text"]
        numeric = Simulator(kettle).numerics["target_temperature"]
        moved = abs(task["goal_conditions"]["target_temperature"] - task["initial"]["target_temperature"])
        assert keys[0]["args"]["count"] == moved // numeric.step


def test_a_keypad_time_is_typed_as_its_digits() -> None:
    micro = load_hag_dict(first_of_style("microwave", "keypad"))
    sim = Simulator(micro)
    numeric = sim.numerics["cook_time"]
    timed = [t for t in tasks_for_hag(micro, SynthConfig(tasks_per_appliance=40, seed=2)) if t["attributes"].get("duration")]
    assert timed
    digit_of = {p.name: p.edges[0].effects.append["cook_time"] for p in micro.parts
                if p.edges and "cook_time" in p.edges[0].effects.append}
    for task in timed:
        typed = "".join(digit_of[a["args"]["part"]] * a["args"]["count"] for a in task["plan"]
                        if a["name"] == "press" and a["args"]["part"] in digit_of)
        end = sim.run(sim.from_dict(task["initial"]), [Action.from_json(a) for a in task["plan"]])[0]
        value = end[sim.index["cook_time"]] if task["goal"]["status"] != "finished" else None
        wanted = numeric.digits_of(value) if value is not None else typed
        assert typed and typed.endswith(wanted), task["plan_text"]
        assert len(typed) <= numeric.max_digits


RANGE = re.compile(r"The (?P<name>[\w ]+) can be set from (?P<low>.+?) to (?P<high>.+?)(?: in steps of (?P<step>.+?))?"
                   r"(?:; after .+)?\.")


@pytest.mark.parametrize("category, style", sorted(NUMERIC_STYLES) + [("kettle", "base_presets")])
def test_manual_states_each_numeric_range_as_the_hag_declares_it(category: str, style: str) -> None:
    """Every numeric field is described once, with the HAG's min, max and (for keys that step) step."""
    hag = first_of_style(category, style)
    lex = Lexicon(hag)
    text = "\n".join(page_texts(hag))
    found = {m.group("name"): m for m in RANGE.finditer(text)}
    for var in hag["variables"]:
        if var["type"] not in NUMERIC_TYPES:
            continue
        numeric = numeric_from_dict(var)
        match = found.get(var["name"])
        assert match is not None, f"{hag['id']}: the manual never gives the range of the {var['name']}"
        assert match.group("low") == lex.numeric_text(var["id"], numeric.min)
        assert match.group("high") == lex.numeric_text(var["id"], numeric.max)
        if numeric.entry is None:
            assert match.group("step") == lex.step_words(var["id"])
        assert text.count(f"The {var['name']} can be set from") == 1


def test_manual_tells_what_a_stepper_press_does() -> None:
    hag = first_of_style("bread_machine", "lcd_keys")
    lex = Lexicon(hag)
    text = "\n".join(page_texts(hag)).lower()
    assert f"the timer delay goes up by one step ({lex.step_words('delay')})" in text
    assert f"the timer delay goes down by one step ({lex.step_words('delay')})" in text
    assert "{'" not in text and "0s" not in text.replace("10s", "")  # no raw conditions or literals leak


def test_numeric_words() -> None:
    hag = first_of_style("bread_machine", "lcd_keys")
    lex = Lexicon(hag)
    assert lex.numeric_text("delay", "8h30min") == "8 hours 30 minutes"
    assert lex.numeric_text("delay", 0) == "0 seconds"
    assert lex.atom("delay", {"ge": "1h"}) == "the timer delay is at least 1 hour"
    assert lex.atom("delay", {"ge": "1h"}, negate=True) == "the timer delay is less than 1 hour"
    micro = first_of_style("microwave", "keypad")
    assert Lexicon(micro).atom("cook_time", {"ge": "1s"}) == "a cooking time has been entered"
