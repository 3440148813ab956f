"""The specifications page: brand, model, the instance's specs, dimensions and colour."""

from __future__ import annotations

from typing import Any

from mage_cli.library.manual.blocks import Block, Paragraph, Table
from mage_cli.library.manual.describe import cap, num
from mage_cli.library.manual.writers.context import ManualContext
from mage_cli.library.manual.writers.flow import Section, distribute


def write(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """The specification table with dimensions and colour."""
    rng = ctx.rng("specifications")
    header = rng.choice([("Item", "Value"), ("Specification", ""), ("Parameter", "Data")])
    rows: list[tuple[str, str]] = [("Brand", ctx.brand), ("Model", ctx.model),
                                   ("Product", cap(ctx.appliance))]
    for key, value in ((ctx.hag.get("instance") or {}).get("specs") or {}).items():
        rows.append((str(key), num(value)))
    appearance = ctx.hag.get("appearance") or {}
    size = appearance.get("size")
    if size and len(size) == 3:
        w, d, h = (round(float(v) * 1000) for v in size)
        rows.append(("Dimensions (W x D x H)", f"{w} x {d} x {h} mm"))
    if appearance.get("color"):
        rows.append(("Colour", colour_name(str(appearance["color"]))))
    note = rng.choice(["Specifications are subject to change without notice.",
                       "The rating plate with the electrical data is on the back of the appliance.",
                       "In the interest of continuous improvement, technical data may change without notice."])
    sections: list[Section] = [("", [Table(header, tuple(rows), (0.5, 0.5))]), ("", [Paragraph(note, "small")])]
    return distribute(sections, len(pages))


def colour_name(hex_colour: str) -> str:
    """A rough colour name for '#rrggbb'."""
    text = hex_colour.lstrip("#")
    try:
        r, g, b = (int(text[k:k + 2], 16) / 255 for k in (0, 2, 4))
    except (ValueError, IndexError):
        return hex_colour
    high, low = max(r, g, b), min(r, g, b)
    light = (high + low) / 2
    if high - low < 0.12:
        return "white" if light > 0.88 else "silver" if light > 0.7 else "grey" if light > 0.35 else "black"
    if r >= g and r >= b:
        hue = "red" if g < 0.6 * r else "orange" if b < 0.5 * g else "pink"
    elif g >= r and g >= b:
        hue = "green"
    else:
        hue = "blue"
    return ("dark " if light < 0.3 else "light " if light > 0.75 else "") + hue
