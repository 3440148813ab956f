"""Microwave ovens: mechanical two-knob, dial-and-button, and keypad panels (modelled on real manuals)."""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk

CATEGORY = "microwave"
BENCHMARK = True
DISPLAY_NAME = "microwave oven"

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
    power = _power_button(rng, {"face": "front", "x": 0.72, "y": 0.2, "w": 0.2, "h": 0.06})
    keys = tk.keypad("cook_time", max_length=rng.choice([3, 4]), requires={"status": ["idle", "finished", "paused"]},
                     layout_origin=(0.72, 0.3), key_size=0.055)
    buttons = _start_stop(rng, {"cook_time": {"not": ""}},
                          {"face": "front", "x": 0.72, "y": 0.82, "w": 0.09, "h": 0.06},
                          {"face": "front", "x": 0.83, "y": 0.82, "w": 0.09, "h": 0.06}, ["cook_time"])
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["cook_time", "power_level", "status", "child_lock"],
                         layout={"face": "front", "x": 0.72, "y": 0.06, "w": 0.2, "h": 0.11})
    return {
        "parts": [display, power, *keys, *buttons],
        "variables": [tk.status_var(with_paused=True), tk.enum_var("child_lock", "child lock", ["off", "on"]),
                      tk.digits_var("cook_time", "cooking time", keys[0]["states"]["max_presses"])],
        "logic": {
            "interlocks": _child_lock_logic(rng),
            "rules": [tk.rule("door_pauses_cooking", {"door": "open", "status": "running"}, {"status": "paused"})],
            "program": {"status": "status", "duration": {"variable": "cook_time", "format": "mmss"},
                        "on_finish": {"clear": ["cook_time"]}},
        },
    }
