"""Pop-up toasters, modelled on real two-slot toaster manuals.

Three panel styles:

- ``browning_dial``: the common electromechanical toaster (Russell Hobbs, Breville, Philips
  HD25xx class): carriage lever pushed down to start, browning control knob 1-6/1-7 whose shade
  sets the toasting time, Cancel button, optional Defrost/Reheat/Bagel buttons, crumb tray.
- ``classic_timer``: the "classic" catering-style toaster (Dualit Classic class): a mechanical
  timer knob in minutes, a toast/defrost/reheat selector, a carriage lever that only stays down
  once the timer is set and an eject on lifting the lever.
- ``digital``: touch-panel toasters (Cuisinart CPT touch, Breville "Smart" class): shade
  lighter/darker keys with an LED bar, function keys, an electromagnetically held lever that only
  Cancel releases.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "toaster"
BENCHMARK = True
DISPLAY_NAME = "toaster"

# What the manual says about a toaster beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="toasting",
    safety=(
        "Bread may burn. Do not use the toaster near or below curtains or other combustible material.",
        "Never insert metal objects such as knives or forks into the toasting slots.",
        "Do not toast bread that has been buttered or covered with toppings.",
        "Do not cover the toaster while it is in use.",
        "If a slice gets stuck, unplug the toaster and let it cool before removing the bread.",
        "Empty the crumb tray regularly; accumulated crumbs can catch fire.",
    ),
    placement=(
        "Keep the toaster at least 30 cm away from walls, cupboards and curtains.",
        "Use the toaster in an upright position only.",
    ),
    first_use=(
        "Run the toaster empty at a medium setting two or three times to burn off manufacturing residues.",
    ),
    cleaning=(
        "Pull out the crumb tray and empty it after every few uses.",
        "Turn the unplugged toaster upside down over a sink and shake it gently to remove loose crumbs.",
        "Never clean the slots with metal objects or a brush that could damage the heating wires.",
    ),
    maintenance=("Store the toaster with the cord wrapped loosely around the cord storage.",),
    trouble=(
        ("The bread is too pale or too dark", "The browning setting does not suit the bread",
         "Choose a higher setting for pale toast and a lower one for dark toast"),
        ("The carriage lever does not stay down", "The toaster is not plugged in",
         "Plug in the toaster; the lever only locks when power is available"),
    ),
    tips=(
        "Use a lower setting for thin slices and for bread that is already dry.",
        "Frozen bread needs a higher setting or the defrost function.",
    ),
)

LEVER_NAMES = ["carriage lever", "toasting lever", "bread lever", "slot lever"]
BROWNING_NAMES = ["browning control", "browning knob", "shade control knob", "toast colour dial"]
CANCEL_NAMES = ["cancel button", "stop button", "cancel key"]
TRAY_NAMES = ["crumb tray", "slide-out crumb tray", "crumb drawer"]
TIMER_NAMES = ["timer knob", "toasting timer", "timer dial"]
SELECTOR_NAMES = ["function selector", "toast selector", "mode lever"]
LIGHTER_NAMES = ["lighter button", "shade - key", "lighter key"]
DARKER_NAMES = ["darker button", "shade + key", "darker key"]
DISPLAY_NAMES = ["shade display", "LED display", "display", "countdown display"]
FUNCTION_NAMES = {
    "defrost": ["defrost button", "frozen button", "defrost key"],
    "reheat": ["reheat button", "warm button", "reheat key"],
    "bagel": ["bagel button", "bagel key", "bagel function button"],
}
BREADS = [("bread", "slice of bread"), ("bagel_half", "bagel half"), ("crumpet", "crumpet"),
          ("muffin", "english muffin"), ("waffle", "frozen waffle")]
COLOURS = ["#c0c0c0", "#1e1e1e", "#f3efe6", "#b22222", "#2f4f7f", "#9fb8a0", "#e8d9b0"]


def build(rng: random.Random) -> dict[str, Any]:
    """One toaster: panel style, names, shade range, functions and bread drawn from `rng`."""
    style = rng.choice(["browning_dial", "classic_timer", "digital"])
    body = {"browning_dial": _browning_dial, "classic_timer": _classic_timer, "digital": _digital}[style](rng)
    tray = tk.binary("crumb_tray", tk.pick_name(rng, TRAY_NAMES), "tray", states=("in", "out"),
                     actions=("pull", "push"), labels=("pushed in", "pulled out"),
                     layout={"face": "front", "x": 0.2, "y": 0.9, "w": 0.6, "h": 0.07})
    body["parts"].append(tray)
    food_id, food_name = rng.choice(BREADS)
    slots = rng.choice([2, 2, 2, 4])
    body["objects"] = [{"id": food_id, "name": food_name, "initial": "counter",
                        "locations": ["counter", "toaster_slot"]}]
    body["locations"] = [
        {"id": "counter", "name": "counter"},
        # The carriage must be up to drop bread in or lift it out.
        {"id": "toaster_slot", "name": rng.choice(["toaster slot", "bread slot", "toasting slot"]),
         "access": {"lever": "up"}, "inside": True},
    ]
    watts = rng.choice([800, 850, 900, 1000, 1100] if slots == 2 else [1500, 1600, 1800, 2200])
    width = rng.uniform(0.26, 0.32) if slots == 2 else rng.uniform(0.36, 0.42)
    body["appearance"] = {"shape": rng.choice(["rounded_box", "box"]),
                          "size": [round(width, 3), round(rng.uniform(0.16, 0.22), 3), round(rng.uniform(0.18, 0.22), 3)],
                          "color": rng.choice(COLOURS), "panel": "front", "slots": slots}
    body["specs"] = {"Rated power": f"{watts} W", "Rated voltage": rng.choice(["220-240 V ~ 50/60 Hz", "230 V ~ 50 Hz"]),
                     "Number of slots": str(slots), "Slot width": f"{rng.choice([26, 30, 34, 38])} mm",
                     "Cord length": f"{rng.choice([0.7, 0.8, 0.9, 1.0])} m", "Net weight": f"{rng.choice([1.1, 1.3, 1.6, 2.4])} kg"}
    body["style"] = style
    return body


def _lever(rng: random.Random, *, push_requires: dict | None = None, lift_requires: dict | None = None,
           lift_message: str | None = None, push_message: str | None = None) -> dict[str, Any]:
    """The carriage lever: pushed down to lower the bread, lifted to raise it."""
    lever = tk.binary("lever", tk.pick_name(rng, LEVER_NAMES), "lever", states=("up", "down"),
                      actions=("push", "lift"), labels=("raised", "lowered"),
                      layout={"face": "side", "x": 0.72, "y": 0.12, "w": 0.16, "h": 0.1})
    push, lift = lever["states"]["edges"]
    if push_requires:
        push["requires"] = push_requires
    if push_message:
        push["message"] = push_message
    # Lifting the lever by hand cancels the cycle (where the lever is not held electronically).
    lift["effects"] = {"set": {"status": "idle"}}
    if lift_requires:
        lift["requires"] = lift_requires
    if lift_message:
        lift["message"] = lift_message
    return lever


def _renumber(part: dict[str, Any], prefix: str, start: int) -> None:
    """Rename a knob's detent ids to match its printed numbers (shade_1 ... shade_7)."""
    graph = part["states"]
    mapping = {node["id"]: f"{prefix}_{k + start}" for k, node in enumerate(graph["nodes"])}
    for node in graph["nodes"]:
        node["id"] = mapping[node["id"]]
    for edge in graph["edges"]:
        edge["from"], edge["to"] = mapping[edge["from"]], mapping[edge["to"]]
    graph["initial"] = mapping[graph["initial"]]


