"""Electric fans, modelled on real instruction leaflets of three kinds.

- ``pedestal_keys``: a pedestal fan with piano keys 0 / 1 / 2 / 3 on the base, an oscillation
  knob on the motor housing pushed down to oscillate and pulled up to stop, a tilting head and
  optionally a wind-up timer knob (Honeywell / Russell Hobbs / Argos pedestal fan style).
- ``desk_rotary``: a desk or table fan with a rotary speed switch 0-1-2-3, an oscillation push
  knob or rocker, a tilting head and optionally a wind-up timer (Vornado / Rowenta desk fan style).
- ``tower_digital``: a tower fan with a power key, a speed key, a breeze-mode key, an
  oscillation key and a timer key that switches the fan off when it runs out (De'Longhi / Honeywell /
  Lasko tower style).

The wind-up timer is one-way, as on the real thing: it is wound clockwise to 15..120 minutes
and only runs back down by itself (`wait`); turned counterclockwise past 0 it rests at the
continuous "on" position. The blades turn only with a speed selected and the timer not at 0.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "electric_fan"
BENCHMARK = False
DISPLAY_NAME = "electric fan"

# What the manual says about a electric fan beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="operation",
    heat=False,
    safety=(
        "Do not insert fingers, pencils or other objects through the guard while the fan is running.",
        "Never operate the fan without the guard fully assembled.",
        "Place the fan on a stable surface so that it cannot tip over.",
        "Do not use the fan near water, in a bathroom or in the rain.",
        "Keep curtains, clothes and hair away from the fan.",
    ),
    placement=("Assemble the base, the stand and the guard as shown before connecting the fan.",),
    first_use=("Check that the guard clips are closed and the blade is fixed firmly.",),
    cleaning=(
        "Unplug the fan, remove the front guard and wipe the blades with a damp cloth.",
        "Clean the guards with a soft brush or a vacuum cleaner.",
    ),
    maintenance=("Do not lubricate the motor; it is permanently lubricated.",),
    trouble=(
        ("The fan does not oscillate", "The oscillation is switched off",
         "Switch on the oscillation function"),
        ("The fan is noisy", "The blade is loose or the guard is not fixed",
         "Tighten the blade and close the guard clips"),
    ),
    tips=("Use the lowest speed at night for a quiet, gentle breeze.",),
)

OSC_KNOB_NAMES = ["oscillation knob", "oscillation control knob", "swing knob"]
OSC_ROCKER_NAMES = ["oscillation switch", "oscillation rocker switch", "swing switch"]
TILT_NAMES = ["fan head", "tilt head", "fan head tilt"]
TIMER_NAMES = ["timer knob", "wind-up timer", "timer dial", "off timer knob"]
SPEED_SWITCH_NAMES = ["speed switch", "speed selector", "rotary speed switch", "speed control knob"]
KEY_TEMPLATES = [("{k} key", "0 key"), ("speed {k} button", "off button"), ("speed key {k}", "off key")]
POWER_NAMES = ["power button", "on/off button", "power key"]
SPEED_KEY_NAMES = ["speed button", "fan speed key", "speed key"]
MODE_NAMES = ["mode button", "breeze mode button", "wind mode key", "natural breeze button"]
OSC_KEY_NAMES = ["oscillation button", "swing button", "oscillate key"]
TIMER_KEY_NAMES = ["timer button", "timer key", "off timer button"]
COLORS = ["#ffffff", "#e6e6e6", "#202020", "#5b6770", "#2f6db3"]



def build(rng: random.Random) -> dict[str, Any]:
    """One fan: kind, names, speeds and timer range drawn from `rng`."""
    style = rng.choice(["pedestal_keys", "desk_rotary", "tower_digital"])
    body = {"pedestal_keys": _pedestal, "desk_rotary": _desk, "tower_digital": _tower}[style](rng)
    body["objects"], body["locations"] = [], []
    blade = {"pedestal_keys": [40, 43, 45], "desk_rotary": [23, 30, 35], "tower_digital": [0]}[style]
    size = {"pedestal_keys": [0.45, 0.45, round(rng.uniform(1.05, 1.35), 3)],
            "desk_rotary": [round(rng.uniform(0.26, 0.38), 3), 0.22, round(rng.uniform(0.35, 0.5), 3)],
            "tower_digital": [0.26, 0.26, round(rng.uniform(0.78, 1.07), 3)]}[style]
    body["appearance"] = {"shape": {"pedestal_keys": "pedestal", "desk_rotary": "desk fan", "tower_digital": "tower"}[style],
                          "size": size, "color": rng.choice(COLORS),
                          "panel": "base" if style != "tower_digital" else "top"}
    specs = {"Rated power": f"{rng.choice([35, 40, 45, 50, 55])} W", "Rated voltage": "220-240 V ~ 50 Hz",
             "Number of speeds": str(body.pop("_speeds")),
             "Oscillation angle": f"{rng.choice([70, 80, 90])}°"}
    if blade[0]:
        specs["Blade diameter"] = f"{rng.choice(blade)} cm"
    if "_timer" in body:
        specs["Timer"] = body.pop("_timer")
    specs["Noise level"] = f"{rng.choice([42, 46, 50, 55])} dB(A)"
    body["specs"] = specs
    body["style"] = style
    return body


def _custom_part(pid: str, name: str, kind: str, graph: dict[str, Any], layout: dict[str, Any]) -> dict[str, Any]:
    """A part with a hand-built state graph, in the same shape as the toolkit's builders."""
    return {"id": pid, "name": name, "kind": kind, "pages": [], "layout": layout, "boxes": {},
            "provenance": tk.prov(), "states": graph}


