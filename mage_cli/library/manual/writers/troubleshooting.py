"""The troubleshooting pages: a problem / cause / solution table from the HAG's guards plus common faults."""

from __future__ import annotations

from typing import Any

from mage_cli.library.manual import catalog
from mage_cli.library.manual.blocks import Block, Paragraph, Table
from mage_cli.library.manual.describe import PARTICIPLE, cap
from mage_cli.library.manual.writers.context import ManualContext
from mage_cli.library.manual.writers.flow import Section, distribute
from mage_cli.library.manual.writers.phrasing import sentence


def write(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """A problem / cause / solution table from the HAG's guards plus common faults."""
    rng = ctx.rng("troubleshooting")
    header = rng.choice([("Problem", "Possible cause", "Solution"), ("Symptom", "Cause", "What to do"),
                         ("Fault", "Reason", "Remedy")])
    rows = trouble_rows(ctx)
    cat_rows = list(ctx.lex.cat.trouble)
    rng.shuffle(cat_rows)
    generic = [r for r in catalog.GENERIC_TROUBLE if rng.random() < 0.7] or list(catalog.GENERIC_TROUBLE[:1])
    order = [generic[:1], rows, cat_rows, generic[1:]]
    all_rows = [tuple(r) for group in order for r in group]
    intro = rng.choice([
        "Before calling for service, check whether you can solve the problem yourself with the help of this "
        "table.",
        "Many problems are easy to solve. Check the table below before contacting customer service.",
        f"If your {ctx.appliance} does not work as expected, look for the problem in the table.",
    ])
    outro = rng.choice([
        f"If the problem persists, switch the appliance off, unplug it and contact customer service. Quote "
        f"the model number {ctx.model}.",
        f"If none of these solutions helps, contact an authorised service centre and give the model number "
        f"{ctx.model}.",
    ])
    sections: list[Section] = [("", [Paragraph(intro)]),
                               ("", [Table(header, tuple(all_rows), (0.3, 0.33, 0.37))]),
                               ("", [Paragraph(outro)])]
    return distribute(sections, len(pages))


def trouble_rows(ctx: ManualContext) -> list[tuple[str, str, str]]:
    """Rows derived from requires guards, interlocks and pausing rules."""
    lex = ctx.lex
    rows: list[tuple[str, str, str]] = []
    seen: set[tuple[str, str]] = set()

    def add(problem: str, cause: str, solution: str) -> None:
        """Add one row unless it repeats an earlier problem and cause."""
        key = (problem, cause)
        if cause and solution and key not in seen:
            seen.add(key)
            rows.append((sentence(problem)[:-1], sentence(cause)[:-1], sentence(solution)[:-1]))

    act = lex.activity
    groups: dict[tuple[str, str, str, str], list[str]] = {}
    for pid in lex.parts:
        for edge in lex.edges(pid):
            req = edge.get("requires")
            if not req:
                continue
            starts = lex.status_var and str(((edge.get("effects") or {}).get("set") or {})
                                            .get(lex.status_var)) == "running"
            action = str(edge.get("action"))
            for cid, spec in req.items():
                cause = lex.atom(cid, spec, negate=True)
                solution = lex.fix(cid, spec)
                if edge.get("message") and len(req) == 1:
                    solution = f"{solution} ({edge['message']})" if solution else str(edge["message"])
                key = ("start" if starts else "respond", action, cause, solution)
                if pid not in groups.setdefault(key, []):
                    groups[key].append(pid)
    for (what, action, cause, solution), pids in groups.items():
        if what == "start":
            problem = f"{cap(act)} does not start when {lex.names(pids, 'or')} is " \
                      f"{PARTICIPLE.get(action, action)}"
        else:
            many = len(pids) > 1
            problem = f"{cap(lex.names(pids))} {'do' if many else 'does'} not respond"
        add(problem, cause, solution)
    for lock in lex.interlocks():
        subject, plural = lex.blocked_subject(lock)
        problem = f"{cap(subject)} {'do' if plural else 'does'} not respond"
        cause = lex.condition(lock.get("when"))
        fixes = [lex.fix(cid, {"not": spec}) for cid, spec in (lock.get("when") or {}).items()]
        solution = "; ".join(f for f in fixes if f) or str(lock.get("message", ""))
        add(problem, cause, solution)
    if lex.status_var:
        for rule in lex.rules():
            new = str((rule.get("set") or {}).get(lex.status_var))
            when = rule.get("when") or {}
            parts = {cid: spec for cid, spec in when.items() if cid in lex.parts}
            if not parts:
                continue
            normal = any(str(lex.states(c).get("initial")) in lex.yes(c, s_) for c, s_ in parts.items())
            if new in ("paused", "idle", "finished") and not normal:
                verb = {"paused": "pauses", "idle": "stops", "finished": "stops"}[new]
                cause = lex.condition(parts)
                solution = "; ".join(f for f in (lex.fix(c, {"not": s}) for c, s in parts.items()) if f)
                resume = resume_hint(ctx)
                if resume and new == "paused":
                    solution += f"; {resume}"
                add(f"{cap(act)} {verb} unexpectedly", cause, solution)
            elif new == "running":
                for cid, spec in parts.items():
                    add(f"{cap(act)} does not start", lex.atom(cid, spec, negate=True), lex.fix(cid, spec))
    return rows


def resume_hint(ctx: ManualContext) -> str:
    """How paused operation continues: a button press or automatically."""
    lex = ctx.lex
    for pid, edge in lex.setters(lex.status_var or "", ["running"]):
        when = (edge.get("when") or {}).get(lex.status_var or "")
        if when is not None and "paused" in lex.yes(lex.status_var or "", when):
            return f"then {lex.action_phrase(pid, edge)} to resume"
    for rule in lex.rules():
        if str((rule.get("set") or {}).get(lex.status_var)) == "running":
            return f"{lex.activity} then continues automatically"
    return ""
