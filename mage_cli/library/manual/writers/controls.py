"""One control's section on an operating page: what and where it is, its settings, use, guards, effects."""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library.manual.blocks import Block, Heading, Paragraph
from mage_cli.library.manual.describe import KIND_NOUN, cap, join_words, num
from mage_cli.library.manual.writers.actions import common_guard, how_to_sentences
from mage_cli.library.manual.writers.behaviour import finish_clauses, program_summary, rule_condition
from mage_cli.library.manual.writers.context import ManualContext
from mage_cli.library.manual.writers.phrasing import sentence


def part_section(ctx: ManualContext, pid: str, rng: random.Random) -> list[Block]:
    """The blocks describing one part."""
    lex = ctx.lex
    part = lex.parts[pid]
    states = part.get("states") or {}
    gtype = states.get("type")
    what = what_it_is(ctx, pid, rng)
    if gtype == "display":
        return [Heading(ctx.part_heading(pid), 2), Paragraph(" ".join([what] + display_sentences(ctx, pid, rng)))]
    settings = settings_sentences(ctx, pid, rng)
    ctx.part_voice = None
    ctx.part_voice = ctx.imperative(rng)
    how = how_to_sentences(ctx, pid, rng)
    ctx.part_voice = None
    guards = common_guard(ctx, pid, rng) + guard_sentences(ctx, pid, rng)
    effects = rule_sentences(ctx, pid, rng)
    blocks: list[Block] = [Heading(ctx.part_heading(pid), 2)]
    first = " ".join([what] + settings)
    blocks.append(Paragraph(first))
    fmt = ctx.op_format if ctx.op_format != "mixed" else rng.choice(["prose", "steps"])
    if how:
        if fmt == "steps" and len(how) > 1:
            blocks.append(ctx.items(how, steps=gtype != "momentary"))
        else:
            blocks.append(Paragraph(" ".join(how)))
    tail = guards + effects
    if rng.random() < 0.5:
        tail = effects + guards
    if tail:
        if fmt == "steps" and len(tail) > 1 and rng.random() < 0.5:
            blocks.append(ctx.items(tail))
        else:
            blocks.append(Paragraph(" ".join(tail)))
    return blocks


def what_it_is(ctx: ManualContext, pid: str, rng: random.Random) -> str:
    """'The timer knob (3) is a rotary knob on the right of the front panel, near the bottom.'"""
    lex = ctx.lex
    part = lex.parts[pid]
    kind = str(part.get("kind", "other"))
    noun = KIND_NOUN.get(kind, "part")
    where = position_words(part)
    n = lex.callout[pid]
    article = "an" if noun[:1] in "aeiou" else "a"
    text = rng.choice([
        f"{cap(lex.the(pid))} ({n}) is {article} {noun} {where}.",
        f"{cap(lex.the(pid))} is {article} {noun} {where} (item {n} in the overview).",
        f"You will find {lex.the(pid)} ({n}), {article} {noun}, {where}.",
    ])
    aliases = [a for a in part.get("aliases") or [] if str(a).lower() != lex.name(pid).lower()]
    if aliases:
        text += " " + rng.choice([f"It is also called the {join_words(aliases, 'or')}.",
                                  f"This manual also refers to it as the {join_words(aliases, 'or')}."])
    if part.get("description"):
        text += " " + sentence(str(part["description"]))
    return text


def display_sentences(ctx: ManualContext, pid: str, rng: random.Random) -> list[str]:
    """What a display shows and when it is lit; it has no action of its own."""
    lex = ctx.lex
    part = lex.parts[pid]
    shown = []
    for cid in part.get("shows") or []:
        if cid == lex.status_var:
            shown.append(f"the {lex.activity} status")
        elif cid in lex.parts:
            shown.append(f"the setting of {lex.the(cid)}")
        else:
            shown.append(lex.the(cid))
    out = [rng.choice([f"It shows {join_words(shown)}.", f"{cap(lex.the(pid))} reads out {join_words(shown)}.",
                       f"Here you can read {join_words(shown)}."])]
    lit = lex.condition(part.get("lit") or {})
    if lit:
        out.append(rng.choice([f"It is lit only while {lit}.", f"The display stays dark unless {lit}."]))
    out.append(rng.choice(["It only shows information; it is not a control.",
                           "The display has no buttons of its own; use the controls described on these pages."]))
    return out


