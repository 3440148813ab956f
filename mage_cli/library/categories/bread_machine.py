"""Bread machines: an LCD panel with menu, crust, loaf-size and timer keys, a programme dial with a
crust slide switch, and a compact two-key model.

Modelled on common bread maker manuals (Panasonic SD, Kenwood BM and Morphy Richards style): the
bread pan is fitted into the baking chamber under the lid, a Menu key cycles the programmes (Basic,
French, Wholewheat, Quick, Sweet, Gluten free, Dough, Jam, Bake), Crust cycles light/medium/dark
(not offered for dough and jam), Loaf Size cycles the weights, the timer keys delay the end of the
programme in steps, Start begins and Start/Stop held for a few seconds cancels or ends keep-warm.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "bread_machine"
BENCHMARK = True
DISPLAY_NAME = "bread machine"

# What the manual says about a bread machine beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="the baking programme",
    safety=(
        "The bread pan, the kneading paddle and the bread are very hot at the end of the programme. Use "
        "oven gloves.",
        "Do not open the lid during the baking phase.",
        "Do not put ingredients directly into the baking chamber; always use the bread pan.",
        "Never remove the bread pan while the programme is running.",
        "Keep at least 10 cm of space around the appliance during operation.",
    ),
    placement=("Do not place the bread machine on a hot surface or near a heat source.",),
    first_use=("Run the bake programme empty for 10 minutes with the lid open to remove residues.",),
    cleaning=(
        "Remove the bread pan and the kneading paddle and wash them in warm soapy water.",
        "If the paddle sticks, fill the pan with warm water for 30 minutes to loosen it.",
        "Wipe the baking chamber with a damp cloth once it has cooled down.",
    ),
    maintenance=("Do not use metal utensils that may damage the non-stick coating of the pan.",),
    trouble=(
        ("The bread has not risen", "Too little yeast or the yeast touched salt or liquid",
         "Measure the yeast carefully and put it in the hollow of the flour"),
        ("The bread collapsed", "Too much liquid or yeast", "Reduce the liquid and the yeast slightly"),
    ),
    tips=("Add the ingredients in the order given in the recipe: liquids first, yeast last.",),
)

LID_NAMES = ["lid", "top lid", "viewing window lid"]
MENU_NAMES = ["menu button", "select button", "program key"]
DIAL_NAMES = ["programme dial", "menu dial", "program selector"]
CRUST_NAMES = ["crust button", "crust colour button", "color key"]
CRUST_SLIDER_NAMES = ["crust switch", "crust colour selector"]
SIZE_NAMES = ["loaf size button", "size button", "weight key"]
UP_NAMES = ["timer up button", "time + button", "timer up key"]
DOWN_NAMES = ["timer down button", "time - button", "timer down key"]
START_NAMES = ["start/stop button", "start/stop key", "start/cancel button"]
PAN_NAMES = ["bread pan", "baking pan", "bread tin"]
CHAMBER_NAMES = ["baking chamber", "pan holder", "oven chamber"]
COUNTER_NAMES = ["counter", "worktop", "kitchen counter"]
DISPLAY_NAMES = ["LCD display", "display", "display window", "LCD panel"]

# (id, label synonyms, minutes for the medium loaf, crust selectable)
PROGRAMS = [
    ("basic", ["Basic", "White", "Normal"], 180, True),
    ("french", ["French"], 230, True),
    ("wholewheat", ["Wholewheat", "Whole Wheat", "Wholemeal"], 220, True),
    ("quick", ["Quick", "Rapid", "Rapid Bake"], 115, True),
    ("sweet", ["Sweet", "Brioche"], 175, True),
    ("gluten_free", ["Gluten Free", "Gluten-free"], 160, True),
    ("cake", ["Cake"], 90, True),
    ("dough", ["Dough", "Pizza Dough"], 90, False),
    ("jam", ["Jam"], 80, False),
    ("bake", ["Bake", "Bake Only"], 60, True),
]
IDLE_ONLY = "settings cannot be changed while a programme runs; hold Start/Stop to cancel it first"
CRUSTS = [("light", "light"), ("medium", "medium"), ("dark", "dark")]




def _menu(rng: random.Random, low: int, high: int) -> tuple[list[tuple[str, str]], list[float], list[str]]:
    count = rng.randint(low, high)
    keep = [0] + sorted(rng.sample(range(1, len(PROGRAMS)), count - 1))
    options = [(PROGRAMS[k][0], rng.choice(PROGRAMS[k][1])) for k in keep]
    minutes = [float(PROGRAMS[k][2]) for k in keep]
    no_crust = [PROGRAMS[k][0] for k in keep if not PROGRAMS[k][3]]
    return options, minutes, no_crust


def _with_values(part: dict[str, Any], minutes: list[float]) -> dict[str, Any]:
    part["states"]["unit"] = "min"
    for node, value in zip(part["states"]["nodes"], minutes):
        node["value"] = value
    return part


def _crust_guard(part: dict[str, Any], no_crust: list[str], options: list[tuple[str, str]], program: str) -> None:
    """Crust colour is not offered for programmes that do not bake (dough, jam)."""
    if not no_crust:
        return
    names = " or ".join(label for pid, label in options if pid in no_crust)
    for edge in part["states"]["edges"]:
        edge["requires"] = {**edge.get("requires", {}), program: {"not": no_crust}}
        edge["message"] = f"the crust colour is set before the start and is not offered for {names}"


def _start_stop(rng: random.Random) -> dict[str, Any]:
    seconds = rng.choice(["1s", "2s", "3s"])
    return tk.momentary("start_stop", tk.pick_name(rng, START_NAMES), [
        {"action": "press", "when": {"status": "idle"}, "requires": {"bread_pan": "chamber"},
         "message": "fit the bread pan into the baking chamber first", "effects": {"set": {"status": "running"}}},
        {"action": "hold", "duration": seconds, "when": {"status": ["running", "finished"]},
         "effects": {"set": {"status": "idle"}}},
    ])


def _row(parts: list[dict[str, Any]], x0: float, x1: float, y: float) -> None:
    count = len(parts)
    for k, part in enumerate(parts):
        cx = x0 + (x1 - x0) * (k + 0.5) / count
        w = 0.16 if part["kind"] == "dial" else 0.1
        part["layout"] = tk.lay("top", cx - w / 2, y, w, 0.14 if part["kind"] == "dial" else 0.07)


def build(rng: random.Random) -> dict[str, Any]:
    """One bread machine: panel style, programmes, loaf sizes and timer range drawn from `rng`."""
    style = rng.choice(["lcd_keys", "dial_slider", "compact"])
    lid = tk.door("lid", tk.pick_name(rng, LID_NAMES), kind="lid", layout=tk.lay("top", 0.06, 0.04, 0.88, 0.6))
    body = {"lcd_keys": _lcd, "dial_slider": _dial, "compact": _compact}[style](rng)
    body["parts"].insert(0, lid)
    body["objects"] = [{"id": "bread_pan", "name": tk.pick_name(rng, PAN_NAMES), "initial": "counter",
                        "locations": ["counter", "chamber"]}]
    body["locations"] = [{"id": "counter", "name": tk.pick_name(rng, COUNTER_NAMES)},
                         {"id": "chamber", "name": tk.pick_name(rng, CHAMBER_NAMES),
                          "access": {"lid": "open", "status": ["idle", "finished"]}, "inside": True}]
    ids = {p["id"] for p in body["parts"]} | {v["id"] for v in body["variables"]}
    shows = [c for c in ("menu", "crust", "loaf_size", "delay", "status") if c in ids]
    # the LCD sits between the lid and the key row; appended so that parts[1] stays the menu
    body["parts"].append(tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), shows,
                                    layout=tk.lay("top", 0.3, 0.655, 0.4, 0.09)))
    loaf = body.pop("_max_loaf")
    body["appearance"] = {"shape": "box", "size": [round(rng.uniform(0.24, 0.3), 3), round(rng.uniform(0.34, 0.4), 3),
                                                   round(rng.uniform(0.29, 0.34), 3)],
                          "color": rng.choice(["#ffffff", "#b5b5b5", "#2a2a2a", "#d8d2c4"]), "panel": "top"}
    body["specs"] = {"Rated power": f"{rng.choice([550, 600, 650, 700, 850])} W",
                     "Rated voltage": rng.choice(["220-240 V ~ 50 Hz", "230 V ~ 50 Hz"]),
                     "Maximum loaf weight": loaf, "Keep warm": f"{rng.choice([60, 60, 80])} min after baking",
                     "Number of programmes": str(len(body["parts"][1]["states"]["nodes"]))}
    body["style"] = style
    return body


def _program_logic() -> dict[str, Any]:
    return {"status": "status", "duration": {"part": "menu"}, "on_finish": {"set": {"status": "finished"}}}


def _lcd(rng: random.Random) -> dict[str, Any]:
    """LCD panel: menu, crust, loaf size, timer up/down and start/stop keys."""
    idle = {"status": "idle"}
    options, minutes, no_crust = _menu(rng, 7, 10)
    menu = _with_values(tk.cyclic_button("menu", tk.pick_name(rng, MENU_NAMES), options, requires=idle), minutes)
    sizes = rng.choice([[("s500", "500 g"), ("s750", "750 g"), ("s1000", "1000 g")],
                        [("lb1_5", "1.5 lb"), ("lb2", "2.0 lb")],
                        [("lb1", "1.0 lb"), ("lb1_5", "1.5 lb"), ("lb2", "2.0 lb")]])
    crust = tk.cyclic_button("crust", tk.pick_name(rng, CRUST_NAMES), CRUSTS, initial="medium", requires=idle)
    _crust_guard(crust, no_crust, options, "menu")
    size = tk.cyclic_button("loaf_size", tk.pick_name(rng, SIZE_NAMES), sizes, initial=sizes[-1][0], requires=idle)
    # The delay timer (HAG v2): a duration the -/+ keys move in 10 or 30 minute steps up to 12 or 13 hours.
    step, top = rng.choice([("10min", "13h"), ("10min", "12h"), ("30min", "13h")])
    up = tk.stepper("timer_up", tk.pick_name(rng, UP_NAMES), "delay", 1, requires=idle, max_presses=3)
    down = tk.stepper("timer_down", tk.pick_name(rng, DOWN_NAMES), "delay", -1, requires=idle, max_presses=3)
    start = _start_stop(rng)
    panel = [menu, crust, size, down, up, start]
    for part in panel:
        tk.explain(part, IDLE_ONLY)
    _row(panel, 0.06, 0.94, 0.78)
    return {
        "parts": panel, "_max_loaf": sizes[-1][1],
        "variables": [tk.status_var(), tk.numeric_var("delay", "timer delay", "duration", "0s", top, step=step,
                                                      fmt="hmm")],
        "logic": {"program": {**_program_logic(),
                              "on_finish": {"set": {"status": "finished", "delay": "0s"}}}},
    }


def _dial(rng: random.Random) -> dict[str, Any]:
    """Programme dial, crust slide switch (or key) and start/stop; some with a loaf size key."""
    idle = {"status": "idle"}
    options, minutes, no_crust = _menu(rng, 5, 8)
    dial = _with_values(tk.dial("menu", tk.pick_name(rng, DIAL_NAMES), options, step_angle=rng.choice([24, 30, 36]),
                                wrap=rng.random() < 0.5, requires=idle), minutes)
    if rng.random() < 0.5:
        crust = tk.slider("crust", tk.pick_name(rng, CRUST_SLIDER_NAMES), CRUSTS, requires=idle)
        crust["states"]["initial"] = "medium"
    else:
        crust = tk.cyclic_button("crust", tk.pick_name(rng, CRUST_NAMES), CRUSTS, initial="medium", requires=idle)
    _crust_guard(crust, no_crust, options, "menu")
    panel = [dial, crust]
    max_loaf = "1000 g"
    if rng.random() < 0.5:
        sizes = [("small", "small loaf"), ("large", "large loaf")]
        panel.append(tk.cyclic_button("loaf_size", tk.pick_name(rng, SIZE_NAMES), sizes, initial="large", requires=idle))
        max_loaf = rng.choice(["900 g", "1000 g"])
    panel.append(_start_stop(rng))
    for part in panel:
        tk.explain(part, IDLE_ONLY)
    _row(panel, 0.08, 0.92, 0.76)
    return {"parts": panel, "_max_loaf": max_loaf, "variables": [tk.status_var()], "logic": {"program": _program_logic()}}


def _compact(rng: random.Random) -> dict[str, Any]:
    """Compact model: menu key, crust key and start/stop only."""
    idle = {"status": "idle"}
    options, minutes, no_crust = _menu(rng, 5, 7)
    menu = _with_values(tk.cyclic_button("menu", tk.pick_name(rng, MENU_NAMES), options, requires=idle), minutes)
    crust = tk.cyclic_button("crust", tk.pick_name(rng, CRUST_NAMES), CRUSTS, initial="medium", requires=idle)
    _crust_guard(crust, no_crust, options, "menu")
    panel = [menu, crust, _start_stop(rng)]
    for part in panel:
        tk.explain(part, IDLE_ONLY)
    _row(panel, 0.2, 0.8, 0.78)
    return {"parts": panel, "_max_loaf": rng.choice(["500 g", "750 g"]), "variables": [tk.status_var()],
            "logic": {"program": _program_logic()}}
