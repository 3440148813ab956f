"""The shared state of one manual: its HAG, lexicon and the style choices drawn once per manual.

The phrasing of a manual is drawn from a `random.Random` seeded with the HAG id, so one HAG always
reads the same while two instances of a category read differently (templates, synonyms, voice,
sentence order, list style). Page writers draw from `ctx.rng(tag)`, one stream per page or section,
so that one page's wording does not shift when another page changes.
"""

from __future__ import annotations

import random
from typing import Any, Sequence

from mage_cli.library.manual.blocks import Items
from mage_cli.library.manual.describe import Lexicon, cap


class ManualContext:
    """What every page writer of one manual reads: the HAG, its lexicon and the manual's style."""

    def __init__(self, hag: dict[str, Any]) -> None:
        self.hag = hag
        self.lex = Lexicon(hag)
        self.ident = str(hag.get("id", "manual"))
        # The order of these draws fixes every manual's style: keep it.
        base = random.Random(f"manual:{self.ident}")
        self.voice = base.choice(["imperative", "descriptive"])
        self.bullet = base.choice(["-", "-", "*", "1."])
        self.step_marker = base.choice(["1.", "1)"])
        self.legend_sep = base.choice(["  ", " - ", ". ", ": "])
        self.heading_style = base.choice(["num_dot", "name_paren", "num_space", "name_callout"])
        self.footer_style = base.choice(["brand_dash", "page_of", "pipe", "model_only"])
        self.signal_words = base.random() < 0.6
        self.op_format = base.choice(["prose", "steps", "mixed"])
        doc = hag.get("document", {}) or {}
        self.brand = str(doc.get("brand", ""))
        self.model = str(doc.get("model", ""))
        self.pages: list[dict[str, Any]] = list(hag.get("pages", []) or [])
        self.total = len(self.pages)
        self.appliance = self.lex.appliance
        # Set while one part's section is written, so all of its sentences share one voice.
        self.part_voice: bool | None = None
        # Rules already told on the current operating page (each is told with its first part).
        self.rules_told: set[str] = set()
        self.overview_page = next((p["number"] for p in self.pages if p["type"] == "product_overview"), None)

    def rng(self, tag: Any) -> random.Random:
        """A random stream for one page or section of this manual."""
        return random.Random(f"manual:{self.ident}:{tag}")

    def imperative(self, rng: random.Random) -> bool:
        """Imperative or descriptive voice for one sentence (biased by the manual's voice)."""
        if self.part_voice is not None:
            return self.part_voice
        return rng.random() < (0.75 if self.voice == "imperative" else 0.3)

    def footer(self, number: int) -> str:
        """The footer line of page `number`."""
        name = f"{self.brand} {self.model}".strip()
        return {"brand_dash": f"{name} - {number}", "page_of": f"Page {number} of {self.total}  {name}",
                "pipe": f"{number} | {name}", "model_only": f"{self.model}   {number}"}[self.footer_style]

    def part_heading(self, pid: str) -> str:
        """The heading of a part's section, with its callout number."""
        n = self.lex.callout[pid]
        name = cap(self.lex.name(pid))
        return {"num_dot": f"{n}. {name}", "name_paren": f"{name} ({n})", "num_space": f"{n}  {name}",
                "name_callout": f"{name} - item {n}"}[self.heading_style]

    def items(self, texts: Sequence[str], steps: bool = False) -> Items:
        """A list block in this manual's list style."""
        return Items(tuple(texts), self.step_marker if steps else self.bullet)
