"""How to operate one control: sentences derived from its edges (turn, press, cycle, step, toggle)."""

from __future__ import annotations

import random
import re
from typing import Any

from mage_cli.library.manual.describe import GERUND, PARTICIPLE, cap, degrees, duration_words, join_words, num
from mage_cli.library.manual.writers.behaviour import chain, rotation
from mage_cli.library.manual.writers.context import ManualContext
from mage_cli.library.manual.writers.phrasing import sentence, times_words


def how_to_sentences(ctx: ManualContext, pid: str, rng: random.Random) -> list[str]:
    """How to operate the part, from its edges."""
    lex = ctx.lex
    states = lex.states(pid)
    gtype = states.get("type")
    edges = lex.edges(pid)
    actions = [str(e.get("action")) for e in edges]
    common = common_requires(edges)
    out: list[str] = []
    if gtype == "momentary":
        counters, rest = counter_groups(ctx, edges)
        out = [counter_sentence(ctx, pid, group, rng, common is None) for group in counters]
        out += [momentary_sentence(ctx, pid, edge, rng, common is None) for edge in rest]
    elif gtype == "continuous" or (gtype == "discrete" and actions and all(a == "rotate" for a in actions)):
        out = rotary_sentences(ctx, pid, rng)
    elif gtype == "discrete" and actions and all(a == "press" for a in actions):
        out = cycle_sentences(ctx, pid, rng)
    elif gtype == "discrete" and actions and all(a == "set" for a in actions):
        labels = [lex.label(pid, n["id"]) for n in lex.nodes(pid)]
        verb = "Slide" if lex.part_kind(pid) == "slider" else "Set"
        out = [rng.choice([
            f"{verb} {lex.the(pid)} directly to the position you want: {join_words(labels, 'or')}.",
            f"To change the setting, move {lex.the(pid)} to {join_words(labels, 'or')}.",
        ])]
    else:
        out = [edge_sentence(ctx, pid, edge, rng, common is None) for edge in edges]
    return [s for s in out if s]


def common_guard(ctx: ManualContext, pid: str, rng: random.Random) -> list[str]:
    """The guard shared by all of a part's edges, as one sentence."""
    lex = ctx.lex
    common = common_requires(lex.edges(pid))
    cond = lex.condition(common) if common else ""
    if not cond:
        return []
    return [rng.choice([f"{cap(lex.the(pid))} can only be used when {cond}.",
                        f"It only responds while {cond}.",
                        f"Note: {lex.the(pid)} can only be operated when {cond}."])]


def common_requires(edges: list[dict[str, Any]]) -> dict[str, Any] | None:
    """The `requires` shared by every edge, or None when they differ or are absent."""
    reqs = [e.get("requires") for e in edges]
    if not reqs or any(r is None for r in reqs):
        return None
    first = reqs[0]
    return first if all(r == first for r in reqs) else None


def edge_sentence(ctx: ManualContext, pid: str, edge: dict[str, Any], rng: random.Random, with_requires: bool) -> str:
    """One sentence for a state-changing edge of a binary or irregular part."""
    lex = ctx.lex
    action = str(edge.get("action"))
    to_label = lex.label(pid, edge.get("to"))
    from_label = lex.label(pid, edge.get("from"))
    phrase = lex.action_phrase(pid, edge)
    implied = {"open": "open", "close": "closed", "lift": "up", "lower": "down"}.get(action) == to_label.lower() \
        or "switch it" in phrase
    effects = lex.effect_clauses(edge.get("effects"), edge.get("when"))
    if ctx.imperative(rng):
        text = cap(phrase) + ("" if implied else f" (position: {to_label})")
        if edge.get("when"):
            text = f"{cap(rng.choice(['when', 'if', 'while']))} {lex.condition(edge['when'])}, {phrase}"
        if effects:
            text += f"; {join_words(effects)}"
    else:
        gerund = GERUND.get(action, action + "ing")
        options = [f"{cap(gerund)} {lex.the(pid)} changes it from {from_label} to {to_label}"]
        if not implied:
            options.append(f"{cap(lex.the(pid))} goes from {from_label} to {to_label} when it is "
                           f"{PARTICIPLE.get(action, action)}")
        else:
            options.append(f"{cap(lex.the(pid))} can be {PARTICIPLE.get(action, action)} "
                           f"({from_label} to {to_label})")
        text = rng.choice(options)
        if effects:
            text += f", and {join_words(effects)}"
    text = sentence(text)
    return text + requires_text(ctx, edge, rng) if with_requires else text