def _function_buttons(rng: random.Random, kinds: list[str], x0: float, y0: float) -> list[dict[str, Any]]:
    """Latching function keys with an indicator light, reset after each cycle."""
    parts = []
    for k, kind in enumerate(kinds):
        name = tk.pick_name(rng, FUNCTION_NAMES[kind])
        parts.append(tk.binary(kind, name, "button", states=("off", "on"), actions=("press", "press"),
                               labels=(f"{kind} light off", f"{kind} light on"),
                               layout={"face": "side", "x": x0, "y": round(y0 + k * 0.12, 3), "w": 0.14, "h": 0.08}))
    return parts


def _browning_dial(rng: random.Random) -> dict[str, Any]:
    top = rng.choice([6, 7])
    # Shade k toasts for about 40 s + 25 s per step (a typical manual's shade chart).
    base, per = rng.choice([(40, 25), (45, 30), (30, 30)])
    values = [round((base + per * (k - 1)) / 60, 4) for k in range(1, top + 1)]
    knob = tk.knob("browning", tk.pick_name(rng, BROWNING_NAMES), values, unit="min", quantity="shade",
                   step_angle=rng.choice([30, 36, 40]), labels=[f"shade {k}" for k in range(1, top + 1)],
                   initial_index=rng.choice([2, 3]),
                   layout={"face": "side", "x": 0.4, "y": 0.18, "w": 0.18, "h": 0.18})
    _renumber(knob, "shade", start=1)
    lever = _lever(rng)
    kinds = [k for k in ("defrost", "reheat", "bagel") if rng.random() < 0.6]
    functions = _function_buttons(rng, kinds, 0.42, 0.45)
    reset = {k: "off" for k in kinds}
    cancel = tk.momentary("cancel", tk.pick_name(rng, CANCEL_NAMES), [
        {"action": "press", "when": {"status": "running"},
         "effects": {"set": {"status": "idle", "lever": "up", **reset}}},
    ], layout={"face": "side", "x": 0.12, "y": 0.2, "w": 0.14, "h": 0.08})
    return {
        "parts": [lever, knob, cancel, *functions],
        "variables": [tk.status_var()],
        "logic": {
            "rules": [tk.rule("lever_down_starts_toasting", {"lever": "down", "status": ["idle", "finished"]},
                              {"status": "running"})],
            "program": {"status": "status", "duration": {"part": "browning"},
                        "on_finish": {"set": {"status": "finished", "lever": "up", **reset}}},
        },
    }