def position_words(part: dict[str, Any]) -> str:
    """Position words from the part's layout."""
    layout = part.get("layout") or {}
    face = str(layout.get("face", "front"))
    try:
        cx = float(layout.get("x", 0.5)) + float(layout.get("w", 0)) / 2
        cy = float(layout.get("y", 0.5)) + float(layout.get("h", 0)) / 2
        area = float(layout.get("w", 0)) * float(layout.get("h", 0))
    except (TypeError, ValueError):
        cx, cy, area = 0.5, 0.5, 0.0
    horiz = "on the left of" if cx < 0.34 else ("in the middle of" if cx < 0.66 else "on the right of")
    vert = "near the top" if cy < 0.34 else ("halfway down" if cy < 0.66 else "near the bottom")
    if face == "front":
        if area > 0.25:
            across = "left-hand" if cx < 0.42 else "right-hand" if cx > 0.58 else ""
            height = "upper" if cy < 0.42 else "lower" if cy > 0.58 else ""
            region = " ".join(w for w in (height, across) if w)
            return f"covering the {region} part of the front" if region else "covering most of the front"
        return f"{horiz} the front, {vert}"
    if face == "top":
        depth = "back" if cy < 0.4 else ("front" if cy > 0.6 else "middle")
        across = "left" if cx < 0.34 else ("right" if cx > 0.66 else "centre")
        spot = "in the centre" if (depth, across) == ("middle", "centre") else \
            f"at the {depth}" + ("" if across == "centre" else f" {across}") if depth != "middle" else \
            f"on the {across}"
        return f"on the top of the appliance, {spot}"
    if face == "side":
        return f"on the side of the appliance, {vert}"
    if face == "inside":
        return "inside the appliance"
    return f"on the {face}"


def settings_sentences(ctx: ManualContext, pid: str, rng: random.Random) -> list[str]:
    """What states the part has."""
    lex = ctx.lex
    states = lex.states(pid)
    gtype = states.get("type")
    nodes = lex.nodes(pid)
    labels = [str(n.get("label", n["id"])) for n in nodes]
    init = lex.label(pid, states.get("initial")) if states.get("initial") is not None else None
    if gtype == "binary":
        return [rng.choice([
            f"It has two positions, {labels[0]} and {labels[1]}; it is {init} when the appliance is delivered.",
            f"Its two states are {labels[0]} and {labels[1]} (initially {init}).",
            f"It is either {labels[0]} or {labels[1]}; the starting position is {init}.",
        ])]
    if gtype == "discrete":
        return [rng.choice([
            f"It offers {len(labels)} settings: {join_words(labels)}. The default setting is {init}.",
            f"The available settings are {join_words(labels)} (default: {init}).",
            f"You can choose between {join_words(labels, 'and')}; {init} is selected at first.",
        ])]
    if gtype == "continuous":
        values = [n.get("value") for n in nodes]
        quantity = str(states.get("quantity", "setting")).replace("_", " ")
        out = []
        if values and all(isinstance(v, (int, float)) for v in values):
            steps = {round(float(values[k + 1]) - float(values[k]), 6) for k in range(len(values) - 1)}
            step_text = f" {lex.step_text(pid, steps.pop())}" if len(steps) == 1 else ""
            rng_text = f"from {num(values[0])} to {lex.value_text(pid, values[-1])}"
            out.append(rng.choice([
                f"It sets the {quantity} {rng_text}{step_text}.",
                f"The {quantity} can be set {rng_text}{step_text}.",
                f"Its range is {rng_text}{step_text}.",
            ]))
        out.append(rng.choice([f"The positions are marked {join_words(labels)}.",
                               f"Markings: {', '.join(labels)}.",
                               f"The scale reads {join_words(labels)}."]))
        out.append(rng.choice([f"It starts at {init}.", f"Its initial position is {init}.",
                               f"When delivered it is at {init}."]))
        return out
    if gtype == "momentary":
        return numeric_sentences(ctx, pid, rng)
    return []


