"""The product overview: the drawing, its caption, the numbered legend and where the controls are."""

from __future__ import annotations

from typing import Any

from mage_cli.library.manual.blocks import Block, Figure, Heading, Legend, Paragraph
from mage_cli.library.manual.describe import cap, join_words
from mage_cli.library.manual.writers.context import ManualContext


def write(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """The drawing, its caption and the numbered legend."""
    out = []
    lex = ctx.lex
    faces = {str((p.get("layout") or {}).get("face", "front")) for p in lex.parts.values()}
    for page in pages:
        rng = ctx.rng(page["number"])
        views = ["front"] + [f for f in ("top", "side", "inside") if f in faces]
        view_text = join_words([{"front": "the front", "top": "the top", "side": "the side",
                                 "inside": "the inside"}[v] for v in views])
        intro = rng.choice([
            f"The illustration shows {view_text} of the {ctx.appliance}. The numbers refer to the list below.",
            f"Get to know the parts of your {ctx.appliance}. Each number in the drawing marks one part.",
            f"The drawing below shows {view_text} of the appliance; the key names every numbered part.",
            f"Before using the {ctx.appliance}, identify its parts with the help of this diagram.",
        ])
        caption = rng.choice([f"Fig. 1 {cap(ctx.appliance)}, {view_text}", f"Figure 1: {cap(view_text)} view",
                              f"{cap(ctx.appliance)} - parts and controls"])
        legend = []
        for pid, part in lex.parts.items():
            face = str((part.get("layout") or {}).get("face", "front"))
            suffix = "" if face == "front" else f" ({face})"
            legend.append((lex.callout[pid], f"{lex.name(pid)}{suffix}"))
        blocks: list[Block] = [Paragraph(intro), Figure("overview", 0.5, caption),
                               Heading(rng.choice(["Key", "Legend", "Parts", "Parts and controls"]), 2),
                               Legend(tuple(legend), ctx.legend_sep)]
        panel = str((ctx.hag.get("appearance") or {}).get("panel", "") or "")
        if panel in ("right", "left", "top", "bottom", "front"):
            where = {"right": "on the right-hand side of the front", "left": "on the left-hand side of the front",
                     "top": "along the top of the front", "bottom": "along the bottom of the front",
                     "front": "on the front"}[panel]
            blocks.append(Paragraph(rng.choice([f"The control panel is {where}.",
                                                f"All controls are grouped on a panel {where}."])))
        out.append(blocks)
    return out
