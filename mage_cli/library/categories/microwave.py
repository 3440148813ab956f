"""Microwave ovens: mechanical two-knob, dial-and-button, and keypad panels (modelled on real manuals)."""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "microwave"
BENCHMARK = True
DISPLAY_NAME = "microwave oven"

# What the manual says about a microwave beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="cooking",
    safety=(
        "Do not attempt to operate this oven with the door open: open-door operation can result in harmful "
        "exposure to microwave energy. Do not defeat or tamper with the safety interlocks.",
        "Do not place any object between the front face and the door, and do not allow soil or cleaner "
        "residue to accumulate on the sealing surfaces.",
        "Do not operate the oven if the door, the door hinges, the latches or the door seals are damaged.",
        "Liquids and other foods must not be heated in sealed containers since they are liable to explode.",
        "Microwave heating of beverages can result in delayed eruptive boiling; take care when handling the "
        "container and stir liquids before and after heating.",
        "Do not heat eggs in their shell or whole hard-boiled eggs; they may explode even after heating "
        "has ended.",
        "Do not use metal containers, cutlery or dishes with metallic trim; they may cause sparks.",
        "If smoke is emitted, keep the door closed and switch off or unplug the oven to stifle any flames.",
        "The contents of feeding bottles and baby food jars must be stirred or shaken and the temperature "
        "checked before consumption in order to avoid burns.",
    ),
    placement=(
        "Leave at least 20 cm of free space above the oven, 10 cm at the back and 5 cm at each side.",
        "Do not block the ventilation openings; do not place the oven in a cabinet unless it is designed "
        "for building in.",
        "Do not remove the feet from the bottom of the oven.",
    ),
    first_use=(
        "Place the roller ring in the recess at the bottom of the cavity and put the glass turntable on "
        "top, so that it engages with the drive coupling.",
        "Never operate the oven empty. For a first test, heat a cup of water for one minute.",
    ),
    cleaning=(
        "Clean the cavity after use with a damp cloth; food splashes left inside absorb microwave energy.",
        "Remove the turntable and the roller ring and wash them in warm soapy water.",
        "Keep the door seal and the sealing surfaces clean; wipe them with a damp cloth.",
        "To loosen stubborn dirt, heat a cup of water with a little lemon juice for several minutes and "
        "wipe the cavity afterwards.",
        "Do not remove the mica cover inside the cavity.",
    ),
    maintenance=(
        "Check the door and the door seal regularly for damage. Do not use the oven until a damaged door "
        "has been repaired by a qualified technician.",
        "Never remove the outer casing; there is high voltage inside.",
    ),
    trouble=(
        ("Sparks inside the cavity", "Metal objects or dishes with metal trim are in the oven",
         "Remove all metal and use only microwave-safe dishes"),
        ("The turntable does not rotate or is noisy", "The roller ring is dirty or not placed correctly",
         "Clean the roller ring and the cavity floor and place the turntable on the coupling"),
        ("Food is not heated evenly", "The food is too thick or was not stirred",
         "Stir or turn the food halfway through and let it stand for a few minutes"),
    ),
    tips=(
        "Use full power for boiling water and reheating drinks; use lower levels for defrosting and for "
        "delicate food such as sauces.",
        "Cover food with a microwave-safe lid to keep it moist and to avoid splashes.",
        "Let food stand for a minute or two after heating so that the heat spreads evenly.",
    ),
)

DOOR_NAMES = ["door", "oven door", "microwave door"]
START_NAMES = ["start button", "start/+30s button", "start key"]
STOP_NAMES = ["stop/cancel button", "stop button", "cancel button"]
POWER_NAMES = ["power level button", "power button", "power/clock button"]
TIMER_NAMES = ["timer knob", "time knob", "cooking time knob"]
POWER_KNOB_NAMES = ["power knob", "power selector", "function knob"]
TIME_DIAL_NAMES = ["time dial", "menu/time dial", "time selector"]
DISPLAY_NAMES = ["display", "digital display", "LED display", "time display"]
FOODS = [("popcorn", "popcorn bag"), ("soup", "bowl of soup"), ("plate", "dinner plate"), ("milk", "cup of milk")]


