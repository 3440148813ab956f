"""Electric deep fryers, modelled on real deep fryer manuals.

Three styles:

- ``mechanical``: lidded fryers with knobs (DeLonghi Roto/Classic, Tefal Filtra, Breville class):
  a spring lid opened only with the lid-release button, a thermostat knob 130/150-190 C, an
  on/off switch, a 0-30 min minute-minder timer knob and a basket lowered into the oil with an
  external handle while the lid is closed.
- ``digital``: lidded fryers with a touch panel (Tefal Filtra Pro digital, Cuisinart CDF class):
  power key, temperature key cycling 150-190 C, a timer key stepping the frying time, and a
  start/stop key refused until the lid is shut and the basket is down.
- ``open_basket``: lid-less countertop fryers (Presto, Hamilton Beach professional, catering
  single-tank class): power switch, thermostat knob in C or F, basket hooked up or lowered and an
  optional minute-minder timer knob.
"""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library import toolkit as tk
from mage_cli.library.knowledge import CategoryText

CATEGORY = "deep_fryer"
BENCHMARK = True
DISPLAY_NAME = "deep fryer"

# What the manual says about a deep fryer beyond its controls (safety, installation, care, faults, tips).
MANUAL_TEXT = CategoryText(
    activity="frying",
    safety=(
        "Hot oil can cause severe burns. Never move the fryer while the oil is hot.",
        "Never pour water into hot oil and never put wet food into the fryer.",
        "In case of fire, unplug the fryer and cover it with the lid or a fire blanket. Never use water.",
        "Do not fill oil above the MAX mark or below the MIN mark.",
        "Lower the basket slowly to avoid splashes of hot oil.",
        "Change the oil regularly; old oil can catch fire more easily.",
    ),
    placement=("Place the fryer out of reach of children and away from curtains and cupboards.",),
    first_use=("Wash the basket and the oil container with hot soapy water and dry them carefully.",),
    cleaning=(
        "Let the oil cool completely before emptying the fryer.",
        "Wash the basket, the oil container and the lid in hot soapy water.",
        "Replace the grease filter in the lid when it becomes saturated.",
    ),
    maintenance=("Filter the oil after use and store it in a closed container.",),
    trouble=(
        ("The oil foams or overflows", "The food is wet or the oil is old",
         "Dry the food well and change the oil"),
        ("The food is not crispy", "The oil temperature is too low or the basket is overfilled",
         "Wait until the oil has reached the temperature and fry smaller portions"),
    ),
    tips=("Fry small portions at a time so that the oil stays hot.",),
)

LID_NAMES = ["lid", "fryer lid", "filter lid"]
RELEASE_NAMES = ["lid release button", "lid opening button", "lid button"]
THERMO_NAMES = ["thermostat knob", "temperature control", "thermostat dial"]
TIMER_NAMES = ["timer knob", "timer dial", "minute timer"]
BASKET_NAMES = ["basket handle", "basket lift lever", "basket lowering knob"]
ROCKER_NAMES = ["on/off switch", "power switch", "main switch"]
POWER_NAMES = ["power key", "on/off button", "power button"]
TEMP_KEY_NAMES = ["temperature button", "temp key", "temperature select key"]
TIMER_KEY_NAMES = ["timer button", "timer key", "time key"]
START_NAMES = ["start/stop button", "start key", "start/stop key"]
DISPLAY_NAMES = ["display", "digital display", "timer display", "LED display"]
FOODS = [("fries", "chips"), ("fries", "french fries"), ("chicken", "chicken pieces"), ("fish", "battered fish"),
         ("onion_rings", "onion rings"), ("doughnuts", "doughnuts")]
COLOURS = ["#c0c0c0", "#1f1f1f", "#f0f0f0", "#8c8c8c", "#2f3e4e"]


