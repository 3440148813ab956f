"""Waffle makers, modelled on real instruction booklets of three designs.

- ``classic_dial``: a clamshell waffle iron with a browning control dial (1..5, 1..6 or
  light..dark), red power and green ready lights, a lid lock for upright storage, switched on by
  plugging in or by a rocker switch (Cuisinart WMR-CA, Tefal, Russell Hobbs style).
- ``belgian_flip``: a rotating Belgian waffle maker: pour batter, close the lid and turn the
  housing 180° by its handle; it only turns with the lid closed and opens upright (Cuisinart
  WAF-F20, Presto FlipSide, Breville style).
- ``digital``: an On/Off key and a shade key cycling the browning levels, ready beep/light
  (Krups, Sage/Breville No-Mess style).

The ready light is the programme status: switching on preheats (`running`) until the light
comes on (`finished`); batter poured onto the ready plate with the lid closed (and, for the
rotating model, the housing turned) bakes for the time the browning setting gives, after which
the light comes on again and the waffle is baked and can go onto the serving plate.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "waffle_maker"
BENCHMARK = False
DISPLAY_NAME = "waffle maker"

# What the manual says about a waffle maker beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="baking",
    safety=(
        "The baking plates and the outer surfaces become very hot. Use the handle only.",
        "Steam escapes from the sides while baking. Keep your hands away from the gap between the plates.",
        "Do not use metal utensils to remove the waffles; use wooden or heat-resistant plastic tools.",
        "Close the appliance only gently; do not press the lid down.",
    ),
    placement=("Place the waffle maker on a heat-resistant surface with space around it.",),
    first_use=(
        "Brush the baking plates lightly with oil and heat the closed appliance for 10 minutes to remove "
        "residues.",
    ),
    cleaning=(
        "Unplug the appliance and let it cool down with the lid open.",
        "Wipe the baking plates with kitchen paper or a damp cloth; do not immerse the appliance.",
        "Remove batter residues with a soft brush.",
    ),
    maintenance=("Store the appliance closed and upright if it has a locking clip.",),
    trouble=(
        ("The waffles stick to the plates", "The plates were not greased or were not hot enough",
         "Grease the plates lightly and wait until the ready light comes on"),
        ("The waffles are too pale", "The baking time was too short", "Bake the waffles a little longer"),
    ),
    tips=("Fill the lower plate so that the batter just covers it; too much batter overflows.",),
)

LID_NAMES = ["lid", "upper plate", "top cover", "lid handle"]
LOCK_NAMES = ["lid lock", "storage lock", "lid latch", "locking clip"]
DIAL_NAMES = ["browning control dial", "browning dial", "temperature control knob", "shade control dial"]
SHADE_KEY_NAMES = ["shade button", "browning button", "browning level key", "shade key"]
ROCKER_NAMES = ["on/off switch", "power switch", "rocker switch"]
POWER_KEY_NAMES = ["on/off button", "power button", "on/off key"]
PLUG_NAMES = ["power plug", "mains plug", "plug"]
HANDLE_NAMES = ["rotating handle", "flip handle", "rotary handle"]
BATTER_NAMES = ["waffle batter", "ladle of batter", "batter"]
BOWL_NAMES = ["mixing bowl", "batter bowl", "jug of batter"]
SERVING_NAMES = ["serving plate", "cooling rack", "dinner plate"]
PLATE_NAMES = ["lower baking plate", "waffle plate", "lower grid"]
COLORS = ["#c0c0c0", "#1e1e1e", "#b22222", "#f2efe6", "#4a4a4a"]
SHAPES = ["round", "square", "heart", "four-square Belgian"]



def build(rng: random.Random) -> dict[str, Any]:
    """One waffle maker: design, names, browning scale, power control and batter drawn from `rng`."""
    style = rng.choice(["classic_dial", "belgian_flip", "digital"])
    lid = tk.lid_lift("lid", tk.pick_name(rng, LID_NAMES), layout=tk.lay("top", 0.06, 0.06, 0.88, 0.88))
    parts: list[dict[str, Any]] = [lid]
    browning, levels = _browning(rng, digital=style == "digital")
    power = _power(rng, style)
    parts += [power, browning]
    bake_needs: dict[str, Any] = {}
    if style == "classic_dial":
        lock = tk.binary("lid_lock", tk.pick_name(rng, LOCK_NAMES), "lever", states=("unlocked", "locked"),
                         actions=("push", "pull"), requires={"lid": "down"}, layout=tk.lay("front", 0.42, 0.72, 0.16, 0.1))
        for edge in lock["states"]["edges"]:
            edge["message"] = "close the lid before using the lock"
        lid["states"]["edges"][0]["requires"] = {"lid_lock": "unlocked"}
        lid["states"]["edges"][0]["message"] = "release the lid lock first"
        parts.append(lock)
    elif style == "belgian_flip":
        handle = tk.dial("housing", tk.pick_name(rng, HANDLE_NAMES), [("upright", "upright"), ("flipped", "flipped")],
                         step_angle=180, wrap=False, requires={"lid": "down"}, layout=tk.lay("side", 0.3, 0.35, 0.4, 0.3))
        handle["kind"] = "handle"
        for edge in handle["states"]["edges"]:
            edge["message"] = "close the lid before turning the waffle maker"
        back = handle["states"]["edges"][1]
        back["requires"] = {"lid": "down", "phase": {"not": "baking"}}
        back["message"] = "leave the waffle maker turned over until the ready light comes on"
        lid["states"]["edges"][0]["requires"] = {"housing": "upright"}
        lid["states"]["edges"][0]["message"] = "turn the waffle maker back upright before opening"
        parts.append(handle)
        bake_needs["housing"] = "flipped"

    batter_name = tk.pick_name(rng, BATTER_NAMES)
    objects = [{"id": "batter", "name": batter_name, "aliases": ["waffle"], "initial": "bowl",
                "locations": ["bowl", "plate", "serving"]}]
    locations = [
        {"id": "bowl", "name": tk.pick_name(rng, BOWL_NAMES)},
        {"id": "plate", "name": tk.pick_name(rng, PLATE_NAMES), "access": {"lid": "up", "status": "finished"},
         "inside": True},
        {"id": "serving", "name": tk.pick_name(rng, SERVING_NAMES), "access": {"waffle": "baked"}},
    ]
    lower = lid["states"]["edges"][1]
    lower["requires"] = {"batter": {"not": "held:plate"}}
    lower["message"] = "take the ladle or fork out before closing the lid"

    variables = [tk.status_var(), tk.enum_var("phase", "heating phase", ["none", "preheat", "baking"], "none"),
                 tk.enum_var("waffle", "waffle", ["raw", "baked"], "raw")]
    rules = [
        tk.rule("switch_on_preheats", {"power": "on", "status": "idle"}, {"status": "running", "phase": "preheat"}),
        tk.rule("switch_off_cools", {"power": "off", "status": {"not": "idle"}}, {"status": "idle", "phase": "none"}),
        tk.rule("preheated", {"phase": "preheat", "status": "finished"}, {"phase": "none"}),
        tk.rule("waffle_done", {"phase": "baking", "status": "finished"}, {"waffle": "baked", "phase": "none"}),
        tk.rule("closing_on_batter_bakes", {"batter": "plate", "lid": "down", "waffle": "raw", "status": "finished",
                                             **bake_needs}, {"status": "running", "phase": "baking"}),
        tk.rule("opening_early_stops_baking", {"lid": "up", "phase": "baking"}, {"status": "finished", "phase": "none"}),
        tk.rule("fresh_batter_from_bowl", {"batter": ["bowl", "held:bowl"], "waffle": "baked"}, {"waffle": "raw"}),
    ]
    body: dict[str, Any] = {
        "parts": parts, "variables": variables,
        "logic": {"rules": rules,
                  "program": {"status": "status", "duration": {"part": "browning"},
                              "on_finish": {"set": {"status": "finished"}}}},
        "objects": objects, "locations": locations,
    }
    watts = rng.choice([700, 850, 1000, 1200, 1400])
    shape = rng.choice(SHAPES) if style != "belgian_flip" else rng.choice(["round", "four-square Belgian"])
    body["appearance"] = {"shape": "round" if shape in ("round", "heart") else "box",
                          "size": [round(rng.uniform(0.24, 0.32), 3), round(rng.uniform(0.24, 0.42), 3),
                                   round(rng.uniform(0.09, 0.14), 3)],
                          "color": rng.choice(COLORS), "panel": "front" if style != "belgian_flip" else "side"}
    body["specs"] = {"Rated power": f"{watts} W", "Rated voltage": "220-240 V ~ 50/60 Hz",
                     "Waffle shape": shape, "Browning settings": levels,
                     "Plates": rng.choice(["non-stick coated", "non-stick, removable and dishwasher safe", "cast aluminium, non-stick"]),
                     "Indicator lights": "power (red), ready (green)"}
    body["style"] = style
    return body


def _browning(rng: random.Random, digital: bool) -> tuple[dict[str, Any], str]:
    """The browning control; its positions carry the baking time in minutes."""
    scale = rng.choice(["1-5", "1-6", "1-7", "light-dark"])
    if scale == "light-dark":
        options = [("light", "light"), ("light_medium", "light-medium"), ("medium", "medium"),
                   ("medium_dark", "medium-dark"), ("dark", "dark")]
    else:
        top = int(scale[-1])
        options = [(f"shade_{k}", str(k)) for k in range(1, top + 1)]
    base = rng.choice([2.5, 3.0, 3.5])
    step = rng.choice([0.5, 1.0]) if len(options) <= 5 else 0.5
    minutes = [base + k * step for k in range(len(options))]
    if digital:
        part = tk.cyclic_button("browning", tk.pick_name(rng, SHADE_KEY_NAMES), options,
                                layout=tk.lay("front", 0.58, 0.7, 0.12, 0.12))
        for node, value in zip(part["states"]["nodes"], minutes):
            node["value"] = value
        part["states"]["unit"] = "min"
    else:
        part = tk.dial("browning", tk.pick_name(rng, DIAL_NAMES), options, step_angle=rng.choice([30, 36, 45]),
                       wrap=False, values=minutes, unit="min", layout=tk.lay("front", 0.7, 0.66, 0.16, 0.2))
    part["states"]["initial"] = options[len(options) // 2][0]
    return part, scale.replace("-", " to ") if scale != "light-dark" else "light to dark"


def _power(rng: random.Random, style: str) -> dict[str, Any]:
    if style == "digital":
        return tk.power_button("power", tk.pick_name(rng, POWER_KEY_NAMES), layout=tk.lay("front", 0.3, 0.7, 0.12, 0.12))
    if rng.random() < 0.5:
        return tk.rocker("power", tk.pick_name(rng, ROCKER_NAMES), layout=tk.lay("front", 0.12, 0.68, 0.14, 0.14))
    return tk.binary("power", tk.pick_name(rng, PLUG_NAMES), "other", states=("off", "on"), actions=("push", "pull"),
                     labels=("unplugged", "plugged in"), layout=tk.lay("side", 0.05, 0.6, 0.12, 0.12))
