"""Fridge-freezers, modelled on real owner's manuals of three control layouts.

- ``mechanical``: a thermostat dial 1..7 (or 0/off..7, or 1..5) inside the fridge compartment,
  optionally a second freezer thermostat behind the freezer door (Beko/Indesit/Hotpoint style).
- ``inside_panel``: an electronic panel at the top of the fridge compartment with keys that
  cycle the fridge setting (2..8 °C) and the freezer setting (-16..-24 °C), super cooling,
  eco/holiday mode and an alarm-off key (Bosch/Siemens KGN/KGV style).
- ``door_display``: a display strip on the front with fridge/freezer keys (cycling, or +/-
  pairs), power cool / eco keys, a lock key held for 3 seconds and an alarm key (Samsung/LG style).

The electronic models have the door-open alarm: a door left open for one or two minutes
starts the buzzer; the alarm key silences it (it sounds again after the same delay if the door
stays open) and closing every door resets it. The crisper drawer
sits inside the fridge compartment (door open to pull it out; the door does not close over it).
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "refrigerator"
BENCHMARK = False
DISPLAY_NAME = "fridge-freezer"

# What the manual says about a refrigerator beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="cooling",
    heat=False,
    fixed=True,
    safety=(
        "This appliance contains a flammable refrigerant. Do not damage the refrigerant circuit.",
        "Do not store explosive substances such as aerosol cans with flammable propellant in the "
        "appliance.",
        "Do not use electrical appliances inside the food storage compartments.",
        "Do not use mechanical devices or sharp objects to accelerate defrosting.",
        "Keep the ventilation openings free of obstruction.",
    ),
    placement=(
        "Wait at least 2 hours after transport before switching the appliance on.",
        "Keep at least 5 cm of space above and behind the appliance for ventilation.",
        "Do not install the appliance in direct sunlight or next to an oven or radiator.",
    ),
    first_use=(
        "Clean the interior with lukewarm water and a little bicarbonate of soda.",
        "Let the appliance run for several hours before putting food inside.",
    ),
    cleaning=(
        "Switch off the appliance and remove all food before cleaning.",
        "Wash shelves and drawers in lukewarm soapy water.",
        "Clean the defrost water drain hole at the back of the fridge compartment regularly.",
    ),
    maintenance=(
        "Defrost the freezer when the ice layer is thicker than about 5 mm.",
        "Clean the condenser at the back with a brush once a year.",
    ),
    trouble=(
        ("The appliance is not cold enough", "The door is opened often or the setting is too warm",
         "Keep the door closed and choose a colder setting"),
        ("Water on the floor of the fridge", "The defrost water drain is blocked",
         "Clean the drain hole"),
    ),
    tips=("Let hot food cool down before putting it into the appliance.",),
)

FRIDGE_DOOR_NAMES = ["fridge door", "refrigerator door", "fridge compartment door"]
FREEZER_DOOR_NAMES = {"bottom": ["freezer drawer", "freezer door", "freezer compartment door"],
                      "top": ["freezer door", "freezer compartment door", "top freezer door"]}
CRISPER_NAMES = ["crisper drawer", "vegetable drawer", "salad crisper", "fruit and vegetable drawer"]
THERMOSTAT_NAMES = ["thermostat dial", "temperature dial", "thermostat knob", "temperature control dial"]
FREEZER_THERMOSTAT_NAMES = ["freezer thermostat", "freezer temperature knob", "freezer control dial"]
FRIDGE_KEY_NAMES = ["fridge temperature button", "fridge button", "refrigerator temperature key", "fridge key"]
FREEZER_KEY_NAMES = ["freezer temperature button", "freezer button", "freezer temperature key", "freezer key"]
SUPER_NAMES = ["super cool button", "super cooling key", "power cool button", "fast cool button"]
ECO_NAMES = ["eco mode button", "holiday mode button", "vacation button", "eco key"]
ALARM_NAMES = ["alarm off button", "alarm button", "alarm off key", "buzzer off button"]
LOCK_NAMES = ["lock button", "control lock key", "child lock button"]
COLORS = ["#f2f2f2", "#c0c3c7", "#8e9297", "#2e3033", "#e8e4da"]

# Object options: (id, name, location id, location name, access condition builder key)
FOODS = {
    "fridge": [("milk", "milk carton", "door_shelf", "door shelf"), ("juice", "bottle of juice", "door_shelf", "door bottle rack"),
               ("leftovers", "container of leftovers", "fridge_shelf", "fridge shelf"),
               ("butter", "butter dish", "fridge_shelf", "middle shelf")],
    "freezer": [("peas", "bag of frozen peas", "freezer_basket", "freezer basket"),
                ("ice_cream", "tub of ice cream", "freezer_basket", "freezer drawer basket"),
                ("ice_tray", "ice cube tray", "freezer_basket", "freezer shelf")],
    "crisper": [("lettuce", "head of lettuce", "crisper_bin", "crisper bin"),
                ("apples", "bag of apples", "crisper_bin", "vegetable bin")],
}



def build(rng: random.Random) -> dict[str, Any]:
    """One fridge-freezer: control style, freezer position, names, ranges and food drawn from `rng`."""
    style = rng.choice(["mechanical", "inside_panel", "door_display"])
    freezer_at = rng.choice(["bottom", "top"])
    top_strip = 0.1 if style == "door_display" else 0.0
    if freezer_at == "bottom":
        fridge_box = tk.lay("front", 0.03, 0.02 + top_strip, 0.94, 0.6 - top_strip)
        freezer_box = tk.lay("front", 0.03, 0.64, 0.94, 0.34)
    else:
        freezer_box = tk.lay("front", 0.03, 0.02 + top_strip, 0.94, 0.28 - top_strip * 0.5)
        fridge_box = tk.lay("front", 0.03, 0.34, 0.94, 0.64)
    fridge_door = tk.door("fridge_door", tk.pick_name(rng, FRIDGE_DOOR_NAMES), layout=fridge_box)
    freezer_name = tk.pick_name(rng, FREEZER_DOOR_NAMES[freezer_at])
    freezer_door = tk.door("freezer_door", freezer_name, kind="drawer" if "drawer" in freezer_name else "door",
                           layout=freezer_box)
    crisper = tk.binary("crisper", tk.pick_name(rng, CRISPER_NAMES), "drawer", states=("closed", "open"),
                        actions=("open", "close"), requires={"fridge_door": "open"},
                        layout=tk.lay("inside", 0.1, 0.8, 0.8, 0.16, behind="fridge_door"))
    for edge in crisper["states"]["edges"]:
        edge["message"] = "the crisper drawer is inside the fridge compartment; open the fridge door first"

    body = {"mechanical": _mechanical, "inside_panel": _inside_panel, "door_display": _door_display}[style](rng)
    body["parts"] = [fridge_door, freezer_door, crisper, *body["parts"]]

    objects, locations = _food(rng)
    body["objects"], body["locations"] = objects, locations
    _door_close_guards(fridge_door, freezer_door, crisper, objects)

    height = rng.choice([1.76, 1.82, 1.86, 2.01, 2.03]) if freezer_at == "bottom" else rng.choice([1.44, 1.6, 1.72])
    body["appearance"] = {"shape": "box", "size": [rng.choice([0.55, 0.595, 0.6, 0.7]), round(rng.uniform(0.6, 0.67), 3), height],
                          "color": rng.choice(COLORS), "panel": "inside" if style != "door_display" else "front",
                          "freezer": freezer_at}
    fridge_l = rng.choice([200, 230, 250, 280, 320])
    freezer_l = rng.choice([60, 90, 100, 110, 120])
    body["specs"] = {"Total gross volume": f"{fridge_l + freezer_l + 20} L", "Fridge net volume": f"{fridge_l} L",
                     "Freezer net volume": f"{freezer_l} L",
                     "Climate class": rng.choice(["SN-T", "SN-ST", "N-ST"]),
                     "Energy efficiency class": rng.choice(["C", "D", "E", "F"]),
                     "Annual energy consumption": f"{rng.choice([160, 180, 210, 240, 270])} kWh/annum",
                     "Freezing capacity": f"{rng.choice([3, 4, 5, 7])} kg/24 h",
                     "Noise level": f"{rng.choice([35, 36, 38, 39, 41])} dB(A) re 1 pW",
                     "Refrigerant": "R600a", "Rated voltage": "220-240 V ~ 50 Hz"}
    body["style"] = style
    return body


def _food(rng: random.Random) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    kinds = rng.sample(["fridge", "freezer", "crisper"], rng.choice([1, 2]))
    access = {"fridge": {"fridge_door": "open"}, "freezer": {"freezer_door": "open"}, "crisper": {"crisper": "open"}}
    objects: list[dict[str, Any]] = []
    locations: list[dict[str, Any]] = [{"id": "counter", "name": rng.choice(["counter", "kitchen counter", "worktop"])}]
    for kind in kinds:
        oid, name, loc, loc_name = rng.choice(FOODS[kind])
        objects.append({"id": oid, "name": name, "initial": "counter", "locations": ["counter", loc]})
        locations.append({"id": loc, "name": loc_name, "access": dict(access[kind]), "inside": True})
    return objects, locations


def _door_close_guards(fridge_door: dict, freezer_door: dict, crisper: dict, objects: list[dict]) -> None:
    """Doors and drawers do not close over a pulled-out crisper or an arm reaching inside."""
    behind = {"door_shelf": fridge_door, "fridge_shelf": fridge_door, "crisper_bin": crisper,
              "freezer_basket": freezer_door}
    fridge_close = fridge_door["states"]["edges"][1]
    fridge_close["requires"] = {"crisper": "closed"}
    fridge_close["message"] = "push the crisper drawer in and take your hand out before closing the door"
    for obj in objects:
        loc = obj["locations"][1]
        close = behind[loc]["states"]["edges"][1]
        close.setdefault("requires", {})[obj["id"]] = {"not": f"held:{loc}"}
        close.setdefault("message", "take your hand out before closing")


def _inside_lock(parts: list[str]) -> dict[str, Any]:
    return tk.interlock("panel_inside_fridge", {"fridge_door": "closed"},
                        "the controls are inside the fridge compartment; open the fridge door first", parts=parts)


def _mechanical(rng: random.Random) -> dict[str, Any]:
    scale = rng.choice(["1-7", "0-7", "1-5", "min-max"])
    if scale == "1-7":
        options = [(f"setting_{k}", str(k)) for k in range(1, 8)]
        initial = "setting_4"
    elif scale == "0-7":
        options = [("off", "off")] + [(f"setting_{k}", str(k)) for k in range(1, 8)]
        initial = "setting_3"
    elif scale == "1-5":
        options = [(f"setting_{k}", str(k)) for k in range(1, 6)]
        initial = "setting_3"
    else:
        options = [("min", "min"), ("setting_2", "2"), ("setting_3", "3"), ("setting_4", "4"), ("max", "max")]
        initial = "setting_3"
    dial = tk.dial("thermostat", tk.pick_name(rng, THERMOSTAT_NAMES), options, step_angle=rng.choice([30, 36, 40]),
                   wrap=False, layout=tk.lay("inside", 0.78, 0.04, 0.14, 0.1, behind="fridge_door"))
    dial["states"]["initial"] = initial
    parts = [dial]
    locked = ["thermostat"]
    interlocks = []
    if rng.random() < 0.4:
        fz = tk.dial("freezer_thermostat", tk.pick_name(rng, FREEZER_THERMOSTAT_NAMES),
                     [("fz_min", "min"), ("fz_normal", "normal"), ("fz_max", "max"), ("fz_fast", "fast freeze")],
                     step_angle=45, wrap=False, layout=tk.lay("inside", 0.8, 0.05, 0.12, 0.1, behind="freezer_door"))
        fz["states"]["initial"] = "fz_normal"
        parts.append(fz)
        interlocks.append(tk.interlock("freezer_dial_inside", {"freezer_door": "closed"},
                                       "the freezer thermostat is behind the freezer door; open it first",
                                       parts=["freezer_thermostat"]))
    interlocks.insert(0, _inside_lock(locked))
    return {"parts": parts, "variables": [], "logic": {"interlocks": interlocks}}


def _temp_cycle(rng: random.Random, pid: str, names: list[str], values: list[int], initial: int,
                layout: dict[str, Any]) -> dict[str, Any]:
    """A key that steps the set temperature colder on each press and wraps to the warmest."""
    options = [(f"{pid}_{'m' if v < 0 else 'p'}{abs(v)}", f"{v}°C") for v in sorted(values, reverse=True)]
    part = tk.cyclic_button(pid, tk.pick_name(rng, names), options, layout=layout)
    part["states"]["initial"] = f"{pid}_{'m' if initial < 0 else 'p'}{abs(initial)}"
    return part


def _ranges(rng: random.Random) -> tuple[list[int], int, list[int], int]:
    """Fridge and freezer set-point ranges (°C) as printed in real manuals, with the factory setting."""
    low, high = rng.choice([(2, 8), (1, 7), (3, 8), (2, 7)])
    fridge = list(range(low, high + 1))
    if rng.random() < 0.5:
        freezer = list(range(-24, -15, 2))
    else:
        freezer = list(range(rng.choice([-24, -23, -22]), -15))
    return fridge, 4 if 4 in fridge else low + 2, freezer, -18


def _alarm_logic(duration: str) -> tuple[dict[str, Any], list[dict[str, Any]], dict[str, Any]]:
    var = tk.enum_var("door_alarm", "door alarm", ["idle", "running", "finished"], "idle")
    rules = [
        tk.rule("fridge_door_starts_alarm_delay", {"fridge_door": "open", "door_alarm": "idle"}, {"door_alarm": "running"}),
        tk.rule("freezer_door_starts_alarm_delay", {"freezer_door": "open", "door_alarm": "idle"}, {"door_alarm": "running"}),
        tk.rule("closed_doors_reset_alarm", {"fridge_door": "closed", "freezer_door": "closed",
                                             "door_alarm": {"not": "idle"}}, {"door_alarm": "idle"}),
    ]
    program = {"status": "door_alarm", "duration": {"value": duration}, "on_finish": {"set": {"door_alarm": "finished"}}}
    return var, rules, program


def _alarm_key(rng: random.Random, layout: dict[str, Any]) -> dict[str, Any]:
    return tk.momentary("alarm_off", tk.pick_name(rng, ALARM_NAMES), [
        {"action": "press", "when": {"door_alarm": "finished"}, "effects": {"set": {"door_alarm": "running"}}},
    ], layout=layout)


def _modes(rng: random.Random, y: float, x0: float, face: str, behind: str | None) -> list[dict[str, Any]]:
    super_cool = tk.binary("super_cool", tk.pick_name(rng, SUPER_NAMES), "button", states=("off", "on"),
                           actions=("press", "press"), layout=tk.lay(face, x0, y, 0.1, 0.05, behind))
    parts = [super_cool]
    if rng.random() < 0.7:
        eco = tk.binary("eco_mode", tk.pick_name(rng, ECO_NAMES), "button", states=("off", "on"),
                        actions=("press", "press"), effects=({"set": {"super_cool": "off"}}, None),
                        layout=tk.lay(face, x0 + 0.12, y, 0.1, 0.05, behind))
        super_cool["states"]["edges"][0]["effects"] = {"set": {"eco_mode": "off"}}
        parts.append(eco)
    return parts


def _inside_panel(rng: random.Random) -> dict[str, Any]:
    fridge_vals, fridge_init, freezer_vals, freezer_init = _ranges(rng)
    behind = "fridge_door"
    y = 0.04
    fridge_key = _temp_cycle(rng, "fridge_temp", FRIDGE_KEY_NAMES, fridge_vals, fridge_init,
                             tk.lay("inside", 0.06, y, 0.1, 0.05, behind))
    freezer_key = _temp_cycle(rng, "freezer_temp", FREEZER_KEY_NAMES, freezer_vals, freezer_init,
                              tk.lay("inside", 0.18, y, 0.1, 0.05, behind))
    modes = _modes(rng, y, 0.32, "inside", behind)
    alarm = _alarm_key(rng, tk.lay("inside", 0.82, y, 0.1, 0.05, behind))
    parts = [fridge_key, freezer_key, *modes, alarm]
    var, rules, program = _alarm_logic(rng.choice(["1min", "2min"]))
    return {"parts": parts, "variables": [var],
            "logic": {"interlocks": [_inside_lock([p["id"] for p in parts])], "rules": rules, "program": program}}


def _plus_minus(rng: random.Random, comp: str, label: str, values: list[int], x: float) -> list[dict[str, Any]]:
    """Warmer/colder keys stepping an enum setting; refused at the end of the range."""
    ordered = sorted(values)
    up_edges, down_edges = [], []
    for a, b in zip(ordered, ordered[1:]):
        up_edges.append({"action": "press", "when": {comp: str(a)}, "effects": {"set": {comp: str(b)}}})
        down_edges.append({"action": "press", "when": {comp: str(b)}, "effects": {"set": {comp: str(a)}}})
    word = rng.choice(["+", "warmer"])
    other = "-" if word == "+" else "colder"
    layout_up = tk.lay("front", x, 0.03, 0.06, 0.05)
    layout_down = tk.lay("front", x + 0.07, 0.03, 0.06, 0.05)
    return [tk.momentary(f"{comp}_up", f"{label} {word} button", up_edges, max_presses=len(values) - 1, layout=layout_up),
            tk.momentary(f"{comp}_down", f"{label} {other} button", down_edges, max_presses=len(values) - 1,
                         layout=layout_down)]


def _door_display(rng: random.Random) -> dict[str, Any]:
    fridge_vals, fridge_init, freezer_vals, freezer_init = _ranges(rng)
    variables: list[dict[str, Any]] = []
    if rng.random() < 0.5:
        keys = [_temp_cycle(rng, "fridge_temp", FRIDGE_KEY_NAMES, fridge_vals, fridge_init,
                            tk.lay("front", 0.06, 0.03, 0.1, 0.05)),
                _temp_cycle(rng, "freezer_temp", FREEZER_KEY_NAMES, freezer_vals, freezer_init,
                            tk.lay("front", 0.18, 0.03, 0.1, 0.05))]
    else:
        freezer_vals = list(range(-24, -15, 2))
        keys = _plus_minus(rng, "fridge_set", "fridge", fridge_vals, 0.04) + \
            _plus_minus(rng, "freezer_set", "freezer", freezer_vals, 0.2)
        variables += [tk.enum_var("fridge_set", "fridge temperature", [str(v) for v in fridge_vals], str(fridge_init)),
                      tk.enum_var("freezer_set", "freezer temperature", [str(v) for v in freezer_vals], str(freezer_init))]
    modes = _modes(rng, 0.03, 0.38, "front", None)
    if len(keys) == 4 and len(modes) == 2:
        modes = modes[:1]
        modes[0]["states"]["edges"][0].pop("effects", None)
    alarm = _alarm_key(rng, tk.lay("front", 0.64, 0.03, 0.1, 0.05))
    lock = tk.momentary("lock_key", tk.pick_name(rng, LOCK_NAMES), [
        {"action": "hold", "duration": "3s", "when": {"panel_lock": "off"}, "effects": {"set": {"panel_lock": "on"}}},
        {"action": "hold", "duration": "3s", "when": {"panel_lock": "on"}, "effects": {"set": {"panel_lock": "off"}}},
    ], layout=tk.lay("front", 0.78, 0.03, 0.1, 0.05))
    var, rules, program = _alarm_logic(rng.choice(["1min", "2min"]))
    variables += [var, tk.enum_var("panel_lock", "control lock", ["off", "on"])]
    locked = [p["id"] for p in keys + modes]
    return {
        "parts": [*keys, *modes, alarm, lock],
        "variables": variables,
        "logic": {"interlocks": [tk.interlock("lock_blocks_settings", {"panel_lock": "on"},
                                              "the controls are locked; hold the lock key for 3 seconds", parts=locked)],
                  "rules": rules, "program": program},
    }
