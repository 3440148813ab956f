"""The product overview: the drawing, its caption, the numbered legend and where the controls are."""

from __future__ import annotations

import random
from collections import Counter
from typing import Any

from mage_cli.library.manual.blocks import Block, Figure, Heading, Legend, Paragraph
from mage_cli.library.manual.describe import cap, join_words
from mage_cli.library.manual.writers.context import ManualContext

# Where `appearance.panel` puts the control panel on the front; other values get no panel sentence.
FRONT_PANEL = {"right": "on the right-hand side of the front", "left": "on the left-hand side of the front",
               "top": "along the top of the front", "bottom": "along the bottom of the front", "front": "on the front"}
# The part kinds a person operates or reads (doors, lids, drawers and trays are not on a control panel).
CONTROL_KINDS = ("button", "knob", "dial", "switch", "slider", "key", "display", "lever")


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
        if panel in FRONT_PANEL:
            blocks.append(Paragraph(panel_sentence(ctx, panel, rng)))
        out.append(blocks)
    return out


def part_face(part: dict[str, Any]) -> str:
    """The face a part sits on, as its layout gives it (the legend's '(side)' and the renderer use the same)."""
    return str((part.get("layout") or {}).get("face", "front"))


def panel_sentence(ctx: ManualContext, panel: str, rng: random.Random) -> str:
    """Where the control panel is, agreeing with the faces the legend gives each control.

    `appearance.panel` says where the panel lies on the front, but some appliances carry their
    controls on the side (toasters), the top (cooktops, touch air fryers) or inside (fridges): the
    panel is then named by the face most controls sit on, and controls elsewhere are named too.
    """
    faces = {pid: part_face(part) for pid, part in ctx.lex.parts.items() if part.get("kind") in CONTROL_KINDS}
    counts = Counter(faces.values())
    main = counts.most_common(1)[0][0] if counts else "front"
    where = FRONT_PANEL[panel] if main == "front" else face_words(main)
    others = [pid for pid, face in faces.items() if face != main]
    if not others:
        return rng.choice([f"The control panel is {where}.", f"All controls are grouped on a panel {where}."])
    text = rng.choice([f"The control panel is {where}.", f"Most controls are grouped on a panel {where}."])
    for face in dict.fromkeys(faces[pid] for pid in others):
        here = [pid for pid in others if faces[pid] == face]
        names = join_words([ctx.lex.the(pid) for pid in here])
        text += f" {cap(names)} {'is' if len(here) == 1 else 'are'} {face_words(face)}."
    return text


def face_words(face: str) -> str:
    """'on the top of the appliance' for a face other than a position on the front."""
    return {"front": "on the front", "top": "on the top of the appliance", "side": "on the side of the appliance",
            "inside": "inside the appliance"}.get(face, f"on the {face}")
