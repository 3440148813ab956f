"""Slow cookers, modelled on real instruction booklets of three designs.

- ``manual_knob``: a heat selector knob Off / Low / High (and Auto or Keep Warm) with a
  power-on indicator light (Crock-Pot manual, Morphy Richards, Russell Hobbs style).
- ``cook_and_carry``: the same knob plus lid clips that lock the lid down for transport; the
  lid lifts only with the clips released (Crock-Pot Cook & Carry style).
- ``programmable``: an On/Off key, a temperature key cycling High / Low / Warm, a cook-time key
  (4..10 hours or 30-minute steps) and Start/Cancel; when the time is up the cooker shifts to
  Warm by itself (Crock-Pot programmable, Cuisinart, Hamilton Beach style).

Food goes into the stoneware crock with the lid lifted; the lid is not lowered over a hand.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "slow_cooker"
BENCHMARK = False
DISPLAY_NAME = "slow cooker"

# What the manual says about a slow cooker beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="cooking",
    safety=(
        "The pot, the lid and the base become hot during use. Use oven gloves when handling them.",
        "Never operate the slow cooker without the cooking pot in place.",
        "Do not place the hot cooking pot on a cold or wet surface; it could crack.",
        "Thaw frozen meat before cooking it in the slow cooker.",
        "Do not fill the pot above the MAX mark.",
    ),
    placement=("Leave enough space around the slow cooker so that the heat can dissipate.",),
    first_use=("Wash the ceramic pot and the glass lid in warm soapy water.",),
    cleaning=(
        "Let the pot cool down before washing it; sudden temperature changes can crack the ceramic.",
        "Wipe the inside of the base with a damp cloth; never pour water into the base.",
    ),
    maintenance=("Check the ceramic pot for cracks regularly and do not use it if it is damaged.",),
    trouble=(
        ("The food is not cooked at the end of the time", "The setting was too low or the lid was lifted",
         "Use the higher setting and avoid lifting the lid during cooking"),
    ),
    tips=(
        "Each time the lid is lifted, add about 15 minutes to the cooking time.",
        "Fill the pot at least halfway for the best results.",
    ),
)

LID_NAMES = ["lid", "glass lid", "tempered glass lid"]
KNOB_NAMES = ["heat selector knob", "temperature control knob", "control dial", "heat setting knob"]
CLIP_NAMES = ["lid clips", "lid latch", "locking lid clips"]
POWER_NAMES = ["on/off button", "power button", "on/off key"]
MODE_NAMES = ["temperature button", "select button", "heat setting button", "temp key"]
TIME_NAMES = ["cook time button", "timer button", "time key", "cooking time button"]
START_NAMES = ["start/cancel button", "start button", "start/stop key"]
FOODS = [("stew", "beef stew ingredients"), ("chicken", "whole chicken"), ("vegetables", "chopped vegetables"),
         ("chilli", "chilli ingredients"), ("pork", "pork shoulder")]
COLORS = ["#1f1f1f", "#c0c0c0", "#8b1e1e", "#e8e2d0", "#2c3e50"]
KNOB_OPTIONS = [
    [("off", "off"), ("low", "low"), ("high", "high"), ("warm", "warm")],
    [("off", "off"), ("low", "low"), ("high", "high"), ("auto", "auto")],
    [("off", "off"), ("warm", "keep warm"), ("low", "low"), ("high", "high")],
    [("off", "off"), ("low", "low"), ("high", "high")],
]



def build(rng: random.Random) -> dict[str, Any]:
    """One slow cooker: design, names, settings and food drawn from `rng`."""
    style = rng.choice(["manual_knob", "cook_and_carry", "programmable"])
    lid = tk.lid_lift("lid", tk.pick_name(rng, LID_NAMES), layout=tk.lay("top", 0.1, 0.1, 0.8, 0.8))
    body = {"manual_knob": _manual_knob, "cook_and_carry": _cook_and_carry, "programmable": _programmable}[style](rng)
    body["parts"].insert(0, lid)
    if style == "cook_and_carry":
        lid["states"]["edges"][0]["requires"] = {"lid_clips": "released"}
        lid["states"]["edges"][0]["message"] = "release the lid clips before lifting the lid"
    food_id, food_name = rng.choice(FOODS)
    body["objects"] = [{"id": food_id, "name": food_name, "initial": "counter", "locations": ["counter", "crock"]}]
    body["locations"] = [
        {"id": "counter", "name": rng.choice(["counter", "chopping board", "worktop"])},
        {"id": "crock", "name": rng.choice(["stoneware crock", "ceramic pot", "cooking pot"]), "access": {"lid": "up"},
         "inside": True},
    ]
    lower = lid["states"]["edges"][1]
    lower["requires"] = {food_id: {"not": "held:crock"}}
    lower["message"] = "take your hand out of the pot before lowering the lid"
    litres = rng.choice([1.5, 3.5, 4.7, 5.7, 6.5])
    body["appearance"] = {"shape": rng.choice(["oval", "round"]),
                          "size": [round(0.22 + litres * 0.03, 3), round(0.2 + litres * 0.02, 3), round(0.2 + litres * 0.012, 3)],
                          "color": rng.choice(COLORS), "panel": "front"}
    body["specs"] = {"Capacity": f"{litres} L", "Rated power": f"{int(120 + litres * 30)} W",
                     "Rated voltage": "220-240 V ~ 50 Hz",
                     "Cooking times": rng.choice(["Low 6-8 h, High 3-4 h", "Low 8-10 h, High 4-6 h", "Low 7-9 h, High 3-5 h"]),
                     "Crock": "removable stoneware, oven and dishwasher safe"}
    body["style"] = style
    return body


def _indicator() -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """The power-on light follows the knob (a derived variable)."""
    var = tk.enum_var("indicator", "power indicator light", ["off", "on"])
    rules = [tk.rule("indicator_on", {"heat_knob": {"not": "off"}, "indicator": "off"}, {"indicator": "on"}),
             tk.rule("indicator_off", {"heat_knob": "off", "indicator": "on"}, {"indicator": "off"})]
    return var, rules


def _knob(rng: random.Random) -> dict[str, Any]:
    options = rng.choice(KNOB_OPTIONS)
    return tk.dial("heat_knob", tk.pick_name(rng, KNOB_NAMES), options, step_angle=rng.choice([45, 60, 90]), wrap=False,
                   layout=tk.lay("front", 0.42, 0.6, 0.16, 0.22))


def _manual_knob(rng: random.Random) -> dict[str, Any]:
    knob = _knob(rng)
    var, rules = _indicator()
    return {"parts": [knob], "variables": [var], "logic": {"rules": rules}}


def _cook_and_carry(rng: random.Random) -> dict[str, Any]:
    knob = _knob(rng)
    clips = tk.binary("lid_clips", tk.pick_name(rng, CLIP_NAMES), "lever", states=("released", "locked"),
                      actions=("push", "pull"), requires={"lid": "down"}, layout=tk.lay("side", 0.3, 0.05, 0.4, 0.12))
    for edge in clips["states"]["edges"]:
        edge["message"] = "lower the lid onto the pot first"
    var, rules = _indicator()
    return {"parts": [knob, clips], "variables": [var], "logic": {"rules": rules}}


def _programmable(rng: random.Random) -> dict[str, Any]:
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}},
                            layout=tk.lay("front", 0.2, 0.62, 0.1, 0.08))
    modes = rng.choice([[("high", "high"), ("low", "low"), ("warm", "warm")],
                        [("low", "low"), ("high", "high"), ("warm", "keep warm")]])
    mode = tk.cyclic_button("mode", tk.pick_name(rng, MODE_NAMES), modes, layout=tk.lay("front", 0.34, 0.62, 0.1, 0.08))
    hours = rng.choice([[4, 6, 8, 10], [2, 4, 6, 8, 10, 12], [0.5, 1, 1.5, 2, 3, 4, 6, 8]])
    time_options = [(f"h{str(h).replace('.', '_')}", tk.minutes_label(h * 60)) for h in hours]
    cook_time = tk.cyclic_button("cook_time", tk.pick_name(rng, TIME_NAMES), time_options,
                                 requires={"status": ["idle", "finished"]}, layout=tk.lay("front", 0.48, 0.62, 0.1, 0.08))
    for edge in cook_time["states"]["edges"]:
        edge["message"] = "cancel the running programme before changing the time"
    cook_time["states"]["unit"] = "h"
    for node, h in zip(cook_time["states"]["nodes"], hours):
        node["value"] = h
    start = tk.momentary("start", tk.pick_name(rng, START_NAMES), [
        {"action": "press", "when": {"status": ["idle", "finished"]}, "requires": {"mode": ["high", "low"]},
         "message": "choose High or Low before starting", "effects": {"set": {"status": "running"}}},
        {"action": "press", "when": {"status": "running"}, "effects": {"set": {"status": "idle"}}},
    ], layout=tk.lay("front", 0.66, 0.62, 0.12, 0.08))
    return {
        "parts": [power, mode, cook_time, start],
        "variables": [tk.status_var()],
        "logic": {
            "interlocks": [tk.interlock("power_off_blocks_keys", {"power": "off"}, "press On/Off first",
                                        parts=["mode", "cook_time", "start"])],
            "program": {"status": "status", "duration": {"part": "cook_time"},
                        "on_finish": {"set": {"status": "finished", "mode": "warm"}}},
        },
    }