def requires_text(ctx: ManualContext, edge: dict[str, Any], rng: random.Random) -> str:
    """' This only works when ... Otherwise ...' for an edge's guard."""
    lex = ctx.lex
    req = edge.get("requires")
    if not req:
        return ""
    cond = lex.condition(req)
    if not cond:
        return ""
    text = " " + rng.choice([f"This only works when {cond}.", f"This is only possible if {cond}.",
                             f"Make sure that {cond} first."])
    if edge.get("message"):
        text += " " + rng.choice([f"Otherwise the appliance does not respond ({edge['message']}).",
                                  f"If not: {edge['message']}.",
                                  f"If nothing happens: {edge['message']}."])
    return text


def momentary_sentence(ctx: ManualContext, pid: str, edge: dict[str, Any], rng: random.Random,
                       with_requires: bool) -> str:
    """One sentence for a push-button edge."""
    lex = ctx.lex
    action = str(edge.get("action", "press"))
    phrase = lex.action_phrase(pid, edge)
    effects = join_words(lex.effect_clauses(edge.get("effects"), edge.get("when"))) or "nothing else changes"
    when = lex.condition(edge.get("when")) if edge.get("when") else ""
    passive = f"{lex.the(pid)} is {PARTICIPLE.get(action, action)}"
    if action == "hold":
        passive += f" for {duration_words(edge.get('duration', '3s'))}"
    if ctx.imperative(rng):
        options = [f"{phrase}: {effects}", f"{phrase} and {effects}"]
        if when:
            options = [f"{rng.choice(['while', 'when', 'if'])} {when}, {phrase}: {effects}",
                       f"{phrase} while {when}; {effects}"]
    else:
        options = [f"when you {phrase}, {effects}", f"{effects} when {passive}"]
        if when:
            options = [f"if you {phrase} while {when}, {effects}", f"{effects} when {passive} while {when}",
                       f"while {when}, {effects} as soon as {passive}"]
    text = sentence(rng.choice(options))
    return text + requires_text(ctx, edge, rng) if with_requires else text


def counter_groups(ctx: ManualContext,
                   edges: list[dict[str, Any]]) -> tuple[list[list[dict[str, Any]]], list[dict[str, Any]]]:
    """Edges that step one numeric component up or down by a fixed amount, grouped; and the rest.

    A group shares the action, the stepped component, the step, the other `when` conditions and
    the guard, e.g. the 9 edges 'press -: level 9 -> 8, 8 -> 7, ...' of one cooking zone.
    """
    groups: dict[str, list[dict[str, Any]]] = {}
    rest: list[dict[str, Any]] = []
    for edge in edges:
        sets = (edge.get("effects") or {}).get("set") or {}
        when = edge.get("when") or {}
        key = None
        if len(sets) == 1 and not (edge.get("effects") or {}).get("append") and \
                not (edge.get("effects") or {}).get("clear"):
            (cid, after), = sets.items()
            delta = step_delta(ctx, cid, when.get(cid), after)
            if delta:
                others = {k: v for k, v in when.items() if k != cid}
                key = repr((edge.get("action"), cid, delta, sorted(others.items(), key=str),
                            edge.get("requires"), edge.get("message"), edge.get("duration")))
        if key is None:
            rest.append(edge)
        else:
            groups.setdefault(key, []).append(edge)
    counters = [g for g in groups.values() if len(g) >= 3]
    for group in groups.values():
        if len(group) < 3:
            rest.extend(group)
    rest.sort(key=edges.index)
    return counters, rest


def step_delta(ctx: ManualContext, cid: str, before: Any, after: Any) -> float:
    """after - before for numbers, else the distance in the component's value list (0 if unknown)."""
    if before is None or isinstance(before, (list, dict)):
        return 0.0
    try:
        return float(str(after)) - float(str(before))
    except (TypeError, ValueError):
        pass
    domain = [str(v) for v in ctx.lex.domain(cid) or []]
    if str(before) in domain and str(after) in domain:
        return float(domain.index(str(after)) - domain.index(str(before)))
    return 0.0


