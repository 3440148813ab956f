"""The installation pages: unpacking, placement, electrical connection and first use."""

from __future__ import annotations

from typing import Any

from mage_cli.library.manual import catalog
from mage_cli.library.manual.blocks import Block, Paragraph
from mage_cli.library.manual.describe import join_words
from mage_cli.library.manual.writers.context import ManualContext
from mage_cli.library.manual.writers.flow import Section, distribute
from mage_cli.library.manual.writers.phrasing import sentence


def write(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """Unpacking, placement, electrical connection and first use."""
    rng = ctx.rng("installation")
    cat = ctx.lex.cat
    unpack = [t for t in catalog.UNPACKING if rng.random() < 0.75] or list(catalog.UNPACKING[:3])
    place = list(cat.placement) + [t for t in catalog.GENERIC_PLACEMENT
                                   if rng.random() < 0.6 and catalog.suits(t, cat)]
    size = (ctx.hag.get("appearance") or {}).get("size")
    if size and len(size) == 3:
        w, d, h = (round(float(v) * 100) for v in size)
        place.insert(0, rng.choice([
            f"The appliance measures {w} x {d} x {h} cm (width x depth x height). Choose a place with "
            "enough room around it.",
            f"Allow for the size of the appliance ({w} cm wide, {d} cm deep and {h} cm high) plus the "
            "clearances given below.",
        ]))
    elec = [t for t in catalog.ELECTRICAL if rng.random() < 0.7] or list(catalog.ELECTRICAL[:2])
    specs = (ctx.hag.get("instance") or {}).get("specs") or {}
    volt = next((str(v) for k, v in specs.items() if "volt" in str(k).lower()), None)
    if volt:
        elec.insert(0, f"Connect the appliance only to a {volt} supply.")
    first = list(cat.first_use) + [t for t in catalog.GENERIC_FIRST_USE if rng.random() < 0.6]
    initial = initial_settings(ctx)
    sections: list[Section] = [
        (rng.choice(["Unpacking", "Unpacking the appliance", "Removing the packaging"]), [ctx.items(unpack)]),
        (rng.choice(["Placement", "Choosing a location", "Where to place the appliance"]), [ctx.items(place)]),
        (rng.choice(["Electrical connection", "Connecting to the mains", "Power supply"]), [ctx.items(elec)]),
        (rng.choice(["Before first use", "First use", "Getting started"]), [ctx.items(first, steps=True)]),
    ]
    if initial:
        sections[-1][1].append(Paragraph(initial))
    if rng.random() < 0.5:
        sections[1], sections[2] = sections[2], sections[1]
    return distribute(sections, len(pages))


def initial_settings(ctx: ManualContext) -> str:
    """One sentence naming how each stateful part is set when delivered."""
    lex = ctx.lex
    rng = ctx.rng("initial")
    phrases = []
    for pid, part in lex.parts.items():
        states = part.get("states") or {}
        if states.get("type") == "momentary" or states.get("initial") is None:
            continue
        label = lex.label(pid, states["initial"])
        if states.get("type") == "binary":
            phrases.append(f"{lex.the(pid)} is {label}")
        else:
            phrases.append(f"{lex.the(pid)} is set to {label}")
    if not phrases:
        return ""
    lead = rng.choice(["When the appliance is delivered,", "Factory settings:", "Initially,",
                       "When you first unpack it,"])
    return sentence(f"{lead} {join_words(phrases)}")
