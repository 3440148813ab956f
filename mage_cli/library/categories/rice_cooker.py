"""Electric rice cookers, modelled on real rice cooker manuals.

Three styles:

- ``one_switch``: conventional cookers (Panasonic SR-Y, Tatung, Aroma basic, Tefal classic class):
  one cook lever pushed down to cook that clicks back up to Warm when the rice is done; the
  lever only stays down with the inner pot seated on the heating plate.
- ``micom``: microcomputer cookers (Zojirushi NS, Tiger JBV, Cuckoo basic class): a hinged lid
  opened with the lid release button, a Menu key cycling the cooking menus, Cook/Start,
  Keep Warm/Cancel and a delay Timer key (preset start, refused once cooking started).
- ``menu_dial``: multi-menu cookers with a rotary selector (Philips/Midea/Russell Hobbs class):
  menu dial, Start and Keep Warm/Cancel keys and a lid that must be closed to start.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "rice_cooker"
BENCHMARK = True
DISPLAY_NAME = "rice cooker"

# What the manual says about a rice cooker beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="cooking",
    safety=(
        "Steam escapes from the steam vent during cooking. Do not put your hands or face over the vent.",
        "Always use the inner pot; never put rice or water directly into the housing.",
        "Do not fill the inner pot above the highest water mark.",
        "Do not open the lid during cooking; hot steam and water may escape.",
        "Make sure the outside of the inner pot and the heating plate are dry and clean before cooking.",
    ),
    placement=("Place the rice cooker away from walls and cupboards so that the steam can escape freely.",),
    first_use=("Wash the inner pot, the steam basket and the spatula in warm soapy water.",),
    cleaning=(
        "Remove the inner pot and wash it with a soft sponge; do not use metal utensils on the non-stick "
        "coating.",
        "Remove and clean the steam vent cap and the inner lid after each use.",
        "Wipe the heating plate with a damp cloth; remove any grains of rice.",
    ),
    maintenance=("Replace the inner pot if the non-stick coating is scratched or peeling.",),
    trouble=(
        ("The rice is too hard", "Too little water was added",
         "Add water according to the marks in the inner pot"),
        ("The rice is burnt at the bottom", "The heating plate is dirty or the pot is not seated properly",
         "Clean the heating plate and turn the pot slightly to seat it"),
    ),
    tips=(
        "Rinse the rice until the water runs clear before cooking.",
        "Use the measuring cup supplied with the appliance and the water marks in the inner pot.",
    ),
)

LID_NAMES = ["lid", "outer lid", "cooker lid"]
GLASS_LID_NAMES = ["glass lid", "lid", "vented lid"]
LEVER_NAMES = ["cook switch", "cook lever", "cook/warm switch"]
RELEASE_NAMES = ["lid release button", "open button", "lid open button"]
MENU_NAMES = ["menu button", "menu key", "menu select button"]
COOK_NAMES = ["cook button", "start button", "start/cook key"]
WARM_NAMES = ["keep warm/cancel button", "warm/off button", "cancel/keep warm key"]
TIMER_NAMES = ["timer button", "delay timer key", "preset button"]
DIAL_NAMES = ["menu dial", "function selector", "programme dial"]
DISPLAY_NAMES = ["LCD display", "display", "LCD panel", "digital display"]
STATUS_TEXT = {"running": "COOK", "scheduled": "TIMER", "keep_warm": "WARM", "finished": "DONE"}
MENUS = [("white", "white rice", 50), ("mixed", "mixed rice", 55), ("brown", "brown rice", 100),
         ("porridge", "porridge", 90), ("quick", "quick cook", 35), ("sushi", "sushi rice", 50),
         ("steam", "steam", 30), ("gaba", "GABA brown", 120), ("jasmine", "jasmine rice", 45),
         ("cake", "cake", 60)]
COLOURS = ["#f5f5f5", "#c9c9c9", "#2a2a2a", "#d6c7a1", "#a33b2f", "#e9e4da"]


def build(rng: random.Random) -> dict[str, Any]:
    """One rice cooker: style, menus, names and looks drawn from `rng`."""
    style = rng.choice(["one_switch", "micom", "menu_dial"])
    body = {"one_switch": _one_switch, "micom": _micom, "menu_dial": _menu_dial}[style](rng)
    lid_part = body["parts"][0]
    open_value = "up" if lid_part["states"]["nodes"][1]["id"] == "up" else "open"
    pot_name = rng.choice(["inner pot", "inner cooking pan", "inner bowl"])
    body["objects"] = [{"id": "inner_pot", "name": pot_name, "initial": "cooker", "locations": ["counter", "cooker"]}]
    body["locations"] = [
        {"id": "counter", "name": "counter"},
        {"id": "cooker", "name": rng.choice(["heating plate", "cooker body", "inner housing"]),
         "access": {lid_part["id"]: open_value}, "inside": True},
    ]
    cups = rng.choice([3, 5, 5.5, 8, 10])
    litres = {3: 0.54, 5: 1.0, 5.5: 1.0, 8: 1.5, 10: 1.8}[cups]
    watts = {3: 350, 5: 500, 5.5: 610, 8: 700, 10: 860}[cups]
    body["appearance"] = {"shape": rng.choice(["rounded_box", "cylinder"]),
                          "size": [round(0.22 + litres * 0.05, 3), round(0.27 + litres * 0.05, 3),
                                   round(0.2 + litres * 0.04, 3)],
                          "color": rng.choice(COLOURS), "panel": "front"}
    body["specs"] = {"Rated power": f"{watts} W", "Rated voltage": rng.choice(["220-240 V ~ 50 Hz", "120 V ~ 60 Hz"]),
                     "Capacity": f"{cups:g} cups uncooked rice / {litres} L",
                     "Keep warm power": f"{rng.choice([30, 40, 50])} W", "Cord": "detachable" if rng.random() < 0.5 else "retractable"}
    body["style"] = style
    return body


def _pot_in(value: str = "cooker") -> dict[str, Any]:
    return {"inner_pot": value}


def _one_switch(rng: random.Random) -> dict[str, Any]:
    if rng.random() < 0.5:
        lid = tk.lid_lift("lid", tk.pick_name(rng, GLASS_LID_NAMES), labels=("on", "lifted off"),
                          layout={"face": "top", "x": 0.1, "y": 0.1, "w": 0.8, "h": 0.8})
    else:
        lid = tk.door("lid", tk.pick_name(rng, LID_NAMES), kind="lid",
                      layout={"face": "top", "x": 0.1, "y": 0.1, "w": 0.8, "h": 0.8})
    lever = tk.binary("cook_switch", tk.pick_name(rng, LEVER_NAMES), "lever", states=("warm", "cook"),
                      actions=("push", "lift"), labels=("warm", "cook"),
                      layout={"face": "front", "x": 0.42, "y": 0.55, "w": 0.16, "h": 0.14})
    push, lift = lever["states"]["edges"]
    push["requires"] = _pot_in()
    push["message"] = "the switch only stays down with the inner pot seated on the heating plate"
    lift["effects"] = {"set": {"status": "idle"}}
    minutes = rng.choice(["20min", "25min", "30min", "35min"])
    return {
        "parts": [lid, lever],
        "variables": [tk.status_var()],
        "logic": {
            "rules": [
                tk.rule("switch_down_starts_cooking", {"cook_switch": "cook", "status": ["idle", "finished"]},
                        {"status": "running"}),
                tk.rule("pot_removed_releases_switch", {"cook_switch": "cook", "inner_pot": {"not": "cooker"}},
                        {"cook_switch": "warm", "status": "idle"}),
            ],
            "program": {"status": "status", "duration": {"value": minutes},
                        "on_finish": {"set": {"cook_switch": "warm", "status": "finished"}}},
        },
    }


def _menu_options(rng: random.Random) -> list[tuple[str, str, int]]:
    chosen = sorted(rng.sample(range(1, len(MENUS)), rng.randint(3, 6)))
    return [MENUS[0]] + [MENUS[k] for k in chosen]


def _warm_cancel(rng: random.Random, layout: dict, extra_idle: list[str]) -> dict[str, Any]:
    busy = ["running", "finished", "keep_warm"] + extra_idle
    return tk.momentary("warm_cancel", tk.pick_name(rng, WARM_NAMES), [
        {"action": "press", "when": {"status": busy}, "effects": {"set": {"status": "idle"}}},
        {"action": "press", "when": {"status": "idle"}, "effects": {"set": {"status": "keep_warm"}}},
    ], max_presses=2, layout=layout)


def _status() -> dict[str, Any]:
    status = tk.enum_var("status", "status", ["idle", "running", "finished", "keep_warm"], "idle")
    status["display"] = {k: v for k, v in STATUS_TEXT.items() if k in status["values"]}
    return status


def _micom(rng: random.Random) -> dict[str, Any]:
    lid = tk.door("lid", tk.pick_name(rng, LID_NAMES), kind="lid",
                  layout={"face": "top", "x": 0.08, "y": 0.05, "w": 0.84, "h": 0.62})
    # The latched lid is only opened with the release button: closing it is the lid's one edge.
    lid["states"]["edges"] = [lid["states"]["edges"][1]]
    lid["states"]["edges"][0]["irreversible"] = True
    release = tk.momentary("lid_release", tk.pick_name(rng, RELEASE_NAMES), [
        {"action": "press", "when": {"lid": "closed"}, "effects": {"set": {"lid": "open"}}},
    ], layout={"face": "front", "x": 0.4, "y": 0.08, "w": 0.2, "h": 0.08})
    menus = _menu_options(rng)
    menu = tk.cyclic_button("menu", tk.pick_name(rng, MENU_NAMES), [(i, label) for i, label, _ in menus],
                            requires={"status": ["idle", "finished", "keep_warm"]},
                            layout={"face": "front", "x": 0.12, "y": 0.6, "w": 0.16, "h": 0.08})
    menu["states"]["unit"] = "min"
    menu["states"]["quantity"] = "cooking time"
    for node, (_, _, minutes) in zip(menu["states"]["nodes"], menus):
        node["value"] = minutes
    delays = rng.choice([[0, 4, 6, 8, 10, 12], [0, 6, 8, 10, 13], [0, 2, 4, 6, 8]])
    timer = tk.cyclic_button("delay", tk.pick_name(rng, TIMER_NAMES),
                             [("off", "no delay")] + [(f"h{h}", f"ready in {h}h") for h in delays[1:]],
                             requires={"status": ["idle", "finished", "keep_warm"]},
                             layout={"face": "front", "x": 0.32, "y": 0.6, "w": 0.16, "h": 0.08})
    ready = {"lid": "closed", **_pot_in()}
    cook = tk.momentary("cook", tk.pick_name(rng, COOK_NAMES), [
        {"action": "press", "when": {"status": ["idle", "finished", "keep_warm"], "delay": "off"}, "requires": ready,
         "message": "seat the inner pot and close the lid first", "effects": {"set": {"status": "running"}}},
        {"action": "press", "when": {"status": ["idle", "finished", "keep_warm"]}, "requires": ready,
         "message": "seat the inner pot and close the lid first", "effects": {"set": {"status": "scheduled"}}},
    ], layout={"face": "front", "x": 0.56, "y": 0.6, "w": 0.16, "h": 0.08})
    warm = _warm_cancel(rng, {"face": "front", "x": 0.76, "y": 0.6, "w": 0.16, "h": 0.08}, ["scheduled"])
    status = _status()
    status["values"].insert(1, "scheduled")
    status["display"]["scheduled"] = STATUS_TEXT["scheduled"]
    for node in timer["states"]["nodes"]:  # the preset shows as the hours until the rice is ready
        node["display"] = "" if node["id"] == "off" else f"+{node['id'][1:]}H"
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["menu", "delay", "status"],
                         layout={"face": "front", "x": 0.3, "y": 0.3, "w": 0.4, "h": 0.18})
    return {
        "parts": [lid, release, display, menu, timer, cook, warm],
        "variables": [status],
        "logic": {
            "rules": [tk.rule("pot_removed_stops", {"inner_pot": {"not": "cooker"},
                                                    "status": ["running", "scheduled", "keep_warm", "finished"]},
                              {"status": "idle"})],
            "program": {"status": "status", "duration": {"part": "menu"}, "on_finish": {"set": {"status": "finished"}}},
        },
    }


def _menu_dial(rng: random.Random) -> dict[str, Any]:
    lid = tk.door("lid", tk.pick_name(rng, LID_NAMES), kind="lid",
                  layout={"face": "top", "x": 0.08, "y": 0.05, "w": 0.84, "h": 0.7})
    menus = _menu_options(rng)
    dial = tk.dial("menu", tk.pick_name(rng, DIAL_NAMES), [(i, label) for i, label, _ in menus],
                   step_angle=rng.choice([30, 36, 45]), wrap=rng.random() < 0.5, values=[m for _, _, m in menus],
                   unit="min", requires={"status": ["idle", "finished", "keep_warm"]},
                   layout={"face": "front", "x": 0.4, "y": 0.5, "w": 0.2, "h": 0.2})
    start = tk.momentary("start", tk.pick_name(rng, COOK_NAMES), [
        {"action": "press", "when": {"status": ["idle", "finished", "keep_warm"]},
         "requires": {"lid": "closed", **_pot_in()}, "message": "seat the inner pot and close the lid first",
         "effects": {"set": {"status": "running"}}},
    ], layout={"face": "front", "x": 0.66, "y": 0.56, "w": 0.16, "h": 0.08})
    warm = _warm_cancel(rng, {"face": "front", "x": 0.18, "y": 0.56, "w": 0.16, "h": 0.08}, [])
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["menu", "status"],
                         layout={"face": "front", "x": 0.32, "y": 0.26, "w": 0.36, "h": 0.16})
    return {
        "parts": [lid, display, dial, start, warm],
        "variables": [_status()],
        "logic": {
            "rules": [
                tk.rule("pot_removed_stops", {"inner_pot": {"not": "cooker"},
                                              "status": ["running", "keep_warm", "finished"]}, {"status": "idle"}),
            ],
            "program": {"status": "status", "duration": {"part": "menu"}, "on_finish": {"set": {"status": "finished"}}},
        },
    }