def _classic_timer(rng: random.Random) -> dict[str, Any]:
    step = rng.choice([0.5, 1])
    top = rng.choice([4, 5, 6]) if step == 0.5 else rng.choice([6, 8, 10])
    timer = tk.knob("timer", tk.pick_name(rng, TIMER_NAMES), tk.frange(0, top, step), unit="min", quantity="time",
                    step_angle=rng.choice([20, 24, 30]), label=lambda v: tk.minutes_label(v),
                    layout={"face": "front", "x": 0.06, "y": 0.3, "w": 0.2, "h": 0.2})
    zero = timer["states"]["nodes"][0]["id"]
    lever = _lever(rng, push_requires={"timer": {"not": zero}},
                   push_message="set the timer first; the carriage only stays down while the timer runs")
    selector = tk.slider("selector", tk.pick_name(rng, SELECTOR_NAMES),
                         rng.choice([[("toast", "toast"), ("defrost", "defrost"), ("reheat", "reheat")],
                                     [("toast", "toast"), ("frozen", "frozen bread")]]),
                         layout={"face": "front", "x": 0.74, "y": 0.3, "w": 0.18, "h": 0.12})
    return {
        "parts": [lever, timer, selector],
        "variables": [tk.status_var()],
        "logic": {
            "rules": [
                tk.rule("lever_down_starts_toasting", {"lever": "down", "status": ["idle", "finished"]},
                        {"status": "running"}),
                # Turning the timer back to 0 ejects the toast.
                tk.rule("timer_zero_ejects", {"timer": zero, "lever": "down"}, {"lever": "up", "status": "idle"}),
            ],
            "program": {"status": "status", "duration": {"part": "timer"},
                        "on_finish": {"set": {"status": "finished", "lever": "up", "timer": zero}}},
        },
    }


def _digital(rng: random.Random) -> dict[str, Any]:
    top = rng.choice([5, 6, 7])
    shades = [f"s{k}" for k in range(1, top + 1)]
    initial = shades[rng.choice([2, 3]) if top > 4 else 2]
    shade = tk.enum_var("shade", "shade setting", shades, initial)
    shade["display"] = {s: s[1:] for s in shades}
    lighter = tk.momentary("lighter", tk.pick_name(rng, LIGHTER_NAMES), [
        {"action": "press", "when": {"shade": shades[k]}, "effects": {"set": {"shade": shades[k - 1]}}}
        for k in range(1, top)
    ], max_presses=top - 1, layout={"face": "side", "x": 0.12, "y": 0.42, "w": 0.14, "h": 0.08})
    darker = tk.momentary("darker", tk.pick_name(rng, DARKER_NAMES), [
        {"action": "press", "when": {"shade": shades[k]}, "effects": {"set": {"shade": shades[k + 1]}}}
        for k in range(top - 1)
    ], max_presses=top - 1, layout={"face": "side", "x": 0.3, "y": 0.42, "w": 0.14, "h": 0.08})
    lever = _lever(rng, lift_requires={"status": {"not": "running"}},
                   lift_message="the carriage is held down electronically; press Cancel to raise it")
    kinds = rng.choice([["defrost", "reheat", "bagel"], ["bagel", "defrost"], ["defrost", "reheat"]])
    functions = _function_buttons(rng, kinds, 0.55, 0.3)
    for part in functions:  # the function lights show on the display
        for node in part["states"]["nodes"]:
            node["display"] = part["id"].upper() if node["id"] == "on" else ""
    reset = {k: "off" for k in kinds}
    cancel = tk.momentary("cancel", tk.pick_name(rng, CANCEL_NAMES), [
        {"action": "press", "when": {"status": "running"},
         "effects": {"set": {"status": "idle", "lever": "up", **reset}}},
    ], layout={"face": "side", "x": 0.12, "y": 0.2, "w": 0.32, "h": 0.1})
    minutes = rng.choice(["2min30s", "3min", "3min30s"])
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["shade", "status", *kinds],
                         layout={"face": "side", "x": 0.12, "y": 0.55, "w": 0.32, "h": 0.12})
    return {
        "parts": [lever, display, lighter, darker, cancel, *functions],
        "variables": [tk.status_var(), shade],
        "logic": {
            "rules": [tk.rule("lever_down_starts_toasting", {"lever": "down", "status": ["idle", "finished"]},
                              {"status": "running"})],
            "interlocks": [tk.interlock("shade_locked_while_toasting", {"status": "running"},
                                        "the shade cannot be changed once toasting has started",
                                        parts=["lighter", "darker"])],
            "program": {"status": "status", "duration": {"value": minutes},
                        "on_finish": {"set": {"status": "finished", "lever": "up", **reset}}},
        },
    }
