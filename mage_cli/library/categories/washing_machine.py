"""Washing machines: front loaders with a programme dial (with or without an Off position) and
top loaders with a programme button.

Modelled on real manuals: the Samsung SW75V9W top loader (power button, a programme button that
cycles Fuzzy/Blanket/Wool/Quick/Super Clean/Water Saving, water supply and rinse buttons, a
delay-start button in 3 h steps, start/pause, a child lock held for 3 s, lifting the lid pauses
the wash) and common front loaders (programme dial, temperature and spin-speed buttons that cycle
through their levels, delay end, the door locked while a programme runs).
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "washing_machine"
BENCHMARK = True
DISPLAY_NAME = "washing machine"

# What the manual says about a washing machine beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="the wash cycle",
    fixed=True,
    safety=(
        "Do not open the door while water is visible in the drum or while the drum is turning.",
        "Remove all objects from pockets: coins, keys and pins can damage the drum and the laundry.",
        "Do not wash items that have been treated with flammable solvents.",
        "The door glass can become hot during high-temperature programmes.",
        "Keep children away from the machine and do not let them play with it or climb into the drum.",
        "Turn off the water tap when the machine is not in use.",
    ),
    placement=(
        "Remove the transport bolts at the back of the machine before first use and keep them for later "
        "transport.",
        "Level the machine by adjusting the feet so that it stands firmly on all four feet.",
        "Connect the inlet hose to a cold water tap and hook the drain hose over a standpipe or sink.",
        "Do not install the machine in a room where the temperature may drop below 0 degrees.",
    ),
    first_use=(
        "Run a cotton programme at 60 degrees without laundry and with a small amount of detergent to "
        "clean the drum and the pipes.",
    ),
    cleaning=(
        "Clean the detergent drawer regularly; pull it out and rinse it under warm water.",
        "Wipe the door seal after each wash and leave the door ajar so that the drum can dry.",
        "Clean the drain pump filter every few months; place a shallow container under it first.",
        "Run a hot programme without laundry once a month to prevent odours.",
    ),
    maintenance=(
        "Check the inlet and drain hoses regularly for cracks and kinks.",
        "Clean the filter in the inlet hose if the machine fills slowly.",
    ),
    trouble=(
        ("The machine does not fill with water", "The water tap is closed or the inlet hose is kinked",
         "Open the tap and straighten the inlet hose"),
        ("The machine does not drain or spin", "The drain filter or the drain hose is blocked",
         "Clean the drain pump filter and check the drain hose"),
        ("The machine vibrates strongly during spinning",
         "The transport bolts were not removed or the machine is not level",
         "Remove the transport bolts and adjust the feet"),
    ),
    tips=(
        "Sort laundry by colour and fabric type and follow the care labels.",
        "Do not overload the drum; leave a hand's width of space above the laundry.",
    ),
)

DOOR_NAMES = ["door", "porthole door", "loading door"]
LID_NAMES = ["lid", "washer lid", "top lid"]
DIAL_NAMES = ["programme dial", "program selector", "program dial", "wash programme knob"]
PROGRAM_BUTTON_NAMES = ["program button", "programme selection button", "course button"]
POWER_NAMES = ["power button", "on/off button", "mains button"]
START_NAMES = ["start/pause button", "start button", "start/pause key"]
TEMP_NAMES = ["temperature button", "temp button", "wash temperature button"]
SPIN_NAMES = ["spin button", "spin speed button", "spin key"]
DELAY_NAMES = ["delay end button", "delay start button", "finish time button", "time delay button"]
LOCK_NAMES = ["child lock button", "key lock button", "lock key"]
DRAWER_NAMES = ["detergent drawer", "dispenser drawer", "detergent dispenser"]
WATER_NAMES = ["water supply button", "water temperature button"]
RINSE_NAMES = ["rinse button", "rinse count button"]
LEVEL_NAMES = ["water level button", "level button"]
LAUNDRY_NAMES = ["laundry", "load of laundry", "clothes", "bundle of towels"]
BASKET_NAMES = ["laundry basket", "laundry hamper", "clothes basket"]
DISPLAY_NAMES = ["display", "digital display", "LED display", "programme display"]
SHOWN = ("program_dial", "program", "temperature", "water_supply", "rinse", "water_level", "spin_speed", "spin", "delay",
         "status", "child_lock")

# Front-loader programmes: (id, label synonyms, minutes at the default temperature).
FRONT_PROGRAMS = [
    ("cotton", ["Cotton", "Cottons"], 178),
    ("eco", ["Eco 40-60", "Eco"], 215),
    ("synthetics", ["Synthetics", "Easy Care"], 112),
    ("mixed", ["Mixed", "Mixed Load"], 95),
    ("delicates", ["Delicates", "Delicate"], 58),
    ("wool", ["Wool", "Wool/Handwash"], 48),
    ("quick", ["Quick 15", "Rapid 15min", "Quick Wash"], 15),
    ("bedding", ["Bedding", "Duvet"], 100),
    ("sportswear", ["Sportswear", "Sports"], 70),
    ("shirts", ["Shirts", "Shirts/Blouses"], 75),
    ("rinse_spin", ["Rinse + Spin", "Rinse and Spin"], 22),
    ("spin_only", ["Spin only", "Spin/Drain"], 12),
]
TOP_PROGRAMS = [
    ("fuzzy", ["Fuzzy", "Normal"], 52),
    ("blanket", ["Blanket", "Bulky"], 65),
    ("wool", ["Wool", "Delicate"], 40),
    ("quick", ["Quick", "Speed Wash"], 29),
    ("super_clean", ["Super Clean", "Heavy Duty"], 75),
    ("water_saving", ["Water Saving", "Eco"], 58),
    ("soak", ["Soak", "Soak Wash"], 90),
]
SETTING_LOCKED = "settings can only be changed while the machine is stopped or paused"
DELAY_LOCKED = "the delay can only be set before the programme starts"
TEMPERATURES = [("cold", "Cold"), ("t20", "20°C"), ("t30", "30°C"), ("t40", "40°C"), ("t60", "60°C"),
                ("t90", "90°C")]




def _row(count: int, face: str, x0: float, x1: float, y: float, w: float, h: float) -> list[dict[str, Any]]:
    """`count` equally spaced controls of size w x h centred on a row from x0 to x1."""
    out = []
    for k in range(count):
        cx = x0 + (x1 - x0) * (k + 0.5) / count
        out.append(tk.lay(face, cx - w / 2, y, w, h))
    return out


def _only_existing(locks: list[dict[str, Any]], parts: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Drop part ids of optional parts this instance does not have from interlock lists."""
    ids = {p["id"] for p in parts}
    for lock in locks:
        for key, names in lock["blocks"].items():
            lock["blocks"][key] = [n for n in names if n in ids]
    return locks


