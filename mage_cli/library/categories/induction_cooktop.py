"""Induction hobs, modelled on real instruction manuals of three control concepts.

- ``touch_select``: a main on/off touch key, one select key per cooking zone and a shared
  +/- pair acting on the selected zone (levels 0..9, optionally a boost key "P"), a childproof
  lock key held with the hob switched off, and on two-zone hobs optionally a switch-off timer
  (Bosch/Siemens/IKEA/Beko style).
- ``zone_sliders``: a main key and one touch slider per zone (touch a number to set the level,
  optionally a boost position), lock key and, on two-zone hobs, an optional timer
  (AEG/Electrolux/Zanussi style).
- ``knobs``: one rotary knob per zone (0..9, optionally boost), no main switch; the zone display
  shows whether the zone heats or flashes the no-pan symbol (knob-controlled built-in hobs).

Pan detection: a touch-controlled zone refuses a level above 0 without its pan on it and
switches itself off when the pan is lifted; a knob zone only heats while its pan is there.
The timer counts down once set, switches every zone off when it runs out and beeps until the
timer key is touched. Hobs have 2-4 zones; each pan has its own zones, and the timer is only
offered on two-zone touch hobs (with 3-4 zones of +/- levels it made full-state searches take
seconds).
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "induction_cooktop"
BENCHMARK = False
DISPLAY_NAME = "induction hob"

# What the manual says about a induction cooktop beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="cooking",
    fixed=True,
    safety=(
        "The cooking zones remain hot after use. Do not touch them while the residual heat indicator is "
        "lit.",
        "Do not place metal objects such as knives, forks, spoons and lids on the cooktop surface.",
        "Persons with a pacemaker should consult their doctor before using an induction cooktop.",
        "If the glass surface is cracked, switch off the appliance to avoid the possibility of electric "
        "shock.",
        "Never leave cooking with fat or oil unattended; it can catch fire.",
        "Do not use the cooktop as a work surface or for storage.",
    ),
    placement=("The cooktop must be installed and connected by a qualified electrician.",),
    first_use=("Clean the glass surface with a damp cloth and a glass-ceramic cleaner.",),
    cleaning=(
        "Clean the cooktop after each use once it has cooled down.",
        "Remove sugar and melted plastic immediately with a scraper while the surface is still warm.",
        "Do not use abrasive sponges that could scratch the glass.",
    ),
    maintenance=("Use only cookware with a magnetic base that is suitable for induction.",),
    trouble=(
        ("A cooking zone does not heat", "The cookware is not suitable for induction",
         "Use cookware with a magnetic base"),
        ("A humming noise during cooking", "This is normal with some cookware at high power",
         "No action is required"),
    ),
    tips=("Use a pan that matches the size of the cooking zone.",),
)

ZONES = {"fl": "front left", "rl": "rear left", "fr": "front right", "rr": "rear right", "l": "left", "r": "right",
         "c": "centre"}
ZONE_SETS = {
    "touch_select": [("fl", "rr"), ("l", "r"), ("fl", "rl", "r"), ("fl", "rl", "fr", "rr")],
    "zone_sliders": [("fl", "rr"), ("l", "r"), ("fl", "rl", "r"), ("fl", "rl", "fr", "rr")],
    "knobs": [("l", "r"), ("fl", "rl", "r"), ("fl", "rl", "fr", "rr"), ("fl", "rl", "c", "rr")],
}
ZONE_POS = {"fl": (0.24, 0.6), "rl": (0.24, 0.25), "fr": (0.74, 0.6), "rr": (0.74, 0.25), "l": (0.27, 0.42),
            "r": (0.73, 0.42), "c": (0.5, 0.42)}
SELECT_TEMPLATES = ["{z} zone key", "{z} zone select key", "{z} selection key"]
SLIDER_TEMPLATES = ["{z} zone slider", "{z} touch slider", "{z} power slider"]
KNOB_TEMPLATES = ["{z} zone knob", "{z} control knob", "{z} hotplate knob"]
MAIN_NAMES = ["main switch", "on/off key", "power key", "main on/off touch key"]
PLUS_MINUS_NAMES = [("plus key", "minus key"), ("+ key", "- key"), ("increase key", "decrease key"),
                    ("+ touch key", "- touch key")]
BOOST_NAMES = ["boost key", "powerboost key", "P key"]
LOCK_NAMES = ["childproof lock key", "lock key", "child lock key", "key lock"]
TIMER_NAMES = ["timer key", "switch-off timer key", "cooking timer key"]
PANS = [("frying_pan", "frying pan"), ("saucepan", "saucepan"), ("wok", "wok"), ("stock_pot", "stock pot"),
        ("casserole", "casserole dish"), ("milk_pan", "milk pan")]
COLORS = ["#111214", "#1c1d21", "#202326", "#f0f0f0"]



def build(rng: random.Random) -> dict[str, Any]:
    """One induction hob: control concept, zones, levels and cookware drawn from `rng`."""
    style = rng.choice(["touch_select", "zone_sliders", "knobs"])
    zones = list(rng.choice(ZONE_SETS[style]))
    boost = rng.random() < 0.6
    objects, locations, pan_of = _cookware(rng, zones)
    body = {"touch_select": _touch_select, "zone_sliders": _zone_sliders, "knobs": _knobs}[style](
        rng, zones, pan_of, boost)
    body["objects"], body["locations"] = objects, locations
    _zone_displays(body, style, zones)
    domino = zones == ["l", "r"] or style == "knobs"
    width = rng.choice([0.29, 0.3, 0.38]) if domino else rng.choice([0.58, 0.6, 0.78, 0.8])
    body["appearance"] = {"shape": "slab", "size": [width, rng.choice([0.51, 0.52]), round(rng.uniform(0.045, 0.06), 3)],
                          "color": rng.choice(COLORS), "panel": "front" if style != "knobs" else "front edge",
                          "zones": {z: list(ZONE_POS[z]) for z in zones}}
    total = rng.choice([3.5, 3.7, 4.6, 7.2, 7.4])
    body["specs"] = {"Total connected load": f"{total} kW", "Rated voltage": "220-240 V ~ 50/60 Hz",
                     "Number of cooking zones": str(len(zones)),
                     "Power levels": "1-9" + (" + boost" if boost else ""),
                     "Cookware": "ferromagnetic base, minimum diameter 12 cm",
                     "Built-in dimensions": f"{int(width * 1000) - 20} x {rng.choice([490, 500])} mm"}
    for z in zones:
        body["specs"][f"{ZONES[z].capitalize()} zone"] = (f"{rng.choice([145, 180, 210])} mm, "
                                                          f"{rng.choice([1.4, 1.8, 2.2])} kW" +
                                                          (f" / boost {rng.choice([2.0, 2.5, 3.1])} kW" if boost else ""))
    body["style"] = style
    return body


def _zone_displays(body: dict[str, Any], style: str, zones: list[str]) -> None:
    """One small power-level display above each zone's control; knob hobs flash U without a pan."""
    parts = {p["id"]: p for p in body["parts"]}
    control = {"touch_select": "select_{z}", "zone_sliders": "slider_{z}", "knobs": "knob_{z}"}[style]
    for z in zones:
        lay = parts[control.format(z=z)]["layout"]
        x = lay["x"] + lay["w"] / 2 - 0.035
        y = lay["y"] - 0.085
        if style == "touch_select":
            shows, lit = [f"level_{z}"], {"main": "on"}
        elif style == "zone_sliders":
            shows, lit = [f"slider_{z}"], {"main": "on"}
        else:
            shows, lit = [f"knob_{z}", f"display_{z}"], {f"display_{z}": {"not": "off"}}
        display = tk.display(f"level_display_{z}", f"{ZONES[z]} power level display", shows, lit=lit,
                             layout=tk.lay("top", x, y, 0.07, 0.07))
        body["parts"].insert(body["parts"].index(parts[control.format(z=z)]) + 1, display)
    for var in body["variables"]:
        if var["id"].startswith("display_"):
            var["display"] = {"heating": "", "no_pan": "U"}  # the flashing no-pan symbol