def _tilt(rng: random.Random, layout: dict[str, Any]) -> dict[str, Any]:
    nodes = [{"id": "down", "label": "tilted down"}, {"id": "level", "label": "level"}, {"id": "up", "label": "tilted up"}]
    edges = [{"from": "down", "to": "level", "action": "lift"}, {"from": "level", "to": "up", "action": "lift"},
             {"from": "up", "to": "level", "action": "lower"}, {"from": "level", "to": "down", "action": "lower"}]
    graph = {"type": "discrete", "initial": "level", "nodes": nodes, "edges": edges}
    return _custom_part("tilt", tk.pick_name(rng, TILT_NAMES), "other", graph, layout)


def _windup_timer(rng: random.Random, layout: dict[str, Any]) -> tuple[dict[str, Any], str]:
    """A spring timer: 'on' <-> 0 both ways, 0 -> 15 -> ... -> 120 clockwise only."""
    minutes = rng.choice([[15, 30, 45, 60, 90, 120], [30, 60, 90, 120], [10, 20, 30, 40, 50, 60], [15, 30, 60, 120]])
    step = rng.choice([30, 36]) if len(minutes) <= 6 else 30
    nodes = [{"id": "on", "label": "on", "value": 0, "angle": -step}, {"id": "off", "label": "0", "value": 0, "angle": 0}]
    nodes += [{"id": f"t{m}", "label": tk.minutes_label(m), "value": m, "angle": (k + 1) * step}
              for k, m in enumerate(minutes)]
    edges: list[dict[str, Any]] = [
        {"from": "off", "to": "on", "action": "rotate", "direction": "counterclockwise", "angle": step},
        {"from": "on", "to": "off", "action": "rotate", "direction": "clockwise", "angle": step},
    ]
    for a, b in zip(nodes[1:], nodes[2:]):
        edges.append({"from": a["id"], "to": b["id"], "action": "rotate", "direction": "clockwise", "angle": step,
                      "irreversible": True})
    graph = {"type": "continuous", "quantity": "time", "unit": "min", "initial": "on", "nodes": nodes, "edges": edges}
    part = _custom_part("timer", tk.pick_name(rng, TIMER_NAMES), "knob", graph, layout)
    return part, f"0-{minutes[-1]} min"


def _motor_rules(speed: str, zero: str, timer: bool) -> list[dict[str, Any]]:
    running = {speed: {"not": zero}, "motor": "stopped"}
    if timer:
        running["timer"] = {"not": "off"}
    rules = [tk.rule("blades_turn", running, {"motor": "running"}),
             tk.rule("speed_zero_stops", {speed: zero, "motor": "running"}, {"motor": "stopped"})]
    if timer:
        rules.append(tk.rule("timer_zero_stops", {"timer": "off", "motor": "running"}, {"motor": "stopped"}))
        rules += [tk.rule("timer_wound", {"timer": {"not": ["on", "off"]}, "status": ["idle", "finished"]},
                          {"status": "running"}),
                  tk.rule("timer_on_position", {"timer": "on", "status": "finished"}, {"status": "idle"})]
    return rules


def _mechanical_extras(rng: random.Random, body: dict[str, Any], speed: str, zero: str, timer_layout: dict[str, Any]) -> None:
    with_timer = rng.random() < 0.6
    body["variables"].append(tk.enum_var("motor", "fan motor", ["stopped", "running"], "stopped"))
    if with_timer:
        timer, text = _windup_timer(rng, timer_layout)
        body["parts"].append(timer)
        body["variables"].append(tk.status_var())
        body["logic"]["program"] = {"status": "status", "duration": {"part": "timer"},
                                    "on_finish": {"set": {"status": "finished", "timer": "off"}}}
        body["_timer"] = text + " wind-up"
    body["logic"]["rules"] = _motor_rules(speed, zero, with_timer)


def _oscillation(rng: random.Random, layout: dict[str, Any], rocker: bool) -> dict[str, Any]:
    if rocker:
        return tk.rocker("oscillation", tk.pick_name(rng, OSC_ROCKER_NAMES), layout=layout)
    return tk.binary("oscillation", tk.pick_name(rng, OSC_KNOB_NAMES), "knob", states=("off", "on"),
                     actions=("push", "pull"), labels=("fixed", "oscillating"), layout=layout)


