"""The cleaning and maintenance pages: generic and category care, the controls, the door."""

from __future__ import annotations

from typing import Any

from mage_cli.library.manual import catalog
from mage_cli.library.manual.blocks import Block, Paragraph
from mage_cli.library.manual.writers.context import ManualContext
from mage_cli.library.manual.writers.flow import Section, distribute


def write(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """Category-aware cleaning, maintenance and storage text."""
    lex = ctx.lex
    rng = ctx.rng("cleaning")
    cat = lex.cat
    clean = [t for t in catalog.GENERIC_CLEANING if rng.random() < 0.7 and catalog.suits(t, cat)] \
        or list(catalog.GENERIC_CLEANING[:1])
    clean += list(cat.cleaning)
    power = [pid for pid in lex.parts if lex.states(pid).get("type") == "binary"
             and {str(n.get("label")).lower() for n in lex.nodes(pid)} == {"on", "off"}]
    if power:
        clean.insert(0, f"Switch the appliance off with {lex.the(power[0])} and unplug it before cleaning.")
    controls = [pid for pid in lex.parts if lex.part_kind(pid) in ("knob", "dial", "button", "key", "switch")]
    if controls:
        clean.append(rng.choice([
            "Wipe the control panel with a slightly damp cloth only; do not let water get behind "
            f"{lex.names(controls[:3])}.",
            f"Clean the controls ({lex.names(controls[:3])}) with a soft, slightly damp cloth.",
        ]))
    doors = [pid for pid in lex.parts if lex.part_kind(pid) in ("door", "lid")]
    for pid in doors[:1]:
        clean.append(rng.choice([f"Clean {lex.the(pid)} inside and out and check that it closes properly.",
                                 f"Wipe the inside of {lex.the(pid)} and its edges after use."]))
    maint = list(cat.maintenance) + [t for t in catalog.GENERIC_MAINTENANCE if rng.random() < 0.7]
    intro = rng.choice([
        f"Regular cleaning keeps your {ctx.appliance} in good condition and extends its life.",
        "Clean the appliance regularly and remove any food or dirt residues.",
        "Proper care ensures safe operation and good results.",
    ])
    sections: list[Section] = [("", [Paragraph(intro)]),
                               (rng.choice(["Cleaning", "Cleaning the appliance", "Everyday cleaning"]),
                                [ctx.items(clean)]),
                               (rng.choice(["Maintenance", "Care and storage", "Maintenance and disposal"]),
                                [ctx.items(maint)])]
    return distribute(sections, len(pages))