def _programs(rng: random.Random, table: list, low: int, high: int) -> list[tuple[str, str, int]]:
    """A realistic subset of programmes, in the table's order, with synonyms drawn per label."""
    count = rng.randint(low, min(high, len(table)))
    keep = sorted(rng.sample(range(len(table)), count))
    return [(table[k][0], rng.choice(table[k][1]), table[k][2]) for k in keep]


def _spin_levels(rng: random.Random) -> list[tuple[str, str]]:
    top = rng.choice([1000, 1200, 1400, 1600])
    step = rng.choice([200, 400]) if top >= 1200 else 200
    speeds = list(range(top, 399, -step))[:rng.randint(3, 4)]
    levels = [(f"s{v}", f"{v} rpm") for v in sorted(speeds)]
    return [("no_spin", "no spin")] + levels


def _start_button(rng: random.Random, door: str, ready: dict[str, Any], layout: dict[str, Any],
                  door_word: str) -> dict[str, Any]:
    return tk.momentary("start_pause", tk.pick_name(rng, START_NAMES), [
        {"action": "press", "when": {"status": "running"}, "effects": {"set": {"status": "paused"}}},
        {"action": "press", "when": {"status": "paused"}, "requires": {door: "closed"},
         "message": f"close the {door_word} before resuming", "effects": {"set": {"status": "running"}}},
        {"action": "press", "when": {"status": ["idle", "finished"]}, "requires": {door: "closed", **ready},
         "message": f"close the {door_word} and select a programme first" if ready else f"close the {door_word} first",
         "effects": {"set": {"status": "running"}}},
    ], layout=layout)