def _cookware(rng: random.Random, zones: list[str]) -> tuple[list[dict], list[dict], dict[str, str]]:
    """Pans and the zones each may stand on (one pan per zone group), and which pan serves each zone."""
    pans = rng.sample(PANS, 2 if len(zones) > 1 else 1)
    groups = [zones[0::2], zones[1::2]]
    objects, pan_of = [], {}
    locations = [{"id": "counter", "name": rng.choice(["counter", "worktop", "kitchen counter"])}]
    for (pid, name), group in zip(pans, groups):
        objects.append({"id": pid, "name": name, "initial": "counter", "locations": ["counter", *[f"zone_{z}" for z in group]]})
        for z in group:
            pan_of[z] = pid
    for z in zones:
        locations.append({"id": f"zone_{z}", "name": f"{ZONES[z]} cooking zone"})
    return objects, locations, pan_of


def _levels(boost: bool, boost_label: str = "P") -> list[tuple[str, str]]:
    out = [(f"lv{k}", str(k)) for k in range(10)]
    if boost:
        out.append(("boost", boost_label))
    return out


def _main_switch(rng: random.Random, reset: dict[str, Any]) -> dict[str, Any]:
    """The main touch key; switching off clears every zone (and the timer)."""
    return tk.power_button("main", tk.pick_name(rng, MAIN_NAMES), effects_off={"set": reset},
                           layout=tk.lay("top", 0.05, 0.86, 0.08, 0.1))