def numeric_sentences(ctx: ManualContext, pid: str, rng: random.Random) -> list[str]:
    """The range and step of each numeric field (HAG v2) this key moves, told at the first key that moves it."""
    lex = ctx.lex
    out = []
    for vid in lex.variables:
        if lex.numeric(vid) is None:
            continue
        steppers, typers = lex.numeric_keys(vid)
        if (steppers + typers)[:1] != [pid]:
            continue
        out.append(lex.range_sentence(vid))
        initial = lex.variables[vid].get("initial")
        if initial is not None and not typers:
            out.append(rng.choice([f"It starts at {lex.numeric_text(vid, initial)}.",
                                   f"When the appliance is switched on, the {lex.name(vid)} is "
                                   f"{lex.numeric_text(vid, initial)}."]))
    return out


def guard_sentences(ctx: ManualContext, pid: str, rng: random.Random) -> list[str]:
    """Interlocks that block this part, when there are only a few blocked parts."""
    lex = ctx.lex
    out = []
    for lock in lex.interlocks():
        if pid in lex.blocked(lock) and len(lex.blocked(lock)) <= 2:
            when = lex.condition(lock.get("when"))
            text = rng.choice([f"While {when}, {lex.the(pid)} is locked.",
                               f"{cap(lex.the(pid))} does not respond while {when}."])
            if lock.get("message"):
                text += " " + sentence(str(lock["message"]))
            out.append(text)
    return out


def rule_sentence(ctx: ManualContext, rule: dict[str, Any], rng: random.Random) -> str | None:
    """A rule in words: 'When C, E' (None when its effects cannot be told)."""
    lex = ctx.lex
    clauses = lex.effect_clauses({"set": rule.get("set"), "clear": rule.get("clear")}, rule.get("when"))
    if not clauses:
        return None
    cond = lex.condition(rule_condition(ctx.lex, rule))
    return sentence(rng.choice([f"when {cond}, {join_words(clauses)}",
                                f"{join_words(clauses)} automatically when {cond}",
                                f"if {cond}, {join_words(clauses)}"]))


def partless_rule_sentences(ctx: ManualContext, rng: random.Random) -> list[str]:
    """The rules no part's section tells: those whose condition names no part (an object's place, the status,
    a variable), which a manual tells among the appliance's automatic functions."""
    lex = ctx.lex
    out = []
    for rule in lex.rules():
        if any(cid in lex.parts for cid in rule.get("when") or {}):
            continue
        told = rule_sentence(ctx, rule, rng)
        if told:
            out.append(told)
    return out


def rule_sentences(ctx: ManualContext, pid: str, rng: random.Random) -> list[str]:
    """Automatic behaviour (rules, program end) that involves this part."""
    lex = ctx.lex
    out = []
    for rule in lex.rules():
        if pid not in (rule.get("when") or {}) or rule.get("id") in ctx.rules_told:
            continue
        ctx.rules_told.add(str(rule.get("id")))
        told = rule_sentence(ctx, rule, rng)
        if told:
            out.append(told)
    program = lex.logic.get("program") or {}
    duration = program.get("duration") or {}
    if duration.get("part") == pid:
        out.append(program_summary(ctx.lex, rng))
        finish = finish_clauses(ctx.lex)
        if finish:
            out.append(sentence(f"When the time is up, {join_words(finish)}"))
    return out