def _lock_button(rng: random.Random, layout: dict[str, Any]) -> dict[str, Any]:
    seconds = rng.choice([3, 3, 5])
    return tk.momentary("child_lock_button", tk.pick_name(rng, LOCK_NAMES), [
        {"action": "hold", "duration": f"{seconds}s", "when": {"child_lock": "off"},
         "effects": {"set": {"child_lock": "on"}}},
        {"action": "hold", "duration": f"{seconds}s", "when": {"child_lock": "on"},
         "effects": {"set": {"child_lock": "off"}}},
    ], layout=layout)


def build(rng: random.Random) -> dict[str, Any]:
    """One washing machine: loader type, panel, programmes and options drawn from `rng`."""
    style = rng.choice(["dial_off", "dial_power", "top_loader"])
    body = {"dial_off": _dial_off, "dial_power": _dial_power, "top_loader": _top_loader}[style](rng)
    top = style == "top_loader"
    _add_display(rng, body, top)
    door = "lid" if top else "door"
    basket = tk.pick_name(rng, BASKET_NAMES)
    drum = rng.choice(["spin basket", "wash tub"]) if top else rng.choice(["drum", "wash drum"])
    body["objects"] = [{"id": "laundry", "name": tk.pick_name(rng, LAUNDRY_NAMES), "initial": "laundry_basket",
                        "locations": ["laundry_basket", "drum"]}]
    body["locations"] = [{"id": "laundry_basket", "name": basket},
                         {"id": "drum", "name": drum, "access": {door: "open"}, "inside": True}]
    capacity = rng.choice([6, 7, 8, 9, 10]) if not top else rng.choice([7, 7.5, 8.5, 10])
    if top:
        size = [round(rng.uniform(0.54, 0.62), 3), round(rng.uniform(0.56, 0.64), 3), round(rng.uniform(0.88, 0.98), 3)]
    else:
        size = [0.595 if rng.random() < 0.6 else 0.6, round(rng.uniform(0.48, 0.62), 3), round(rng.uniform(0.845, 0.85), 3)]
    body["appearance"] = {"shape": "box", "size": size, "panel": "back" if top else "top",
                          "color": rng.choice(["#f5f5f3", "#ffffff", "#c9ccd0", "#3a3d42"]),
                          "door_shape": "rectangle" if top else "round"}
    spin_max = body.pop("_spin_max")
    body["specs"] = {"Washing capacity": f"{capacity:g} kg", "Maximum spin speed": f"{spin_max} rpm",
                     "Rated voltage": rng.choice(["220-240 V ~ 50 Hz", "230 V ~ 50 Hz"]),
                     "Rated power": f"{rng.choice([1800, 2000, 2100, 2200])} W",
                     "Water pressure": "0.05-0.8 MPa",
                     "Dimensions W x D x H": f"{round(size[0] * 1000)} x {round(size[1] * 1000)} x {round(size[2] * 1000)} mm"}
    if not top:
        body["specs"]["Energy efficiency class"] = rng.choice(["A", "B", "C"])
    body["style"] = style
    return body


def _add_display(rng: random.Random, body: dict[str, Any], top: bool) -> None:
    """The programme display next to the programme control: time left, options, status and lock."""
    # what a display can show: stateful parts (not a stepper key, whose value is a variable) and variables
    ids = [p["id"] for p in body["parts"] if p["states"]["type"] != "momentary"] + [v["id"] for v in body["variables"]]
    for part in body["parts"]:
        if part["id"] == "delay":  # the delay shows as the hours still to wait
            for node in part["states"]["nodes"]:
                node["display"] = "" if node["id"] == "no_delay" else f"+{node['id'][1:].upper()}"
    lit = {"power": "on"} if "power" in ids else {"program_dial": {"not": "off"}}
    layout = tk.lay("top", 0.35, 0.215, 0.3, 0.075) if top else tk.lay("front", 0.55, 0.14, 0.3, 0.1)
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), [c for c in SHOWN if c in ids], lit=lit,
                         layout=layout)
    where = next(k for k, p in enumerate(body["parts"]) if p["id"] in ("program_dial", "program")) + 1
    body["parts"].insert(where, display)