def shown_scale(var: dict[str, Any], domain: list[str]) -> tuple[dict[str, float], float, str] | None:
    """({value: number shown}, step, unit) for an enum variable whose display shows evenly spaced numbers with
    one unit ('80°C', '90°C', ...); None otherwise."""
    display = var.get("display") or {}
    shown: dict[str, float] = {}
    units = set()
    for value in domain:
        match = re.match(r"^\s*(-?\d+(?:\.\d+)?)\s*(\S*)\s*$", str(display.get(value, "")))
        if not match:
            return None
        shown[value] = float(match.group(1))
        units.add(match.group(2))
    numbers = [shown[v] for v in domain]
    steps = {round(b - a, 6) for a, b in zip(numbers, numbers[1:])}
    if len(units) != 1 or len(steps) != 1 or len(numbers) < 3:
        return None
    unit = units.pop()
    return shown, abs(steps.pop()), (unit.replace("°", " °").split()[-1] if unit.startswith("°") else unit)


def counter_sentence(ctx: ManualContext, pid: str, group: list[dict[str, Any]], rng: random.Random,
                     with_requires: bool) -> str:
    """'While the selected zone is fl, press the plus key to raise the power level by one step (up to 9).'"""
    lex = ctx.lex
    first = group[0]
    (cid, _), = ((first.get("effects") or {}).get("set") or {}).items()
    values = [((e.get("effects") or {}).get("set") or {})[cid] for e in group]
    delta = step_delta(ctx, cid, (first.get("when") or {})[cid], values[0])
    others = {k: v for k, v in (first.get("when") or {}).items() if k != cid}
    cond = lex.condition(others) if others else ""
    up = delta > 0
    try:
        numbers = [float(str(v)) for v in values]
        limit = num(max(numbers) if up else min(numbers))
        amount = "one step" if abs(delta) == 1 else f"{num(abs(delta))}"
    except ValueError:
        domain = [str(v) for v in lex.domain(cid) or []]
        ranks = sorted((domain.index(str(v)), str(v)) for v in values if str(v) in domain)
        limit = lex.label(cid, (ranks[-1] if up else ranks[0])[1]) if ranks else "the limit"
        amount = "one step" if abs(delta) == 1 else f"{num(abs(delta))} steps"
        scale = shown_scale(lex.variables.get(cid) or {}, domain)
        if scale is not None and ranks:
            # a manual tells a setting as the display shows it ('by 10 °C (up to 200 °C)'), never an id
            shown, step, unit = scale
            limit = f"{num(shown[(ranks[-1] if up else ranks[0])[1]])} {unit}"
            amount = f"{num(step * abs(delta))} {unit}"
    name = lex.name(cid)
    phrase = lex.action_phrase(pid, first)
    way = "up" if up else "down"
    if ctx.imperative(rng):
        text = f"{phrase} to {'raise' if up else 'lower'} the {name} by {amount} ({way} to {limit})"
    else:
        done = PARTICIPLE.get(str(first.get("action")), "pressed")
        text = f"each time {lex.the(pid)} is {done}, the {name} goes {way} by {amount} ({way} to {limit})"
    if cond:
        text = f"{rng.choice(['while', 'when'])} {cond}, {text}"
    text = sentence(text)
    return text + requires_text(ctx, first, rng) if with_requires else text


def shown_value(ctx: ManualContext, cid: str, value: Any) -> str:
    """A value as the manual tells it: a part's label, or what the display shows for a variable ('160 °C')."""
    var = ctx.lex.variables.get(cid) or {}
    shown = (var.get("display") or {}).get(str(value))
    if shown is not None:
        return re.sub(r"(\d)(°)", r"\1 \2", str(shown))
    return ctx.lex.label(cid, value)


def selection_effects(ctx: ManualContext, pid: str, action: str) -> list[str]:
    """What selecting each setting does besides ('Selecting cake sets the set temperature to 160 °C')."""
    lex = ctx.lex
    out = []
    for edge in lex.edges(pid):
        sets = (edge.get("effects") or {}).get("set") or {}
        if edge.get("action") != action or edge.get("to") is None or not sets:
            continue
        told = [f"the {lex.name(cid)} to {shown_value(ctx, cid, value)}" for cid, value in sets.items()
                if cid in lex.variables and cid != lex.status_var]
        if told:
            out.append(sentence(f"selecting {lex.label(pid, edge['to'])} sets {join_words(told)}"))
    return out


