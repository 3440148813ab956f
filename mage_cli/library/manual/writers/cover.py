"""The cover page: brand, model, product name, a drawing, a read-me note and the contents."""

from __future__ import annotations

from typing import Any

from mage_cli.library.manual.blocks import Block, Figure, Heading, Paragraph, Table
from mage_cli.library.manual.describe import cap
from mage_cli.library.manual.writers.context import ManualContext


def write(ctx: ManualContext, pages: list[dict[str, Any]]) -> list[list[Block]]:
    """Brand, model, product name, a drawing, a read-me note and the contents."""
    out = []
    for page in pages:
        rng = ctx.rng(page["number"])
        blocks: list[Block] = [Paragraph(ctx.brand, "brand"), Paragraph(cap(ctx.appliance), "lead")]
        blocks.append(Paragraph(rng.choice([f"Model {ctx.model}", f"Model: {ctx.model}",
                                            f"Type {ctx.model}", f"Model number {ctx.model}"]), "center"))
        blocks.append(Figure("cover", 0.28))
        blocks.append(Paragraph(rng.choice([
            "Please read these instructions carefully before using the appliance and keep them for future "
            "reference.",
            "Read this manual thoroughly before first use and keep it in a safe place.",
            f"Thank you for choosing this {ctx.appliance}. Read the safety instructions and the operating "
            "instructions before using it.",
            "Keep this manual for future use. If you pass the appliance on, pass the manual on too.",
        ]), "center"))
        rows = []
        for title, first, last in _contents(ctx):
            rows.append((title, str(first) if first == last else f"{first}-{last}"))
        blocks.append(Heading(rng.choice(["Contents", "Table of contents", "In this manual"])))
        blocks.append(Table(("Section", "Page"), tuple(rows), (0.8, 0.2)))
        out.append(blocks)
    return out


def _contents(ctx: ManualContext) -> list[tuple[str, int, int]]:
    runs: list[tuple[str, int, int]] = []
    last_type = None
    for page in ctx.pages[1:]:
        if page["type"] == last_type:
            title, first, _ = runs[-1]
            runs[-1] = (title, first, page["number"])
        else:
            runs.append((str(page.get("title") or page["type"]), page["number"], page["number"]))
        last_type = page["type"]
    return runs