def _front_common(rng: random.Random, dial_options: list[tuple[str, str]], dial_values: list[float],
                  power: bool) -> dict[str, Any]:
    """Door, drawer, dial and option buttons shared by both front-loader panels."""
    not_running = {"status": ["idle", "paused", "finished"]}
    door = tk.door("door", tk.pick_name(rng, DOOR_NAMES), layout=tk.lay("front", 0.2, 0.3, 0.6, 0.6))
    parts: list[dict[str, Any]] = [door]
    if rng.random() < 0.5:
        parts.append(tk.binary("detergent_drawer", tk.pick_name(rng, DRAWER_NAMES), "drawer",
                               states=("pushed_in", "pulled_out"), actions=("pull", "push"),
                               layout=tk.lay("front", 0.03, 0.04, 0.24, 0.11)))
    step = 360 / len(dial_options) if rng.random() < 0.5 else 30
    dial = tk.dial("program_dial", tk.pick_name(rng, DIAL_NAMES), dial_options, step_angle=round(step, 3),
                   wrap=step * len(dial_options) >= 359.9, values=dial_values, unit="min", requires=not_running,
                   layout=tk.lay("front", 0.31, 0.03, 0.13, 0.13))
    parts.append(tk.explain(dial, "pause the programme before turning the dial"))
    temps = TEMPERATURES[:] if rng.random() < 0.5 else [t for t in TEMPERATURES if t[0] != "t90"]
    if rng.random() < 0.5:
        temps = [t for t in temps if t[0] != "t20"]
    spins = _spin_levels(rng)
    # The spin key is a stepper (HAG v2): each press the next speed up, after the top one the lowest again.
    speeds = [int(sid[1:]) for sid, _ in spins[1:]]
    gap = speeds[1] - speeds[0] if len(speeds) > 1 else 200
    spin_var = tk.numeric_var("spin_speed", "spin speed", "number", speeds[0], speeds[-1], step=gap,
                              initial=speeds[-1], unit="rpm", wrap=True)
    options = [tk.cyclic_button("temperature", tk.pick_name(rng, TEMP_NAMES), temps, initial="t40",
                                requires=not_running),
               tk.stepper("spin", tk.pick_name(rng, SPIN_NAMES), "spin_speed", 1, requires=not_running,
                          max_presses=len(speeds) - 1)]
    if rng.random() < 0.6:
        hours = rng.choice([[3, 6, 9], [3, 6, 9, 12], [2, 4, 6, 8], [1, 3, 6, 9]])
        options.append(tk.cyclic_button("delay", tk.pick_name(rng, DELAY_NAMES),
                                        [("no_delay", "no delay")] + [(f"d{h}h", f"{h}h") for h in hours],
                                        requires={"status": ["idle", "finished"]}))
    has_lock = power or rng.random() < 0.5
    count = len(options) + 1 + (1 if has_lock else 0) + (1 if power else 0)
    slots = _row(count, "front", 0.46, 0.98, 0.06, 0.07, 0.06)
    for part, slot in zip(options, slots):
        part["layout"] = slot
    for part in options:
        tk.explain(part, SETTING_LOCKED if part["id"] != "delay" else DELAY_LOCKED)
    parts += options
    rest = slots[len(options):]
    return {"parts": parts, "has_lock": has_lock, "slots": rest, "spin_max": int(spins[-1][0][1:]),
            "variables": [spin_var]}