def _lock_key(rng: random.Random, x: float) -> dict[str, Any]:
    duration = rng.choice(["3s", "4s"])
    return tk.momentary("lock_key", tk.pick_name(rng, LOCK_NAMES), [
        {"action": "hold", "duration": duration, "when": {"child_lock": "off"}, "requires": {"main": "off"},
         "message": "switch the hob off before locking it", "effects": {"set": {"child_lock": "on"}}},
        {"action": "hold", "duration": duration, "when": {"child_lock": "on"}, "effects": {"set": {"child_lock": "off"}}},
    ], layout=tk.lay("top", x, 0.86, 0.07, 0.1))


def _timer(rng: random.Random, x: float) -> dict[str, Any]:
    minutes = rng.choice([[5, 10, 15, 30, 60], [10, 20, 30, 60, 90], [1, 5, 10, 20, 30]])
    options = [("off", "off")] + [(f"t{m}", tk.minutes_label(m)) for m in minutes]
    part = tk.cyclic_button("timer", tk.pick_name(rng, TIMER_NAMES), options, layout=tk.lay("top", x, 0.86, 0.07, 0.1))
    part["states"]["unit"] = "min"
    for node, value in zip(part["states"]["nodes"], [0] + minutes):
        node["value"] = value
    # After the time is up the signal sounds until the timer key is touched.
    part["states"]["edges"].insert(0, {"from": "off", "to": "off", "action": "press", "when": {"status": "finished"},
                                       "effects": {"set": {"status": "idle"}}})
    return part


def _timer_logic(level_comps: list[str]) -> tuple[list[dict], dict[str, Any]]:
    rules = [tk.rule("timer_starts_countdown", {"timer": {"not": "off"}, "status": ["idle", "finished"]}, {"status": "running"}),
             tk.rule("timer_cancelled", {"timer": "off", "status": "running"}, {"status": "idle"})]
    program = {"status": "status", "duration": {"part": "timer"},
               "on_finish": {"set": {"status": "finished", "timer": "off", **{c: _level0(c) for c in level_comps}}}}
    return rules, program


def _level0(comp: str) -> str:
    """The 'zone off' value of a level component (enum variable '0' or slider node 'lv0')."""
    return "0" if comp.startswith("level_") else "lv0"


