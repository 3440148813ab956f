"""Food mixers, modelled on real stand-mixer and hand-mixer manuals.

Four styles:

- ``tilt_head``: tilt-head stand mixers (KitchenAid Artisan/Classic class): a speed control
  lever Off/Stir/2-10, a head-locking lever, the motor head tilted up to fit the bowl and beater.
- ``bowl_lift``: bowl-lift stand mixers (KitchenAid Professional class): speed lever and a
  bowl-lift handle that raises the bowl to the beater for mixing.
- ``kitchen_machine``: kitchen machines with a speed dial (Kenwood Chef/kMix class): a rotary
  speed control Off/Min/1-6..8, a pulse position held by hand, and a head-lift lever; a safety
  switch keeps the motor off while the head is raised.
- ``hand_mixer``: hand mixers (Bosch, Philips, Russell Hobbs class): a 0-5 speed slider, a turbo
  button held for top speed and a beater-eject button usable only at speed 0.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "mixer"
BENCHMARK = True
DISPLAY_NAME = "mixer"

# What the manual says about a mixer beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="mixing",
    heat=False,
    safety=(
        "Keep hands, hair, clothing, spatulas and other utensils away from the beaters during operation.",
        "Switch the mixer off and unplug it before inserting or removing the beaters, dough hooks or "
        "other attachments.",
        "Never touch moving parts. Wait until the beaters have come to a complete stop.",
        "Do not operate the mixer for longer than the maximum continuous operating time; let it cool down "
        "between uses.",
        "Do not use the mixer with hot liquids above 60 degrees.",
    ),
    placement=("Place the stand mixer on a dry, stable work surface away from the edge.",),
    first_use=("Wash the bowl and all attachments in warm soapy water before first use.",),
    cleaning=(
        "Remove the attachments and wash them in warm soapy water immediately after use.",
        "Wipe the motor housing with a damp cloth only; never immerse it.",
        "Dough hooks and beaters may be cleaned in the dishwasher if this manual says so.",
    ),
    maintenance=("Do not overload the mixer with heavy dough; reduce the quantity if the motor slows down.",),
    trouble=(
        ("The motor slows down or stops", "The dough is too heavy or the mixer is overheated",
         "Reduce the quantity, switch off and let the motor cool down for 15 minutes"),
        ("The attachments cannot be inserted", "The attachments are used in the wrong sockets",
         "Insert each attachment into its matching socket until it clicks"),
    ),
    tips=(
        "Start at the lowest speed to avoid splashing, then increase the speed gradually.",
        "Use the dough hooks for yeast dough and the beaters for cream, egg whites and batter.",
    ),
)

SPEED_LEVER_NAMES = ["speed control lever", "speed lever", "speed control"]
LOCK_NAMES = ["head locking lever", "locking lever", "head lock"]
HEAD_NAMES = ["motor head", "mixer head", "tilt head"]
BOWL_LIFT_NAMES = ["bowl-lift lever", "bowl lift handle", "bowl lifting lever"]
DIAL_NAMES = ["speed dial", "speed control dial", "speed/pulse control"]
HEAD_LIFT_NAMES = ["mixer head", "power head", "head"]
PULSE_NAMES = ["pulse button", "pulse key"]
SLIDER_NAMES = ["speed switch", "speed selector", "speed slider"]
TURBO_NAMES = ["turbo button", "boost button", "turbo key"]
EJECT_NAMES = ["beater eject button", "eject button", "release button"]
BEATERS = [("flat_beater", "flat beater"), ("wire_whip", "wire whisk"), ("dough_hook", "dough hook")]
COLOURS = ["#c0392b", "#f4f1ea", "#1f1f1f", "#8fa9c4", "#e5c100", "#6b8e23", "#b0b0b0"]


def build(rng: random.Random) -> dict[str, Any]:
    """One mixer: style, speed range, names, attachments and looks drawn from `rng`."""
    style = rng.choice(["tilt_head", "bowl_lift", "kitchen_machine", "hand_mixer"])
    body = {"tilt_head": _tilt_head, "bowl_lift": _bowl_lift, "kitchen_machine": _kitchen_machine,
            "hand_mixer": _hand_mixer}[style](rng)
    if style == "hand_mixer":
        watts = rng.choice([250, 300, 350, 400, 450, 500])
        body["appearance"] = {"shape": "handheld", "size": [round(rng.uniform(0.08, 0.1), 3), round(rng.uniform(0.18, 0.22), 3),
                                                             round(rng.uniform(0.14, 0.17), 3)], "color": rng.choice(COLOURS),
                              "panel": "top"}
        body["specs"] = {"Rated power": f"{watts} W", "Rated voltage": "220-240 V ~ 50/60 Hz",
                         "Speed settings": body.pop("_speeds"), "Accessories": "2 beaters, 2 dough hooks",
                         "Maximum operating time": f"{rng.choice([5, 10])} min"}
    else:
        watts = rng.choice([300, 325, 500, 575, 1000, 1200])
        litres = rng.choice([3.3, 4.3, 4.8, 5.7, 6.7])
        body["appearance"] = {"shape": "stand_mixer", "size": [round(rng.uniform(0.22, 0.28), 3),
                                                               round(rng.uniform(0.34, 0.38), 3),
                                                               round(rng.uniform(0.33, 0.42), 3)],
                              "color": rng.choice(COLOURS), "panel": "side"}
        body["specs"] = {"Rated power": f"{watts} W", "Rated voltage": rng.choice(["220-240 V ~ 50/60 Hz", "120 V ~ 60 Hz"]),
                         "Bowl capacity": f"{litres} L", "Speed settings": body.pop("_speeds"),
                         "Net weight": f"{rng.choice([6.5, 8.2, 10.4, 11.8])} kg"}
    body["style"] = style
    return body


def _guard_from_off(part: dict[str, Any], off: str, requires: dict[str, Any], message: str) -> None:
    """Switching on (leaving the off position) needs `requires`; switching off is always allowed."""
    for edge in part["states"]["edges"]:
        if edge["from"] == off:
            edge["requires"] = dict(requires)
            edge["message"] = message


def _lever_speeds(rng: random.Random) -> list[tuple[str, str]]:
    return rng.choice([
        [("off", "off"), ("stir", "stir"), ("s2", "2"), ("s4", "4"), ("s6", "6"), ("s8", "8"), ("s10", "10")],
        [("off", "off"), ("stir", "stir"), ("s2", "2"), ("s4", "4"), ("s6", "6"), ("s10", "10")],
        [("off", "0"), ("s1", "1"), ("s2", "2"), ("s3", "3"), ("s4", "4"), ("s5", "5"), ("s6", "6")],
    ])


def _stand_objects(rng: random.Random, mount_name: str, access: dict[str, Any]) -> dict[str, Any]:
    beater_id, beater_name = rng.choice(BEATERS)
    bowl_name = rng.choice(["mixing bowl", "stainless steel bowl", "glass bowl"])
    return {
        "objects": [
            {"id": "bowl", "name": bowl_name, "initial": "counter", "locations": ["counter", "bowl_seat"]},
            {"id": beater_id, "name": beater_name, "initial": "counter", "locations": ["counter", "beater_shaft"]},
        ],
        "locations": [
            {"id": "counter", "name": "counter"},
            {"id": "bowl_seat", "name": mount_name, "access": dict(access)},
            {"id": "beater_shaft", "name": rng.choice(["beater shaft", "attachment shaft"]), "access": dict(access)},
        ],
    }


def _tilt_head(rng: random.Random) -> dict[str, Any]:
    speeds = _lever_speeds(rng)
    speed = tk.slider("speed", tk.pick_name(rng, SPEED_LEVER_NAMES), speeds, kind="lever",
                      layout={"face": "side", "x": 0.52, "y": 0.18, "w": 0.16, "h": 0.08})
    _guard_from_off(speed, "off", {"head": "down", "head_lock": "locked"},
                    "lower the motor head and lock it before mixing")
    lock = tk.slider("head_lock", tk.pick_name(rng, LOCK_NAMES), [("locked", "lock"), ("unlocked", "unlock")],
                     kind="lever", layout={"face": "side", "x": 0.3, "y": 0.42, "w": 0.1, "h": 0.06})
    head = tk.binary("head", tk.pick_name(rng, HEAD_NAMES), "other", states=("down", "up"), actions=("lift", "lower"),
                     labels=("lowered", "tilted up"), requires=None,
                     layout={"face": "top", "x": 0.1, "y": 0.1, "w": 0.8, "h": 0.5})
    tilt_up, tilt_down = head["states"]["edges"]
    tilt_up["requires"] = {"head_lock": "unlocked", "speed": "off"}
    tilt_up["message"] = "turn the speed control off and unlock the head first"
    # The locking lever holds the head in whichever position it is in.
    tilt_down["requires"] = {"head_lock": "unlocked"}
    tilt_down["message"] = "slide the locking lever to unlock before lowering the head"
    body = {"parts": [speed, lock, head], "variables": [], "logic": {},
            "_speeds": f"{len(speeds) - 1} speeds + off"}
    body.update(_stand_objects(rng, "bowl clamping plate", {"head": "up"}))
    return body


def _bowl_lift(rng: random.Random) -> dict[str, Any]:
    speeds = _lever_speeds(rng)
    speed = tk.slider("speed", tk.pick_name(rng, SPEED_LEVER_NAMES), speeds, kind="lever",
                      layout={"face": "side", "x": 0.52, "y": 0.16, "w": 0.16, "h": 0.08})
    lift = tk.binary("bowl_lift", tk.pick_name(rng, BOWL_LIFT_NAMES), "lever", states=("down", "up"),
                     actions=("lift", "lower"), labels=("bowl lowered", "bowl raised"),
                     layout={"face": "side", "x": 0.36, "y": 0.5, "w": 0.12, "h": 0.12})
    parts = [speed, lift]
    if rng.random() < 0.5:
        # Professional models with an interlock: the motor only runs with the bowl raised.
        _guard_from_off(speed, "off", {"bowl_lift": "up"}, "raise the bowl into mixing position first")
    body = {"parts": parts, "variables": [], "logic": {}, "_speeds": f"{len(speeds) - 1} speeds + off"}
    body.update(_stand_objects(rng, rng.choice(["bowl support arms", "bowl locating pins"]),
                               {"bowl_lift": "down", "speed": "off"}))
    return body


def _kitchen_machine(rng: random.Random) -> dict[str, Any]:
    top = rng.choice([6, 6, 8])
    options = [("off", "off"), ("min", "min")] + [(f"s{k}", str(k)) for k in range(1, top + 1)]
    if rng.random() < 0.5:
        options[-1] = (options[-1][0], "max")
    dial = tk.dial("speed", tk.pick_name(rng, DIAL_NAMES), options, step_angle=rng.choice([25, 30]), wrap=False,
                   layout={"face": "side", "x": 0.55, "y": 0.12, "w": 0.14, "h": 0.14})
    _guard_from_off(dial, "off", {"head": "down"}, "the safety switch keeps the motor off until the head is lowered")
    head = tk.binary("head", tk.pick_name(rng, HEAD_LIFT_NAMES), "other", states=("down", "up"),
                     actions=("lift", "lower"), labels=("head down", "head raised"),
                     layout={"face": "top", "x": 0.1, "y": 0.1, "w": 0.8, "h": 0.5})
    head["states"]["edges"][0]["requires"] = {"speed": "off"}
    head["states"]["edges"][0]["message"] = "switch the speed control to off before raising the head"
    pulse = tk.momentary("pulse", tk.pick_name(rng, PULSE_NAMES), [
        {"action": "hold", "duration": "1s", "requires": {"speed": "off", "head": "down"},
         "message": "pulse works from the off position with the head lowered"},
    ], layout={"face": "side", "x": 0.74, "y": 0.14, "w": 0.1, "h": 0.08})
    body = {"parts": [dial, pulse, head], "variables": [], "logic": {},
            "_speeds": f"min + {top} speeds + pulse"}
    body.update(_stand_objects(rng, rng.choice(["bowl base", "bowl socket"]), {"head": "up"}))
    return body


def _hand_mixer(rng: random.Random) -> dict[str, Any]:
    top = rng.choice([3, 5, 5, 6])
    options = [("off", "0")] + [(f"s{k}", str(k)) for k in range(1, top + 1)]
    slider = tk.slider("speed", tk.pick_name(rng, SLIDER_NAMES), options,
                       layout={"face": "top", "x": 0.35, "y": 0.2, "w": 0.3, "h": 0.12})
    turbo = tk.momentary("turbo", tk.pick_name(rng, TURBO_NAMES), [
        {"action": "hold", "duration": "2s", "requires": {"speed": {"not": "off"}},
         "message": "turbo works while the mixer is running"},
    ], layout={"face": "top", "x": 0.4, "y": 0.4, "w": 0.2, "h": 0.1})
    eject = tk.momentary("eject", tk.pick_name(rng, EJECT_NAMES), [
        {"action": "press", "when": {"beaters": "sockets"}, "requires": {"speed": "off"},
         "message": "set the speed switch to 0 before ejecting the beaters", "effects": {"set": {"beaters": "counter"}}},
    ], layout={"face": "top", "x": 0.38, "y": 0.6, "w": 0.24, "h": 0.1})
    beater_name = rng.choice(["pair of beaters", "dough hooks", "balloon whisks"])
    return {
        "parts": [slider, turbo, eject], "variables": [], "logic": {},
        "objects": [{"id": "beaters", "name": beater_name, "initial": "counter", "locations": ["counter", "sockets"]}],
        "locations": [{"id": "counter", "name": "counter"},
                      {"id": "sockets", "name": rng.choice(["beater sockets", "accessory sockets"]),
                       "access": {"speed": "off"}}],
        "_speeds": f"{top} speeds + turbo",
    }