def _dial_off(rng: random.Random) -> dict[str, Any]:
    """Programme dial with an Off position that also switches the machine on."""
    programs = _programs(rng, FRONT_PROGRAMS, 6, 9)
    options = [("off", "Off")] + [(pid, label) for pid, label, _ in programs]
    values = [0.0] + [float(m) for _, _, m in programs]
    common = _front_common(rng, options, values, power=False)
    parts = common["parts"]
    slots = common["slots"]
    locks = [tk.interlock("dial_off_blocks_keys", {"program_dial": "off"},
                          "the machine is off; turn the programme dial to a programme first",
                          all_except=["program_dial", "door", "detergent_drawer"]),
             tk.interlock("door_locked_while_running", {"status": "running"},
                          "the door is locked while a programme runs; press Start/Pause and wait for the lock to release",
                          parts=["door"])]
    variables = [tk.status_var(with_paused=True), *common["variables"]]
    if common["has_lock"]:
        parts.append(_lock_button(rng, slots.pop(0)))
        variables.append(tk.enum_var("child_lock", "child lock", ["off", "on"]))
        locks.append(tk.interlock("child_lock_blocks_keys", {"child_lock": "on"},
                                  "the child lock is on; hold the lock button to release it",
                                  all_except=["child_lock_button", "door", "detergent_drawer"]))
    parts.append(_start_button(rng, "door", {"program_dial": {"not": "off"}}, slots.pop(0), "door"))
    _only_existing(locks, parts)
    return {
        "parts": parts, "variables": variables, "_spin_max": common["spin_max"],
        "logic": {
            "interlocks": locks,
            "rules": [tk.rule("dial_off_cancels", {"program_dial": "off", "status": ["paused", "finished"]},
                              {"status": "idle"}),
                      tk.rule("door_open_clears_end", {"door": "open", "status": "finished"}, {"status": "idle"})],
            "program": {"status": "status", "duration": {"part": "program_dial"}, "on_finish": {"set": {"status": "finished"}}},
        },
    }


def _dial_power(rng: random.Random) -> dict[str, Any]:
    """Separate power button, an endless programme dial and touch option keys."""
    programs = _programs(rng, FRONT_PROGRAMS, 5, 8)
    options = [(pid, label) for pid, label, _ in programs]
    values = [float(m) for _, _, m in programs]
    common = _front_common(rng, options, values, power=True)
    parts = common["parts"]
    slots = common["slots"]
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}},
                            layout=slots.pop())
    parts.insert(1, power)
    parts.append(_lock_button(rng, slots.pop(0)))
    parts.append(_start_button(rng, "door", {}, slots.pop(0), "door"))
    return {
        "parts": parts, "_spin_max": common["spin_max"],
        "variables": [tk.status_var(with_paused=True), tk.enum_var("child_lock", "child lock", ["off", "on"]),
                      *common["variables"]],
        "logic": {
            "interlocks": _only_existing([
                tk.interlock("power_off_blocks_keys", {"power": "off"}, "the machine is off; press the power button first",
                             all_except=["power", "door", "detergent_drawer"]),
                tk.interlock("door_locked_while_running", {"status": "running"},
                             "the door is locked while a programme runs; press Start/Pause and wait for the lock to release",
                             parts=["door"]),
                tk.interlock("child_lock_blocks_keys", {"child_lock": "on"},
                             "the child lock is on; hold the lock button to release it",
                             all_except=["child_lock_button", "power", "door", "detergent_drawer"]),
            ], parts),
            "rules": [tk.rule("door_open_clears_end", {"door": "open", "status": "finished"}, {"status": "idle"})],
            "program": {"status": "status", "duration": {"part": "program_dial"}, "on_finish": {"set": {"status": "finished"}}},
        },
    }


