"""Air purifiers, modelled on real user manuals of three control panels.

- ``button_panel``: power, a fan-speed key cycling (sleep/) 1 / 2 / 3 (/ turbo), an Auto key, a
  timer key 2 / 4 / 8 h, a lock key and a filter-reset key held for 3 seconds, optionally a
  display-light key (Levoit Core / Winix style).
- ``touch_ring``: a touch panel where the speed key cycles Auto / Sleep / 1 / 2 / 3 / Turbo,
  a light-brightness key, timer 1 / 4 / 8 h, child lock and filter reset (Philips Series 1000-2000 style).
- ``rotary``: a rotary fan switch Off / Sleep / Low / Medium / High with a filter-reset button and
  no electronics; the fan only runs with the cover shut (Honeywell / basic HEPA tower style).

The filter sits behind a cover: the purifier refuses to start with the cover open and stops
when it is opened; the filter indicator lights while the filter is out and is cleared by holding
the reset key with a filter fitted. The timer switches the purifier off when it runs out.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "air_purifier"
BENCHMARK = False
DISPLAY_NAME = "air purifier"

# What the manual says about a air purifier beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="purification",
    heat=False,
    safety=(
        "Do not insert fingers or objects into the air inlet or outlet.",
        "Do not use the purifier in rooms with high humidity such as bathrooms.",
        "Never operate the purifier without its filters in place.",
        "Do not sit on the purifier or place objects on top of it.",
        "Do not use the purifier near gas appliances or open flames.",
    ),
    placement=(
        "Place the purifier on a flat surface at least 30 cm from walls and furniture.",
        "Close windows and doors in the room for the best cleaning effect.",
    ),
    first_use=("Remove the plastic wrapping from the filters before first use and reinsert them.",),
    cleaning=(
        "Vacuum the pre-filter every two weeks.",
        "Wipe the air quality sensor opening with a dry cotton bud.",
        "Wipe the housing with a dry, soft cloth.",
    ),
    maintenance=("Replace the main filter when the filter indicator lights up or at least once a year.",),
    trouble=(
        ("The air flow is weak", "The filters are dirty", "Clean the pre-filter or replace the filter"),
        ("An unusual odour", "The filter is saturated", "Replace the filter"),
    ),
    tips=("Use the highest fan speed for a few minutes to clean the air quickly, then reduce it.",),
)

POWER_NAMES = ["power button", "on/off button", "power key"]
SPEED_NAMES = ["fan speed button", "speed button", "fan speed key", "airflow button"]
AUTO_NAMES = ["auto mode button", "auto button", "auto key"]
TIMER_NAMES = ["timer button", "timer key", "sleep timer button"]
LOCK_NAMES = ["child lock button", "lock button", "child lock key"]
RESET_NAMES = ["filter reset button", "filter reset key", "reset button"]
LIGHT_NAMES = ["display light button", "light button", "brightness key", "display button"]
COVER_NAMES = ["filter cover", "back cover", "bottom cover", "front panel"]
KNOB_NAMES = ["fan speed knob", "control knob", "rotary switch", "fan switch"]
FILTERS = [("filter", "HEPA filter"), ("filter", "filter cartridge"), ("filter", "3-stage filter"),
           ("filter", "true HEPA filter")]
COLORS = ["#f4f4f4", "#e9e9e6", "#3b3b3b", "#d8dde2", "#ffffff"]



def build(rng: random.Random) -> dict[str, Any]:
    """One air purifier: panel style, names, speeds, timer steps drawn from `rng`."""
    style = rng.choice(["button_panel", "touch_ring", "rotary"])
    cover_name = tk.pick_name(rng, COVER_NAMES)
    cover_face = "front" if cover_name in ("front panel", "bottom cover") else "side"
    cover = tk.door("cover", cover_name, kind="lid" if cover_name == "bottom cover" else "door",
                    layout=tk.lay(cover_face, 0.1, 0.35 if cover_face == "front" else 0.1, 0.8, 0.6 if cover_face == "front" else 0.85))
    filter_id, filter_name = rng.choice(FILTERS)
    close = cover["states"]["edges"][1]
    close["requires"] = {filter_id: {"not": "held:housing"}}
    close["message"] = "let go of the filter before closing the cover"
    body = {"button_panel": _button_panel, "touch_ring": _touch_ring, "rotary": _rotary}[style](rng)
    body["parts"] = [*body["parts"], cover]
    body["objects"] = [{"id": filter_id, "name": filter_name, "initial": "housing", "locations": ["housing", "table"]}]
    body["locations"] = [{"id": "housing", "name": "filter housing", "access": {"cover": "open"}, "inside": True},
                         {"id": "table", "name": rng.choice(["table", "floor", "worktop"])}]
    logic = body["logic"]
    logic.setdefault("rules", []).insert(0, tk.rule("filter_missing_light", {filter_id: {"not": "housing"}, "filter_light": "off"},
                                                    {"filter_light": "on"}))
    body["variables"].append(tk.enum_var("filter_light", "filter indicator", ["off", "on"]))
    reset = next(p for p in body["parts"] if p["id"] == "filter_reset")
    reset["states"]["edges"][0]["requires"] = {filter_id: "housing", "cover": "closed"}
    reset["states"]["edges"][0]["message"] = "fit the filter and close the cover first"
    if style != "rotary":
        power_on = next(p for p in body["parts"] if p["id"] == "power")["states"]["edges"][0]
        power_on["requires"] = {"cover": "closed"}
        power_on["message"] = "the safety switch stops the purifier while the cover is open; close it first"
        if rng.random() < 0.5:
            power_on["requires"][filter_id] = "housing"
            power_on["message"] = "fit the filter and close the cover first"
    cadr = rng.choice([120, 170, 250, 300, 400])
    shape = rng.choice(["cylinder", "tower", "box"])
    h = round(rng.uniform(0.33, 0.62), 3)
    body["appearance"] = {"shape": shape, "size": [round(rng.uniform(0.2, 0.38), 3), round(rng.uniform(0.2, 0.3), 3), h],
                          "color": rng.choice(COLORS), "panel": "top"}
    body["specs"] = {"Clean air delivery rate": f"{cadr} m³/h", "Recommended room size": f"{int(cadr / 8)} m²",
                     "Rated power": f"{rng.choice([24, 35, 45, 56])} W", "Rated voltage": "220-240 V ~ 50/60 Hz",
                     "Noise level": f"{rng.choice([22, 24, 26])}-{rng.choice([48, 50, 53])} dB(A)",
                     "Filter": rng.choice(["HEPA H13 with activated carbon", "True HEPA, pre-filter and carbon",
                                           "NanoProtect HEPA"]),
                     "Filter life": rng.choice(["6-8 months", "up to 12 months", "about 4300 hours"])}
    body["style"] = style
    return body


def _panel_keys(rng: random.Random) -> tuple[list[dict], list[dict], dict[str, Any]]:
    """Timer, lock and filter-reset keys with the timer programme; parts, variables, logic pieces."""
    hours = rng.choice([[2, 4, 8], [1, 4, 8], [1, 2, 4, 8], [2, 4, 6, 8, 12]])
    options = [("off", "off")] + [(f"t{h}", f"{h}h") for h in hours]
    timer = tk.cyclic_button("timer", tk.pick_name(rng, TIMER_NAMES), options, layout=tk.lay("top", 0.62, 0.68, 0.14, 0.12))
    timer["states"]["unit"] = "h"
    for node, h in zip(timer["states"]["nodes"], [0] + hours):
        node["value"] = h
    lock = tk.momentary("lock_key", tk.pick_name(rng, LOCK_NAMES), [
        {"action": "hold", "duration": "3s", "when": {"child_lock": "off"}, "effects": {"set": {"child_lock": "on"}}},
        {"action": "hold", "duration": "3s", "when": {"child_lock": "on"}, "effects": {"set": {"child_lock": "off"}}},
    ], layout=tk.lay("top", 0.24, 0.68, 0.14, 0.12))
    reset = _reset_key(rng, tk.lay("top", 0.43, 0.84, 0.14, 0.1))
    variables = [tk.status_var(), tk.enum_var("child_lock", "child lock", ["off", "on"])]
    rules = [
        tk.rule("timer_starts_countdown", {"timer": {"not": "off"}, "power": "on", "status": ["idle", "finished"]},
                {"status": "running"}),
        tk.rule("timer_cancelled", {"timer": "off", "status": "running"}, {"status": "idle"}),
        tk.rule("switched_on_after_timer", {"power": "on", "status": "finished"}, {"status": "idle"}),
        tk.rule("cover_open_stops", {"cover": "open", "power": "on"}, {"power": "off", "timer": "off", "status": "idle"}),
    ]
    program = {"status": "status", "duration": {"part": "timer"},
               "on_finish": {"set": {"status": "finished", "power": "off", "timer": "off"}}}
    return [timer, lock, reset], variables, {"rules": rules, "program": program}


def _reset_key(rng: random.Random, layout: dict[str, Any]) -> dict[str, Any]:
    return tk.momentary("filter_reset", tk.pick_name(rng, RESET_NAMES), [
        {"action": "hold", "duration": "3s", "when": {"filter_light": "on"}, "effects": {"set": {"filter_light": "off"}}},
    ], layout=layout)


def _power(rng: random.Random) -> dict[str, Any]:
    return tk.power_button("power", tk.pick_name(rng, POWER_NAMES),
                           effects_off={"set": {"timer": "off", "status": "idle"}},
                           layout=tk.lay("top", 0.43, 0.5, 0.14, 0.12))


def _interlocks(keys: list[str]) -> list[dict[str, Any]]:
    return [
        tk.interlock("power_off_blocks_keys", {"power": "off"}, "the purifier is off; press the power button first", parts=keys),
        tk.interlock("child_lock_blocks_keys", {"child_lock": "on"},
                     "the child lock is on; hold the lock key for 3 seconds to release it", all_except=["lock_key", "cover"]),
    ]


def _button_panel(rng: random.Random) -> dict[str, Any]:
    speeds = rng.choice([[("s1", "1"), ("s2", "2"), ("s3", "3")],
                         [("low", "low"), ("medium", "medium"), ("high", "high")],
                         [("sleep", "sleep"), ("s1", "1"), ("s2", "2"), ("s3", "3")],
                         [("sleep", "sleep"), ("s1", "1"), ("s2", "2"), ("s3", "3"), ("turbo", "turbo")]])
    speed = tk.cyclic_button("speed", tk.pick_name(rng, SPEED_NAMES), speeds, layout=tk.lay("top", 0.24, 0.5, 0.14, 0.12))
    for edge in speed["states"]["edges"]:
        edge["effects"] = {"set": {"auto_mode": "off"}}
    auto = tk.binary("auto_mode", tk.pick_name(rng, AUTO_NAMES), "button", states=("off", "on"),
                     actions=("press", "press"), layout=tk.lay("top", 0.62, 0.5, 0.14, 0.12))
    keys, variables, logic = _panel_keys(rng)
    parts = [_power(rng), speed, auto, *keys]
    if rng.random() < 0.4:
        parts.append(tk.binary("display_light", tk.pick_name(rng, LIGHT_NAMES), "button", states=("on", "off"),
                               actions=("press", "press"), layout=tk.lay("top", 0.43, 0.68, 0.14, 0.12)))
    blocked = [p["id"] for p in parts if p["id"] not in ("power", "lock_key")]
    logic["interlocks"] = _interlocks(blocked)
    return {"parts": parts, "variables": variables, "logic": logic}


def _touch_ring(rng: random.Random) -> dict[str, Any]:
    speeds = rng.choice([[("auto", "auto"), ("sleep", "sleep"), ("s1", "1"), ("s2", "2"), ("s3", "3"), ("turbo", "turbo")],
                         [("auto", "auto"), ("sleep", "sleep"), ("s1", "speed 1"), ("s2", "speed 2"), ("turbo", "turbo")],
                         [("auto", "general"), ("sleep", "sleep"), ("s1", "1"), ("s2", "2"), ("s3", "3")]])
    speed = tk.cyclic_button("speed", tk.pick_name(rng, SPEED_NAMES), speeds, layout=tk.lay("top", 0.24, 0.5, 0.14, 0.12))
    light = tk.cyclic_button("light", tk.pick_name(rng, LIGHT_NAMES),
                             rng.choice([[("bright", "100%"), ("dim", "50%"), ("dark", "off")],
                                         [("bright", "bright"), ("dark", "off")]]),
                             layout=tk.lay("top", 0.62, 0.5, 0.14, 0.12))
    keys, variables, logic = _panel_keys(rng)
    parts = [_power(rng), speed, light, *keys]
    blocked = [p["id"] for p in parts if p["id"] not in ("power", "lock_key")]
    logic["interlocks"] = _interlocks(blocked)
    return {"parts": parts, "variables": variables, "logic": logic}


def _rotary(rng: random.Random) -> dict[str, Any]:
    options = rng.choice([[("off", "off"), ("sleep", "sleep"), ("low", "low"), ("medium", "medium"), ("high", "high")],
                          [("off", "off"), ("s1", "1"), ("s2", "2"), ("s3", "3")],
                          [("off", "off"), ("low", "low"), ("high", "high"), ("turbo", "turbo")]])
    knob = tk.dial("fan_knob", tk.pick_name(rng, KNOB_NAMES), options, step_angle=rng.choice([30, 45, 60]), wrap=False,
                   layout=tk.lay("top", 0.38, 0.3, 0.24, 0.24))
    reset = _reset_key(rng, tk.lay("top", 0.43, 0.7, 0.14, 0.1))
    reset["states"]["edges"][0]["when"]["fan_knob"] = {"not": "off"}
    fan = tk.enum_var("fan", "fan motor", ["stopped", "running"], "stopped")
    rules = [
        tk.rule("fan_starts", {"fan_knob": {"not": "off"}, "cover": "closed", "fan": "stopped"}, {"fan": "running"}),
        tk.rule("fan_off_at_knob", {"fan_knob": "off", "fan": "running"}, {"fan": "stopped"}),
        tk.rule("cover_safety_switch", {"cover": "open", "fan": "running"}, {"fan": "stopped"}),
    ]
    return {"parts": [knob, reset], "variables": [fan], "logic": {"rules": rules}}
