"""Electric hot pots, modelled on real hot pot / multi-cooker pot manuals.

Three styles:

- ``dial``: basic electric hot pots (Dezin, Tayama, Aroma class): a heat control dial
  Off/Keep warm/1-5 or Low-High with a pilot light, an optional power switch and a glass lid.
- ``digital``: touch-control hot pots (Midea, Joyoung, Liven class): a power key, a function key
  cycling hot pot/stir fry/steam/soup/keep warm, power level +/- keys and a Timer key whose
  countdown switches the pot off at the end.
- ``dual_zone``: divided "yin-yang" twin hot pots: a main rocker switch and one heat knob per
  half, with food placed in either half.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "hot_pot"
BENCHMARK = True
DISPLAY_NAME = "electric hot pot"

# What the manual says about a hot pot beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="heating",
    safety=(
        "The pot, the lid and the contents become very hot. Use the handles and keep children away.",
        "Never operate the hot pot empty.",
        "Do not fill the pot above the MAX mark; boiling liquid may overflow.",
        "Place the hot pot on the table before filling it and do not move it while it contains hot food.",
        "Keep the cord away from where people sit or walk around the table.",
    ),
    placement=("Use the hot pot on a stable, heat-resistant table away from the table edge.",),
    first_use=("Boil water in the pot once and discard it before preparing food.",),
    cleaning=(
        "Let the pot cool completely, empty it and wash the inside with warm soapy water.",
        "Wipe the base with a damp cloth; never immerse the base or the control unit.",
    ),
    maintenance=("Remove scale deposits with a solution of water and vinegar.",),
    trouble=(
        ("The contents do not get hot", "The temperature setting is too low",
         "Turn the control to a higher setting"),
        ("Liquid boils over", "The pot is too full or the setting is too high",
         "Reduce the level and choose a lower setting"),
    ),
    tips=("Bring the broth to the boil on a high setting, then reduce it to keep it simmering.",),
)

LID_NAMES = ["glass lid", "lid", "tempered glass lid"]
DIAL_NAMES = ["heat control dial", "temperature dial", "heat selector", "control knob"]
ROCKER_NAMES = ["power switch", "on/off switch", "main switch"]
POWER_NAMES = ["power button", "on/off key", "power key"]
FUNCTION_NAMES = ["function button", "menu key", "mode key"]
PLUS_NAMES = ["+ button", "level up key", "power + key"]
MINUS_NAMES = ["- button", "level down key", "power - key"]
TIMER_NAMES = ["timer button", "timer key", "countdown key"]
DISPLAY_NAMES = ["display", "LED display", "power level display", "digital display"]
FOODS = [("beef", "sliced beef"), ("noodles", "noodles"), ("tofu", "tofu cubes"), ("dumplings", "dumplings"),
         ("vegetables", "leafy vegetables"), ("meatballs", "fish balls")]
COLOURS = ["#b22222", "#f2f2f2", "#222222", "#d4a017", "#6c7a89", "#e6e0d4"]


def build(rng: random.Random) -> dict[str, Any]:
    """One hot pot: style, heat levels, names, food and looks drawn from `rng`."""
    style = rng.choice(["dial", "digital", "dual_zone"])
    lid = tk.lid_lift("lid", tk.pick_name(rng, LID_NAMES), labels=("on the pot", "lifted off"),
                      layout={"face": "top", "x": 0.1, "y": 0.1, "w": 0.8, "h": 0.8})
    body = {"dial": _dial, "digital": _digital, "dual_zone": _dual_zone}[style](rng)
    body["parts"].insert(0, lid)
    food_id, food_name = rng.choice(FOODS)
    if style == "dual_zone":
        sections = [("left_half", rng.choice(["left half", "spicy side"])),
                    ("right_half", rng.choice(["right half", "mild side"]))]
    else:
        sections = [("pot", rng.choice(["pot", "cooking pot", "inner pot"]))]
    body["objects"] = [{"id": food_id, "name": food_name, "initial": "counter",
                        "locations": ["counter", *[s for s, _ in sections]]}]
    body["locations"] = [{"id": "counter", "name": rng.choice(["plate", "serving plate", "counter"])}] + [
        {"id": sid, "name": name, "access": {"lid": "up"}, "inside": True} for sid, name in sections]
    litres = rng.choice([2.5, 3.0, 4.0, 5.0, 6.0])
    watts = rng.choice([1000, 1200, 1350, 1500, 1800, 2100])
    diameter = round(0.26 + litres * 0.012, 3)
    body["appearance"] = {"shape": "round_pot", "size": [diameter, diameter, round(0.14 + litres * 0.01, 3)],
                          "color": rng.choice(COLOURS), "panel": "front"}
    body["specs"] = {"Rated power": f"{watts} W", "Rated voltage": rng.choice(["220 V ~ 50 Hz", "220-240 V ~ 50/60 Hz", "120 V ~ 60 Hz"]),
                     "Capacity": f"{litres} L", "Pot diameter": f"{round(diameter * 100)} cm",
                     "Coating": rng.choice(["non-stick", "stainless steel", "ceramic non-stick"])}
    body["style"] = style
    return body


def _levels(rng: random.Random, prefix: str = "") -> list[tuple[str, str]]:
    """Heat dial positions as printed on real dials."""
    scheme = rng.choice(["numbers", "words", "warm_numbers"])
    if scheme == "words":
        options = [("off", "off"), ("low", "low"), ("medium", "medium"), ("high", "high")]
    elif scheme == "numbers":
        options = [("off", "off")] + [(f"l{k}", str(k)) for k in range(1, rng.choice([5, 6]) + 1)]
    else:
        options = [("off", "off"), ("warm", "keep warm")] + [(f"l{k}", str(k)) for k in range(1, 6)] + [("max", "max")]
    if prefix:
        options = [(i, f"{prefix} {label}") for i, label in options]
    return options


def _dial(rng: random.Random) -> dict[str, Any]:
    dial = tk.dial("heat", tk.pick_name(rng, DIAL_NAMES), _levels(rng), step_angle=rng.choice([30, 36, 45]), wrap=False,
                   layout={"face": "front", "x": 0.4, "y": 0.55, "w": 0.2, "h": 0.3})
    parts = [dial]
    if rng.random() < 0.5:
        parts.append(tk.rocker("power", tk.pick_name(rng, ROCKER_NAMES), labels=("O", "I"),
                               layout={"face": "front", "x": 0.68, "y": 0.62, "w": 0.1, "h": 0.16}))
    return {"parts": parts, "variables": [], "logic": {}}


def _digital(rng: random.Random) -> dict[str, Any]:
    functions = rng.choice([
        [("hotpot", "hot pot"), ("stir_fry", "stir fry"), ("steam", "steam"), ("soup", "soup"), ("warm", "keep warm")],
        [("hotpot", "hot pot"), ("fry", "fry"), ("stew", "stew"), ("warm", "keep warm")],
        [("hotpot", "hot pot"), ("boil", "rapid boil"), ("simmer", "simmer")],
    ])
    top = rng.choice([5, 6, 8])
    level_values = [f"p{k}" for k in range(1, top + 1)]
    level = tk.enum_var("power_level", "power level", level_values, level_values[top // 2])
    level["display"] = {v: v.upper() for v in level_values}
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES),
                            effects_off={"set": {"status": "idle", "timer": "off"}},
                            layout={"face": "front", "x": 0.72, "y": 0.6, "w": 0.12, "h": 0.14})
    function = tk.cyclic_button("function", tk.pick_name(rng, FUNCTION_NAMES), functions,
                                layout={"face": "front", "x": 0.16, "y": 0.6, "w": 0.12, "h": 0.14})
    plus = tk.momentary("level_up", tk.pick_name(rng, PLUS_NAMES), [
        {"action": "press", "when": {"power_level": level_values[k]}, "effects": {"set": {"power_level": level_values[k + 1]}}}
        for k in range(top - 1)
    ], max_presses=top - 1, layout={"face": "front", "x": 0.44, "y": 0.6, "w": 0.1, "h": 0.14})
    minus = tk.momentary("level_down", tk.pick_name(rng, MINUS_NAMES), [
        {"action": "press", "when": {"power_level": level_values[k]}, "effects": {"set": {"power_level": level_values[k - 1]}}}
        for k in range(1, top)
    ], max_presses=top - 1, layout={"face": "front", "x": 0.32, "y": 0.6, "w": 0.1, "h": 0.14})
    step, count = rng.choice([(30, 4), (15, 8), (10, 6), (30, 6)])
    minutes = [step * k for k in range(count + 1)]
    timer = tk.cyclic_button("timer", tk.pick_name(rng, TIMER_NAMES),
                             [("off", "timer off")] + [(f"m{m}", tk.minutes_label(m)) for m in minutes[1:]],
                             layout={"face": "front", "x": 0.58, "y": 0.6, "w": 0.1, "h": 0.14})
    timer["states"]["unit"] = "min"
    timer["states"]["quantity"] = "countdown"
    for node, m in zip(timer["states"]["nodes"], minutes):
        node["value"] = m
    timer["states"]["nodes"][0]["display"] = ""  # no countdown shown while the timer is off
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["power_level", "timer", "function", "status"],
                         lit={"power": "on"}, layout={"face": "front", "x": 0.36, "y": 0.32, "w": 0.28, "h": 0.2})
    return {
        "parts": [power, display, function, minus, plus, timer],
        "variables": [tk.status_var(), level],
        "logic": {
            "interlocks": [tk.interlock("power_off_blocks_keys", {"power": "off"},
                                        "the pot is switched off; press the power key first", all_except=["power", "lid"])],
            "rules": [
                tk.rule("timer_starts_countdown", {"power": "on", "timer": {"not": "off"}, "status": ["idle", "finished"]},
                        {"status": "running"}),
                tk.rule("timer_cleared_stops", {"timer": "off", "status": "running"}, {"status": "idle"}),
            ],
            "program": {"status": "status", "duration": {"part": "timer"},
                        "on_finish": {"set": {"status": "finished", "power": "off", "timer": "off"}}},
        },
    }


def _dual_zone(rng: random.Random) -> dict[str, Any]:
    words = rng.random() < 0.5
    left_options = _levels(rng, "left") if not words else [(i, f"left {label}") for i, label in
                                                            [("off", "off"), ("low", "low"), ("medium", "medium"), ("high", "high")]]
    right_options = [(i, label.replace("left", "right", 1)) for i, label in left_options]
    step = rng.choice([30, 45])
    left = tk.dial("left_heat", rng.choice(["left knob", "left zone dial", "left heat control"]), left_options,
                   step_angle=step, wrap=False, layout={"face": "front", "x": 0.12, "y": 0.55, "w": 0.18, "h": 0.28})
    right = tk.dial("right_heat", rng.choice(["right knob", "right zone dial", "right heat control"]), right_options,
                    step_angle=step, wrap=False, layout={"face": "front", "x": 0.7, "y": 0.55, "w": 0.18, "h": 0.28})
    rocker = tk.rocker("power", tk.pick_name(rng, ROCKER_NAMES), labels=("O", "I"),
                       layout={"face": "front", "x": 0.45, "y": 0.6, "w": 0.1, "h": 0.16})
    return {"parts": [rocker, left, right], "variables": [], "logic": {}}