def _top_loader(rng: random.Random) -> dict[str, Any]:
    """Top loader with a lid, power button and a programme button (Samsung SW75V9W-like)."""
    not_running = {"status": ["idle", "paused", "finished"]}
    programs = _programs(rng, TOP_PROGRAMS, 4, 7)
    lid = tk.door("lid", tk.pick_name(rng, LID_NAMES), kind="lid", layout=tk.lay("top", 0.08, 0.3, 0.84, 0.64))
    program = tk.cyclic_button("program", tk.pick_name(rng, PROGRAM_BUTTON_NAMES),
                               [(pid, label) for pid, label, _ in programs], requires=not_running)
    program["states"]["unit"] = "min"
    for node, (_, _, minutes) in zip(program["states"]["nodes"], programs):
        node["value"] = float(minutes)
    extras: list[dict[str, Any]] = []
    choice = rng.sample(["water", "rinse", "level", "spin"], rng.randint(1, 2))
    if "water" in choice:
        extras.append(tk.cyclic_button("water_supply", tk.pick_name(rng, WATER_NAMES),
                                       [("cold", "Cold"), ("cold_hot", "Cold & Hot"), ("hot", "Hot")],
                                       requires=not_running))
    if "rinse" in choice:
        top = rng.choice([3, 4, 5])
        extras.append(tk.cyclic_button("rinse", tk.pick_name(rng, RINSE_NAMES),
                                       [(f"r{k}", f"{k} rinse" + ("s" if k > 1 else "")) for k in range(1, top + 1)],
                                       initial="r2", requires=not_running))
    if "level" in choice:
        levels = rng.choice([["auto", "low", "mid", "high"], ["auto", "low", "mid low", "mid", "high", "max"]])
        extras.append(tk.cyclic_button("water_level", tk.pick_name(rng, LEVEL_NAMES),
                                       [(tk.slug(v), f"level {v}" if v != "auto" else "auto level") for v in levels],
                                       requires=not_running))
    spins = None
    if "spin" in choice:
        top = rng.choice([700, 800, 1000])
        spins = [("no_spin", "no spin"), ("s400", "400 rpm")] + [(f"s{v}", f"{v} rpm") for v in (600, top) if v < top]
        spins.append((f"s{top}", f"{top} rpm"))
        extras.append(tk.cyclic_button("spin", tk.pick_name(rng, SPIN_NAMES), spins, initial=spins[-1][0],
                                       requires=not_running))
    delay = None
    if rng.random() < 0.6:
        hours = rng.choice([[3, 6, 9, 12], [3, 6, 12, 18], [3, 9, 18]])
        delay = tk.cyclic_button("delay", tk.pick_name(rng, DELAY_NAMES),
                                 [("no_delay", "no delay")] + [(f"d{h}h", f"{h}h") for h in hours],
                                 requires={"status": ["idle", "finished"]})
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}})
    lock = _lock_button(rng, {})
    start = _start_button(rng, "lid", {}, {}, "lid")
    tk.explain(program, SETTING_LOCKED)
    for part in extras:
        tk.explain(part, SETTING_LOCKED)
    if delay:
        tk.explain(delay, DELAY_LOCKED)
    panel = [power, program, *extras] + ([delay] if delay else []) + [lock, start]
    for part, slot in zip(panel, _row(len(panel), "top", 0.04, 0.96, 0.05, 0.08, 0.16)):
        part["layout"] = slot
    return {
        "parts": [lid, *panel], "_spin_max": int(spins[-1][0][1:]) if spins else rng.choice([700, 800]),
        "variables": [tk.status_var(with_paused=True), tk.enum_var("child_lock", "child lock", ["off", "on"])],
        "logic": {
            "interlocks": [
                tk.interlock("power_off_blocks_keys", {"power": "off"}, "the washer is off; press the power button first",
                             all_except=["power", "lid"]),
                tk.interlock("child_lock_blocks_keys", {"child_lock": "on"},
                             "the child lock is on; hold the lock button to release it",
                             all_except=["child_lock_button", "power", "lid"]),
            ],
            "rules": [tk.rule("lid_open_pauses", {"lid": "open", "status": "running"}, {"status": "paused"}),
                      tk.rule("lid_open_clears_end", {"lid": "open", "status": "finished"}, {"status": "idle"})],
            "program": {"status": "status", "duration": {"part": "program"}, "on_finish": {"set": {"status": "finished"}}},
        },
    }