def build(rng: random.Random) -> dict[str, Any]:
    """One deep fryer: style, ranges, names, food and looks drawn from `rng`."""
    style = rng.choice(["mechanical", "digital", "open_basket"])
    body = {"mechanical": _mechanical, "digital": _digital, "open_basket": _open_basket}[style](rng)
    basket = tk.binary("basket", tk.pick_name(rng, BASKET_NAMES), "handle", states=("raised", "lowered"),
                       actions=("lower", "lift"), labels=("basket raised", "basket in oil"),
                       layout={"face": "side", "x": 0.3, "y": 0.2, "w": 0.4, "h": 0.14})
    lidded = style != "open_basket"
    if lidded:
        # Lowering into hot oil is done with the lid shut to avoid splashes.
        basket["states"]["edges"][0]["requires"] = {"lid": "closed"}
        basket["states"]["edges"][0]["message"] = "close the lid before lowering the basket into the oil"
        body["parts"][:0] = _lid(rng)
    body["parts"].append(basket)
    food_id, food_name = rng.choice(FOODS)
    access: dict[str, Any] = {"basket": "raised", **({"lid": "open"} if lidded else {})}
    body["objects"] = [{"id": food_id, "name": food_name, "initial": "counter", "locations": ["counter", "fry_basket"]}]
    body["locations"] = [
        {"id": "counter", "name": rng.choice(["counter", "tray"])},
        {"id": "fry_basket", "name": rng.choice(["frying basket", "basket", "fry basket"]), "access": access,
         "inside": True},
    ]
    litres = rng.choice([1.0, 1.2, 2.0, 2.5, 3.0, 3.5, 4.0])
    watts = 1600 if litres < 1.5 else (2000 if litres < 3 else rng.choice([2200, 3000]))
    body["appearance"] = {"shape": "box", "size": [round(0.22 + litres * 0.04, 3), round(0.3 + litres * 0.03, 3),
                                                   round(0.22 + litres * 0.02, 3)],
                          "color": rng.choice(COLOURS), "panel": "front", "viewing_window": lidded}
    body["specs"] = {"Rated power": f"{watts} W", "Rated voltage": rng.choice(["220-240 V ~ 50/60 Hz", "120 V ~ 60 Hz"]),
                     "Oil capacity": f"{litres} L", "Food capacity": f"{round(litres * 0.4, 1)} kg",
                     "Thermostat range": body.pop("_thermo_range")}
    body["style"] = style
    return body


def _lid(rng: random.Random) -> list[dict[str, Any]]:
    """A spring lid opened by its release button; pressing it shut is the lid's only own edge."""
    lid = tk.door("lid", tk.pick_name(rng, LID_NAMES), kind="lid",
                  layout={"face": "top", "x": 0.08, "y": 0.08, "w": 0.84, "h": 0.72})
    lid["states"]["edges"] = [lid["states"]["edges"][1]]
    lid["states"]["edges"][0]["irreversible"] = True
    release = tk.momentary("lid_release", tk.pick_name(rng, RELEASE_NAMES), [
        {"action": "press", "when": {"lid": "closed"}, "effects": {"set": {"lid": "open"}}},
    ], layout={"face": "top", "x": 0.4, "y": 0.84, "w": 0.2, "h": 0.1})
    return [lid, release]


def _thermostat(rng: random.Random, layout: dict, *, fahrenheit: bool = False) -> tuple[dict[str, Any], str]:
    if fahrenheit:
        low, high, step = rng.choice([(250, 375, 25), (275, 375, 25), (250, 400, 25)])
        unit = "°F"
    else:
        low, high, step = rng.choice([(130, 190, 10), (150, 190, 10), (140, 190, 10), (150, 190, 20)])
        unit = "°C"
    knob = tk.knob("thermostat", tk.pick_name(rng, THERMO_NAMES), tk.frange(low, high, step), unit=unit,
                   quantity="oil temperature", step_angle=rng.choice([30, 36, 40]), label=lambda v: f"{v:g}{unit}",
                   initial_index=rng.randrange(3), layout=layout)
    return knob, f"{low}-{high} {unit}"


def _timer_knob(rng: random.Random, layout: dict) -> tuple[dict[str, Any], str]:
    step, top = rng.choice([(5, 30), (3, 30), (5, 60), (2, 20)])
    timer = tk.knob("timer", tk.pick_name(rng, TIMER_NAMES), tk.frange(0, top, step), unit="min", quantity="time",
                    step_angle=round(300 / (top / step), 3), label=lambda v: tk.minutes_label(v), layout=layout)
    return timer, timer["states"]["nodes"][0]["id"]


def _minute_minder(zero: str) -> dict[str, Any]:
    """A mechanical timer that rings at 0 (it does not switch the heating)."""
    return {
        "rules": [
            tk.rule("timer_runs", {"timer": {"not": zero}, "status": ["idle", "finished"]}, {"status": "running"}),
            tk.rule("timer_back_to_zero", {"timer": zero, "status": "running"}, {"status": "idle"}),
        ],
        "program": {"status": "status", "duration": {"part": "timer"},
                    "on_finish": {"set": {"status": "finished", "timer": zero}}},
    }