def _pan_rules(zones: list[str], pan_of: dict[str, str], comp: str, zero: str) -> list[dict[str, Any]]:
    return [tk.rule(f"no_pan_switches_off_{z}", {pan_of[z]: {"not": f"zone_{z}"}, comp.format(z=z): {"not": zero}},
                    {comp.format(z=z): zero}) for z in zones]


def _touch_select(rng: random.Random, zones: list[str], pan_of: dict[str, str], boost: bool) -> dict[str, Any]:
    with_timer = rng.random() < 0.5 and len(zones) == 2
    levels = [str(k) for k in range(10)] + (["P"] if boost else [])
    level_vars = [tk.enum_var(f"level_{z}", f"{ZONES[z]} zone power level", levels, "0") for z in zones]
    reset = {f"level_{z}": "0" for z in zones}
    reset["selected"] = "none"
    if with_timer:
        reset.update({"timer": "off", "status": "idle"})
    main = _main_switch(rng, reset)
    parts: list[dict[str, Any]] = [main]
    x = 0.16
    template = rng.choice(SELECT_TEMPLATES)
    for z in zones:
        parts.append(tk.momentary(f"select_{z}", template.format(z=ZONES[z]), [
            {"action": "press", "effects": {"set": {"selected": z}}}], kind="key", layout=tk.lay("top", x, 0.86, 0.07, 0.1)))
        x += 0.09
    jump_to_nine = rng.random() < 0.3
    plus, minus, boost_edges = [], [], []
    for z in zones:
        var = f"level_{z}"
        pan_needed = {pan_of[z]: f"zone_{z}"}
        msg = "no pan detected on the zone; put a pan on it first"
        for k in range(9):
            plus.append({"action": "press", "when": {"selected": z, var: str(k)}, "requires": pan_needed, "message": msg,
                         "effects": {"set": {var: str(k + 1)}}})
            minus.append({"action": "press", "when": {"selected": z, var: str(k + 1)}, "effects": {"set": {var: str(k)}}})
        if jump_to_nine:
            minus.append({"action": "press", "when": {"selected": z, var: "0"}, "requires": pan_needed, "message": msg,
                          "effects": {"set": {var: "9"}}})
        if boost:
            minus.append({"action": "press", "when": {"selected": z, var: "P"}, "effects": {"set": {var: "9"}}})
            boost_edges.append({"action": "press", "when": {"selected": z, var: [str(k) for k in range(1, 10)]},
                                "requires": pan_needed, "message": msg, "effects": {"set": {var: "P"}}})
            boost_edges.append({"action": "press", "when": {"selected": z, var: "P"}, "effects": {"set": {var: "9"}}})
    plus_name, minus_name = rng.choice(PLUS_MINUS_NAMES)
    parts.append(tk.momentary("minus", minus_name, minus, kind="key", max_presses=9,
                              layout=tk.lay("top", x, 0.86, 0.07, 0.1)))
    parts.append(tk.momentary("plus", plus_name, plus, kind="key", max_presses=9,
                              layout=tk.lay("top", x + 0.09, 0.86, 0.07, 0.1)))
    x += 0.18
    if boost:
        parts.append(tk.momentary("boost_key", tk.pick_name(rng, BOOST_NAMES), boost_edges, kind="key",
                                  layout=tk.lay("top", x, 0.86, 0.07, 0.1)))
        x += 0.09
    keys = [p["id"] for p in parts if p["id"] != "main"]
    variables = [tk.enum_var("selected", "selected zone", ["none", *zones], "none"), *level_vars,
                 tk.enum_var("child_lock", "childproof lock", ["off", "on"])]
    logic: dict[str, Any] = {"rules": _pan_rules(zones, pan_of, "level_{z}", "0")}
    return _touch_panel(rng, parts, variables, logic, keys, [f"level_{z}" for z in zones] if with_timer else None, x)


