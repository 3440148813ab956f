"""Electric ovens, modelled on real built-in oven and range manuals.

Three control styles:

- ``mechanical``: built-in single ovens with three knobs (Beko, Indesit, Zanussi class): a
  function selector (off, lamp, conventional, fan, grill, defrost...), a thermostat knob with an
  off position and 50-250 C markings, and a 0-120 min end-of-cooking timer that switches the
  heating off and rings.
- ``electronic``: ovens with an electronic clock (Bosch/Siemens/Neff EasyClock class): function
  selector, thermostat knob, a time-setting knob for the cooking duration, a lamp key, a rapid
  heat-up key (only for the fan and conventional functions) and a childproof lock held 4 s.
- ``range_keypad``: North-American electric range ovens (GE, Whirlpool, Frigidaire class): Bake and
  Broil Hi/Lo pads, number pads for the temperature in F, Start, Cancel/Off, oven light and a
  Lock Controls pad; Start preheats and the oven signals when it has reached temperature.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "oven"
BENCHMARK = True
DISPLAY_NAME = "electric oven"

# What the manual says about a oven beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="cooking",
    safety=(
        "The appliance and its accessible parts become hot during use. Care should be taken to avoid "
        "touching the heating elements.",
        "Use oven gloves when inserting or removing trays and dishes.",
        "Never line the oven floor with aluminium foil and do not place dishes directly on the oven floor.",
        "Fat and oil can catch fire when overheated. Never leave the oven unattended while grilling.",
        "Do not store flammable items in the oven.",
        "Take care when opening the door: hot steam may escape.",
    ),
    placement=(
        "Keep a clearance of at least 10 cm on each side and above the oven for ventilation.",
        "Do not place the appliance under curtains or wall cupboards.",
    ),
    first_use=(
        "Remove all accessories and wash them in warm soapy water.",
        "Heat the empty oven at the highest temperature for about 30 minutes to burn off manufacturing "
        "residues. Ventilate the room while doing so.",
    ),
    cleaning=(
        "Let the oven cool down before cleaning it.",
        "Wash the racks, trays and the crumb tray in warm soapy water.",
        "Clean the inside of the door glass with a soft cloth and a mild detergent.",
        "Do not use oven sprays on the heating elements or on the thermostat sensor.",
    ),
    maintenance=(
        "Check the door seal regularly; a damaged seal lets heat escape.",
        "If the oven lamp fails, have it replaced by a qualified technician.",
    ),
    trouble=(
        ("The food is not cooked evenly", "The oven was not preheated or the shelf position is wrong",
         "Preheat the oven and use the middle shelf position"),
        ("Smoke comes from the oven", "Fat or food residues are burning on the cavity walls",
         "Let the oven cool down and clean the cavity"),
    ),
    tips=(
        "Preheat the oven for about 10 minutes before baking.",
        "Avoid opening the door frequently during baking, as heat escapes.",
    ),
)

DOOR_NAMES = ["oven door", "door", "main oven door"]
FUNCTION_NAMES = ["function selector", "oven function control", "function knob", "mode selector"]
TEMP_NAMES = ["temperature knob", "thermostat knob", "temperature control", "temperature selector"]
TIMER_NAMES = ["timer knob", "end of cooking timer", "cooking timer knob", "minute timer"]
TIME_KNOB_NAMES = ["time setting knob", "clock control knob", "cooking time knob"]
LAMP_NAMES = ["oven light button", "lamp key", "light button"]
RAPID_NAMES = ["rapid heat button", "quick heat key", "fast preheat button"]
LOCK_KEY_NAMES = ["childproof lock key", "key lock button", "child lock button"]
DISPLAY_NAMES = ["display", "clock display", "electronic clock display", "control panel display"]
HEATING = [("conventional", ["conventional", "top and bottom heat", "static"]),
           ("fan", ["fan oven", "hot air", "true fan", "fan forced"]),
           ("fan_grill", ["fan grill", "turbo grill", "thermal grilling"]),
           ("grill", ["full grill", "grill", "full width grill"]),
           ("half_grill", ["half grill", "economy grill", "centre grill"]),
           ("bottom", ["bottom heat", "base heat"]),
           ("pizza", ["pizza setting", "pizza function"]),
           ("eco", ["eco fan", "eco hot air"])]
DISHES = [("baking_tray", "baking tray"), ("roasting_tin", "roasting tin"), ("casserole", "casserole dish"),
          ("pizza", "pizza on a tray"), ("cake_tin", "cake tin")]
COLOURS = ["#1c1c1c", "#c8c8c8", "#f2f2f2", "#3a3a3a", "#d7d2c8"]


def build(rng: random.Random) -> dict[str, Any]:
    """One oven: control style, functions, ranges, names and dish drawn from `rng`."""
    style = rng.choice(["mechanical", "electronic", "range_keypad"])
    door = tk.door("door", tk.pick_name(rng, DOOR_NAMES),
                   layout={"face": "front", "x": 0.04, "y": 0.22, "w": 0.92, "h": 0.74})
    body = {"mechanical": _mechanical, "electronic": _electronic, "range_keypad": _range_keypad}[style](rng)
    body["parts"].insert(0, door)
    dish_id, dish_name = rng.choice(DISHES)
    shelves = rng.choice([["shelf_2", "shelf_3"], ["shelf_1", "shelf_2", "shelf_3"], ["shelf_3", "shelf_4"]])
    shelf_word = rng.choice(["shelf level", "shelf position", "rack position"])
    body["objects"] = [{"id": dish_id, "name": dish_name, "initial": "counter", "locations": ["counter", *shelves]}]
    body["locations"] = [{"id": "counter", "name": "worktop"}] + [
        {"id": s, "name": f"{shelf_word} {s[-1]}", "access": {"door": "open"}, "inside": True} for s in shelves]
    if style == "range_keypad":
        size = [0.76, round(rng.uniform(0.64, 0.7), 3), 0.91]
        voltage = rng.choice(["240/208 V, 60 Hz", "120/240 V, 60 Hz"])
        capacity = f"{rng.choice([4.8, 5.3, 5.7, 6.3])} cu. ft."
        power = f"{rng.choice([2500, 3000, 3400, 3600])} W bake element"
    else:
        size = [0.595, round(rng.uniform(0.55, 0.57), 3), round(rng.choice([0.595, 0.6]), 3)]
        voltage = "220-240 V ~ 50 Hz"
        capacity = f"{rng.choice([59, 65, 66, 71, 72, 77])} L"
        power = f"{rng.choice([2.6, 2.8, 3.0, 3.3, 3.5])} kW"
    body["appearance"] = {"shape": "box", "size": size, "color": rng.choice(COLOURS), "panel": "top",
                          "window": True}
    body["specs"] = {"Rated power": power, "Supply voltage": voltage, "Usable cavity volume": capacity,
                     "Energy efficiency class": rng.choice(["A", "A+"]) if style != "range_keypad" else "n/a",
                     "Number of shelf positions": str(rng.choice([4, 5]))}
    body["style"] = style
    return body


def _functions(rng: random.Random, *, lamp: bool) -> tuple[list[tuple[str, str]], list[str]]:
    """Selector positions: off, (lamp,) a realistic subset of heating functions, maybe defrost."""
    count = rng.randint(3, 6)
    chosen = sorted(rng.sample(range(len(HEATING)), count))
    heating = [(HEATING[k][0], rng.choice(HEATING[k][1])) for k in chosen]
    options = [("off", "off")] + ([("lamp", "oven lamp")] if lamp else []) + heating
    if rng.random() < 0.6:
        options.append(("defrost", "defrost"))
    return options, [i for i, _ in heating]


def _selector(rng: random.Random, options: list[tuple[str, str]], x: float) -> dict[str, Any]:
    return tk.dial("function", tk.pick_name(rng, FUNCTION_NAMES), options, step_angle=rng.choice([30, 36, 45]),
                   wrap=rng.random() < 0.5, layout={"face": "front", "x": x, "y": 0.04, "w": 0.12, "h": 0.13})


def _thermostat(rng: random.Random, x: float, *, with_off: bool) -> dict[str, Any]:
    low, high, step = rng.choice([(50, 250, 25), (50, 250, 20), (60, 240, 20), (100, 250, 25), (50, 230, 20)])
    values = ([0.0] if with_off else []) + tk.frange(low, high, step)
    return tk.knob("temperature", tk.pick_name(rng, TEMP_NAMES), values, unit="°C", quantity="temperature",
                   step_angle=rng.choice([15, 18, 20]), label=lambda v: "0" if v == 0 else f"{v:g}°C",
                   initial_index=0, layout={"face": "front", "x": x, "y": 0.04, "w": 0.12, "h": 0.13})


def _timed_logic(function_heats: list[str], options: list[tuple[str, str]], timer: str, zero: str,
                 temp_ok: dict[str, Any]) -> dict[str, Any]:
    defrost = any(i == "defrost" for i, _ in options)
    rules = [tk.rule("timer_starts_cooking", {"function": function_heats, timer: {"not": zero}, **temp_ok,
                                              "status": ["idle", "finished"]}, {"status": "running"})]
    if defrost:
        rules.append(tk.rule("defrost_runs_on_timer", {"function": "defrost", timer: {"not": zero},
                                                        "status": ["idle", "finished"]}, {"status": "running"}))
    running_ok = function_heats + (["defrost"] if defrost else [])
    rules.append(tk.rule("switching_off_stops", {"function": {"not": running_ok}, "status": "running"},
                         {"status": "idle"}))
    rules.append(tk.rule("timer_to_zero_stops", {timer: zero, "status": "running"}, {"status": "idle"}))
    if temp_ok:
        rules.append(tk.rule("thermostat_off_stops", {"temperature": "temperature_0", "function": function_heats,
                                                      "status": "running"}, {"status": "idle"}))
    return {"rules": rules,
            "program": {"status": "status", "duration": {"part": timer},
                        "on_finish": {"set": {"status": "finished", timer: zero}}}}


def _mechanical(rng: random.Random) -> dict[str, Any]:
    options, heating = _functions(rng, lamp=True)
    selector = _selector(rng, options, 0.06)
    thermostat = _thermostat(rng, 0.78, with_off=True)
    step, top = rng.choice([(5, 60), (10, 120), (15, 120), (15, 180)])
    timer = tk.knob("timer", tk.pick_name(rng, TIMER_NAMES), tk.frange(0, top, step), unit="min", quantity="time",
                    step_angle=round(300 / (top / step), 3), label=lambda v: tk.minutes_label(v),
                    layout={"face": "front", "x": 0.44, "y": 0.04, "w": 0.12, "h": 0.13})
    zero = timer["states"]["nodes"][0]["id"]
    logic = _timed_logic(heating, options, "timer", zero, {"temperature": {"not": "temperature_0"}})
    return {"parts": [selector, timer, thermostat], "variables": [tk.status_var()], "logic": logic}


def _electronic(rng: random.Random) -> dict[str, Any]:
    options, heating = _functions(rng, lamp=False)
    selector = _selector(rng, options, 0.05)
    thermostat = _thermostat(rng, 0.83, with_off=False)
    step, top = rng.choice([(5, 60), (10, 120), (15, 180)])
    timer = tk.knob("cook_time", tk.pick_name(rng, TIME_KNOB_NAMES), tk.frange(0, top, step), unit="min",
                    quantity="duration", step_angle=15, label=lambda v: tk.minutes_label(v), kind="dial",
                    layout={"face": "front", "x": 0.56, "y": 0.05, "w": 0.1, "h": 0.11})
    zero = timer["states"]["nodes"][0]["id"]
    lamp = tk.binary("lamp", tk.pick_name(rng, LAMP_NAMES), "button", states=("off", "on"),
                     actions=("press", "press"), labels=("lamp off", "lamp on"),
                     layout={"face": "front", "x": 0.22, "y": 0.06, "w": 0.07, "h": 0.08})
    fast = [i for i in heating if i in ("conventional", "fan")]
    parts = [selector, lamp, timer, thermostat]
    variables = [tk.status_var()]
    logic = _timed_logic(heating, options, "cook_time", zero, {})
    if fast:
        rapid = tk.binary("rapid_heat", tk.pick_name(rng, RAPID_NAMES), "button", states=("off", "on"),
                          actions=("press", "press"), labels=("rapid heat off", "rapid heat on"),
                          layout={"face": "front", "x": 0.32, "y": 0.06, "w": 0.07, "h": 0.08})
        rapid["states"]["edges"][0]["requires"] = {"function": fast}
        rapid["states"]["edges"][0]["message"] = "rapid heating works only with the conventional and fan functions"
        parts.insert(2, rapid)
        logic["rules"].append(tk.rule("rapid_heat_cancelled", {"rapid_heat": "on", "function": {"not": fast}},
                                      {"rapid_heat": "off"}))
    if rng.random() < 0.6:
        lock = tk.momentary("lock_key", tk.pick_name(rng, LOCK_KEY_NAMES), [
            {"action": "hold", "duration": "4s", "when": {"child_lock": "off"}, "effects": {"set": {"child_lock": "on"}}},
            {"action": "hold", "duration": "4s", "when": {"child_lock": "on"}, "effects": {"set": {"child_lock": "off"}}},
        ], layout={"face": "front", "x": 0.42, "y": 0.06, "w": 0.07, "h": 0.08})
        parts.insert(len(parts) - 1, lock)
        variables.append(tk.enum_var("child_lock", "childproof lock", ["off", "on"]))
        logic["interlocks"] = [tk.interlock("childproof_lock", {"child_lock": "on"},
                                            "the childproof lock is on; hold the key symbol for 4 seconds",
                                            all_except=["door", "lock_key"])]
    if fast:
        for node in rapid["states"]["nodes"]:
            node["display"] = "RAPID" if node["id"] == "on" else ""
    shows = ["cook_time", "status"] + (["rapid_heat"] if fast else []) + [v["id"] for v in variables[1:]]
    parts.insert(len(parts) - 1, tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), shows,
                                            layout={"face": "front", "x": 0.68, "y": 0.05, "w": 0.13, "h": 0.1}))
    return {"parts": parts, "variables": variables, "logic": logic}


def _range_keypad(rng: random.Random) -> dict[str, Any]:
    pads = {"bake": rng.choice(["bake pad", "bake button", "bake key"]),
            "broil": rng.choice(["broil hi/lo pad", "broil button", "broil key"]),
            "start": rng.choice(["start pad", "start button", "start key"]),
            "cancel": rng.choice(["cancel/off pad", "clear/off button", "cancel key"])}
    preheat = rng.choice(["8min", "10min", "12min", "15min"])
    idle = ["idle", "finished"]
    bake = tk.momentary("bake", pads["bake"], [
        {"action": "press", "effects": {"set": {"mode": "bake", "status": "idle"}, "clear": ["oven_temp"]}},
    ], layout={"face": "front", "x": 0.06, "y": 0.04, "w": 0.1, "h": 0.06})
    broil = tk.momentary("broil", pads["broil"], [
        {"action": "press", "when": {"mode": "broil_hi"}, "effects": {"set": {"mode": "broil_lo", "status": "idle"}}},
        {"action": "press", "effects": {"set": {"mode": "broil_hi", "status": "idle"}, "clear": ["oven_temp"]}},
    ], max_presses=2, layout={"face": "front", "x": 0.06, "y": 0.12, "w": 0.1, "h": 0.06})
    keys = tk.keypad("oven_temp", max_length=3, requires={"mode": "bake"}, layout_origin=(0.56, 0.025),
                     key_size=0.04)
    for key in keys:  # a single row of pads along the control panel
        digit = int(key["id"][-1])
        key["layout"] = {"face": "front", "x": round(0.3 + ((digit - 1) % 10) * 0.045, 4), "y": 0.09,
                         "w": 0.038, "h": 0.05}
        key["name"] = f"{digit} pad" if pads["bake"].endswith("pad") else f"number {digit} key"
        key["states"]["edges"][0]["message"] = "press Bake before entering a temperature"
    start = tk.momentary("start", pads["start"], [
        {"action": "press", "when": {"status": idle}, "requires": {"mode": {"not": "off"}},
         "message": "select Bake or Broil first", "effects": {"set": {"status": "running"}}},
    ], layout={"face": "front", "x": 0.8, "y": 0.04, "w": 0.12, "h": 0.06})
    cancel = tk.momentary("cancel", pads["cancel"], [
        {"action": "press", "when": {"mode": {"not": "off"}},
         "effects": {"set": {"mode": "off", "status": "idle"}, "clear": ["oven_temp"]}},
    ], layout={"face": "front", "x": 0.8, "y": 0.12, "w": 0.12, "h": 0.06})
    light = tk.binary("oven_light", rng.choice(["oven light pad", "light button", "oven light key"]), "button",
                      states=("off", "on"), actions=("press", "press"), labels=("light off", "light on"),
                      layout={"face": "front", "x": 0.2, "y": 0.04, "w": 0.08, "h": 0.05})
    parts = [bake, broil, light, *keys, start, cancel]
    variables = [tk.status_var(), tk.enum_var("mode", "oven mode", ["off", "bake", "broil_hi", "broil_lo"]),
                 tk.numeric_var("oven_temp", "set temperature", "number", 170, 550, step=5, initial=0, unit="°F",
                                entry="number", max_digits=3)]
    logic: dict[str, Any] = {
        "program": {"status": "status", "duration": {"value": preheat}, "on_finish": {"set": {"status": "finished"}}},
    }
    parts.insert(3, tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["oven_temp", "mode", "status"],
                               layout={"face": "front", "x": 0.42, "y": 0.015, "w": 0.22, "h": 0.068}))
    variables[1]["display"] = {"off": "", "bake": "BAKE", "broil_hi": "BROIL HI", "broil_lo": "BROIL LO"}
    variables[0]["display"] = {"running": "PRE", "finished": "READY"}  # Start preheats, then signals
    if rng.random() < 0.5:
        lock = tk.momentary("lock_controls", rng.choice(["lock controls pad", "control lock key"]), [
            {"action": "hold", "duration": "3s", "when": {"control_lock": "off"}, "requires": {"mode": "off"},
             "message": "controls can only be locked while the oven is off",
             "effects": {"set": {"control_lock": "on"}}},
            {"action": "hold", "duration": "3s", "when": {"control_lock": "on"}, "effects": {"set": {"control_lock": "off"}}},
        ], layout={"face": "front", "x": 0.2, "y": 0.12, "w": 0.08, "h": 0.05})
        parts.append(lock)
        variables.append(tk.enum_var("control_lock", "control lock", ["off", "on"]))
        parts[3]["shows"].append("control_lock")
        logic["interlocks"] = [tk.interlock("controls_locked", {"control_lock": "on"},
                                            "the controls are locked; hold Lock Controls for 3 seconds",
                                            all_except=["door", "lock_controls"])]
    return {"parts": parts, "variables": variables, "logic": logic}
