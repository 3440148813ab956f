"""Cordless electric kettles: a classic lever kettle, a kettle with a temperature dial on the handle,
and a variable-temperature kettle with preset buttons on its base.

Modelled on common kettle manuals (Russell Hobbs, Bosch TWK, Breville style): the lid opens with a
lid-release button, the on/off switch is pushed down to boil and pops up by itself when the water
has boiled (or when the kettle is lifted off its power base), a limescale filter sits in the spout
and is taken out through the lid opening for rinsing, and variable-temperature kettles select
70-100 °C on the base and keep warm after heating.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "kettle"
BENCHMARK = True
DISPLAY_NAME = "electric kettle"

# What the manual says about a kettle beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="boiling",
    safety=(
        "Only use the kettle with its own power base, and only to heat water.",
        "Do not fill the kettle above the MAX mark or below the MIN mark; boiling water may splash out.",
        "Make sure the lid is closed while the water is boiling. Do not open the lid while the water is "
        "hot.",
        "Beware of steam escaping from the spout and the lid.",
        "Lift the kettle off its base before filling or emptying it.",
        "The outside of the kettle becomes hot; hold it by the handle only.",
    ),
    placement=("Place the power base on a flat, dry surface away from the edge of the work surface.",),
    first_use=("Fill the kettle up to the MAX mark, boil the water and discard it. Repeat this twice.",),
    cleaning=(
        "Wipe the outside of the kettle and the base with a damp cloth.",
        "Remove the limescale filter at the spout and rinse it under running water.",
    ),
    maintenance=(
        "Descale the kettle regularly with vinegar or a descaling agent; rinse thoroughly afterwards.",
    ),
    trouble=(
        ("The kettle switches off before the water boils", "Scale deposits on the heating element",
         "Descale the kettle"),
        ("The kettle does not switch on", "The kettle is empty or the dry-boil protection has tripped",
         "Fill the kettle with water and let it cool down for a few minutes"),
    ),
    tips=("Boil only as much water as you need to save energy.",),
)

LID_NAMES = ["lid", "hinged lid", "flip lid"]
LID_BUTTON_NAMES = ["lid release button", "lid button", "lid open button"]
BODY_NAMES = ["kettle", "kettle body", "jug"]
SWITCH_NAMES = ["on/off switch", "switch lever", "power lever", "on/off lever"]
DIAL_NAMES = ["temperature dial", "temperature selector", "temp dial"]
START_NAMES = ["start/stop button", "on/off button", "heat button"]
WARM_NAMES = ["keep warm button", "keep-warm button", "warm button"]
TEMP_BUTTON_NAMES = ["temperature button", "temp select button", "temperature key"]
FILTER_NAMES = ["limescale filter", "spout filter", "mesh filter"]
SINK_NAMES = ["sink", "kitchen sink", "tap"]
DISPLAY_NAMES = ["temperature display", "display", "LED display", "base display"]




def _lid(rng: random.Random, by_button: bool) -> list[dict[str, Any]]:
    """The lid, and where it is spring-latched, the button that releases it."""
    lid = tk.door("lid", tk.pick_name(rng, LID_NAMES), kind="lid", layout=tk.lay("top", 0.2, 0.15, 0.6, 0.55))
    if not by_button:
        return [lid]
    button = tk.momentary("lid_button", tk.pick_name(rng, LID_BUTTON_NAMES), [
        {"action": "press", "when": {"lid": "closed"}, "effects": {"set": {"lid": "open"}}},
    ], layout=tk.lay("top", 0.4, 0.78, 0.2, 0.12))
    # The lid is spring-latched: it cannot be pulled open by hand, only the release button opens it,
    # so its own graph keeps just the close edge (a discrete part: the validator's binary check would
    # otherwise ask for an open edge or an irreversible flag, and neither is true of this lid).
    lid["states"]["type"] = "discrete"
    lid["states"]["edges"] = [e for e in lid["states"]["edges"] if e["to"] == "closed"]
    return [lid, button]


def _body(rng: random.Random) -> dict[str, Any]:
    return tk.binary("kettle", tk.pick_name(rng, BODY_NAMES), "other", states=("on_base", "lifted"),
                     actions=("lift", "lower"), labels=("on base", "lifted off base"),
                     layout=tk.lay("front", 0.12, 0.04, 0.76, 0.72))


def _lever(rng: random.Random, layout: dict[str, Any]) -> dict[str, Any]:
    lever = tk.binary("switch", tk.pick_name(rng, SWITCH_NAMES), "lever", states=("off", "on"),
                      actions=("push", "pull"), layout=layout)
    lever["states"]["edges"][0]["requires"] = {"kettle": "on_base"}
    lever["states"]["edges"][0]["message"] = "set the kettle on its power base first"
    return lever


def build(rng: random.Random) -> dict[str, Any]:
    """One kettle: control style, capacity, names and options drawn from `rng`."""
    style = rng.choice(["lever", "dial_lever", "base_presets"])
    body = {"lever": _classic, "dial_lever": _dial, "base_presets": _presets}[style](rng)
    if rng.random() < 0.5:
        body["objects"] = [{"id": "filter", "name": tk.pick_name(rng, FILTER_NAMES), "initial": "spout",
                            "locations": ["spout", "sink"]}]
        body["locations"] = [{"id": "spout", "name": rng.choice(["spout", "kettle spout"]), "access": {"lid": "open"},
                              "inside": True},
                             {"id": "sink", "name": tk.pick_name(rng, SINK_NAMES)}]
    capacity = rng.choice([1.0, 1.2, 1.5, 1.7, 1.7, 1.8])
    watts = rng.choice([2200, 2400, 3000]) if capacity >= 1.5 else rng.choice([1800, 2000, 2200])
    body["appearance"] = {"shape": "cylinder", "size": [round(rng.uniform(0.2, 0.24), 3), round(rng.uniform(0.15, 0.19), 3),
                                                        round(rng.uniform(0.22, 0.27), 3)],
                          "color": rng.choice(["#c0c0c0", "#ffffff", "#1c1c1c", "#b22222", "#f2e6d0"]),
                          "panel": "front" if style == "base_presets" else "side"}
    body["specs"] = {"Capacity": f"{capacity:g} L", "Minimum fill": f"{rng.choice([0.25, 0.3, 0.5]):g} L",
                     "Rated power": f"{watts} W", "Rated voltage": rng.choice(["220-240 V ~ 50/60 Hz", "230 V ~ 50 Hz"]),
                     "Cord length": f"{rng.choice([0.7, 0.75, 0.8])} m",
                     "Body": rng.choice(["stainless steel", "glass", "plastic"])}
    body["style"] = style
    return body


def _boil_time(rng: random.Random) -> str:
    return rng.choice(["3min", "3min30s", "4min", "5min"])


def _lever_logic(extra_rules: list[dict[str, Any]], seconds: str) -> dict[str, Any]:
    return {
        "rules": [
            tk.rule("lifting_switches_off", {"kettle": "lifted", "switch": "on"}, {"switch": "off"}),
            tk.rule("switch_off_stops", {"switch": "off", "status": "running"}, {"status": "idle"}),
            tk.rule("lifted_clears_boiled", {"kettle": "lifted", "status": "finished"}, {"status": "idle"}),
            tk.rule("switch_on_heats", {"switch": "on", "status": ["idle", "finished"]}, {"status": "running"}),
            *extra_rules,
        ],
        "program": {"status": "status", "duration": {"value": seconds},
                    "on_finish": {"set": {"status": "finished", "switch": "off"}}},
    }


def _classic(rng: random.Random) -> dict[str, Any]:
    """Classic kettle: lid, body on base and a lever switch that pops up when boiled."""
    parts = _lid(rng, rng.random() < 0.7)
    parts.append(_body(rng))
    parts.append(_lever(rng, tk.lay("side", 0.78, 0.72, 0.12, 0.1)))
    return {"parts": parts, "variables": [tk.status_var()], "logic": _lever_logic([], _boil_time(rng))}


def _dial(rng: random.Random) -> dict[str, Any]:
    """Lever kettle with a temperature dial on the handle; it switches off at the chosen temperature."""
    parts = _lid(rng, rng.random() < 0.5)
    parts.append(_body(rng))
    step = rng.choice([10, 20])
    values = list(range(100, 39, -step))[::-1] if rng.random() < 0.5 else list(range(100, 59, -step))[::-1]
    dial = tk.knob("temperature", tk.pick_name(rng, DIAL_NAMES), [float(v) for v in values], unit="°C",
                   quantity="temperature", step_angle=rng.choice([30, 36, 45]), label=lambda v: f"{v:g}°C",
                   initial_index=len(values) - 1, kind="dial", layout=tk.lay("side", 0.76, 0.3, 0.14, 0.14))
    parts.append(dial)
    parts.append(_lever(rng, tk.lay("side", 0.78, 0.72, 0.12, 0.1)))
    return {"parts": parts, "variables": [tk.status_var()], "logic": _lever_logic([], _boil_time(rng))}


def _presets(rng: random.Random) -> dict[str, Any]:
    """Variable-temperature kettle: preset keys and a start/stop key on the base."""
    parts = _lid(rng, rng.random() < 0.6)
    parts.append(_body(rng))
    temps = rng.choice([[70, 80, 90, 100], [40, 70, 80, 90, 100], [60, 70, 80, 90, 100], [80, 90, 100]])
    on_base = {"kettle": "on_base"}
    not_heating = {"status": ["idle", "finished"]}
    variables = [tk.status_var()]
    keys: list[dict[str, Any]] = []
    if rng.random() < 0.5:
        # One key per preset (Bosch TWK style), each selecting its temperature.
        variables.append(tk.enum_var("target_temperature", "target temperature", [f"t{t}" for t in temps],
                                     f"t{temps[-1]}"))
        variables[-1]["display"] = {f"t{t}": f"{t}°C" for t in temps}
        for t in temps:
            keys.append(tk.momentary(f"preset_{t}", f"{t}°C button", [
                {"action": "press", "when": {"target_temperature": {"not": f"t{t}"}}, "requires": not_heating,
                 "message": "stop heating before changing the temperature",
                 "effects": {"set": {"target_temperature": f"t{t}"}}},
            ]))
    else:
        # Temperature -/+ keys (HAG v2): the target climbs or falls in 5 or 10 degree steps, stopping at the ends.
        step = rng.choice([5, 10])
        variables.append(tk.numeric_var("target_temperature", "target temperature", "number", temps[0], 100,
                                        step=step, initial=100, unit="°C"))
        for pid, name, sign in (("temp_down", rng.choice(["temp - key", "temperature - button", "minus key"]), -1),
                                ("temp_up", rng.choice(["temp + key", "temperature + button", "plus key"]), 1)):
            keys.append(tk.stepper(pid, name, "target_temperature", sign, requires=not_heating,
                                   message="stop heating before changing the temperature", max_presses=2))
    if rng.random() < 0.6:
        keys.append(tk.binary("keep_warm", tk.pick_name(rng, WARM_NAMES), "button", states=("warm_off", "warm_on"),
                              actions=("press", "press"), labels=("keep warm off", "keep warm on")))
        for node in keys[-1]["states"]["nodes"]:
            node["display"] = "WARM" if node["id"] == "warm_on" else ""
    start = tk.momentary("start", tk.pick_name(rng, START_NAMES), [
        {"action": "press", "when": {"status": ["idle", "finished"]}, "requires": on_base,
         "message": "set the kettle on its base first", "effects": {"set": {"status": "running"}}},
        {"action": "press", "when": {"status": "running"}, "effects": {"set": {"status": "idle"}}},
    ])
    keys.append(start)
    count = len(keys)
    for k, part in enumerate(keys):
        cx = 0.1 + 0.8 * (k + 0.5) / count
        part["layout"] = tk.lay("front", cx - 0.05, 0.86, 0.1, 0.09)
    ids = {p["id"] for p in keys} | {v["id"] for v in variables}
    shows = [c for c in ("target_temperature", "temperature", "keep_warm", "status") if c in ids]
    variables[0]["display"] = {"running": "HEATING", "finished": "DONE"}
    parts.append(tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), shows,
                            layout=tk.lay("front", 0.36, 0.775, 0.28, 0.075)))
    parts += keys
    return {
        "parts": parts, "variables": variables,
        "logic": {
            "rules": [tk.rule("lifting_stops_heating", {"kettle": "lifted", "status": ["running", "finished"]},
                              {"status": "idle"})],
            "program": {"status": "status", "duration": {"value": _boil_time(rng)},
                        "on_finish": {"set": {"status": "finished"}}},
        },
    }