def _touch_panel(rng: random.Random, parts: list[dict[str, Any]], variables: list[dict[str, Any]],
                 logic: dict[str, Any], keys: list[str], timed: list[str] | None, timer_x: float) -> dict[str, Any]:
    """The parts every touch hob shares: the optional switch-off timer, the lock key and the key interlocks."""
    if timed is not None:
        parts.append(_timer(rng, timer_x))
        keys.append("timer")
        rules, program = _timer_logic(timed)
        logic["rules"] += rules
        logic["program"] = program
        variables.append(tk.status_var())
    parts.append(_lock_key(rng, 0.88))
    logic["interlocks"] = [
        tk.interlock("main_off_blocks_keys", {"main": "off"}, "the hob is off; touch the main switch first", parts=keys),
        tk.interlock("childproof_lock", {"child_lock": "on"},
                     "the childproof lock is on; hold the lock key to release it", all_except=["lock_key"]),
    ]
    return {"parts": parts, "variables": variables, "logic": logic}


def _zone_sliders(rng: random.Random, zones: list[str], pan_of: dict[str, str], boost: bool) -> dict[str, Any]:
    with_timer = rng.random() < 0.4 and len(zones) == 2
    reset: dict[str, Any] = {f"slider_{z}": "lv0" for z in zones}
    if with_timer:
        reset.update({"timer": "off", "status": "idle"})
    main = _main_switch(rng, reset)
    parts: list[dict[str, Any]] = [main]
    options = _levels(boost, rng.choice(["P", "boost"]))
    width = 0.7 / len(zones) - 0.03
    template = rng.choice(SLIDER_TEMPLATES)
    for k, z in enumerate(zones):
        slider = tk.slider(f"slider_{z}", template.format(z=ZONES[z]), options,
                           layout=tk.lay("top", 0.15 + k * (width + 0.03), 0.76, width, 0.07))
        for edge in slider["states"]["edges"]:
            if edge["to"] != "lv0":
                edge["requires"] = {pan_of[z]: f"zone_{z}"}
                edge["message"] = "no pan detected on the zone; put a pan on it first"
        parts.append(slider)
    keys = [p["id"] for p in parts if p["id"] != "main"]
    variables: list[dict[str, Any]] = [tk.enum_var("child_lock", "childproof lock", ["off", "on"])]
    logic: dict[str, Any] = {"rules": _pan_rules(zones, pan_of, "slider_{z}", "lv0")}
    return _touch_panel(rng, parts, variables, logic, keys, [f"slider_{z}" for z in zones] if with_timer else None, 0.5)


def _knobs(rng: random.Random, zones: list[str], pan_of: dict[str, str], boost: bool) -> dict[str, Any]:
    options = _levels(boost, rng.choice(["P", "boost"]))
    step = rng.choice([24, 27, 30])
    parts, variables, rules = [], [], []
    width = min(0.14, 0.8 / len(zones) - 0.04)
    template = rng.choice(KNOB_TEMPLATES)
    for k, z in enumerate(zones):
        knob = tk.dial(f"knob_{z}", template.format(z=ZONES[z]), options, step_angle=step, wrap=False,
                       layout=tk.lay("top", 0.08 + k * (width + 0.05), 0.84, width, 0.13))
        parts.append(knob)
        disp = f"display_{z}"
        variables.append(tk.enum_var(disp, f"{ZONES[z]} zone display", ["off", "heating", "no_pan"], "off"))
        knob_id = f"knob_{z}"
        rules += [
            tk.rule(f"{z}_zone_off", {knob_id: "lv0", disp: {"not": "off"}}, {disp: "off"}),
            tk.rule(f"{z}_zone_heats", {knob_id: {"not": "lv0"}, pan_of[z]: f"zone_{z}", disp: {"not": "heating"}},
                    {disp: "heating"}),
            tk.rule(f"{z}_zone_no_pan", {knob_id: {"not": "lv0"}, pan_of[z]: {"not": f"zone_{z}"}, disp: {"not": "no_pan"}},
                    {disp: "no_pan"}),
        ]
    return {"parts": parts, "variables": variables, "logic": {"rules": rules}}
