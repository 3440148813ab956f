"""What each part of an appliance is for, derived from its HAG: access, settings, duration, toggles, lock."""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from mage_cli.hag.numeric import Numeric
from mage_cli.sim.symbolic.engine import Simulator

DIGIT_TIMES = ("30", "45", "100", "130", "200", "230", "300", "400", "500", "1000")  # mm:ss as typed


@dataclass(frozen=True)
class Roles:
    """Component ids by role."""

    access: tuple[str, ...]          # binary parts that guard an inside location
    settings: tuple[str, ...]        # discrete/continuous parts a task may set, then numeric variables (v2) keys move
    duration_part: str | None        # the knob whose position is the program time
    duration_var: str | None         # the digits (or v2 duration) variable that is the program time
    toggles: tuple[str, ...]         # other binary parts (power switch, lever)
    lock: str | None                 # an enum lock variable with off/on values
    inside: dict[str, tuple[str, ...]]  # object id -> locations other than where it starts


def roles_of(sim: Simulator) -> Roles:
    """Classify the components of one appliance."""
    hag = sim.hag
    access = []
    for loc in hag.locations:
        for comp in loc.access:
            if comp in sim.parts and comp not in access:
                access.append(comp)
    program = hag.program
    duration_part = program.duration.get("part") if program else None
    duration_var = program.duration.get("variable") if program else None
    touched = set()
    for rule in hag.rules:
        touched |= rule.effects.touched()
    if program is not None:  # parts that change what Start does (a delay timer) are not free settings
        for part in hag.parts:
            for edge in part.edges:
                if program.status in edge.effects.set:
                    touched |= set(edge.when) - {program.status}
    settings = tuple(p.id for p in hag.parts
                     if p.type in ("discrete", "continuous") and p.id != duration_part and p.id not in access
                     and p.kind != "display" and len(p.nodes) > 1 and p.id not in touched)
    settings += _numeric_settings(sim, touched | {duration_var})
    toggles = tuple(p.id for p in hag.parts if p.type == "binary" and p.id not in access
                    and p.id not in touched)
    lock = next((v.id for v in hag.variables if v.type == "enum" and "lock" in v.id and set(v.values) >= {"on", "off"}),
                None)
    inside = {o.id: tuple(loc for loc in o.locations if loc != o.initial) for o in hag.objects}
    return Roles(tuple(access), settings, duration_part, duration_var, toggles, lock, inside)


def _numeric_settings(sim: Simulator, excluded: set[str | None]) -> tuple[str, ...]:
    """HAG v2 numeric variables that a control moves (+/- keys, a keypad) and no rule drives: settings a
    task may ask for, like a part's positions."""
    moved: set[str] = set()
    for part in sim.hag.parts:
        for edge in part.edges:
            effects = edge.effects
            moved |= set(effects.shift) | set(effects.add) | set(effects.append)
    return tuple(v for v in sim.numerics if v in moved and v not in excluded)


ROUND_CHOICES = 30  # at most this many round values of a numeric setting are offered to a task
# Round strides: numbers in their own unit (5 %, 25 °F), durations and times in seconds (30 s, 30 min).
NUMBER_STRIDES = (1, 2, 5, 10, 25, 50, 100, 250, 500, 1000)
TIME_STRIDES = (1, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 10800)


@lru_cache(maxsize=256)  # asked for every task: a keypad field's grid has thousands of values
def round_values(numeric: Numeric) -> tuple[Any, ...]:
    """The values of a numeric variable a person would ask for: the multiples of the finest round stride
    (a multiple of the step: 5 %, 25 °F, 30 min) that leaves at most ROUND_CHOICES values in range."""
    grid = tuple(numeric.grid())
    if len(grid) <= ROUND_CHOICES:
        return grid
    step = numeric.step
    for stride in NUMBER_STRIDES if numeric.type == "number" else TIME_STRIDES:
        if stride < step or (stride * 1000) % round(step * 1000):
            continue
        picked = tuple(v for v in grid if round(v * 1000) % round(stride * 1000) == 0)
        if 1 < len(picked) <= ROUND_CHOICES:
            return picked
    return grid[::-(-len(grid) // ROUND_CHOICES)]