def cycle_sentences(ctx: ManualContext, pid: str, rng: random.Random) -> list[str]:
    """A button that steps through settings."""
    lex = ctx.lex
    order, wraps = chain(ctx.lex, pid, "press")
    labels = [lex.label(pid, n) for n in order]
    the = lex.the(pid)
    back = f", and then back to {labels[0]}" if wraps else ""
    if ctx.imperative(rng):
        out = [rng.choice([
            f"Press {the} repeatedly to step through the settings in this order: {', '.join(labels)}{back}.",
            f"Each time you press {the}, the next setting is selected: {', '.join(labels)}{back}.",
        ])]
    else:
        out = [rng.choice([
            f"Every press of {the} selects the next setting ({', then '.join(labels)}){back}.",
            f"Pressing {the} moves from one setting to the next in the order {', '.join(labels)}{back}.",
        ])]
    if not wraps and len(labels) > 1:
        out.append(f"At {labels[-1]} further presses have no effect.")
    out += selection_effects(ctx, pid, "press")
    if len(labels) >= 3:
        k = rng.randint(2, len(labels) - 1)
        out.append(rng.choice([
            f"For example, pressing it {times_words(k)} from {labels[0]} selects {labels[k]}.",
            f"Starting from {labels[0]}, {k} presses give {labels[k]}.",
        ]))
    return out


def rotary_sentences(ctx: ManualContext, pid: str, rng: random.Random) -> list[str]:
    """A knob or dial turned by angles."""
    lex = ctx.lex
    rot = rotation(ctx.lex, pid)
    nodes = lex.nodes(pid)
    labels = [lex.label(pid, n["id"]) for n in nodes]
    the = lex.the(pid)
    inc, dec, step = rot["inc"], rot["dec"], rot["step"]
    gtype = lex.states(pid).get("type")
    quantity = str(lex.states(pid).get("quantity", "setting")).replace("_", " ")
    out: list[str] = []
    if gtype == "continuous":
        up, up3 = f"to increase the {quantity}", f"increases the {quantity}"
        down, down3 = "to reduce it", "reduces it"
    else:
        up, up3 = f"to move from {labels[0]} towards {labels[-1]}", \
            f"moves it from {labels[0]} towards {labels[-1]}"
        down, down3 = "to go back", "moves it back"
    if rot["one_way"]:
        out.append(rng.choice([f"Turn {the} {inc} {up}. It turns {inc} only and cannot be turned back by hand.",
                               f"{cap(the)} can only be turned {inc}; turning it {up3}."]))
    elif ctx.imperative(rng):
        out.append(f"Turn {the} {inc} {up} and {dec} {down}.")
    else:
        out.append(rng.choice([f"Turning {the} {inc} {up3}; turning it {dec} {down3}.",
                               f"{cap(the)} is turned {inc} {up} and {dec} {down}."]))
    if step is not None:
        out.append(rng.choice([f"Each click is {degrees(step)} of rotation.",
                               f"The positions are {degrees(step)} apart.",
                               f"One step corresponds to a rotation of {degrees(step)}."]))
        if len(labels) >= 3:
            k = rng.randint(2, min(len(labels) - 1, 6))
            out.append(rng.choice([
                f"For example, turning it {inc} by {degrees(k * float(step))} from {labels[0]} selects "
                f"{labels[k]}.",
                f"To go from {labels[0]} to {labels[k]}, turn it {degrees(k * float(step))} {inc}.",
            ]))
    if rot["wrap"]:
        out.append(rng.choice([f"It turns all the way round: after {labels[-1]} it continues with {labels[0]}.",
                               f"There is no end stop; {labels[-1]} is followed by {labels[0]}."]))
    elif not rot["one_way"] and len(labels) > 2:
        out.append(rng.choice([f"It stops at {labels[0]} and at {labels[-1]}.",
                               f"The end positions are {labels[0]} and {labels[-1]}."]))
    return out
