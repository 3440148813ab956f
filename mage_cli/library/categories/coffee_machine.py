"""Coffee machines: a bean-to-cup machine with flavour and quantity dials, a bean-to-cup machine
with drink keys, and a pump espresso machine with a function knob and a portafilter.

Modelled on real manuals, chiefly the De'Longhi ESAM3300 (on/off button, coffee flavour dial from
weak to strong, coffee quantity dial from short to long, one-cup and two-cup buttons that also stop
the delivery, a steam knob, a removable water tank, a removable drip tray that carries the cup
grid, delivery stops when the water tank is taken out) and common manual espresso machines
(function selector standby/coffee/steam, filter holder locked into the group head, ~30 s shots).
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "coffee_machine"
BENCHMARK = True
DISPLAY_NAME = "coffee machine"

# What the manual says about a coffee machine beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="brewing",
    safety=(
        "Hot water and steam come out of the spout and the steam wand. Keep your hands away from them.",
        "Never remove the filter holder or open the brewing unit during brewing.",
        "Fill the water tank with fresh cold water only; never use milk or other liquids.",
        "Do not operate the machine without water in the tank.",
        "The hot plate and the outlets remain hot for a while after use.",
    ),
    placement=("Place the machine on a flat surface at least 10 cm from the wall.",),
    first_use=(
        "Rinse the water tank and fill it with fresh water.",
        "Run two tank fillings of water through the machine without coffee to rinse the system.",
    ),
    cleaning=(
        "Empty the drip tray and the grounds container daily.",
        "Rinse the filter holder and the filter after each use.",
        "Clean the steam wand immediately after frothing milk by letting out steam and wiping it.",
    ),
    maintenance=(
        "Descale the machine regularly, depending on the water hardness, with a suitable descaler.",
        "Change the water filter as recommended to reduce scale deposits.",
    ),
    trouble=(
        ("Coffee runs out slowly or not at all", "The coffee is ground too finely or the machine is scaled",
         "Use a coarser grind and descale the machine"),
        ("The coffee is not hot enough", "The cups were cold", "Preheat the cups with hot water"),
    ),
    tips=("Use freshly ground coffee for the best aroma.", "Preheat the cups for hotter coffee."),
)

POWER_NAMES = ["on/off button", "power button", "standby button"]
ROCKER_NAMES = ["power switch", "main switch", "on/off switch"]
FLAVOUR_NAMES = ["coffee flavour dial", "coffee strength dial", "aroma dial", "strength selector"]
QUANTITY_NAMES = ["coffee quantity dial", "cup size knob", "quantity selector"]
STEAM_NAMES = ["steam knob", "steam/hot water knob", "steam dial"]
TANK_NAMES = ["water tank", "water reservoir", "removable water tank"]
TRAY_NAMES = ["drip tray", "drip tray with cup grid", "drip pan"]
ONE_NAMES = ["one cup button", "1 cup button", "single cup button"]
TWO_NAMES = ["two cup button", "2 cups button", "double cup button"]
AROMA_NAMES = ["aroma button", "strength button", "coffee strength button"]
FUNCTION_NAMES = ["function knob", "selector knob", "control knob"]
CUP_NAMES = ["coffee cup", "espresso cup", "mug", "cappuccino cup"]
PORTAFILTER_NAMES = ["portafilter", "filter holder"]
GROUP_NAMES = ["group head", "boiler outlet"]
CUP_PLACE_NAMES = ["cup grid", "cup support", "spout position"]
COUNTER_NAMES = ["counter", "worktop", "kitchen counter"]
DISPLAY_NAMES = ["display", "text display", "control panel display", "LCD display"]
NOT_BREWING = "wait until the delivery has finished or stop it first"




def _tank_and_tray(rng: random.Random) -> list[dict[str, Any]]:
    tank = tk.binary("water_tank", tk.pick_name(rng, TANK_NAMES), "other", states=("fitted", "removed"),
                     actions=("lift", "lower"), labels=("fitted", "lifted out"), layout=tk.lay("side", 0.55, 0.1, 0.4, 0.6))
    tray = tk.binary("drip_tray", tk.pick_name(rng, TRAY_NAMES), "tray", states=("pushed_in", "pulled_out"),
                     actions=("pull", "push"), labels=("pushed in", "pulled out"), layout=tk.lay("front", 0.25, 0.86, 0.5, 0.1))
    pull = tray["states"]["edges"][0]
    pull["requires"] = {"cup": {"not": "cup_grid"}}
    pull["message"] = "take the cup off the cup grid first"
    return [tank, tray]


def _row(parts: list[dict[str, Any]], y: float, x0: float = 0.08, x1: float = 0.92) -> None:
    count = len(parts)
    for k, part in enumerate(parts):
        cx = x0 + (x1 - x0) * (k + 0.5) / count
        size = 0.12 if part["kind"] in ("dial", "knob") else 0.09
        part["layout"] = tk.lay("front", cx - size / 2, y, size, 0.1 if part["kind"] in ("dial", "knob") else 0.06)


def _brew_button(pid: str, name: str, cups: str, ready: dict[str, Any], message: str) -> dict[str, Any]:
    """A cup key: starts a delivery when idle and stops the running one when pressed again."""
    return tk.momentary(pid, name, [
        {"action": "press", "when": {"status": "running", "cups": cups}, "effects": {"set": {"status": "idle"}}},
        {"action": "press", "when": {"status": ["idle", "finished"]}, "requires": ready, "message": message,
         "effects": {"set": {"status": "running", "cups": cups}}},
    ])


def build(rng: random.Random) -> dict[str, Any]:
    """One coffee machine: type, controls, names and ranges drawn from `rng`."""
    style = rng.choice(["bean_to_cup_dials", "bean_to_cup_keys", "pump_espresso"])
    body = {"bean_to_cup_dials": _dials, "bean_to_cup_keys": _keys, "pump_espresso": _pump}[style](rng)
    cup_place = tk.pick_name(rng, CUP_PLACE_NAMES)
    body["objects"] = [{"id": "cup", "name": tk.pick_name(rng, CUP_NAMES), "initial": "counter",
                        "locations": ["counter", "cup_grid"]}] + body.pop("_objects", [])
    body["locations"] = [{"id": "counter", "name": tk.pick_name(rng, COUNTER_NAMES)},
                         {"id": "cup_grid", "name": cup_place, "access": {"drip_tray": "pushed_in"}}] + body.pop("_locations", [])
    pump = style == "pump_espresso"
    size = ([round(rng.uniform(0.15, 0.24), 3), round(rng.uniform(0.25, 0.3), 3), round(rng.uniform(0.28, 0.31), 3)] if pump
            else [round(rng.uniform(0.24, 0.3), 3), round(rng.uniform(0.36, 0.44), 3), round(rng.uniform(0.33, 0.36), 3)])
    body["appearance"] = {"shape": "box", "size": size, "panel": "front",
                          "color": rng.choice(["#1a1a1a", "#c8c8c8", "#7a7d80", "#f0ece4", "#8b0000"])}
    body["specs"] = {"Rated power": f"{rng.choice([1100, 1350, 1450]) if not pump else rng.choice([1050, 1100, 1300])} W",
                     "Rated voltage": rng.choice(["220-240 V ~ 50/60 Hz", "120 V ~ 60 Hz"]),
                     "Pump pressure": f"{rng.choice([15, 15, 19])} bar",
                     "Water tank capacity": f"{rng.choice([1.1, 1.5, 1.8])} L",
                     "Dimensions W x D x H": f"{round(size[0] * 1000)} x {round(size[1] * 1000)} x {round(size[2] * 1000)} mm"}
    if not pump:
        body["specs"]["Bean container capacity"] = f"{rng.choice([200, 250, 300])} g"
    body["style"] = style
    return body


def _ready(message_parts: dict[str, Any]) -> dict[str, Any]:
    return {"water_tank": "fitted", "drip_tray": "pushed_in", **message_parts}


def _power_off_lock() -> dict[str, Any]:
    return tk.interlock("power_off_blocks_panel", {"power": "off"}, "the machine is off; press the on/off button first",
                        all_except=["power", "water_tank", "drip_tray"])


def _delivery_rules() -> list[dict[str, Any]]:
    return [tk.rule("tank_removed_stops", {"water_tank": "removed", "status": "running"}, {"status": "idle"}),
            tk.rule("tray_removed_stops", {"drip_tray": "pulled_out", "status": "running"}, {"status": "idle"})]


def _dials(rng: random.Random) -> dict[str, Any]:
    """ESAM3300-style panel: on/off, flavour dial, quantity dial, one/two cup keys, steam knob."""
    not_brewing = {"status": ["idle", "finished"]}
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}})
    flavour_sets = [[("extra_mild", "extra mild"), ("mild", "mild"), ("normal", "normal"), ("strong", "strong"),
                     ("extra_strong", "extra strong")],
                    [("weak", "weak"), ("normal", "normal"), ("strong", "strong")],
                    [(f"beans_{k}", f"{k} bean" + ("s" if k > 1 else "")) for k in range(1, 6)]]
    flavour = tk.dial("flavour", tk.pick_name(rng, FLAVOUR_NAMES), rng.choice(flavour_sets),
                      step_angle=rng.choice([45, 60]), wrap=False)
    flavour["states"]["initial"] = flavour["states"]["nodes"][len(flavour["states"]["nodes"]) // 2]["id"]
    volumes = rng.choice([[30, 60, 90, 120, 150, 180], [25, 40, 60, 90, 120], [30, 50, 80, 110, 140, 170, 200]])
    quantity = tk.knob("quantity", tk.pick_name(rng, QUANTITY_NAMES), [float(v) for v in volumes], unit="ml",
                       quantity="volume", step_angle=rng.choice([30, 40]), label=lambda v: f"{v:g} ml",
                       initial_index=2, requires=not_brewing)
    tk.explain(quantity, NOT_BREWING)
    steam = tk.dial("steam", tk.pick_name(rng, STEAM_NAMES), [("closed", "closed"), ("open", "steam open")],
                    step_angle=180, wrap=False, increase="counterclockwise")
    ready = _ready({"steam": "closed"})
    message = "fit the water tank and drip tray and close the steam knob first"
    one = _brew_button("one_cup", tk.pick_name(rng, ONE_NAMES), "one", ready, message)
    two = _brew_button("two_cups", tk.pick_name(rng, TWO_NAMES), "two", ready, message)
    panel = [power, one, two, flavour, quantity]
    if rng.random() < 0.4:
        panel.append(tk.binary("ground_coffee", rng.choice(["ground coffee button", "pre-ground button"]), "button",
                               states=("beans", "pre_ground"), actions=("press", "press"),
                               labels=("coffee beans", "pre-ground coffee"), requires={"status": ["idle", "finished"]}))
        tk.explain(panel[-1], NOT_BREWING)
    _row(panel, 0.06)
    steam["layout"] = tk.lay("side", 0.1, 0.1, 0.18, 0.14)
    return {
        "parts": [*panel, steam, *_tank_and_tray(rng)],
        "variables": [tk.status_var(), tk.enum_var("cups", "cups being made", ["one", "two"])],
        "logic": {
            "interlocks": [_power_off_lock()],
            "rules": _delivery_rules(),
            "program": {"status": "status", "duration": {"value": rng.choice(["40s", "45s", "1min"])},
                        "on_finish": {"set": {"status": "finished"}}},
        },
    }


def _keys(rng: random.Random) -> dict[str, Any]:
    """Touch-key bean-to-cup machine: drink keys, an aroma key cycling the strength, optional hot water."""
    levels = rng.choice([[("mild", "mild aroma"), ("medium", "medium aroma"), ("strong", "strong aroma")],
                         [("aroma_1", "1 bean"), ("aroma_2", "2 beans"), ("aroma_3", "3 beans")],
                         [("extra_mild", "extra mild"), ("mild", "mild"), ("normal", "normal"), ("strong", "strong"),
                          ("extra_strong", "extra strong")]])
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}})
    aroma = tk.explain(tk.cyclic_button("aroma", tk.pick_name(rng, AROMA_NAMES), levels,
                                      requires={"status": ["idle", "finished"]}), NOT_BREWING)
    drinks = rng.choice([[("espresso", "espresso"), ("coffee", "coffee")],
                         [("espresso", "espresso"), ("coffee", "coffee"), ("lungo", "lungo")],
                         [("espresso", "espresso"), ("americano", "americano"), ("long_coffee", "long coffee")]])
    if rng.random() < 0.4:
        drinks.append(("hot_water", "hot water"))
    ready = _ready({})
    message = "fit the water tank and push the drip tray in first"
    keys = [_brew_button(f"{did}_button", f"{label} button", did, ready, message) for did, label in drinks]
    panel = [power, aroma, *keys]
    _row(panel, 0.06)
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["status", "aroma", "cups"], lit={"power": "on"},
                         layout=tk.lay("front", 0.3, 0.2, 0.4, 0.12))
    status = tk.status_var()
    status["display"] = {"idle": "READY", "running": "BREWING", "finished": "ENJOY"}  # the text display's words
    return {
        "parts": [*panel, display, *_tank_and_tray(rng)],
        "variables": [status, tk.enum_var("cups", "drink being made", [d for d, _ in drinks])],
        "logic": {
            "interlocks": [_power_off_lock()],
            "rules": _delivery_rules(),
            "program": {"status": "status", "duration": {"value": rng.choice(["45s", "1min", "1min15s"])},
                        "on_finish": {"set": {"status": "finished"}}},
        },
    }


def _pump(rng: random.Random) -> dict[str, Any]:
    """Pump espresso machine: power switch, function knob standby/coffee/steam, portafilter."""
    if rng.random() < 0.5:
        power = tk.rocker("power", tk.pick_name(rng, ROCKER_NAMES))
        power["states"]["edges"][1]["effects"] = {"set": {"status": "idle"}}
    else:
        power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}})
    positions = [("steam", "steam"), ("standby", "standby"), ("coffee", "coffee")]
    if rng.random() < 0.4:
        # Some machines have a separate hot-water position beyond steam.
        positions.insert(0, ("hot_water", "hot water"))
    knob = tk.dial("function", tk.pick_name(rng, FUNCTION_NAMES), positions, step_angle=rng.choice([45, 60, 90]),
                   wrap=False)
    knob["states"]["initial"] = "standby"
    for edge in knob["states"]["edges"]:
        if edge["to"] == "coffee":
            edge["requires"] = {"portafilter": "group_head"}
            edge["message"] = "lock the filter holder into the group head first"
    panel = [power, knob]
    _row(panel, 0.06, 0.2, 0.8)
    return {
        "parts": [*panel, *_tank_and_tray(rng)],
        "variables": [tk.status_var()],
        "_objects": [{"id": "portafilter", "name": tk.pick_name(rng, PORTAFILTER_NAMES), "initial": "counter",
                      "locations": ["counter", "group_head"]}],
        "_locations": [{"id": "group_head", "name": tk.pick_name(rng, GROUP_NAMES),
                        "access": {"status": ["idle", "finished"]}}],
        "logic": {
            "rules": [
                tk.rule("tank_removed_stops", {"water_tank": "removed", "status": "running"}, {"status": "idle"}),
                tk.rule("knob_back_ends_shot", {"function": {"not": "coffee"}, "status": ["running", "finished"]},
                        {"status": "idle"}),
                tk.rule("coffee_position_pumps", {"function": "coffee", "power": "on", "water_tank": "fitted",
                                                  "portafilter": "group_head", "status": "idle"}, {"status": "running"}),
            ],
            "program": {"status": "status", "duration": {"value": rng.choice(["25s", "30s"])},
                        "on_finish": {"set": {"status": "finished"}}},
        },
    }