def build(rng: random.Random) -> dict[str, Any]:
    """One microwave: panel style, names, ranges and food drawn from `rng`."""
    style = rng.choice(["mechanical", "dial", "keypad"])
    door = tk.door("door", tk.pick_name(rng, DOOR_NAMES), aliases=["door"],
                   layout={"face": "front", "x": 0.04, "y": 0.08, "w": 0.62, "h": 0.84})
    food_id, food_name = rng.choice(FOODS)
    body = {"mechanical": _mechanical, "dial": _dial, "keypad": _keypad}[style](rng)
    body["parts"].insert(0, door)
    body["objects"] = [{"id": food_id, "name": food_name, "initial": "counter", "locations": ["counter", "turntable"]}]
    body["locations"] = [
        {"id": "counter", "name": "counter"},
        {"id": "turntable", "name": "turntable", "access": {"door": "open"}, "inside": True},
    ]
    watts = rng.choice([700, 800, 900, 1000, 1100])
    body["appearance"] = {"shape": "box", "size": [round(rng.uniform(0.44, 0.56), 3), round(rng.uniform(0.26, 0.33), 3),
                                                   round(rng.uniform(0.33, 0.42), 3)],
                          "color": rng.choice(["#d9d9d9", "#2b2b2b", "#f4f4f0", "#8a8d91"]), "panel": "right"}
    body["specs"] = {"Rated microwave power output": f"{watts} W", "Rated voltage": "230 V ~ 50 Hz",
                     "Oven capacity": f"{rng.choice([17, 20, 23, 25, 28])} L", "Turntable diameter": f"{rng.choice([245, 270, 315])} mm"}
    body["style"] = style
    return body


def _mechanical(rng: random.Random) -> dict[str, Any]:
    levels = rng.choice([
        [("low", "Low"), ("defrost", "Defrost"), ("med", "Med"), ("med_high", "MedHigh"), ("high", "High")],
        [("p10", "10%"), ("p30", "30%"), ("p50", "50%"), ("p80", "80%"), ("p100", "100%")],
    ])
    power = tk.dial("power_knob", tk.pick_name(rng, POWER_KNOB_NAMES), levels, step_angle=rng.choice([30, 45]),
                    wrap=False, layout={"face": "front", "x": 0.76, "y": 0.2, "w": 0.14, "h": 0.14})
    step = rng.choice([1, 2])
    top = rng.choice([10, 12, 20]) if step == 2 else rng.choice([8, 10, 12])
    values = tk.frange(0, top, step)
    timer = tk.knob("timer", tk.pick_name(rng, TIMER_NAMES), values, unit="min", quantity="time",
                    step_angle=rng.choice([20, 24, 30]), label=lambda v: tk.minutes_label(v),
                    layout={"face": "front", "x": 0.76, "y": 0.55, "w": 0.14, "h": 0.14})
    zero = timer["states"]["nodes"][0]["id"]
    return {
        "parts": [power, timer],
        "variables": [tk.status_var(with_paused=True)],
        "logic": {
            "rules": [
                tk.rule("timer_starts_cooking", {"timer": {"not": zero}, "door": "closed",
                                                 "status": ["idle", "finished", "paused"]}, {"status": "running"}),
                tk.rule("door_pauses_cooking", {"door": "open", "status": "running"}, {"status": "paused"}),
                tk.rule("timer_at_zero_stops", {"timer": zero, "status": ["running", "paused"]}, {"status": "idle"}),
            ],
            "program": {"status": "status", "duration": {"part": "timer"}, "on_finish": {"set": {"timer": zero}}},
        },
    }


def _start_stop(rng: random.Random, ready: dict[str, Any], layout_start: dict, layout_stop: dict,
                clear: list[str]) -> list[dict[str, Any]]:
    start = tk.momentary("start_button", tk.pick_name(rng, START_NAMES), [
        {"action": "press", "when": {"status": "paused"}, "requires": {"door": "closed"},
         "message": "close the door first", "effects": {"set": {"status": "running"}}},
        {"action": "press", "when": {"status": ["idle", "finished"]}, "requires": {"door": "closed", **ready},
         "message": "close the door and set a cooking time first", "effects": {"set": {"status": "running"}}},
    ], layout=layout_start)
    stop = tk.momentary("stop_button", tk.pick_name(rng, STOP_NAMES), [
        {"action": "press", "when": {"status": "running"}, "effects": {"set": {"status": "paused"}}},
        {"action": "press", "when": {"status": ["paused", "idle", "finished"]},
         "effects": {"set": {"status": "idle"}, **({"clear": clear} if clear else {})}},
        {"action": "hold", "duration": "3s", "when": {"child_lock": "off", "status": ["idle", "finished"]},
         "effects": {"set": {"child_lock": "on"}}},
        {"action": "hold", "duration": "3s", "when": {"child_lock": "on"}, "effects": {"set": {"child_lock": "off"}}},
    ], layout=layout_stop)
    return [start, stop]


