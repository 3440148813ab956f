"""Regenerate docs/contact-sheets/<category>.png: one appliance of each benchmark category, front,
oblique and top views with every visible part boxed and named (the sheet of `mage view --size 400`).

    python scripts/make_contact_sheets.py            # all 14 benchmark categories
    python scripts/make_contact_sheets.py oven kettle

The appliance is the category's example (examples/hag/<category>.yaml) when it has a display,
else the first train instance of the library that has one (mixers have none). Its display is
lit: each component its `lit` condition names takes the first value that meets it (power on, the
programme dial off Off), and the appliance's rules then settle the state. Each sheet is written
with PNG optimisation and stays well under 150 KB (about 10-35 KB).
"""

from __future__ import annotations

import sys
import tempfile
from pathlib import Path

from PIL import Image

from mage_cli.hag.conditions import value_matches
from mage_cli.hag.io import load_hag, load_hag_dict
from mage_cli.hag.model import Hag
from mage_cli.library.registry import BENCHMARK_CATEGORIES
from mage_cli.library.variants import build_instance, split_of
from mage_cli.sim.bullet.sheet import contact_sheet
from mage_cli.sim.symbolic.engine import Simulator

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "contact-sheets"
SEARCH = 40  # library indices looked at for an instance with a display
SIZE = 400  # pixels per view: large enough to read the display and the part names


def pick(category: str) -> Hag:
    """The example HAG if it has a display, else the first train instance with one, else the example."""
    example = load_hag(ROOT / "examples" / "hag" / f"{category}.yaml")
    if any(p.is_display for p in example.parts):
        return example
    for index in range(SEARCH):
        if split_of(category, index) != "train":
            continue
        raw = build_instance(category, index)
        if any(p["kind"] == "display" for p in raw["parts"]):
            return load_hag_dict(raw, raw["id"])
    return example


def lit_state(hag: Hag) -> dict:
    """The initial state with every display's `lit` condition made true (the first value of each
    named component that meets it), then settled by the appliance's rules."""
    sim = Simulator(hag)
    start = sim.to_dict(sim.initial_state())
    wanted = {}
    for part in (p for p in hag.parts if p.is_display):
        for comp, spec in part.lit.items():
            values = [start[comp], *(sim.domain(comp) or ())]
            wanted[comp] = next(v for v in values if value_matches(v, spec))
    return sim.to_dict(sim.settle(sim.from_dict(wanted)))


def main(categories: list[str]) -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for category in categories:
        hag = pick(category)
        target = OUT / f"{category}.png"
        with tempfile.TemporaryDirectory() as tmp:
            raw = contact_sheet(hag, Path(tmp) / "sheet.png", size=SIZE, state=lit_state(hag))
            Image.open(raw).save(target, optimize=True)  # smaller than the default encoding, same pixels
        print(f"{target.relative_to(ROOT)}  {hag.id}  {target.stat().st_size // 1024} KB")


if __name__ == "__main__":
    main(sys.argv[1:] or list(BENCHMARK_CATEGORIES))
