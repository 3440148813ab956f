"""The operating pages: every control of each page, page-wide locks, the program time and loading."""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library.manual.blocks import Block, Heading, Paragraph
from mage_cli.library.manual.describe import cap, duration_words, join_words
from mage_cli.library.manual.writers.behaviour import finish_clauses
from mage_cli.library.manual.writers.context import ManualContext
from mage_cli.library.manual.writers.controls import part_section, partless_rule_sentences
from mage_cli.library.manual.writers.phrasing import sentence


def write(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """For each part on each page: what it is, its settings, how to use it, guards and effects."""
    lex = ctx.lex
    object_page = loading_page(ctx, pages)
    program_page = time_page(ctx, pages)
    out = []
    for index, page in enumerate(pages):
        rng = ctx.rng(page["number"])
        number = page["number"]
        parts = [pid for pid, p in lex.parts.items() if number in (p.get("pages") or [])]
        blocks: list[Block] = []
        if index == 0:
            ref = f" on page {ctx.overview_page}" if ctx.overview_page else ""
            blocks.append(Paragraph(rng.choice([
                f"This section explains every control of the {ctx.appliance}. The numbers in brackets refer "
                f"to the product overview{ref}.",
                f"The following pages describe how to operate each part. Numbers refer to the drawing{ref}.",
                f"Each control is described below with its settings and how to use it (see the "
                f"overview{ref}).",
            ])))
        ctx.rules_told = set()
        for pid in parts:
            blocks.extend(part_section(ctx, pid, rng))
        locks = page_interlocks(ctx, parts, rng)
        if locks:
            blocks.append(Heading(rng.choice(["Locks and safety functions", "Interlocks", "Blocked controls"]), 2))
            blocks.append(ctx.items(locks))
        if number == program_page:
            blocks.extend(program_section(ctx, rng))
        if number == object_page:
            blocks.extend(object_section(ctx, rng))
        if index == len(pages) - 1:
            automatic = partless_rule_sentences(ctx, rng)
            if automatic:
                blocks.append(Heading(rng.choice(["Automatic functions", "What the appliance does by itself"]), 2))
                blocks.append(ctx.items(automatic))
        out.append(blocks)
    return out


def page_interlocks(ctx: ManualContext, parts: list[str], rng: random.Random) -> list[str]:
    """Interlocks blocking several of this page's parts, described once per page."""
    lex = ctx.lex
    out = []
    for lock in lex.interlocks():
        blocked = lex.blocked(lock)
        here = [p for p in parts if p in blocked]
        if not here or len(blocked) <= 2:
            continue
        when = lex.condition(lock.get("when"))
        plural = len(here) > 1 or any(lex.part_kind(p) == "key" for p in here) and len(here) > 1
        text = rng.choice([f"While {when}, {lex.names(here)} {'are' if plural else 'is'} locked",
                           f"{cap(lex.names(here))} {'do' if plural else 'does'} not respond while {when}"])
        text = sentence(text)
        if lock.get("message"):
            text += " " + sentence(str(lock["message"]))
        out.append(text)
    return out


def time_page(ctx: ManualContext, pages: list[dict[str, Any]]) -> int | None:
    """The operating page that explains the program duration (digits entry / fixed time)."""
    lex = ctx.lex
    program = lex.logic.get("program") or {}
    duration = program.get("duration") or {}
    if not program or duration.get("part"):
        return None
    var = duration.get("variable")
    for page in pages:
        for pid, part in lex.parts.items():
            if page["number"] in (part.get("pages") or []) and var and any(
                    var in ((e.get("effects") or {}).get("append") or {}) for e in lex.edges(pid)):
                return page["number"]
    return pages[0]["number"] if pages else None


def program_section(ctx: ManualContext, rng: random.Random) -> list[Block]:
    """How the program time is entered and what happens at its end."""
    lex = ctx.lex
    program = lex.logic.get("program") or {}
    duration = program.get("duration") or {}
    out: list[str] = []
    var = duration.get("variable")
    if var:
        name = lex.name(var)
        declared = lex.variables.get(var, {})
        max_len = declared.get("max_length") or declared.get("max_digits")
        if (duration.get("format") or declared.get("entry")) == "mmss":
            limit = f" (up to {max_len} digits)" if max_len else ""
            out.append(rng.choice([
                f"Enter the {name} as minutes and seconds{limit}: the last two digits are seconds. For example, "
                f"1, 3, 0 sets 1 minute 30 seconds and 5, 0 sets 50 seconds.",
                f"The {name} is typed in minutes and seconds{limit}; for example 2, 0, 0 means 2 minutes and "
                f"4, 5 means 45 seconds.",
            ]))
        else:
            out.append(f"Enter the {name} with the keys" + (f" (up to {max_len} digits)." if max_len else "."))
        numeric = lex.numeric(var)
        fix = lex.fix(var, {"ge": numeric.amount_text(numeric.step)} if numeric is not None else {"not": ""})
        if fix:
            out.append(sentence(f"{fix}, then start {lex._bare_activity()}"))
    elif duration.get("value"):
        out.append(f"{cap(lex.activity)} always lasts {duration_words(str(duration['value']))}.")
    finish = finish_clauses(ctx.lex)
    if finish:
        out.append(sentence(f"When {lex.activity} has finished, {join_words(finish)}"))
    if not out:
        return []
    heading = rng.choice(["Setting the time", "Entering the time"]) if var else \
        rng.choice(["Programme duration", "Duration"])
    return [Heading(heading, 2), Paragraph(" ".join(out))]


def loading_page(ctx: ManualContext, pages: list[dict[str, Any]]) -> int | None:
    """The operating page that explains loading objects (where the access parts are)."""
    lex = ctx.lex
    if not lex.objects or not pages:
        return None
    access_parts = [cid for loc in lex.locations.values() for cid in (loc.get("access") or {}) if cid in lex.parts]
    for page in pages:
        for cid in access_parts:
            if page["number"] in (lex.parts[cid].get("pages") or []):
                return page["number"]
    return pages[0]["number"]


def initial_value(ctx: ManualContext, cid: str) -> Any:
    """The initial value of a part, variable or object (None if unknown)."""
    lex = ctx.lex
    if cid in lex.parts:
        return lex.states(cid).get("initial")
    if cid in lex.variables:
        return lex.variables[cid].get("initial")
    if cid in lex.objects:
        return lex.objects[cid].get("initial")
    return None


def object_section(ctx: ManualContext, rng: random.Random) -> list[Block]:
    """Steps for putting each object into its location(s)."""
    lex = ctx.lex
    blocks: list[Block] = []
    for oid, obj in lex.objects.items():
        locs = [str(v) for v in obj.get("locations") or []]
        start = str(obj.get("initial", locs[0] if locs else ""))
        for lid in locs:
            if lid == start:
                continue
            loc = lex.locations.get(lid, {})
            start_access = (lex.locations.get(start, {}) or {}).get("access") or {}
            access = {**start_access, **(loc.get("access") or {})}  # to take it out, then to put it in
            steps = []
            closing = []
            for cid, spec in access.items():
                initial = initial_value(ctx, cid)
                split = lex.allowed(cid, spec)
                holds = initial is not None and split is not None and \
                    str(initial) in [str(v) for v in split[0]]
                if holds or (initial is not None and split is None and not lex.fix(cid, spec)):
                    clause = lex.atom(cid, spec)
                    if clause:
                        steps.append(sentence(f"make sure {clause}"))
                elif lex.fix(cid, spec):
                    steps.append(sentence(lex.fix(cid, spec)))
                    if cid in lex.parts and initial is not None:
                        back = lex.fix(cid, initial)
                        if back:
                            closing.insert(0, sentence(back))
            obj_name = lex.name(oid)
            start_name = lex.name(start) if start else ""
            pick = rng.choice([f"Pick up the {obj_name}", f"Take the {obj_name}"])
            steps.append(sentence(pick + (f" from the {start_name}" if start_name else "")))
            inside = " inside the appliance" if loc.get("inside") and "inside" not in lex.name(lid) else ""
            steps.append(sentence(rng.choice(["place", "put"]) +
                                  f" the {obj_name} {lex.prep(lid)} the {lex.name(lid)}{inside}"))
            steps.extend(closing)
            cond = lex.condition(loc.get("access") or {})
            heading = rng.choice([f"Putting the {lex.name(oid)} {lex.prep(lid)} the {lex.name(lid)}",
                                  f"Loading the {lex.name(lid)}", f"Using the {lex.name(lid)}"])
            blocks.append(Heading(cap(heading), 2))
            told = [(lid, cond)] if cond else []
            if start_access:
                told.insert(0, (start, lex.condition(start_access)))
            for place, place_cond in told:
                blocks.append(Paragraph(rng.choice([
                    f"The {lex.name(place)} can only be reached when {place_cond}.",
                    f"You can reach the {lex.name(place)} only while {place_cond}.",
                ])))
            blocks.append(ctx.items(steps, steps=True))
    return blocks
