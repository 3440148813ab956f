"""What the HAG's logic does, in the terms more than one page needs: knob travel, rules, the program."""

from __future__ import annotations

import random
from typing import Any

from mage_cli.library.manual.describe import Lexicon, cap, duration_words


def chain(lex: Lexicon, pid: str, action: str) -> tuple[list[str], bool]:
    """Node ids in the order one action walks them from the initial node; True if it wraps."""
    states = lex.states(pid)
    nxt: dict[str, str] = {}
    for edge in lex.edges(pid):
        if edge.get("action") == action and edge.get("from") is not None and str(edge["from"]) not in nxt:
            nxt[str(edge["from"])] = str(edge["to"])
    start = str(states.get("initial", lex.nodes(pid)[0]["id"] if lex.nodes(pid) else ""))
    order = [start]
    while order[-1] in nxt and nxt[order[-1]] not in order:
        order.append(nxt[order[-1]])
    wraps = order[-1] in nxt and nxt[order[-1]] == order[0]
    return order, wraps


def rotation(lex: Lexicon, pid: str) -> dict[str, Any]:
    """Increase direction, step angle, wrap and one-way facts of a rotary part."""
    nodes = lex.nodes(pid)
    ids = [str(n["id"]) for n in nodes]
    inc, step, wrap, back = "clockwise", None, False, False
    for edge in lex.edges(pid):
        if edge.get("action") != "rotate":
            continue
        a, b = str(edge.get("from")), str(edge.get("to"))
        if a in ids and b in ids:
            ia, ib = ids.index(a), ids.index(b)
            if ib == ia + 1:
                inc, step = str(edge.get("direction", "clockwise")), edge.get("angle", step)
            elif ib == ia - 1:
                back = True
            elif ia == len(ids) - 1 and ib == 0:
                wrap = True
    dec = "counterclockwise" if inc == "clockwise" else "clockwise"
    return {"inc": inc, "dec": dec, "step": step, "wrap": wrap, "one_way": not back}


def rule_condition(lex: Lexicon, rule: dict[str, Any]) -> dict[str, Any]:
    """A rule's `when` without the guards that only stop it from firing twice (X is not <new X>)."""
    sets = rule.get("set") or {}
    if len(sets) > 1:
        return dict(rule.get("when") or {})  # 'X is not <new X>' also decides the other effects: told
    out = {}
    for cid, spec in (rule.get("when") or {}).items():
        if cid in sets:
            split = lex.allowed(cid, spec)
            if split is not None and [str(v) for v in split[1]] == [str(sets[cid])]:
                continue
        out[cid] = spec
    return out or dict(rule.get("when") or {})


def program_summary(lex: Lexicon, rng: random.Random) -> str:
    """How the program duration is set, for the settings page."""
    program = lex.logic.get("program") or {}
    duration = program.get("duration") or {}
    if duration.get("part"):
        pid = duration["part"]
        unit = str(lex.states(pid).get("unit", "") or "")
        if lex.states(pid).get("type") == "continuous" and unit in ("min", "s", "h"):
            return rng.choice([f"The duration of {lex.activity} is set with {lex.the(pid)}.",
                               f"Set the time with {lex.the(pid)}; {lex.activity} ends when it has run down."])
        return rng.choice([f"How long {lex.activity} lasts depends on the setting of {lex.the(pid)} "
                           "(see the Value column).",
                           f"The duration of {lex.activity} follows from the position of {lex.the(pid)}."])
    if duration.get("variable"):
        var = duration["variable"]
        fmt = " in minutes and seconds" if duration.get("format") == "mmss" else ""
        return f"The {lex.name(var)} is entered{fmt} before starting; see the operating instructions."
    if duration.get("value"):
        return f"{cap(lex.activity)} lasts {duration_words(str(duration['value']))}."
    return ""


def finish_clauses(lex: Lexicon) -> list[str]:
    """What the program's end changes, leaving out the obvious status change to finished."""
    finish = dict((lex.logic.get("program") or {}).get("on_finish") or {})
    sets = {k: v for k, v in (finish.get("set") or {}).items()
            if not (k == lex.status_var and str(v) == "finished")}
    finish["set"] = sets
    return lex.effect_clauses(finish)