def _power_button(rng: random.Random, layout: dict) -> dict[str, Any]:
    levels = rng.choice([[100, 80, 60, 40, 20], [100, 90, 70, 50, 30, 10], [100, 70, 50, 30]])
    return tk.cyclic_button("power_level", tk.pick_name(rng, POWER_NAMES),
                            [(f"p{v}", f"{v}%") for v in levels], requires={"status": ["idle", "finished"]},
                            layout=layout)


def _child_lock_logic(rng: random.Random) -> list[dict[str, Any]]:
    return [tk.interlock("child_lock_blocks_keys", {"child_lock": "on"},
                         "the child lock is on; hold Stop for 3 seconds to release it", all_except=["stop_button", "door"])]


def _dial(rng: random.Random) -> dict[str, Any]:
    power = _power_button(rng, {"face": "front", "x": 0.74, "y": 0.22, "w": 0.18, "h": 0.07})
    top = rng.choice([8, 10, 12])
    values = tk.frange(0, top, 1)
    dial = tk.knob("time_dial", tk.pick_name(rng, TIME_DIAL_NAMES), values, unit="min", quantity="time",
                   step_angle=rng.choice([15, 20, 30]), label=lambda v: tk.minutes_label(v), kind="dial",
                   requires={"status": ["idle", "finished", "paused"]},
                   layout={"face": "front", "x": 0.75, "y": 0.38, "w": 0.16, "h": 0.16})
    zero = dial["states"]["nodes"][0]["id"]
    buttons = _start_stop(rng, {"time_dial": {"not": zero}},
                          {"face": "front", "x": 0.74, "y": 0.62, "w": 0.18, "h": 0.07},
                          {"face": "front", "x": 0.74, "y": 0.74, "w": 0.18, "h": 0.07}, [])
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["time_dial", "power_level", "status", "child_lock"],
                         layout={"face": "front", "x": 0.74, "y": 0.07, "w": 0.18, "h": 0.11})
    return {
        "parts": [display, power, dial, *buttons],
        "variables": [tk.status_var(with_paused=True), tk.enum_var("child_lock", "child lock", ["off", "on"])],
        "logic": {
            "interlocks": _child_lock_logic(rng),
            "rules": [tk.rule("door_pauses_cooking", {"door": "open", "status": "running"}, {"status": "paused"})],
            "program": {"status": "status", "duration": {"part": "time_dial"},
                        "on_finish": {"set": {"time_dial": zero}}},
        },
    }


def _keypad(rng: random.Random) -> dict[str, Any]:
    """Number pad panel (HAG v2): the typed digits are the cooking time, a numeric field read as m:ss."""
    power = _power_button(rng, {"face": "front", "x": 0.72, "y": 0.2, "w": 0.2, "h": 0.06})
    digits = rng.choice([3, 4])
    keys = tk.keypad("cook_time", max_length=digits, requires={"status": ["idle", "finished", "paused"]},
                     layout_origin=(0.72, 0.3), key_size=0.055)
    buttons = _start_stop(rng, {"cook_time": {"ge": "1s"}},
                          {"face": "front", "x": 0.72, "y": 0.82, "w": 0.09, "h": 0.06},
                          {"face": "front", "x": 0.83, "y": 0.82, "w": 0.09, "h": 0.06}, ["cook_time"])
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["cook_time", "power_level", "status", "child_lock"],
                         layout={"face": "front", "x": 0.72, "y": 0.06, "w": 0.2, "h": 0.11})
    cook_time = tk.numeric_var("cook_time", "cooking time", "duration", "0s", "9min59s" if digits == 3 else "99min59s",
                               step="1s", entry="mmss", max_digits=digits, fmt="mmss")
    return {
        "parts": [display, power, *keys, *buttons],
        "variables": [tk.status_var(with_paused=True), tk.enum_var("child_lock", "child lock", ["off", "on"]),
                      cook_time],
        "logic": {
            "interlocks": _child_lock_logic(rng),
            "rules": [tk.rule("door_pauses_cooking", {"door": "open", "status": "running"}, {"status": "paused"})],
            "program": {"status": "status", "duration": {"variable": "cook_time"},
                        "on_finish": {"clear": ["cook_time"]}},
        },
    }
