"""The programs and settings pages: a table of every position of each control, plus tips."""

from __future__ import annotations

from typing import Any

from mage_cli.library.manual import catalog
from mage_cli.library.manual.blocks import Block, Heading, Paragraph, Table
from mage_cli.library.manual.describe import degrees
from mage_cli.library.manual.writers.behaviour import chain, program_summary, rotation
from mage_cli.library.manual.writers.context import ManualContext
from mage_cli.library.manual.writers.phrasing import times_words


def write(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """Settings tables of the discrete and continuous parts, plus tips."""
    lex = ctx.lex
    rng = ctx.rng("programs")
    header = rng.choice([("Control", "Setting", "Value", "Angle", "How to select"),
                         ("Control", "Position", "Value", "Dial angle", "Operation"),
                         ("Control", "Label", "Value", "Angle", "To select")])
    tips = list(lex.cat.tips) + [t for t in catalog.GENERIC_TIPS if rng.random() < 0.5]
    out = []
    assigned = {page["number"]: [pid for pid, p in lex.parts.items()
                                 if page["number"] in (p.get("pages") or [])
                                 and (p.get("states") or {}).get("type") in ("discrete", "continuous")]
                for page in pages}
    if not any(assigned.values()):
        assigned[pages[-1]["number"]] = [pid for pid, p in lex.parts.items()
                                         if (p.get("states") or {}).get("type") in ("discrete", "continuous")]
    for index, page in enumerate(pages):
        prng = ctx.rng(page["number"])
        blocks: list[Block] = []
        parts = assigned[page["number"]]
        if index == 0 and not parts:
            later = next((pg["number"] for pg in pages if assigned[pg["number"]]), None)
            if later:
                blocks.append(Paragraph(prng.choice([
                    f"The table on page {later} lists every position of each control with its value and "
                    "the angle or number of presses needed to reach it from the default setting.",
                    f"See page {later} for the settings of each control.",
                ])))
        elif index == 0:
            blocks.append(Paragraph(prng.choice([
                "The table lists every position of each control with its value and the angle or number of "
                "presses needed to reach it from the default setting.",
                "Use this chart to choose the right setting. Angles are measured from the starting position.",
                "Each control and its settings are listed below.",
            ])))
        for pid in parts:
            blocks.append(Heading(ctx.part_heading(pid), 2))
            rows = [row[1:] for row in setting_rows(ctx, pid)]
            keep = [0] + [c for c in (1, 2) if any(r[c] != "-" for r in rows)] + [3]
            widths = (0.26, 0.22, 0.18, 0.34)
            blocks.append(Table(tuple(header[1:][c] for c in keep), tuple(tuple(r[c] for c in keep) for r in rows),
                                tuple(widths[c] for c in keep)))
        if index == 0 or not parts:
            extra = program_summary(ctx.lex, prng)
            if extra:
                blocks.append(Paragraph(extra))
        tip_page = next((k for k, pg in enumerate(pages) if not assigned[pg["number"]]), len(pages) - 1)
        if index == tip_page and tips:
            blocks.append(Heading(prng.choice(["Tips", "Useful tips", "Recommendations"]), 2))
            blocks.append(ctx.items(tips if not parts else tips[:3]))
        out.append(blocks)
    return out


def setting_rows(ctx: ManualContext, pid: str) -> list[tuple[str, str, str, str, str]]:
    """One table row per state of a discrete/continuous part."""
    lex = ctx.lex
    states = lex.states(pid)
    nodes = lex.nodes(pid)
    edges = lex.edges(pid)
    actions = {str(e.get("action")) for e in edges}
    init = str(states.get("initial"))
    name = lex.name(pid)
    rows = []
    presses: dict[str, int] = {}
    if actions == {"press"}:
        order, _ = chain(ctx.lex, pid, "press")
        presses = {n: k for k, n in enumerate(order)}
    rot = rotation(ctx.lex, pid) if "rotate" in actions else None
    init_angle = next((n.get("angle") for n in nodes if str(n["id"]) == init), 0) or 0
    for node in nodes:
        nid = str(node["id"])
        label = str(node.get("label", nid))
        value = lex.value_text(pid, node["value"]) if node.get("value") is not None else "-"
        angle = degrees(node["angle"]) if node.get("angle") is not None else "-"
        if nid == init:
            how = "default"
        elif presses:
            k = presses.get(nid)
            how = f"press {times_words(k)}" if k is not None else "-"
        elif rot and node.get("angle") is not None:
            diff = float(node["angle"]) - float(init_angle)
            direction = rot["inc"] if diff > 0 else rot["dec"]
            how = f"turn {degrees(abs(diff))} {direction}"
        elif "set" in actions:
            how = f"set to {label}"
        else:
            how = "-"
        rows.append((name, label, value, angle, how))
    return rows