def _mechanical(rng: random.Random) -> dict[str, Any]:
    thermo, thermo_range = _thermostat(rng, {"face": "front", "x": 0.12, "y": 0.3, "w": 0.18, "h": 0.24})
    timer, zero = _timer_knob(rng, {"face": "front", "x": 0.7, "y": 0.3, "w": 0.18, "h": 0.24})
    rocker = tk.rocker("power", tk.pick_name(rng, ROCKER_NAMES), labels=("O", "I"),
                       layout={"face": "front", "x": 0.44, "y": 0.34, "w": 0.12, "h": 0.16})
    return {"parts": [rocker, thermo, timer], "variables": [tk.status_var()], "logic": _minute_minder(zero),
            "_thermo_range": thermo_range}


def _digital(rng: random.Random) -> dict[str, Any]:
    temps = rng.choice([[150, 160, 170, 180, 190], [140, 150, 160, 170, 180, 190], [150, 170, 190]])
    power = tk.power_button("power", tk.pick_name(rng, POWER_NAMES), effects_off={"set": {"status": "idle"}},
                            layout={"face": "front", "x": 0.08, "y": 0.32, "w": 0.14, "h": 0.14})
    temp = tk.cyclic_button("temp", tk.pick_name(rng, TEMP_KEY_NAMES), [(f"c{t}", f"{t}°C") for t in temps],
                            initial=f"c{temps[-1]}" if rng.random() < 0.5 else None,
                            layout={"face": "front", "x": 0.3, "y": 0.32, "w": 0.14, "h": 0.14})
    step, top = rng.choice([(1, 12), (2, 20), (1, 15)])
    minutes = list(range(step, top + 1, step))
    timer = tk.cyclic_button("timer", tk.pick_name(rng, TIMER_KEY_NAMES),
                             [(f"m{m}", tk.minutes_label(m)) for m in minutes],
                             initial=f"m{rng.choice([m for m in minutes if 4 <= m <= 10])}",
                             requires={"status": ["idle", "finished"]},
                             layout={"face": "front", "x": 0.52, "y": 0.32, "w": 0.14, "h": 0.14})
    timer["states"]["unit"] = "min"
    timer["states"]["quantity"] = "frying time"
    for node, m in zip(timer["states"]["nodes"], minutes):
        node["value"] = m
    start = tk.momentary("start", tk.pick_name(rng, START_NAMES), [
        {"action": "press", "when": {"status": ["idle", "finished"]}, "requires": {"lid": "closed", "basket": "lowered"},
         "message": "close the lid and lower the basket first", "effects": {"set": {"status": "running"}}},
        {"action": "press", "when": {"status": "running"}, "effects": {"set": {"status": "idle"}}},
    ], max_presses=2, layout={"face": "front", "x": 0.74, "y": 0.32, "w": 0.16, "h": 0.14})
    display = tk.display("display", tk.pick_name(rng, DISPLAY_NAMES), ["timer", "temp", "status"], lit={"power": "on"},
                         layout={"face": "front", "x": 0.3, "y": 0.08, "w": 0.4, "h": 0.18})
    return {
        "parts": [power, display, temp, timer, start],
        "variables": [tk.status_var()],
        "logic": {
            "interlocks": [tk.interlock("power_off_blocks_keys", {"power": "off"},
                                        "the fryer is off; press the power key first",
                                        all_except=["power", "lid", "lid_release", "basket"])],
            "rules": [tk.rule("basket_raised_stops_timer", {"basket": "raised", "status": "running"}, {"status": "idle"})],
            "program": {"status": "status", "duration": {"part": "timer"}, "on_finish": {"set": {"status": "finished"}}},
        },
        "_thermo_range": f"{temps[0]}-{temps[-1]} °C",
    }


def _open_basket(rng: random.Random) -> dict[str, Any]:
    fahrenheit = rng.random() < 0.5
    thermo, thermo_range = _thermostat(rng, {"face": "front", "x": 0.1, "y": 0.3, "w": 0.18, "h": 0.24},
                                       fahrenheit=fahrenheit)
    rocker = tk.rocker("power", tk.pick_name(rng, ROCKER_NAMES), labels=("O", "I"),
                       layout={"face": "front", "x": 0.42, "y": 0.34, "w": 0.12, "h": 0.16})
    parts = [rocker, thermo]
    variables: list[dict[str, Any]] = []
    logic: dict[str, Any] = {}
    if rng.random() < 0.6:
        timer, zero = _timer_knob(rng, {"face": "front", "x": 0.72, "y": 0.3, "w": 0.18, "h": 0.24})
        parts.append(timer)
        variables.append(tk.status_var())
        logic = _minute_minder(zero)
    return {"parts": parts, "variables": variables, "logic": logic, "_thermo_range": thermo_range}
