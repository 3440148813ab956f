"""What each part of an appliance is for, derived from its HAG: access, settings, duration, toggles, lock."""

from __future__ import annotations

from dataclasses import dataclass

from mage_cli.sim.symbolic.engine import Simulator

DIGIT_TIMES = ("30", "45", "100", "130", "200", "230", "300", "400", "500", "1000")  # mm:ss as typed


@dataclass(frozen=True)
class Roles:
    """Component ids by role."""

    access: tuple[str, ...]          # binary parts that guard an inside location
    settings: tuple[str, ...]        # discrete/continuous parts a task may set
    duration_part: str | None        # the knob whose position is the program time
    duration_var: str | None         # the digits variable typed as the program time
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
    toggles = tuple(p.id for p in hag.parts if p.type == "binary" and p.id not in access
                    and p.id not in touched)
    lock = next((v.id for v in hag.variables if v.type == "enum" and "lock" in v.id and set(v.values) >= {"on", "off"}),
                None)
    inside = {o.id: tuple(loc for loc in o.locations if loc != o.initial) for o in hag.objects}
    return Roles(tuple(access), settings, duration_part, duration_var, toggles, lock, inside)
