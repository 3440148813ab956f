"""Dishwashers: a freestanding model with a programme button, one with a programme dial, and a
fully integrated model whose controls sit on the top edge of the door.

Modelled on real manuals, chiefly the Zanussi ZDLN5521 (on/off button, programme selection,
Extra Power option that cannot be changed while a programme runs, a 3 h delay start, cancelling by
holding a key for about 3 s, opening the door stops the programme and closing it continues from
the point of interruption) and common integrated dishwashers (panel only reachable with the door
open: select, press Start, then close the door to begin). The lower basket slides out on rails
and must be pushed back in before the door closes.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "dishwasher"
BENCHMARK = False
DISPLAY_NAME = "dishwasher"

# What the manual says about a dishwasher beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="the wash programme",
    fixed=True,
    safety=(
        "Knives and other sharp utensils must be loaded with their points down or placed horizontally.",
        "Do not open the door while the programme is running; hot steam may escape.",
        "Keep detergents and rinse aid out of reach of children.",
        "Do not sit or stand on the open door or on the racks.",
        "Wash only items that are marked dishwasher-safe.",
    ),
    placement=(
        "Connect the inlet hose to a cold water tap and the drain hose to the sink trap or a standpipe.",
        "Level the dishwasher using the adjustable feet.",
    ),
    first_use=(
        "Fill the salt container with dishwasher salt and water before the first programme.",
        "Fill the rinse aid dispenser.",
    ),
    cleaning=(
        "Clean the filters at the bottom of the tub regularly under running water.",
        "Wipe the door seal and the edge of the door with a damp cloth.",
        "Check that the spray arm nozzles are not blocked.",
    ),
    maintenance=("Refill salt and rinse aid when the indicator lights come on.",),
    trouble=(
        ("The dishes are not clean", "The racks are overloaded or the filters are blocked",
         "Load the racks less densely and clean the filters"),
        ("White film on glasses", "Not enough rinse aid or salt", "Refill rinse aid and salt"),
    ),
    tips=("Scrape off food remains before loading; rinsing is not necessary.",),
)

DOOR_NAMES = ["door", "dishwasher door", "front door"]
BASKET_NAMES = ["lower basket", "lower rack", "bottom basket"]
POWER_NAMES = ["on/off button", "power button", "on/off/reset button"]
PROGRAM_BUTTON_NAMES = ["programme button", "program select button", "P button"]
DIAL_NAMES = ["programme dial", "program selector", "program knob"]
START_NAMES = ["start button", "start/reset button", "start/cancel button"]
DELAY_NAMES = ["delay start button", "delay button", "start delay key"]
DISHES = [("plates", ["dirty plates", "stack of plates", "dinner plates"]),
          ("pots", ["saucepan", "cooking pots", "frying pan"]),
          ("bowls", ["cereal bowls", "soup bowls"])]
GLASSES = ["glasses", "drinking glasses", "mugs", "cups"]
COUNTER_NAMES = ["counter", "worktop", "kitchen counter"]
SINK_NAMES = ["sink", "draining board"]

# (id, label synonyms, minutes)
PROGRAMS = [
    ("eco", ["ECO", "Eco 50°C"], 227),
    ("auto", ["AUTO", "Auto 45-65°C"], 150),
    ("intensive", ["Intensive 70°C", "Intensive", "Pots & Pans"], 160),
    ("normal", ["Normal 65°C", "Universal", "90 min"], 90),
    ("quick", ["Quick 30 min", "30 min", "Rapid"], 30),
    ("glass", ["Glass 45°C", "Delicate"], 95),
    ("prewash", ["Pre-rinse", "Prewash"], 14),
    ("hygiene", ["Hygiene", "Sanitise"], 110),
]
OPTIONS = [("extra_power", ["Extra Power button", "extra power key"], ("standard", "extra power")),
           ("half_load", ["half load button", "half load key"], ("full load", "half load")),
           ("extra_dry", ["extra dry button", "extra drying key"], ("normal drying", "extra dry"))]




def _row(parts: list[dict[str, Any]], face: str, x0: float, x1: float, y: float, h: float) -> None:
    count = len(parts)
    for k, part in enumerate(parts):
        cx = x0 + (x1 - x0) * (k + 0.5) / count
        w = min(0.12 if part["kind"] == "dial" else 0.08, (x1 - x0) / count * 0.85)
        part["layout"] = tk.lay(face, cx - w / 2, y, w, h * (1.4 if part["kind"] == "dial" else 1.0))


def _programs(rng: random.Random, low: int, high: int) -> tuple[list[tuple[str, str]], list[float]]:
    count = rng.randint(low, high)
    keep = sorted(rng.sample(range(len(PROGRAMS)), count))
    if 0 not in keep:
        keep = [0] + keep[1:]
    return [(PROGRAMS[k][0], rng.choice(PROGRAMS[k][1])) for k in keep], [float(PROGRAMS[k][2]) for k in keep]


def _options(rng: random.Random, not_running: dict[str, Any]) -> list[dict[str, Any]]:
    out = []
    for oid, names, labels in rng.sample(OPTIONS, rng.randint(1, 2)):
        part = tk.binary(oid, rng.choice(names), "button", states=(f"{oid}_off", f"{oid}_on"),
                         actions=("press", "press"), labels=labels, requires=not_running)
        for edge in part["states"]["edges"]:
            edge["message"] = "options cannot be changed while a programme runs"
        out.append(part)
    return out


def _delay(rng: random.Random, not_running: dict[str, Any]) -> dict[str, Any] | None:
    if rng.random() < 0.3:
        return None
    hours = rng.choice([[3], [3, 6, 9], [1, 2, 3, 4], [3, 6, 9, 12]])
    return tk.explain(tk.cyclic_button("delay", tk.pick_name(rng, DELAY_NAMES),
                                     [("no_delay", "no delay")] + [(f"d{h}h", f"delay {h}h") for h in hours],
                                     requires=not_running), "the delay can only be set before the programme starts")


def _start(rng: random.Random, press_effect: str, door_closed: bool) -> dict[str, Any]:
    """Start: press to begin (running, or waiting for the door to close); hold about 3 s to cancel."""
    press: dict[str, Any] = {"action": "press", "when": {"status": "idle"}, "effects": {"set": {"status": press_effect}}}
    if door_closed:
        press["requires"] = {"door": "closed"}
        press["message"] = "close the door first"
    return tk.momentary("start", tk.pick_name(rng, START_NAMES), [
        press,
        {"action": "hold", "duration": rng.choice(["3s", "4s"]), "when": {"status": ["running", "paused", "finished"]},
         "effects": {"set": {"status": "idle"}}},
    ])


def build(rng: random.Random) -> dict[str, Any]:
    """One dishwasher: build type, programmes, options and baskets drawn from `rng`."""
    style = rng.choice(["freestanding_button", "freestanding_dial", "integrated"])
    not_running = {"status": ["idle", "finished"]}
    integrated = style == "integrated"
    door_box = tk.lay("front", 0.02, 0.02, 0.96, 0.96) if integrated else tk.lay("front", 0.02, 0.12, 0.96, 0.86)
    door = tk.door("door", tk.pick_name(rng, DOOR_NAMES), layout=door_box)
    basket = tk.binary("lower_basket", tk.pick_name(rng, BASKET_NAMES), "drawer", states=("pushed_in", "pulled_out"),
                       actions=("pull", "push"), labels=("pushed in", "pulled out"), requires={"door": "open"},
                       layout={**tk.lay("front", 0.06, 0.5, 0.88, 0.42), "behind": "door"})
    for edge in basket["states"]["edges"]:
        edge["message"] = "open the door first"
    door["states"]["edges"][1]["requires"] = {"lower_basket": "pushed_in"}
    door["states"]["edges"][1]["message"] = "push the lower basket back in before closing the door"
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}})
    if style == "freestanding_dial":
        options, minutes = _programs(rng, 4, 6)
        program = tk.dial("program", tk.pick_name(rng, DIAL_NAMES), options, step_angle=rng.choice([30, 36, 45]),
                          wrap=rng.random() < 0.5, requires=not_running)
    else:
        options, minutes = _programs(rng, 3, 6)
        program = tk.cyclic_button("program", tk.pick_name(rng, PROGRAM_BUTTON_NAMES), options, requires=not_running)
    program["states"]["unit"] = "min"
    for node, value in zip(program["states"]["nodes"], minutes):
        node["value"] = value
    tk.explain(program, "the programme cannot be changed while it runs; hold Start to cancel it first")
    panel = [power, program, *_options(rng, not_running)]
    delay = _delay(rng, not_running)
    if delay:
        panel.append(delay)
    panel.append(_start(rng, "paused" if integrated else "running", door_closed=not integrated))
    if integrated:
        _row(panel, "top", 0.08, 0.92, 0.12, 0.22)
    else:
        _row(panel, "front", 0.04, 0.96, 0.02, 0.07)
    locks = [tk.interlock("power_off_blocks_keys", {"power": "off"}, "the dishwasher is off; press the on/off button first",
                          all_except=["power", "door", "lower_basket"])]
    if integrated:
        locks.insert(0, tk.interlock("panel_hidden_door_closed", {"door": "closed"},
                                     "the control panel is on the top edge of the door; open the door to reach it",
                                     all_except=["door", "lower_basket"]))
    rules = [tk.rule("door_open_interrupts", {"door": "open", "status": "running"}, {"status": "paused"}),
             tk.rule("door_closed_continues", {"door": "closed", "status": "paused"}, {"status": "running"})]
    dish_id, dish_names = rng.choice(DISHES)
    objects = [{"id": dish_id, "name": rng.choice(dish_names), "initial": "counter", "locations": ["counter", "lower_rack"]}]
    locations = [{"id": "counter", "name": tk.pick_name(rng, COUNTER_NAMES + SINK_NAMES)},
                 {"id": "lower_rack", "name": rng.choice(["lower rack space", "bottom rack space", "lower basket rails"]),
                  "access": {"door": "open", "lower_basket": "pulled_out"}, "inside": True}]
    if rng.random() < 0.5:
        objects.append({"id": "glasses", "name": rng.choice(GLASSES), "initial": "counter",
                        "locations": ["counter", "upper_basket"]})
        locations.append({"id": "upper_basket", "name": rng.choice(["upper basket", "top rack"]),
                          "access": {"door": "open"}, "inside": True})
    width = rng.choice([0.45, 0.6, 0.6])
    body: dict[str, Any] = {
        "parts": [door, basket, *panel],
        "variables": [tk.status_var(with_paused=True)],
        "logic": {"interlocks": locks, "rules": rules,
                  "program": {"status": "status", "duration": {"part": "program"},
                              "on_finish": {"set": {"status": "finished"}}}},
        "objects": objects, "locations": locations,
        "appearance": {"shape": "box", "size": [width, round(rng.uniform(0.55, 0.62), 3), round(rng.uniform(0.815, 0.85), 3)],
                       "color": rng.choice(["#ffffff", "#c0c2c4", "#2f2f2f"]) if not integrated else "#e6e6e6",
                       "panel": "top"},
        "specs": {"Place settings": str(rng.choice([9, 10]) if width < 0.5 else rng.choice([12, 13, 14, 15])),
                  "Rated voltage": rng.choice(["220-240 V ~ 50 Hz", "230 V ~ 50 Hz"]),
                  "Connected load": f"{rng.choice([1950, 2000, 2100, 2200])} W",
                  "Water supply pressure": "0.5-8 bar (0.05-0.8 MPa)",
                  "Energy efficiency class": rng.choice(["C", "D", "E"]),
                  "Installation": "fully integrated" if integrated else "freestanding"},
        "style": style,
    }
    return body
