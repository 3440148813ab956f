"""Countertop ice makers: bullet-ice machines with a size button or slide switch, and nugget-ice
machines with a removable side water tank.

Modelled on common countertop ice maker manuals (Igloo, Frigidaire EFIC and GE Opal style): a
power button, an ice size select button (S/L or S/M/L) with indicator lights, a lid over the
water reservoir and ice basket, a drain plug at the base, an "add water" light that comes on
when the reservoir is empty and an "ice full" light that stops ice making until the basket is
emptied; nugget machines run from a side tank that is lifted out and filled at the sink.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "ice_maker"
BENCHMARK = True
DISPLAY_NAME = "ice maker"

# What the manual says about a ice maker beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="ice making",
    heat=False,
    safety=(
        "Use only drinking water in the water reservoir.",
        "Do not tilt the ice maker by more than 45 degrees, and wait 2 hours after transport before "
        "switching it on so that the refrigerant can settle.",
        "This appliance contains a flammable refrigerant. Do not damage the refrigerant circuit and keep "
        "open flames away.",
        "Do not use the ice scoop or your hands to reach into the ice maker while it is operating.",
        "Do not put anything other than water in the reservoir.",
    ),
    placement=(
        "Leave at least 15 cm of space around the ice maker for ventilation.",
        "Keep the ice maker out of direct sunlight and away from sources of heat.",
    ),
    first_use=(
        "Clean the reservoir, the ice basket and the scoop with warm water and a little mild detergent.",
        "Discard the first batches of ice.",
    ),
    cleaning=(
        "Empty the reservoir and the ice basket and wipe them dry when the ice maker is not in use.",
        "Clean the reservoir with a solution of water and vinegar once a month and rinse thoroughly.",
    ),
    maintenance=("Drain all water through the drain plug before storing the ice maker.",),
    trouble=(
        ("No ice is made", "The water level in the reservoir is too low",
         "Fill the reservoir up to the MAX mark"),
        ("The ice cubes stick together", "The ice basket is full or the room is too warm",
         "Empty the ice basket regularly and shake the cubes apart"),
    ),
    tips=(
        "Use chilled water to speed up the first cycles.",
        "Choose small cubes for drinks and large cubes when you need the ice to last longer.",
    ),
)

POWER_NAMES = ["power button", "on/off button", "ON/OFF key"]
ROCKER_NAMES = ["power switch", "main switch", "on/off switch"]
SIZE_NAMES = ["ice size button", "select button", "size select key"]
SLIDER_NAMES = ["ice size switch", "cube size selector", "size slide switch"]
LID_NAMES = ["lid", "top lid", "viewing lid"]
BASKET_NAMES = ["ice basket", "ice tray", "ice bucket"]
BIN_DOOR_NAMES = ["front door", "ice door", "bin door"]
BIN_NAMES = ["ice bin", "ice drawer", "ice storage bin"]
PLUG_NAMES = ["drain plug", "drain cap", "water drain plug"]
JUG_NAMES = ["water jug", "jug of water", "measuring jug", "water bottle"]
TANK_NAMES = ["water tank", "side tank", "water reservoir tank"]
RESERVOIR_NAMES = ["water reservoir", "reservoir", "water tank opening"]
SINK_NAMES = ["sink", "kitchen tap", "sink tap"]
COUNTER_NAMES = ["counter", "worktop", "countertop"]
DISPLAY_NAMES = ["indicator panel", "display", "LED indicator panel", "control panel display"]
DISPLAY_LAYOUT = {"bullet_button": (0.55, 0.06, 0.32, 0.14), "bullet_slider": (0.64, 0.06, 0.24, 0.12),
                  "nugget_tank": (0.64, 0.08, 0.24, 0.14)}




def _indicator_rules(power: str, container: str, in_place: str) -> list[dict[str, Any]]:
    """The ice-making cycle and the two indicator lights, as reactive rules."""
    return [
        tk.rule("container_out_stops", {container: {"not": in_place}, "status": "running"}, {"status": "idle"}),
        tk.rule("power_off_lights", {power: "off"}, {"add_water_light": "off", "ice_full_light": "off"}),
        tk.rule("add_water_light_on", {power: "on", "water": "empty"}, {"add_water_light": "on"}),
        tk.rule("add_water_light_off", {"water": "filled"}, {"add_water_light": "off"}),
        tk.rule("ice_full_light_on", {power: "on", "ice": "full"}, {"ice_full_light": "on"}),
        tk.rule("ice_full_light_off", {"ice": "empty"}, {"ice_full_light": "off"}),
        tk.rule("no_water_stops", {"water": "empty", "status": "running"}, {"status": "idle"}),
        tk.rule("emptied_basket_resets", {"ice": "empty", "status": "finished"}, {"status": "idle"}),
        tk.rule("ice_making_starts", {power: "on", "water": "filled", "ice": "empty", "status": "idle",
                                      container: in_place},
                {"status": "running"}),
    ]


def _variables() -> list[dict[str, Any]]:
    add_water = tk.enum_var("add_water_light", "add water indicator", ["off", "on"])
    add_water["display"] = {"on": "ADD WATER"}
    ice_full = tk.enum_var("ice_full_light", "ice full indicator", ["off", "on"])
    ice_full["display"] = {"on": "ICE FULL"}
    return [tk.status_var(),
            tk.enum_var("water", "water in reservoir", ["empty", "filled"]),
            tk.enum_var("ice", "ice in basket", ["empty", "full"]),
            add_water, ice_full]


def build(rng: random.Random) -> dict[str, Any]:
    """One ice maker: machine type, controls and names drawn from `rng`."""
    style = rng.choice(["bullet_button", "bullet_slider", "nugget_tank"])
    body = {"bullet_button": _bullet_button, "bullet_slider": _bullet_slider, "nugget_tank": _nugget}[style](rng)
    shows = (["ice_size"] if style != "nugget_tank" else []) + ["status", "add_water_light", "ice_full_light"]
    body["parts"].insert(1, tk.display("indicators", tk.pick_name(rng, DISPLAY_NAMES), shows, lit={"power": "on"},
                                       layout=tk.lay("top", *DISPLAY_LAYOUT[style])))
    counter = tk.pick_name(rng, COUNTER_NAMES)
    if style == "nugget_tank":
        body["objects"] = [{"id": "water_tank", "name": tk.pick_name(rng, TANK_NAMES), "initial": "tank_dock",
                            "locations": ["tank_dock", "sink"]}]
        body["locations"] = [{"id": "tank_dock", "name": rng.choice(["tank dock", "tank holder"])},
                             {"id": "sink", "name": tk.pick_name(rng, SINK_NAMES)}]
        size = [round(rng.uniform(0.26, 0.3), 3), round(rng.uniform(0.38, 0.44), 3), round(rng.uniform(0.38, 0.44), 3)]
        daily = rng.choice([11, 12, 13])
        capacity = rng.choice([2.8, 3.0])
    else:
        body["objects"] = [{"id": "water_jug", "name": tk.pick_name(rng, JUG_NAMES), "initial": "counter",
                            "locations": ["counter", "reservoir"]}]
        body["locations"] = [{"id": "counter", "name": counter},
                             {"id": "reservoir", "name": tk.pick_name(rng, RESERVOIR_NAMES), "access": {"lid": "open"},
                              "inside": True}]
        size = [round(rng.uniform(0.22, 0.26), 3), round(rng.uniform(0.3, 0.36), 3), round(rng.uniform(0.31, 0.36), 3)]
        daily = rng.choice([12, 15, 18, 20])
        capacity = rng.choice([1.5, 1.8, 2.0, 2.2])
    body["appearance"] = {"shape": "box", "size": size, "panel": "top",
                          "color": rng.choice(["#1f1f1f", "#e8e8e8", "#b0b3b8", "#c0392b", "#2e86c1"])}
    body["specs"] = {"Ice production": f"{daily} kg per 24 h", "Water reservoir capacity": f"{capacity:g} L",
                     "Rated power": f"{rng.choice([100, 110, 120, 150])} W",
                     "Rated voltage": rng.choice(["220-240 V ~ 50 Hz", "120 V ~ 60 Hz"]),
                     "Refrigerant": rng.choice(["R600a", "R290"]),
                     "Ambient temperature": "10-32 °C"}
    body["style"] = style
    return body


def _bullet_common(rng: random.Random, power: dict[str, Any], size: dict[str, Any]) -> dict[str, Any]:
    lid = tk.door("lid", tk.pick_name(rng, LID_NAMES), kind="lid", layout=tk.lay("top", 0.1, 0.32, 0.8, 0.62))
    basket = tk.binary("ice_basket", tk.pick_name(rng, BASKET_NAMES), "tray", states=("in_place", "lifted_out"),
                       actions=("lift", "lower"), labels=("in place", "lifted out"), requires={"lid": "open"},
                       effects=({"set": {"ice": "empty"}}, None),
                       layout={**tk.lay("top", 0.18, 0.4, 0.64, 0.5), "behind": "lid"})
    tk.explain(basket, "open the lid to reach the ice basket")
    parts = [power, size, lid, basket]
    rules = _indicator_rules("power", "ice_basket", "in_place")
    if rng.random() < 0.5:
        parts.append(tk.binary("drain_plug", tk.pick_name(rng, PLUG_NAMES), "other", states=("fitted", "pulled_out"),
                               actions=("pull", "push"), layout=tk.lay("front", 0.44, 0.88, 0.12, 0.08)))
        rules.insert(0, tk.rule("drain_open_empties", {"drain_plug": "pulled_out"}, {"water": "empty"}))
    rules.insert(0, tk.rule("jug_pours_water", {"water_jug": ["held:reservoir", "reservoir"]}, {"water": "filled"}))
    return {
        "parts": parts, "variables": _variables(),
        "logic": {"rules": rules,
                  "program": {"status": "status", "duration": {"part": "ice_size"},
                              "on_finish": {"set": {"status": "finished", "ice": "full", "water": "empty"}}}},
    }


def _sizes(rng: random.Random) -> tuple[list[tuple[str, str]], list[float]]:
    if rng.random() < 0.5:
        return [("small", "S"), ("large", "L")], [float(rng.choice([6, 7])), float(rng.choice([9, 10, 12]))]
    return ([("small", "S"), ("medium", "M"), ("large", "L")],
            [float(rng.choice([6, 7])), float(rng.choice([8, 9])), float(rng.choice([10, 12, 13]))])


def _bullet_button(rng: random.Random) -> dict[str, Any]:
    """Bullet-ice machine with a power button and an ice size button on the top panel."""
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}},
                            layout=tk.lay("top", 0.12, 0.06, 0.14, 0.12))
    options, minutes = _sizes(rng)
    size = tk.cyclic_button("ice_size", tk.pick_name(rng, SIZE_NAMES), options,
                            layout=tk.lay("top", 0.34, 0.06, 0.14, 0.12))
    size["states"]["unit"] = "min"
    for node, value in zip(size["states"]["nodes"], minutes):
        node["value"] = value
    body = _bullet_common(rng, power, size)
    body["logic"]["interlocks"] = [tk.interlock("power_off_blocks_select", {"power": "off"},
                                                "the ice maker is off; press the power button first",
                                                parts=["ice_size"])]
    return body


def _bullet_slider(rng: random.Random) -> dict[str, Any]:
    """Bullet-ice machine with a rocker power switch and a cube size slide switch."""
    power = tk.binary("power", tk.pick_name(rng, ROCKER_NAMES), "switch", states=("off", "on"),
                      actions=("toggle", "toggle"), effects=(None, {"set": {"status": "idle"}}),
                      layout=tk.lay("side", 0.7, 0.75, 0.12, 0.1))
    options, minutes = _sizes(rng)
    size = tk.slider("ice_size", tk.pick_name(rng, SLIDER_NAMES), options, kind="slider",
                     requires={"status": ["idle", "finished"]}, layout=tk.lay("top", 0.3, 0.07, 0.3, 0.1))
    size["states"]["unit"] = "min"
    for node, value in zip(size["states"]["nodes"], minutes):
        node["value"] = value
    if rng.random() < 0.5:
        size["states"]["initial"] = options[-1][0]
    for edge in size["states"]["edges"]:
        edge["message"] = "the size can only be changed between ice-making cycles"
    return _bullet_common(rng, power, size)


def _nugget(rng: random.Random) -> dict[str, Any]:
    """Nugget-ice machine: power button, pull-out ice bin and a removable side water tank."""
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}},
                            layout=tk.lay("top", 0.4, 0.08, 0.2, 0.14))
    door = tk.door("bin_door", tk.pick_name(rng, BIN_DOOR_NAMES), layout=tk.lay("front", 0.1, 0.4, 0.8, 0.55))
    ice_bin = tk.binary("ice_bin", tk.pick_name(rng, BIN_NAMES), "drawer", states=("pushed_in", "pulled_out"),
                        actions=("pull", "push"), labels=("pushed in", "pulled out"), requires={"bin_door": "open"},
                        effects=({"set": {"ice": "empty"}}, None),
                        layout={**tk.lay("front", 0.15, 0.45, 0.7, 0.45), "behind": "bin_door"})
    tk.explain(ice_bin, "open the front door to reach the ice bin")
    door["states"]["edges"][1]["requires"] = {"ice_bin": "pushed_in"}
    door["states"]["edges"][1]["message"] = "push the ice bin back in before closing the door"
    parts = [power, door, ice_bin]
    if rng.random() < 0.5:
        parts.append(tk.binary("light", rng.choice(["night light button", "light ring button"]), "button",
                               states=("dark", "lit"), actions=("press", "press"),
                               layout=tk.lay("top", 0.4, 0.3, 0.2, 0.1)))
    rules = [tk.rule("tank_filled_at_sink", {"water_tank": ["held:sink", "sink"]}, {"water": "filled"}),
             tk.rule("tank_removed_stops", {"water_tank": {"not": "tank_dock"}, "status": "running"}, {"status": "idle"})]
    rules += _indicator_rules("power", "ice_bin", "pushed_in")
    start = next(r for r in rules if r["id"] == "ice_making_starts")
    start["when"]["water_tank"] = "tank_dock"
    minutes = rng.choice(["15min", "20min", "25min"])
    return {
        "parts": parts, "variables": _variables(),
        "logic": {"rules": rules,
                  "program": {"status": "status", "duration": {"value": minutes},
                              "on_finish": {"set": {"status": "finished", "ice": "full", "water": "empty"}}}},
    }
