"""Tumble dryers, modelled on real owner's manuals of three kinds of machine.

- ``condenser_dial``: condenser dryers with an endless programme selector that is also the
  main switch (Off position) and carries the dryness levels (Bosch/Siemens Serie 4 style), a
  Start/Pause key, a child-lock key held for 3 seconds, the water container drawer and the
  fluff (lint) filter in the door opening.
- ``heat_pump_touch``: heat-pump dryers with an On/Off key, a programme dial or programme key,
  a dryness-level key, Start/Pause, child lock, water tank and lint filter (Beko/Samsung/LG style).
- ``vented_mechanical``: vented timer dryers with a clockwise-only timer knob, a heat selector
  switch and a push-to-start button (Hotpoint/White Knight/Creda style).

The drum is loaded through the door (laundry object); opening the door pauses a running
programme, the filter can only be pulled out with the door open and the door will not close
while it is out, and the start key is refused until door, filter and water tank are in place.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "clothes_dryer"
BENCHMARK = False
DISPLAY_NAME = "tumble dryer"

# What the manual says about a clothes dryer beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="the drying programme",
    fixed=True,
    safety=(
        "Clean the lint filter after every drying cycle; accumulated lint is a fire hazard.",
        "Do not dry items that have been cleaned with flammable solvents or that are stained with oil.",
        "Do not dry foam rubber, rubber-backed items or shower caps.",
        "Never stop the dryer before the end of the cycle unless all items are removed quickly and "
        "spread out to dissipate the heat.",
        "Keep children and pets away from the open drum.",
    ),
    placement=(
        "Make sure that the air can circulate freely around the dryer; do not install it behind a "
        "lockable door.",
        "Install the dryer in a room with a temperature between 5 and 35 degrees.",
    ),
    first_use=("Wipe the drum with a damp cloth before the first drying cycle.",),
    cleaning=(
        "Clean the lint filter after each cycle.",
        "Empty the water container after each cycle (condenser dryers).",
        "Clean the heat exchanger regularly as described on the door.",
    ),
    maintenance=("Have the exhaust duct checked for blockages once a year.",),
    trouble=(
        ("The laundry is still damp", "The lint filter is blocked or the drum was overloaded",
         "Clean the lint filter and dry smaller loads"),
        ("The dryer stops during the cycle", "The water container is full",
         "Empty the water container and restart"),
    ),
    tips=("Spin the laundry at a high speed in the washing machine to shorten the drying time.",),
)

DOOR_NAMES = ["door", "loading door", "dryer door", "porthole door"]
DIAL_NAMES = ["programme selector", "program dial", "programme dial", "program selector knob"]
START_NAMES = ["start/pause button", "start/pause key", "start button", "start/pause touch key"]
LOCK_NAMES = ["child lock button", "child lock key", "key lock button"]
FILTER_NAMES = ["lint filter", "fluff filter", "lint screen", "fluff filter cartridge"]
TANK_NAMES = ["water tank", "water container", "condensed water drawer", "water reservoir drawer"]
DRYNESS_NAMES = ["dryness level button", "dryness button", "drying level key", "dry level button"]
POWER_NAMES = ["on/off button", "power button", "on/off key"]
TIMER_NAMES = ["timer knob", "drying time dial", "timer dial", "time selector knob"]
HEAT_NAMES = ["heat selector", "heat setting switch", "temperature switch"]
PUSH_START_NAMES = ["start button", "push to start button", "start push button"]
LOW_HEAT_NAMES = ["low heat button", "gentle dry button", "delicate heat button"]
CREASE_NAMES = ["anti-crease button", "crease guard button", "wrinkle care button"]
PROGRAM_KEY_NAMES = ["programme key", "program button", "programme select key"]
LAUNDRY = [("laundry", "load of laundry"), ("towels", "wet towels"), ("washing", "damp washing"),
           ("bedding", "bed linen")]
BASKET_NAMES = ["laundry basket", "washing basket", "laundry hamper"]

# (id, label choices, estimated minutes for a full load)
DRYNESS_PROGRAMS = [
    ("cotton_extra", ["cotton extra dry", "cottons extra dry"], 150),
    ("cotton_cupboard", ["cotton cupboard dry", "cottons cupboard dry"], 135),
    ("cotton_iron", ["cotton iron dry", "cottons iron dry"], 115),
]
FABRIC_PROGRAMS = [
    ("synthetics", ["synthetics", "easy care"], 75),
    ("mixed", ["mixed load", "mix"], 90),
    ("delicates", ["delicates", "delicate"], 45),
    ("wool", ["wool finish", "wool refresh"], 10),
    ("shirts", ["shirts", "shirts 15'"], 40),
    ("towels_prog", ["towels", "bath towels"], 140),
    ("outdoor", ["outdoor", "sportswear"], 50),
    ("refresh", ["refresh", "steam refresh"], 20),
]
TIMED = [("timed_20", "timed 20 min", 20), ("timed_40", "timed 40 min", 40), ("timed_60", "timed 60 min", 60),
         ("timed_90", "timed 90 min", 90)]
COLORS = ["#f5f5f3", "#e9eaec", "#c9ccd0", "#3a3d42", "#ffffff"]



def build(rng: random.Random) -> dict[str, Any]:
    """One tumble dryer: style, names, programmes and ranges drawn from `rng`."""
    style = rng.choice(["condenser_dial", "heat_pump_touch", "vented_mechanical"])
    door = tk.door("door", tk.pick_name(rng, DOOR_NAMES), layout=tk.lay("front", 0.2, 0.24, 0.6, 0.66))
    lint = tk.binary("lint_filter", tk.pick_name(rng, FILTER_NAMES), "other", states=("in", "out"),
                     actions=("pull", "push"), requires={"door": "open"},
                     layout=tk.lay("inside", 0.38, 0.74, 0.24, 0.12, behind="door"))
    for edge in lint["states"]["edges"]:
        edge["message"] = "the filter sits in the door opening; open the door first"
    # The door cannot be shut over a pulled-out filter.
    door["states"]["edges"][1]["requires"] = {"lint_filter": "in"}
    door["states"]["edges"][1]["message"] = "push the lint filter back in before closing the door"
    body = {"condenser_dial": _condenser_dial, "heat_pump_touch": _heat_pump_touch,
            "vented_mechanical": _vented_mechanical}[style](rng)
    body["parts"] = [door, *body["parts"], lint]
    rules = body["logic"].setdefault("rules", [])
    rules.insert(0, tk.rule("door_open_pauses", {"door": "open", "status": "running"}, {"status": "paused"}))
    rules.insert(1, tk.rule("door_open_ends_finished", {"door": "open", "status": "finished"}, {"status": "idle"}))
    laundry_id, laundry_name = rng.choice(LAUNDRY)
    # Nor over an arm still reaching into the drum.
    door["states"]["edges"][1]["requires"][laundry_id] = {"not": "held:drum"}
    door["states"]["edges"][1]["message"] = "push the lint filter back in and clear the door opening before closing"
    body["objects"] = [{"id": laundry_id, "name": laundry_name, "initial": "basket", "locations": ["basket", "drum"]}]
    body["locations"] = [
        {"id": "basket", "name": tk.pick_name(rng, BASKET_NAMES)},
        {"id": "drum", "name": "drum", "access": {"door": "open"}, "inside": True},
    ]
    capacity = rng.choice([7, 8, 9]) if style != "vented_mechanical" else rng.choice([6, 7, 8])
    body["appearance"] = {"shape": "box",
                          "size": [round(rng.uniform(0.596, 0.6), 3), round(rng.uniform(0.55, 0.66), 3),
                                   round(rng.uniform(0.84, 0.85), 3)],
                          "color": rng.choice(COLORS), "panel": "top"}
    specs = {"Drying capacity": f"{capacity} kg", "Rated voltage": "220-240 V ~ 50 Hz",
             "Dimensions (H x W x D)": f"{rng.choice([84.2, 85.0, 84.5])} x 59.8 x {rng.choice([54.0, 60.9, 63.6, 65.2])} cm"}
    if style == "vented_mechanical":
        specs.update({"Type": "vented", "Rated power": f"{rng.choice([2200, 2500, 2600])} W",
                      "Energy efficiency class": rng.choice(["B", "C"]),
                      "Maximum drying time": f"{body.pop('_max_time')} min"})
    elif style == "condenser_dial":
        specs.update({"Type": "condenser", "Rated power": f"{rng.choice([2300, 2500, 2800])} W",
                      "Energy efficiency class": "B",
                      "Water container capacity": f"{rng.choice([4.2, 4.8, 5.0])} L"})
    else:
        specs.update({"Type": "heat pump", "Rated power": f"{rng.choice([700, 800, 900, 1000])} W",
                      "Energy efficiency class": rng.choice(["A+", "A++", "A+++"]),
                      "Water container capacity": f"{rng.choice([4.2, 4.8, 5.3])} L",
                      "Refrigerant": rng.choice(["R290", "R134a"])})
    specs["Noise level"] = f"{rng.choice([62, 64, 65, 66])} dB(A)"
    body["specs"] = specs
    body["style"] = style
    return body


def _program_options(rng: random.Random, *, dryness_on_dial: bool, with_off: bool,
                     count: int) -> tuple[list[tuple[str, str]], list[float]]:
    """Dial positions (id, label) and their estimated durations in minutes."""
    picked: list[tuple[str, str, float]] = []
    if with_off:
        picked.append(("off", "Off", 0))
    if dryness_on_dial:
        picked += [(i, rng.choice(labels), m) for i, labels, m in DRYNESS_PROGRAMS]
    else:
        picked.append(("cottons", rng.choice(["cottons", "cotton"]), 130))
    timed = sorted(rng.sample(TIMED, rng.randint(1, 2)), key=lambda t: t[2])
    rest = count - len(picked) - len(timed)
    fabrics = rng.sample(FABRIC_PROGRAMS, rest)
    picked += [(i, rng.choice(labels), m) for i, labels, m in fabrics]
    picked += [(i, label, m) for i, label, m in timed]
    return [(i, label) for i, label, _ in picked], [float(m) for _, _, m in picked]


def _start_pause(rng: random.Random, ready: dict[str, Any], message: str, layout: dict[str, Any],
                 names: list[str] = START_NAMES) -> dict[str, Any]:
    resume_needs = {k: v for k, v in ready.items() if k in ("door", "water_tank", "power")}
    return tk.momentary("start_pause", tk.pick_name(rng, names), [
        {"action": "press", "when": {"status": "running"}, "effects": {"set": {"status": "paused"}}},
        {"action": "press", "when": {"status": "paused"}, "requires": resume_needs,
         "message": "close the door and slide the water tank fully in to resume", "effects": {"set": {"status": "running"}}},
        {"action": "press", "when": {"status": ["idle", "finished"]}, "requires": ready, "message": message,
         "effects": {"set": {"status": "running"}}},
    ], layout=layout)


def _child_lock(rng: random.Random, layout: dict[str, Any]) -> dict[str, Any]:
    return tk.momentary("child_lock_key", tk.pick_name(rng, LOCK_NAMES), [
        {"action": "hold", "duration": "3s", "when": {"child_lock": "off"}, "effects": {"set": {"child_lock": "on"}}},
        {"action": "hold", "duration": "3s", "when": {"child_lock": "on"}, "effects": {"set": {"child_lock": "off"}}},
    ], layout=layout)


def _tank(rng: random.Random, layout: dict[str, Any]) -> dict[str, Any]:
    return tk.binary("water_tank", tk.pick_name(rng, TANK_NAMES), "drawer", states=("in", "out"),
                     actions=("pull", "push"), layout=layout)


def _dial_cancels(dial: dict[str, Any]) -> None:
    """Turning the selector is refused mid-programme and resets a paused or finished one."""
    for edge in dial["states"]["edges"]:
        edge["requires"] = {"status": ["idle", "paused", "finished"]}
        edge["message"] = "pause the programme with Start/Pause before changing it"
        edge["effects"] = {"set": {"status": "idle"}}


def _condenser_dial(rng: random.Random) -> dict[str, Any]:
    count = rng.choice([8, 9, 10, 12])
    options, minutes = _program_options(rng, dryness_on_dial=True, with_off=True, count=count)
    dial = tk.dial("program_dial", tk.pick_name(rng, DIAL_NAMES), options, step_angle=round(360 / count, 3),
                   wrap=True, values=minutes, unit="min", layout=tk.lay("front", 0.42, 0.03, 0.16, 0.15))
    _dial_cancels(dial)
    tank = _tank(rng, tk.lay("front", 0.03, 0.04, 0.3, 0.1))
    start = _start_pause(rng, {"door": "closed", "water_tank": "in", "program_dial": {"not": "off"}},
                         "select a programme, close the door and push the water container in",
                         tk.lay("front", 0.83, 0.06, 0.12, 0.08))
    lock = _child_lock(rng, tk.lay("front", 0.68, 0.06, 0.1, 0.08))
    parts = [dial, tank, start, lock]
    interlocks = [
        tk.interlock("child_lock_blocks_keys", {"child_lock": "on"},
                     "the child lock is on; hold the child lock key for 3 seconds to release it",
                     all_except=["child_lock_key", "door", "lint_filter", "water_tank"]),
        tk.interlock("off_blocks_keys", {"program_dial": "off"}, "the dryer is switched off; turn the programme selector",
                     parts=["start_pause"]),
    ]
    if rng.random() < 0.5:
        low = tk.binary("low_heat", tk.pick_name(rng, LOW_HEAT_NAMES), "button", states=("off", "on"),
                        actions=("press", "press"), requires={"status": ["idle", "paused", "finished"]},
                        layout=tk.lay("front", 0.6, 0.11, 0.07, 0.05))
        parts.insert(3, low)
        interlocks[1]["blocks"]["parts"].append("low_heat")
    return {
        "parts": parts,
        "variables": [tk.status_var(with_paused=True), tk.enum_var("child_lock", "child lock", ["off", "on"])],
        "logic": {
            "interlocks": interlocks,
            "rules": [tk.rule("tank_out_pauses", {"water_tank": "out", "status": "running"}, {"status": "paused"})],
            "program": {"status": "status", "duration": {"part": "program_dial"},
                        "on_finish": {"set": {"status": "finished"}}},
        },
    }


def _heat_pump_touch(rng: random.Random) -> dict[str, Any]:
    use_key = rng.random() < 0.4
    count = rng.choice([5, 6, 7]) if use_key else rng.choice([8, 9, 10])
    options, minutes = _program_options(rng, dryness_on_dial=False, with_off=False, count=count)
    layout = tk.lay("front", 0.36, 0.03, 0.16, 0.15)
    if use_key:
        program = tk.cyclic_button("program_dial", tk.pick_name(rng, PROGRAM_KEY_NAMES), options,
                                   layout=tk.lay("front", 0.36, 0.06, 0.1, 0.08))
        for node, value in zip(program["states"]["nodes"], minutes):
            node["value"] = value
        program["states"]["unit"] = "min"
        for edge in program["states"]["edges"]:
            edge["requires"] = {"status": ["idle", "paused", "finished"]}
            edge["message"] = "pause the programme with Start/Pause before changing it"
            edge["effects"] = {"set": {"status": "idle"}}
    else:
        program = tk.dial("program_dial", tk.pick_name(rng, DIAL_NAMES), options, step_angle=round(360 / count, 3),
                          wrap=True, values=minutes, unit="min", layout=layout)
        _dial_cancels(program)
    levels = rng.choice([
        [("cupboard", "cupboard dry"), ("extra", "extra dry"), ("iron", "iron dry")],
        [("normal", "normal dry"), ("very", "very dry"), ("less", "less dry")],
        [("cupboard", "cupboard dry"), ("cupboard_plus", "cupboard dry plus"), ("extra", "extra dry"), ("iron", "iron dry")],
    ])
    dryness = tk.cyclic_button("dryness", tk.pick_name(rng, DRYNESS_NAMES), levels,
                               requires={"status": ["idle", "paused", "finished"]},
                               layout=tk.lay("front", 0.56, 0.06, 0.1, 0.08))
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}},
                            layout=tk.lay("front", 0.88, 0.06, 0.08, 0.08))
    start = _start_pause(rng, {"power": "on", "door": "closed", "water_tank": "in"},
                         "switch on, close the door and push the water tank in first",
                         tk.lay("front", 0.76, 0.06, 0.1, 0.08))
    lock = _child_lock(rng, tk.lay("front", 0.67, 0.12, 0.07, 0.05))
    tank = _tank(rng, tk.lay("front", 0.03, 0.04, 0.28, 0.1))
    return {
        "parts": [power, program, dryness, start, lock, tank],
        "variables": [tk.status_var(with_paused=True), tk.enum_var("child_lock", "child lock", ["off", "on"])],
        "logic": {
            "interlocks": [
                tk.interlock("power_off_blocks_keys", {"power": "off"}, "the dryer is off; press On/Off first",
                             parts=["program_dial", "dryness", "start_pause"]),
                tk.interlock("child_lock_blocks_keys", {"child_lock": "on"},
                             "the child lock is on; hold the child lock key for 3 seconds to release it",
                             all_except=["child_lock_key", "power", "door", "lint_filter", "water_tank"]),
            ],
            "rules": [tk.rule("tank_out_pauses", {"water_tank": "out", "status": "running"}, {"status": "paused"})],
            "program": {"status": "status", "duration": {"part": "program_dial"},
                        "on_finish": {"set": {"status": "finished"}}},
        },
    }


def _vented_mechanical(rng: random.Random) -> dict[str, Any]:
    step = rng.choice([10, 15])
    top = rng.choice([90, 120]) if step == 15 else rng.choice([80, 100, 120])
    values = tk.frange(0, top, step)
    timer = tk.knob("timer", tk.pick_name(rng, TIMER_NAMES), values, unit="min", quantity="time",
                    step_angle=rng.choice([20, 24, 30]) if len(values) <= 11 else 20,
                    label=tk.minutes_label, one_way=True, kind="dial",
                    layout=tk.lay("front", 0.72, 0.02, 0.16, 0.16))
    zero = timer["states"]["nodes"][0]["id"]
    heat = tk.slider("heat", tk.pick_name(rng, HEAT_NAMES),
                     rng.choice([[("high", "high heat"), ("low", "low heat")],
                                 [("high", "high heat"), ("low", "low heat"), ("cool", "cool air")],
                                 [("normal", "normal"), ("delicate", "delicate"), ("air", "air only")]]),
                     kind="switch", layout=tk.lay("front", 0.38, 0.06, 0.16, 0.07))
    start = tk.momentary("start_pause", tk.pick_name(rng, PUSH_START_NAMES), [
        {"action": "press", "when": {"status": ["idle", "paused", "finished"]},
         "requires": {"door": "closed", "timer": {"not": zero}},
         "message": "close the door and turn the timer to a drying time first", "effects": {"set": {"status": "running"}}},
    ], layout=tk.lay("front", 0.58, 0.05, 0.08, 0.09))
    parts = [timer, heat, start]
    if rng.random() < 0.5:
        crease = tk.binary("anti_crease", tk.pick_name(rng, CREASE_NAMES), "button", states=("off", "on"),
                           actions=("press", "press"), layout=tk.lay("front", 0.06, 0.05, 0.08, 0.09))
        parts.insert(2, crease)
    return {
        "parts": parts,
        "variables": [tk.status_var(with_paused=True)],
        "logic": {"rules": [],
                  "program": {"status": "status", "duration": {"part": "timer"},
                              "on_finish": {"set": {"status": "finished", "timer": zero}}}},
        "_max_time": top,
    }