def _pedestal(rng: random.Random) -> dict[str, Any]:
    speeds = rng.choice([3, 3, 4])
    template, off_name = rng.choice(KEY_TEMPLATES)
    keys = []
    width = 0.5 / (speeds + 1)
    for k in range(speeds + 1):
        name = off_name if k == 0 else template.format(k=k)
        keys.append(tk.momentary(f"key_{k}", name, [{"action": "press", "when": {"speed": {"not": str(k)}},
                                                     "effects": {"set": {"speed": str(k)}}}], kind="key",
                                 layout=tk.lay("front", 0.2 + k * (width + 0.02), 0.9, width, 0.06)))
    osc = _oscillation(rng, tk.lay("top", 0.44, 0.1, 0.12, 0.12), rocker=False)
    tilt = _tilt(rng, tk.lay("side", 0.35, 0.2, 0.3, 0.25))
    body: dict[str, Any] = {"parts": [*keys, osc, tilt],
                            "variables": [tk.enum_var("speed", "fan speed", [str(k) for k in range(speeds + 1)], "0")],
                            "logic": {}, "_speeds": speeds}
    _mechanical_extras(rng, body, "speed", "0", tk.lay("front", 0.82, 0.86, 0.1, 0.1))
    return body


def _desk(rng: random.Random) -> dict[str, Any]:
    speeds = rng.choice([2, 3, 3])
    labels = rng.choice([["0", "1", "2", "3"], ["off", "low", "medium", "high"], ["0", "I", "II", "III"]])
    if speeds == 2:
        labels = [labels[0], labels[1], labels[3]]
    options = [(f"sp{k}", label) for k, label in enumerate(labels)]
    switch = tk.dial("speed_switch", tk.pick_name(rng, SPEED_SWITCH_NAMES), options, step_angle=rng.choice([30, 45]),
                     wrap=False, layout=tk.lay("front", 0.3, 0.84, 0.14, 0.12))
    osc = _oscillation(rng, tk.lay("top", 0.44, 0.1, 0.12, 0.12), rocker=rng.random() < 0.5)
    tilt = _tilt(rng, tk.lay("side", 0.35, 0.25, 0.3, 0.25))
    body: dict[str, Any] = {"parts": [switch, osc, tilt], "variables": [], "logic": {}, "_speeds": speeds}
    _mechanical_extras(rng, body, "speed_switch", "sp0", tk.lay("front", 0.56, 0.84, 0.14, 0.12))
    return body


def _tower(rng: random.Random) -> dict[str, Any]:
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES),
                            effects_off={"set": {"timer": "off", "status": "idle"}},
                            layout=tk.lay("top", 0.1, 0.3, 0.14, 0.3))
    speeds = rng.choice([[("low", "low"), ("medium", "medium"), ("high", "high")],
                         [("s1", "1"), ("s2", "2"), ("s3", "3")],
                         [("s1", "1"), ("s2", "2"), ("s3", "3"), ("s4", "4")]])
    speed = tk.cyclic_button("speed", tk.pick_name(rng, SPEED_KEY_NAMES), speeds, layout=tk.lay("top", 0.28, 0.3, 0.14, 0.3))
    parts = [power, speed]
    if rng.random() < 0.6:
        modes = rng.choice([[("normal", "normal"), ("natural", "natural"), ("sleep", "sleep")],
                            [("normal", "normal"), ("breeze", "breeze")]])
        parts.append(tk.cyclic_button("mode", tk.pick_name(rng, MODE_NAMES), modes, layout=tk.lay("top", 0.46, 0.3, 0.14, 0.3)))
    parts.append(tk.power_button("oscillation", tk.pick_name(rng, OSC_KEY_NAMES), layout=tk.lay("top", 0.64, 0.3, 0.14, 0.3)))
    hours = rng.choice([[1, 2, 4, 8], [0.5, 1, 2, 4], [1, 2, 3, 4, 5, 6, 7], [2, 4, 8]])
    options = [("off", "off")] + [(f"t{str(h).replace('.', '_')}", tk.minutes_label(h * 60)) for h in hours]
    timer = tk.cyclic_button("timer", tk.pick_name(rng, TIMER_KEY_NAMES), options, layout=tk.lay("top", 0.82, 0.3, 0.14, 0.3))
    timer["states"]["unit"] = "h"
    for node, h in zip(timer["states"]["nodes"], [0] + hours):
        node["value"] = h
    parts.append(timer)
    rules = [
        tk.rule("timer_starts_countdown", {"timer": {"not": "off"}, "power": "on", "status": ["idle", "finished"]},
                {"status": "running"}),
        tk.rule("timer_cancelled", {"timer": "off", "status": "running"}, {"status": "idle"}),
        tk.rule("switched_on_after_timer", {"power": "on", "status": "finished"}, {"status": "idle"}),
    ]
    return {
        "parts": parts, "variables": [tk.status_var()], "_speeds": len(speeds),
        "_timer": f"{tk.minutes_label(hours[0] * 60)}-{tk.minutes_label(hours[-1] * 60)} auto-off",
        "logic": {
            "interlocks": [tk.interlock("power_off_blocks_keys", {"power": "off"}, "press the power button first",
                                        parts=[p["id"] for p in parts if p["id"] != "power"])],
            "rules": rules,
            "program": {"status": "status", "duration": {"part": "timer"},
                        "on_finish": {"set": {"status": "finished", "power": "off", "timer": "off"}}},
        },
    }
