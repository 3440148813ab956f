"""The safety pages: general, category-specific and interlock-derived warnings."""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library.manual import catalog
from mage_cli.library.manual.blocks import Block, Paragraph
from mage_cli.library.manual.describe import cap, join_words
from mage_cli.library.manual.writers.behaviour import rule_condition
from mage_cli.library.manual.writers.context import ManualContext
from mage_cli.library.manual.writers.flow import Section, distribute
from mage_cli.library.manual.writers.phrasing import sentence


def write(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """General, category-specific and interlock-derived warnings."""
    rng = ctx.rng("safety")
    cat = ctx.lex.cat
    intro = rng.choice([
        f"Read these safety instructions carefully before using the {ctx.appliance}. Failure to follow "
        "them may result in fire, electric shock, serious injury or damage to property.",
        "To reduce the risk of fire, electric shock or injury, always follow the basic safety precautions "
        "below.",
        f"Your safety is important to us. Please observe the following instructions when using this "
        f"{ctx.appliance}.",
        "The following warnings protect you and others from injury and prevent damage to the appliance.",
    ])
    general = [t for t in catalog.GENERIC_SAFETY if rng.random() < 0.7 and catalog.suits(t, cat)] \
        or list(catalog.GENERIC_SAFETY[:5])
    specific = list(cat.safety)
    rng.shuffle(specific)
    if ctx.signal_words and specific:
        words = ["WARNING", "CAUTION"]
        specific = [f"{words[k % 2] if rng.random() < 0.5 else 'WARNING'}: {t}" if k < 3 else t
                    for k, t in enumerate(specific)]
    derived = interlock_warnings(ctx, rng)
    sections: list[Section] = [("", [Paragraph(intro)])]
    sections.append((rng.choice(["General safety", "General safety instructions", "Basic precautions"]),
                     [ctx.items(general)]))
    if specific:
        sections.append((rng.choice([f"Using your {ctx.appliance} safely", f"{cap(ctx.appliance)} safety",
                                     "Specific safety instructions", "Appliance-specific warnings"]),
                         [ctx.items(specific)]))
    if derived:
        sections.append((rng.choice(["Safety interlocks", "Protective functions", "Built-in safety features"]),
                         [ctx.items(derived)]))
    sections.append(("", [Paragraph(rng.choice(["SAVE THESE INSTRUCTIONS", "Keep these instructions.",
                                               "SAVE THESE INSTRUCTIONS FOR FUTURE USE"]), "note")]))
    return distribute(sections, len(pages))


def interlock_warnings(ctx: ManualContext, rng: random.Random) -> list[str]:
    """Warnings derived from the guards, interlocks and rules of the HAG."""
    lex = ctx.lex
    out: list[str] = []
    for pid in start_guard_parts(ctx):
        closed = lex.atom(pid, start_guard_parts(ctx)[pid])
        other = lex.atom(pid, start_guard_parts(ctx)[pid], negate=True)
        out.append(sentence(rng.choice([
            f"The {ctx.appliance} only operates when {closed}. Never try to operate it while {other}, "
            f"and never tamper with the interlock of {lex.the(pid)}",
            f"{cap(lex.activity)} can only start when {closed}. Do not attempt to defeat this safety "
            "interlock",
        ])))
    for lock in lex.interlocks():
        when = lex.condition(lock.get("when"))
        blocked = lex.blocked_phrase(lock)
        singular = blocked.startswith("every") or len(lex.blocked(lock)) == 1
        verb = rng.choice(["is locked", "does not respond", "cannot be operated"] if singular
                          else ["are locked", "do not respond", "cannot be operated"])
        text = f"While {when}, {blocked} {verb}"
        if lock.get("message"):
            text += f": {lock['message']}"
        out.append(sentence(text))
    for rule in lex.rules():
        sets = rule.get("set") or {}
        if lex.status_var and str(sets.get(lex.status_var)) in ("paused", "idle", "finished"):
            parts = [c for c in (rule.get("when") or {}) if c in lex.parts]
            if parts:
                clauses = lex.effect_clauses({"set": sets, "clear": rule.get("clear")}, rule.get("when"))
                out.append(sentence(f"Safety feature: when {lex.condition(rule_condition(ctx.lex, rule))}, "
                                    f"{join_words(clauses)}"))
    for vid, var in lex.variables.items():
        if "lock" in str(var.get("name", "")).lower() and "on" in [str(v) for v in var.get("values", [])]:
            how = lex.fix(vid, "on")
            undo = lex.fix(vid, "off")
            if how and not how.startswith("make sure"):
                text = rng.choice([
                    f"Use the {lex.name(vid)} to stop children from operating the {ctx.appliance}: {how}",
                    f"When children are nearby, switch the {lex.name(vid)} on: {how}",
                ])
                if undo and undo != how:
                    text += f". To release it, {undo}"
                elif undo:
                    text += "; do the same again to release it"
                out.append(sentence(text))
    return out


def start_guard_parts(ctx: ManualContext) -> dict[str, Any]:
    """Binary parts whose state is required to start the program: part -> required spec."""
    lex = ctx.lex
    out: dict[str, Any] = {}
    if not lex.status_var:
        return out
    conds: list[dict[str, Any]] = []
    for pid in lex.parts:
        for edge in lex.edges(pid):
            if str(((edge.get("effects") or {}).get("set") or {}).get(lex.status_var)) == "running":
                conds.append(edge.get("requires") or {})
    for rule in lex.rules():
        if str((rule.get("set") or {}).get(lex.status_var)) == "running":
            conds.append(rule.get("when") or {})
    for cond in conds:
        for cid, spec in cond.items():
            if cid in lex.parts and lex.states(cid).get("type") == "binary" and cid not in out:
                out[cid] = spec
    return out
