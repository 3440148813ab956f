"""A tiny draft to review, written as `mage annotate` would leave it: three pages with images and text,
the tiny oven's parts (plus a light switch the manual does not have) proposed with their page, span and
quote, a proposed variable and rule, and no split."""

from __future__ import annotations

import copy
from pathlib import Path
from typing import Any

import yaml
from PIL import Image, ImageDraw

FIXTURES = Path(__file__).resolve().parent.parent / "fixtures"

PAGE_TEXTS = {
    1: "Owner's manual\nTestco TO-1 oven\n",
    2: "Parts\n1 oven door\n2 timer knob\n3 start button\n4 light switch\n",
    3: "Operation\nClose the oven door, turn the timer knob, press the start button.\n",
}
PAGE_TYPES = {1: "cover", 2: "product_overview", 3: "operating_instructions"}
LEGEND = {"door": "1 oven door", "timer": "2 timer knob", "start": "3 start button", "light": "4 light switch"}
SIZE = (240, 320)


def _page_image(number: int, path: Path) -> None:
    """A page picture: the title and, on the parts page, an oven with a door and two controls."""
    image = Image.new("RGB", SIZE, "white")
    draw = ImageDraw.Draw(image)
    draw.text((12, 10), PAGE_TEXTS[number].splitlines()[0], fill="black")
    if number == 2:
        draw.rectangle((20, 60, 220, 200), outline="black", width=2)  # the oven
        draw.rectangle((28, 70, 150, 190), outline="gray", width=2)  # its door
        draw.ellipse((170, 80, 205, 115), outline="black", width=2)  # timer knob
        draw.rectangle((172, 140, 204, 160), outline="black", width=2)  # start button
        for i, line in enumerate(PAGE_TEXTS[2].splitlines()[1:]):
            draw.text((20, 220 + 16 * i), line, fill="black")
    image.save(path)


def tiny_draft() -> dict[str, Any]:
    """The draft document (page files under pages/)."""
    oven = yaml.safe_load((FIXTURES / "tiny_oven.yaml").read_text(encoding="utf-8"))
    legend_text = PAGE_TEXTS[2]
    parts = []
    light = {"id": "light", "name": "light switch", "kind": "switch", "pages": [2],
             "states": {"type": "binary", "initial": "off", "nodes": [{"id": "off", "label": "off"}, {"id": "on", "label": "on"}],
                        "edges": [{"from": "off", "to": "on", "action": "press"}, {"from": "on", "to": "off", "action": "press"}]}}
    for part in [*copy.deepcopy(oven["parts"]), light]:
        quote = LEGEND[part["id"]]
        start = legend_text.index(quote)
        part["pages"] = [2, 3] if part["id"] != "light" else [2]
        part["provenance"] = {"page": 2, "status": "proposed", "by": "mage-annotate", "span": [start, start + len(quote)],
                              "quote": quote}
        parts.append(part)
    return {
        "schema_version": 2,
        "id": "testco_to_1",
        "category": "oven",
        "draft": {"stage": "annotated", "by": "mage-annotate", "lacks": ["boxes"]},
        "document": {"id": "manual_testco_to_1", "brand": "Testco", "model": "TO-1", "language": "en",
                     "source": "tests/review/drafts.py", "page_count": 3,
                     "provenance": {"status": "proposed", "by": "mage-collect"}},
        "pages": [{"number": n, "type": PAGE_TYPES[n], "title": PAGE_TEXTS[n].splitlines()[0],
                   "file": f"pages/page-{n:02d}.png", "text_file": f"pages/page-{n:02d}.txt",
                   "provenance": {"page": n, "status": "proposed", "by": "mage-collect"}} for n in PAGE_TEXTS],
        "parts": parts,
        "variables": [{**oven["variables"][0], "provenance": {"page": 3, "status": "proposed", "by": "mage-annotate"}}],
        "logic": {"rules": [{**oven["logic"]["rules"][0], "provenance": {"page": 3, "status": "proposed", "by": "mage-annotate"}}],
                  "program": oven["logic"]["program"]},
    }


def write_tiny_draft(folder: Path) -> Path:
    """Write the draft with its page images and texts into `folder`; the draft's path."""
    pages = folder / "pages"
    pages.mkdir(parents=True, exist_ok=True)
    for number, text in PAGE_TEXTS.items():
        (pages / f"page-{number:02d}.txt").write_text(text, encoding="utf-8")
        _page_image(number, pages / f"page-{number:02d}.png")
    path = folder / "annotated.yaml"
    path.write_text(yaml.safe_dump(tiny_draft(), sort_keys=False, allow_unicode=True), encoding="utf-8")
    return path
