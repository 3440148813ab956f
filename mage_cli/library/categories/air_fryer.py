"""Basket (drawer) air fryers, modelled on real air fryer manuals.

Three control styles:

- ``mechanical``: two-knob models (Philips HD92xx Viva, Tefal EasyFry Classic class): a
  temperature knob 80-200 C, a 0-30/0-60 min timer knob that also switches the fryer on, and the
  pan/basket drawer; pulling the drawer out stops heating until it is pushed back in.
- ``preset_touch``: touch-panel models (Cosori, Tower Vortx, Philips Essential digital class): a
  power key, a preset key cycling programs that each load a time and temperature, temperature
  +/- keys, start/pause and an optional shake-reminder key.
- ``dial_display``: display models with a rotary time dial (Instant Vortex, Ninja AF class):
  power, a program key (air fry, roast, bake, reheat, dehydrate) loading a temperature,
  temperature arrows, a time dial and start/stop; the last time set is kept after a batch.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "air_fryer"
BENCHMARK = True
DISPLAY_NAME = "air fryer"

# What the manual says about a air fryer beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="cooking",
    safety=(
        "Hot air escapes from the air outlet during use. Keep your hands and face away from it.",
        "Never fill the pan with oil or any other liquid; this appliance works with hot air.",
        "The pan and the basket become very hot. Always use the handle and place the pan on a "
        "heat-resistant surface.",
        "Do not cover the air inlet or the air outlet while the appliance is operating.",
        "If dark smoke comes out of the appliance, unplug it immediately and wait until the smoke stops "
        "before you remove the pan.",
        "Do not put food that is too large in the basket; it must not touch the heating element.",
    ),
    placement=(
        "Leave at least 10 cm of free space behind, beside and above the appliance.",
        "Do not place the appliance against a wall or under a wall cupboard.",
    ),
    first_use=(
        "Wash the pan and the basket in hot soapy water and dry them thoroughly.",
        "Run the empty appliance for 10 minutes at 200 degrees to remove manufacturing residues.",
    ),
    cleaning=(
        "Clean the pan and the basket after every use with hot water and a non-abrasive sponge.",
        "Soak the basket in hot soapy water for 10 minutes if food residues stick to it.",
        "Clean the heating element with a soft brush to remove food residues.",
    ),
    maintenance=("Check the basket coating regularly and stop using a basket with a damaged coating.",),
    trouble=(
        ("White smoke comes out of the appliance", "Greasy food is being prepared or fat remains in the pan",
         "Pour off excess fat and clean the pan after every use"),
        ("Fries are not crispy", "The potatoes contain too much water or the basket is overfilled",
         "Dry the fries well, fill the basket less and shake it halfway through"),
    ),
    tips=(
        "Shake the basket halfway through the cooking time for an even result.",
        "Smaller pieces need a slightly shorter cooking time than larger ones.",
    ),
)

DRAWER_NAMES = ["basket drawer", "pan drawer", "frying drawer", "drawer handle"]
TEMP_KNOB_NAMES = ["temperature knob", "temperature control knob", "temp dial"]
TIMER_NAMES = ["timer knob", "time control knob", "timer dial"]
POWER_NAMES = ["power button", "on/off key", "power key"]
PRESET_NAMES = ["preset button", "menu key", "program selector key", "preset key"]
PROGRAM_NAMES = ["function button", "program key", "cooking mode button"]
START_NAMES = ["start/pause button", "start/stop key", "start button"]
UP_NAMES = ["temperature + button", "temp up key", "temperature up arrow"]
DOWN_NAMES = ["temperature - button", "temp down key", "temperature down arrow"]
TIME_DIAL_NAMES = ["time dial", "control dial", "time adjust dial"]
SHAKE_NAMES = ["shake reminder button", "shake alert key"]
DISPLAY_NAMES = ["display", "digital display", "LED display", "touch panel display"]
FOODS = [("fries", "frozen fries"), ("wings", "chicken wings"), ("nuggets", "chicken nuggets"),
         ("vegetables", "vegetable pieces"), ("fish_fingers", "fish fingers")]
PRESETS = [("fries", "fries", 18, 200), ("chicken", "chicken", 25, 180), ("steak", "steak", 12, 200),
           ("fish", "fish", 10, 180), ("shrimp", "shrimp", 8, 160), ("cake", "cake", 30, 160),
           ("vegetables", "vegetables", 15, 180), ("bacon", "bacon", 8, 180), ("frozen", "frozen snacks", 14, 200)]
PROGRAMS = [("air_fry", "air fry", 200), ("roast", "roast", 190), ("bake", "bake", 160),
            ("reheat", "reheat", 170), ("dehydrate", "dehydrate", 60)]
COLOURS = ["#1a1a1a", "#f5f5f5", "#5a5a5a", "#7b8b6f", "#b03030", "#c7c2b8"]


def build(rng: random.Random) -> dict[str, Any]:
    """One air fryer: control style, names, ranges, programs and food drawn from `rng`."""
    style = rng.choice(["mechanical", "preset_touch", "dial_display"])
    drawer = tk.binary("drawer", tk.pick_name(rng, DRAWER_NAMES), "drawer", states=("in", "out"),
                       actions=("pull", "push"), labels=("pushed in", "pulled out"),
                       layout={"face": "front", "x": 0.12, "y": 0.45, "w": 0.76, "h": 0.5})
    body = {"mechanical": _mechanical, "preset_touch": _preset_touch, "dial_display": _dial_display}[style](rng)
    body["parts"].insert(0, drawer)
    body["variables"].insert(0, tk.status_var(with_paused=True))
    rules = body["logic"].setdefault("rules", [])
    rules.append(tk.rule("drawer_out_pauses", {"drawer": "out", "status": "running"}, {"status": "paused"}))
    if style != "mechanical" and rng.random() < 0.5:
        # Many digital models resume by themselves once the drawer clicks back in.
        rules.append(tk.rule("drawer_back_resumes", {"drawer": "in", "status": "paused"}, {"status": "running"}))
    food_id, food_name = rng.choice(FOODS)
    body["objects"] = [{"id": food_id, "name": food_name, "initial": "counter", "locations": ["counter", "basket"]}]
    body["locations"] = [
        {"id": "counter", "name": "counter"},
        {"id": "basket", "name": rng.choice(["basket", "frying basket", "cooking basket"]),
         "access": {"drawer": "out"}, "inside": True},
    ]
    litres = rng.choice([2.2, 3.5, 4.1, 5.5, 6.2])
    watts = 1200 if litres < 3 else (1500 if litres < 5 else 1700)
    body["appearance"] = {"shape": rng.choice(["rounded_box", "cylinder"]),
                          "size": [round(0.26 + litres * 0.012, 3), round(0.3 + litres * 0.015, 3), round(0.29 + litres * 0.008, 3)],
                          "color": rng.choice(COLOURS), "panel": rng.choice(["top", "front"])}
    body["specs"] = {"Rated power": f"{watts} W", "Rated voltage": rng.choice(["220-240 V ~ 50/60 Hz", "120 V ~ 60 Hz"]),
                     "Basket capacity": f"{litres} L", "Temperature range": body.pop("_temp_range"),
                     "Timer": body.pop("_timer_range"), "Net weight": f"{round(3.5 + litres * 0.5, 1)} kg"}
    body["style"] = style
    return body


def _mechanical(rng: random.Random) -> dict[str, Any]:
    low, high, step = rng.choice([(80, 200, 10), (80, 200, 20), (60, 200, 20)])
    temp = tk.knob("temperature", tk.pick_name(rng, TEMP_KNOB_NAMES), tk.frange(low, high, step), unit="°C",
                   quantity="temperature", step_angle=rng.choice([20, 22.5]), label=lambda v: f"{v:g}°C",
                   initial_index=0, layout={"face": "front", "x": 0.12, "y": 0.08, "w": 0.2, "h": 0.2})
    tstep, top = rng.choice([(5, 30), (3, 30), (5, 60)])
    timer = tk.knob("timer", tk.pick_name(rng, TIMER_NAMES), tk.frange(0, top, tstep), unit="min", quantity="time",
                    step_angle=round(300 / (top / tstep), 3), label=lambda v: tk.minutes_label(v),
                    layout={"face": "front", "x": 0.68, "y": 0.08, "w": 0.2, "h": 0.2})
    zero = timer["states"]["nodes"][0]["id"]
    return {
        "parts": [temp, timer],
        "variables": [],
        "logic": {
            "rules": [
                tk.rule("timer_switches_on", {"timer": {"not": zero}, "drawer": "in", "status": ["idle", "finished"]},
                        {"status": "running"}),
                tk.rule("drawer_back_resumes", {"drawer": "in", "status": "paused", "timer": {"not": zero}},
                        {"status": "running"}),
                tk.rule("timer_zero_switches_off", {"timer": zero, "status": ["running", "paused"]}, {"status": "idle"}),
            ],
            "program": {"status": "status", "duration": {"part": "timer"}, "on_finish": {"set": {"timer": zero}}},
        },
        "_temp_range": f"{low}-{high} °C", "_timer_range": f"0-{top} min with auto shut-off",
    }


def _temperature(low: int, high: int, step: int) -> tuple[dict[str, Any], list[str]]:
    values = [f"t{v}" for v in range(low, high + 1, step)]
    var = tk.enum_var("set_temp", "set temperature", values, values[-1])
    var["display"] = {v: f"{v[1:]}°C" for v in values}
    return var, values


def _updown(rng: random.Random, values: list[str], layout_up: dict, layout_down: dict) -> list[dict[str, Any]]:
    """Temperature up/down keys stepping the set temperature; refused while the fryer is off."""
    up = tk.momentary("temp_up", tk.pick_name(rng, UP_NAMES), [
        {"action": "press", "when": {"set_temp": values[k]}, "effects": {"set": {"set_temp": values[k + 1]}}}
        for k in range(len(values) - 1)
    ], max_presses=len(values) - 1, layout=layout_up)
    down = tk.momentary("temp_down", tk.pick_name(rng, DOWN_NAMES), [
        {"action": "press", "when": {"set_temp": values[k]}, "effects": {"set": {"set_temp": values[k - 1]}}}
        for k in range(1, len(values))
    ], max_presses=len(values) - 1, layout=layout_down)
    return [up, down]


def _nearest(values: list[str], celsius: int) -> str:
    return min(values, key=lambda v: abs(int(v[1:]) - celsius))


def _start(rng: random.Random, ready: dict[str, Any], layout: dict) -> dict[str, Any]:
    return tk.momentary("start", tk.pick_name(rng, START_NAMES), [
        {"action": "press", "when": {"status": ["idle", "finished", "paused"]}, "requires": {"drawer": "in", **ready},
         "message": "push the basket drawer fully in first", "effects": {"set": {"status": "running"}}},
        {"action": "press", "when": {"status": "running"}, "effects": {"set": {"status": "paused"}}},
    ], max_presses=2, layout=layout)


def _power(rng: random.Random, layout: dict) -> dict[str, Any]:
    return tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}},
                           layout=layout)


def _preset_touch(rng: random.Random) -> dict[str, Any]:
    chosen = sorted(rng.sample(range(len(PRESETS)), rng.randint(4, 7)))
    presets = [PRESETS[k] for k in chosen]
    low, high, step = rng.choice([(80, 200, 10), (80, 200, 20), (60, 200, 20)])
    temp_var, temps = _temperature(low, high, step)
    options = [(pid, label) for pid, label, _, _ in presets]
    preset = tk.cyclic_button("preset", tk.pick_name(rng, PRESET_NAMES), options,
                              requires={"status": ["idle", "finished", "paused"]},
                              layout={"face": "top", "x": 0.1, "y": 0.55, "w": 0.16, "h": 0.16})
    graph = preset["states"]
    graph["unit"] = "min"
    graph["quantity"] = "preset time"
    for node, (_, _, minutes, _) in zip(graph["nodes"], presets):
        node["value"] = minutes
    for edge in graph["edges"]:
        celsius = next(c for pid, _, _, c in presets if pid == edge["to"])
        edge["effects"] = {"set": {"set_temp": _nearest(temps, celsius)}}
    temp_var["initial"] = _nearest(temps, presets[0][3])
    power = _power(rng, {"face": "top", "x": 0.42, "y": 0.08, "w": 0.16, "h": 0.16})
    keys = _updown(rng, temps, {"face": "top", "x": 0.62, "y": 0.35, "w": 0.14, "h": 0.14},
                   {"face": "top", "x": 0.24, "y": 0.35, "w": 0.14, "h": 0.14})
    start = _start(rng, {}, {"face": "top", "x": 0.42, "y": 0.72, "w": 0.16, "h": 0.16})
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["preset", "set_temp", "status"],
                         lit={"power": "on"}, layout={"face": "top", "x": 0.4, "y": 0.34, "w": 0.2, "h": 0.14})
    parts = [power, display, preset, *keys, start]
    if rng.random() < 0.5:
        parts.append(tk.binary("shake_reminder", tk.pick_name(rng, SHAKE_NAMES), "button", states=("off", "on"),
                               actions=("press", "press"), labels=("reminder off", "reminder on"),
                               layout={"face": "top", "x": 0.74, "y": 0.55, "w": 0.16, "h": 0.16}))
    return {
        "parts": parts,
        "variables": [temp_var],
        "logic": {
            "interlocks": [tk.interlock("power_off_blocks_keys", {"power": "off"},
                                        "the fryer is off; press the power key first", all_except=["power", "drawer"])],
            "program": {"status": "status", "duration": {"part": "preset"}},
        },
        "_temp_range": f"{low}-{high} °C", "_timer_range": "preset times " + ", ".join(f"{m} min" for _, _, m, _ in presets),
    }


def _dial_display(rng: random.Random) -> dict[str, Any]:
    chosen = sorted(rng.sample(range(len(PROGRAMS)), rng.randint(3, 5)))
    programs = [PROGRAMS[k] for k in chosen]
    low, high, step = rng.choice([(40, 200, 20), (60, 200, 20), (80, 200, 20)])
    temp_var, temps = _temperature(low, high, step)
    program = tk.cyclic_button("program", tk.pick_name(rng, PROGRAM_NAMES), [(i, label) for i, label, _ in programs],
                               requires={"status": ["idle", "finished"]},
                               layout={"face": "front", "x": 0.08, "y": 0.1, "w": 0.14, "h": 0.1})
    for edge in program["states"]["edges"]:
        celsius = next(c for i, _, c in programs if i == edge["to"])
        edge["effects"] = {"set": {"set_temp": _nearest(temps, celsius)}}
    temp_var["initial"] = _nearest(temps, programs[0][2])
    tstep, top = rng.choice([(5, 60), (2, 30), (5, 45)])
    dial = tk.knob("time_dial", tk.pick_name(rng, TIME_DIAL_NAMES), tk.frange(0, top, tstep), unit="min",
                   quantity="time", step_angle=15, label=lambda v: tk.minutes_label(v), kind="dial",
                   layout={"face": "front", "x": 0.42, "y": 0.06, "w": 0.16, "h": 0.18})
    zero = dial["states"]["nodes"][0]["id"]
    power = _power(rng, {"face": "front", "x": 0.78, "y": 0.04, "w": 0.12, "h": 0.08})
    keys = _updown(rng, temps, {"face": "front", "x": 0.24, "y": 0.04, "w": 0.12, "h": 0.08},
                   {"face": "front", "x": 0.24, "y": 0.24, "w": 0.12, "h": 0.08})
    start = _start(rng, {"time_dial": {"not": zero}}, {"face": "front", "x": 0.78, "y": 0.24, "w": 0.12, "h": 0.1})
    start["states"]["edges"][0]["message"] = "push the drawer in and set a cooking time first"
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["time_dial", "set_temp", "program", "status"],
                         lit={"power": "on"}, layout={"face": "front", "x": 0.38, "y": 0.26, "w": 0.24, "h": 0.14})
    return {
        "parts": [power, display, program, *keys, dial, start],
        "variables": [temp_var],
        "logic": {
            "interlocks": [tk.interlock("power_off_blocks_keys", {"power": "off"},
                                        "the display is off; press the power key first", all_except=["power", "drawer"])],
            "rules": [tk.rule("time_zero_stops", {"time_dial": zero, "status": ["running", "paused"]}, {"status": "idle"})],
            # Like the real units, the display keeps the last time set for the next batch.
            "program": {"status": "status", "duration": {"part": "time_dial"}},
        },
        "_temp_range": f"{low}-{high} °C", "_timer_range": f"1-{top} min",
    }
