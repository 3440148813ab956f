"""The variant generator: many distinct, deterministic appliance instances per category.

An instance is fixed by (seed, category, index): the same triple always gives the same HAG, and
its split (train or bench) depends only on (category, index), so an instance is never in both.
"""

from __future__ import annotations

import copy
import random
from typing import Any, Iterator

from mage_cli import __version__
from mage_cli.errors import ResolveError
from mage_cli.library import toolkit as tk
from mage_cli.library.registry import ALL_CATEGORIES, BENCHMARK_CATEGORIES, category_module

GENERATOR = f"mage-library {__version__}"
BRANDS = ["Kelvor", "Aurelle", "Nordvik", "Brisa", "Tamura", "Hollis", "Verano", "Zentek", "Morrow", "Lumea",
          "Castell", "Orbis", "Pellam", "Quintra", "Sorensen", "Valtera", "Wexford", "Yuma", "Ardent", "Belmora"]
BENCH_PER_CATEGORY = 7
BENCH_EXTRA = {"oven": 1, "microwave": 1}  # 14 x 7 + 2 = 100 benchmark instances, as RealAppliance-Bench
SPLITS = ("all", "train")  # which instances a library draws: from index 0, or only train-split ones
PAGE_TITLES = {
    "cover": ["Instruction manual", "Owner's manual", "User manual", "Operating instructions"],
    "safety": ["Important safety instructions", "Safety information", "For your safety", "Safety warnings"],
    "installation": ["Installation", "Before first use", "Setting up your appliance", "Installation guide"],
    "product_overview": ["Product overview", "Parts and features", "Product diagram", "Know your appliance"],
    "operating_instructions": ["Operation", "Using your appliance", "Operating instructions", "How to use"],
    "programs_settings": ["Programs and settings", "Settings table", "Cooking guide", "Programme chart"],
    "cleaning_maintenance": ["Cleaning and care", "Maintenance", "Care and cleaning", "Cleaning"],
    "troubleshooting": ["Troubleshooting", "Before calling for service", "Problems and solutions", "Fault finding"],
    "specifications": ["Specifications", "Technical data", "Technical specifications", "Product data"],
}


def split_of(category: str, index: int) -> str:
    """`bench` for the held-out benchmark instances of the 14 benchmark categories, else `train`."""
    if category in BENCHMARK_CATEGORIES and index < BENCH_PER_CATEGORY + BENCH_EXTRA.get(category, 0):
        return "bench"
    return "train"


def instance_id(category: str, index: int) -> str:
    """Stable instance id, e.g. microwave_00017."""
    return f"{category}_{index:05d}"


def instance_rng(seed: int, category: str, index: int) -> random.Random:
    """The random stream of one instance (string seeding is stable across Python runs)."""
    return random.Random(f"mage:{seed}:{category}:{index}")


def build_instance(category: str, index: int, seed: int = 0) -> dict[str, Any]:
    """The full HAG document of one library instance (document, pages, parts, states, logic)."""
    module = category_module(category)
    rng = instance_rng(seed, category, index)
    body = module.build(rng)
    ident = instance_id(category, index)
    brand = rng.choice(BRANDS)
    model = f"{brand[:2].upper()}-{rng.randint(100, 999)}{rng.choice('ABCDEFGHKLMNPRSTX')}"
    parts = copy.deepcopy(body["parts"])
    pages = plan_pages(parts, rng)
    # v2 only where the appliance has a numeric field: every other instance stays the v1 file it was.
    numeric = any(tk.is_numeric_var(v) for v in body.get("variables") or [])
    hag: dict[str, Any] = {
        "schema_version": 2 if numeric else 1,
        "id": ident,
        "category": category,
        "split": split_of(category, index),
        "instance": {"seed": seed, "index": index, "generator": GENERATOR, "style": body.get("style", "standard"),
                     "display_name": getattr(module, "DISPLAY_NAME", category.replace("_", " ")),
                     "specs": body.get("specs", {})},
        "document": {"id": f"manual_{ident}", "brand": brand, "model": model, "language": "en",
                     "source": f"{GENERATOR} (seed {seed}, index {index})", "file": "manual.pdf",
                     "page_count": len(pages)},
        "pages": pages,
        "parts": parts,
    }
    for key in ("variables", "logic", "objects", "locations", "appearance"):
        if body.get(key):
            hag[key] = copy.deepcopy(body[key])
    return hag


def plan_pages(parts: list[dict[str, Any]], rng: random.Random) -> list[dict[str, Any]]:
    """Lay out the manual's pages over the nine page types and point each part at its pages."""
    kinds: list[str] = ["cover"] + ["safety"] * rng.randint(1, 3) + ["installation"] * rng.randint(1, 2)
    kinds.append("product_overview")
    overview = len(kinds)
    per_page = rng.choice([2, 3, 4])
    operating_pages: list[int] = []
    for start in range(0, len(parts), per_page):
        kinds.append("operating_instructions")
        operating_pages.append(len(kinds))
        for part in parts[start:start + per_page]:
            part["pages"] = [overview, len(kinds)]
            part["provenance"]["page"] = len(kinds)
    programs = len(kinds) + 1
    kinds += ["programs_settings"] * rng.randint(1, 2)
    for part in parts:
        if part["states"]["type"] in ("discrete", "continuous"):
            part["pages"].append(programs)
    kinds += ["cleaning_maintenance"] * rng.randint(1, 2) + ["troubleshooting"] * rng.randint(1, 2)
    kinds.append("specifications")
    pages = []
    for number, kind in enumerate(kinds, start=1):
        pages.append({"number": number, "type": kind, "title": rng.choice(PAGE_TITLES[kind]),
                      "file": f"pages/page-{number:02d}.png", "text_file": f"pages/page-{number:02d}.txt",
                      "provenance": {"page": number, "status": "verified", "by": GENERATOR.split()[0]}})
    return pages


def first_index(category: str, split: str = "all") -> int:
    """The first instance index a library of `split` draws from `category`.

    `all` starts at 0, so a benchmark category's first instances are its held-out bench ones; `train`
    starts past them, so that even a small library has training instances of every category.
    """
    if split not in SPLITS:
        raise ResolveError(f"unknown split {split!r}", fix=f"choose one of: {', '.join(SPLITS)}")
    if split == "train" and category in BENCHMARK_CATEGORIES:
        return BENCH_PER_CATEGORY + BENCH_EXTRA.get(category, 0)
    return 0


def library_plan(count: int, categories: tuple[str, ...] = ALL_CATEGORIES,
                 split: str = "all") -> Iterator[tuple[str, int]]:
    """(category, index) for `count` instances spread evenly over `categories`, round-robin.

    With `split="train"` the held-out benchmark instances are left out (see `first_index`).
    """
    starts = [first_index(cat, split) for cat in categories]
    per = [count // len(categories) + (1 if k < count % len(categories) else 0) for k in range(len(categories))]
    for index in range(max(per, default=0)):
        for cat, n, start in zip(categories, per, starts):
            if index < n:
                yield cat, start + index
