"""Countertop jug blenders: a mechanical speed dial, digital speed buttons, and a program selector
with start/stop.

Modelled on common blender manuals (Oster, Ninja and Vitamix style): the jar sits on the motor base
and the lid must be on before the motor runs (a safety switch stops the motor as soon as the jar
is lifted or the lid removed), a speed dial or Low/Medium/High keys, a Pulse control that runs
only while held, and preset programs (smoothie, ice crush, soup) that run for a fixed time and
stop by themselves.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "blender"
BENCHMARK = True
DISPLAY_NAME = "blender"

# What the manual says about a blender beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="blending",
    heat=False,
    safety=(
        "The blades are very sharp. Handle them with care when emptying the jar and when cleaning.",
        "Never put your hands or utensils into the jar while the blender is connected to the power supply.",
        "Always place the lid firmly on the jar before blending.",
        "Do not blend hot liquids above 60 degrees; pressure may build up and the lid may fly off.",
        "Wait until the blades have stopped completely before removing the jar from the base.",
        "Do not operate the blender empty.",
    ),
    placement=("Place the motor base on a dry, level surface; make sure the rubber feet are clean.",),
    first_use=("Wash the jar, the lid and the blade assembly in warm soapy water and rinse well.",),
    cleaning=(
        "For quick cleaning, fill the jar half with warm water and a drop of washing-up liquid and run "
        "the blender for a few seconds, then rinse.",
        "Clean the blade assembly with a brush; never touch the blades with your fingers.",
        "Wipe the motor base with a damp cloth.",
    ),
    maintenance=("Check the sealing ring of the blade assembly and replace it if it is damaged.",),
    trouble=(
        ("The blender does not start", "The jar or the lid is not fitted correctly",
         "Fit the jar on the base and close the lid until it locks"),
        ("The ingredients are not blended evenly", "The jar is overfilled or there is too little liquid",
         "Reduce the quantity or add some liquid"),
    ),
    tips=(
        "Put liquids in the jar first, then soft ingredients and finally ice or frozen fruit.",
        "Use the pulse function for short bursts when chopping.",
    ),
)

JAR_NAMES = ["jar", "blender jug", "glass jar", "blending container"]
LID_NAMES = ["lid", "jar lid", "lid with filler cap"]
DIAL_NAMES = ["speed dial", "speed control knob", "variable speed dial"]
POWER_NAMES = ["power button", "on/off button", "standby button"]
PULSE_NAMES = ["pulse button", "pulse key", "pulse switch"]
PROGRAM_NAMES = ["program dial", "program selector", "preset dial"]
START_NAMES = ["start/stop button", "start/stop switch", "start key"]
FOODS = [("fruit", ["strawberries", "banana slices", "frozen berries", "mango chunks"]),
         ("ice", ["ice cubes", "crushed ice"]),
         ("vegetables", ["chopped vegetables", "cooked vegetables"])]
COUNTER_NAMES = ["counter", "worktop", "chopping board"]
DISPLAY_NAMES = ["display", "LED display", "timer display", "control display"]
DISPLAY_LAYOUT = tk.lay("front", 0.3, 0.715, 0.4, 0.075)  # between the jar and the control row
PROGRAMS = [("smoothie", ["Smoothie", "Smoothies"], 50), ("ice_crush", ["Ice Crush", "Crush"], 30),
            ("frozen", ["Frozen Dessert", "Frozen Drink"], 55), ("soup", ["Hot Soup", "Soup"], 360),
            ("dips", ["Dips & Spreads", "Puree"], 60), ("clean", ["Self-Clean", "Clean"], 60)]
SAFETY = "the motor only runs with the jar locked on the base and the lid on"



def _panel(parts: list[dict[str, Any]]) -> None:
    """Lay controls out in a row on the front of the motor base."""
    count = len(parts)
    for k, part in enumerate(parts):
        cx = 0.1 + 0.8 * (k + 0.5) / count
        size = 0.16 if part["kind"] == "dial" else 0.11
        part["layout"] = tk.lay("front", cx - size / 2, 0.8, size, 0.12 if part["kind"] == "dial" else 0.08)


def _jar_and_lid(rng: random.Random) -> list[dict[str, Any]]:
    jar = tk.binary("jar", tk.pick_name(rng, JAR_NAMES), "other", states=("seated", "lifted"), actions=("lift", "lower"),
                    labels=("locked on base", "lifted off"), layout=tk.lay("front", 0.2, 0.08, 0.6, 0.62))
    lid = tk.binary("lid", tk.pick_name(rng, LID_NAMES), "lid", states=("fitted", "removed"), actions=("lift", "lower"),
                    labels=("fitted", "removed"), layout=tk.lay("top", 0.25, 0.25, 0.5, 0.5))
    return [jar, lid]


def _pulse(rng: random.Random, extra: dict[str, Any] | None = None) -> dict[str, Any]:
    requires = {"jar": "seated", "lid": "fitted", **(extra or {})}
    return tk.momentary("pulse", tk.pick_name(rng, PULSE_NAMES), [
        {"action": "hold", "duration": rng.choice(["1s", "2s"]), "requires": requires, "message": SAFETY},
    ])


def build(rng: random.Random) -> dict[str, Any]:
    """One blender: control style, speeds, programs and food drawn from `rng`."""
    style = rng.choice(["speed_dial", "speed_buttons", "program_dial"])
    body = {"speed_dial": _speed_dial, "speed_buttons": _speed_buttons, "program_dial": _program_dial}[style](rng)
    food_id, names = rng.choice(FOODS)
    body["objects"] = [{"id": food_id, "name": rng.choice(names), "initial": "counter", "locations": ["counter", "jar"]}]
    body["locations"] = [{"id": "counter", "name": tk.pick_name(rng, COUNTER_NAMES)},
                         {"id": "jar", "name": rng.choice(["inside the jar", "jar opening"]),
                          "access": {"lid": "removed"}, "inside": True}]
    watts = rng.choice([500, 600, 700, 1000, 1200, 1500])
    volume = rng.choice([1.25, 1.5, 1.75, 2.0])
    body["appearance"] = {"shape": "box", "size": [round(rng.uniform(0.17, 0.23), 3), round(rng.uniform(0.17, 0.23), 3),
                                                     round(rng.uniform(0.38, 0.5), 3)],
                          "color": rng.choice(["#222222", "#e0e0e0", "#9e1b32", "#3d4f5c", "#ffffff"]),
                          "panel": "front"}
    body["specs"] = {"Rated power": f"{watts} W", "Jar capacity": f"{volume:g} L",
                     "Rated voltage": rng.choice(["220-240 V ~ 50/60 Hz", "230 V ~ 50 Hz", "120 V ~ 60 Hz"]),
                     "Jar material": rng.choice(["glass", "Tritan copolyester", "BPA-free plastic"]),
                     "Maximum continuous operation": rng.choice(["1 min", "2 min", "3 min"])}
    body["style"] = style
    return body


def _speed_dial(rng: random.Random) -> dict[str, Any]:
    """Mechanical speed dial (off plus 3-5 speeds) and a pulse button."""
    speeds = rng.choice([[("low", "low"), ("medium", "medium"), ("high", "high")],
                         [(f"speed_{k}", str(k)) for k in range(1, 4)],
                         [(f"speed_{k}", str(k)) for k in range(1, 6)]])
    dial = tk.dial("speed", tk.pick_name(rng, DIAL_NAMES), [("off", "off")] + speeds,
                   step_angle=rng.choice([30, 45]), wrap=False)
    for edge in dial["states"]["edges"]:
        if edge["from"] == "off":
            edge["requires"] = {"jar": "seated", "lid": "fitted"}
            edge["message"] = SAFETY
    parts = _jar_and_lid(rng)
    controls = [dial, _pulse(rng, {"speed": "off"})]
    _panel(controls)
    return {
        "parts": parts + controls,
        "variables": [tk.enum_var("motor", "motor", ["stopped", "running"])],
        "logic": {"rules": [
            tk.rule("motor_runs", {"speed": {"not": "off"}, "jar": "seated", "lid": "fitted"}, {"motor": "running"}),
            tk.rule("dial_off_stops", {"speed": "off"}, {"motor": "stopped"}),
            tk.rule("jar_lifted_stops", {"jar": "lifted"}, {"motor": "stopped"}),
            tk.rule("lid_off_stops", {"lid": "removed"}, {"motor": "stopped"}),
        ]},
    }


def _speed_buttons(rng: random.Random) -> dict[str, Any]:
    """Digital base: power button, one key per speed (press again to stop), pulse, optional auto program."""
    levels = rng.choice([["low", "medium", "high"], ["low", "high"], ["1", "2", "3"]])
    ready = {"power": "on", "jar": "seated", "lid": "fitted"}
    has_program = rng.random() < 0.5
    values = ["off"] + [tk.slug(v) for v in levels]
    power_off = {"speed": "off", **({"status": "idle"} if has_program else {})}
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": power_off})
    keys = []
    for level in levels:
        sid = tk.slug(level)
        stop_program = {"status": "idle"} if has_program else {}
        name = f"{level} button" if not level.isdigit() else f"speed {level} button"
        keys.append(tk.momentary(f"speed_{sid}", name, [
            {"action": "press", "when": {"speed": sid}, "effects": {"set": {"speed": "off"}}},
            {"action": "press", "when": {"speed": {"not": sid}}, "requires": ready, "message": SAFETY,
             "effects": {"set": {"speed": sid, **stop_program}}},
        ]))
    controls = [power, *keys, _pulse(rng, {"power": "on"})]
    variables = [tk.enum_var("speed", "motor speed", values)]
    rules = [tk.rule("jar_lifted_stops", {"jar": "lifted"}, {"speed": "off"}),
             tk.rule("lid_off_stops", {"lid": "removed"}, {"speed": "off"})]
    logic: dict[str, Any] = {"rules": rules}
    if has_program:
        pid, labels, seconds = PROGRAMS[rng.choice([0, 1, 2])]
        label = rng.choice(labels)
        controls.insert(1, tk.momentary("auto_program", f"{label.lower()} button", [
            {"action": "press", "when": {"status": "running"}, "effects": {"set": {"status": "idle"}}},
            {"action": "press", "when": {"status": ["idle", "finished"]}, "requires": ready, "message": SAFETY,
             "effects": {"set": {"status": "running", "speed": "off"}}},
        ]))
        variables.append(tk.status_var())
        rules += [tk.rule("jar_lifted_ends_program", {"jar": "lifted", "status": ["running", "finished"]}, {"status": "idle"}),
                  tk.rule("lid_off_ends_program", {"lid": "removed", "status": ["running", "finished"]}, {"status": "idle"})]
        logic["program"] = {"status": "status", "duration": {"value": f"{seconds}s"},
                            "on_finish": {"set": {"status": "finished"}}}
    _panel(controls)
    shows = ["speed"] + (["status"] if has_program else [])
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), shows, lit={"power": "on"}, layout=DISPLAY_LAYOUT)
    return {
        "parts": _jar_and_lid(rng) + [display] + controls, "variables": variables,
        "logic": {"interlocks": [tk.interlock("power_off_blocks_keys", {"power": "off"},
                                              "the blender is in standby; press the power button first",
                                              all_except=["power", "jar", "lid"])], **logic},
    }


def _program_dial(rng: random.Random) -> dict[str, Any]:
    """Program selector dial with timed presets, a start/stop switch and pulse (Vitamix style)."""
    count = rng.randint(3, 5)
    chosen = sorted(rng.sample(range(len(PROGRAMS)), count))
    options = [(PROGRAMS[k][0], rng.choice(PROGRAMS[k][1])) for k in chosen]
    seconds = [float(PROGRAMS[k][2]) for k in chosen]
    dial = tk.dial("program", tk.pick_name(rng, PROGRAM_NAMES), options, step_angle=rng.choice([30, 40, 45]),
                   wrap=False, values=seconds, unit="s", requires={"status": ["idle", "finished"]})
    for edge in dial["states"]["edges"]:
        edge["message"] = "stop the blender before choosing another program"
    ready = {"jar": "seated", "lid": "fitted"}
    start = tk.momentary("start", tk.pick_name(rng, START_NAMES), [
        {"action": "press", "when": {"status": "running"}, "effects": {"set": {"status": "idle"}}},
        {"action": "press", "when": {"status": ["idle", "finished"]}, "requires": ready, "message": SAFETY,
         "effects": {"set": {"status": "running"}}},
    ])
    controls = [dial, start, _pulse(rng, {"status": ["idle", "finished"]})]
    _panel(controls)
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["program", "status"], layout=DISPLAY_LAYOUT)
    return {
        "parts": _jar_and_lid(rng) + [display] + controls,
        "variables": [tk.status_var()],
        "logic": {
            "rules": [
                tk.rule("jar_lifted_stops", {"jar": "lifted", "status": "running"}, {"status": "idle"}),
                tk.rule("lid_off_stops", {"lid": "removed", "status": "running"}, {"status": "idle"}),
                tk.rule("lid_off_after_program", {"lid": "removed", "status": "finished"}, {"status": "idle"}),
            ],
            "program": {"status": "status", "duration": {"part": "program"}, "on_finish": {"set": {"status": "finished"}}},
        },
    }
