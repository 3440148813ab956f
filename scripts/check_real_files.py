"""Check the library against the real files in ../shared (each check skips when its folder is absent).

- manuals/: for each real manual whose category the library has, this extracts its text (pypdf)
  and reports how many of the control names our generator uses for that category (over 60
  instances) also occur in the real manual — a realism check of the names and controls we model.
- assets/: for each PartNet-Mobility folder (mobility.urdf + semantics.txt) of a library category,
  this reports which HAG part kinds each labelled link maps to (`urdf_import.link_kinds`), imports
  it onto the library instance whose parts it fits best, and checks that every mapped part's
  states round-trip through its joint.

The files are only read here, never copied into the project.

    python scripts/check_real_files.py [--shared ../shared]
"""

from __future__ import annotations

import argparse
import contextlib
import os
import re
import sys
from pathlib import Path
from typing import Iterator

from mage_cli.library.registry import ALL_CATEGORIES
from mage_cli.library.variants import build_instance


def manual_text(path: Path) -> str:
    """Text of a real manual (PDF via pypdf, or a .txt file), lower-cased with ligatures unfolded."""
    if path.suffix == ".txt":
        text = path.read_text(encoding="utf-8", errors="replace")
    else:
        from pypdf import PdfReader

        text = "\n".join(page.extract_text() or "" for page in PdfReader(path).pages)
    return text.lower().replace("\ufb01", "fi").replace("\ufb02", "fl")


def control_words(category: str, count: int = 60) -> set[str]:
    """Content words of every part name the generator uses for `category`."""
    words: set[str] = set()
    for index in range(count):
        for part in build_instance(category, index)["parts"]:
            for word in re.findall(r"[a-z]{3,}", part["name"].lower()):
                if word not in {"button", "key", "the", "and", "knob", "dial", "number"}:
                    words.add(word)
    return words


ASSET_CATEGORIES = {"microwave": "microwave", "oven": "oven", "coffeemachine": "coffee_machine",
                    "dishwasher": "dishwasher", "washingmachine": "washing_machine", "refrigerator": "refrigerator",
                    "kettle": "kettle", "toaster": "toaster", "fan": "electric_fan"}


@contextlib.contextmanager
def quiet_stdout() -> Iterator[None]:
    """Send the C-level stdout (pybullet's URDF importer warnings) to /dev/null for a while."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(os.devnull, "wb") as null:
        os.dup2(null.fileno(), 1)
        try:
            yield
        finally:
            os.dup2(saved, 1)
            os.close(saved)


def check_assets(folder: Path, instances: int = 40) -> int:
    """Map each real PartNet-Mobility asset onto its best-fitting library instance; return failures."""
    import json

    from mage_cli.hag.io import load_hag_dict
    from mage_cli.sim.bullet.urdf_import import ImportedScene, link_kinds, match_links, parse_semantics

    failures = 0
    for asset in sorted(p for p in folder.iterdir() if (p / "semantics.txt").is_file()):
        meta = json.loads((asset / "meta.json").read_text()) if (asset / "meta.json").is_file() else {}
        category = ASSET_CATEGORIES.get(str(meta.get("model_cat", "")).lower())
        if category is None:
            print(f"{asset.name}: category {meta.get('model_cat')!r} not in the library; skipped")
            continue
        sems = parse_semantics(asset / "semantics.txt")
        movable = [s for s in sems if s.joint in ("hinge", "slider")]
        kinds = {s.link: link_kinds(s) for s in movable}
        print(f"{asset.name} ({category}): " + ", ".join(f"{s.link} {s.joint} {s.label} -> {'/'.join(kinds[s.link]) or '-'}"
                                                      for s in movable))
        first = load_hag_dict(build_instance(category, 0))
        with quiet_stdout(), ImportedScene(asset, first) as scene:
            positions = scene._link_positions()
        best = None
        for index in range(instances):  # the instance whose parts take the most links
            hag = load_hag_dict(build_instance(category, index))
            mapping, unmatched, unused = match_links(hag, sems, positions)
            score = (len(mapping), -len(unmatched))
            if best is None or score > best[0]:
                best = (score, hag, mapping, unmatched, unused)
        _, hag, mapping, unmatched, unused = best
        print(f"  best fit {hag.id} ({hag.raw['instance']['style']}): {len(mapping)}/{len(movable)} links mapped: "
              + ", ".join(f"{pid}={link}" for pid, link in mapping.items()))
        print(f"  parts without a link: {', '.join(unmatched) or 'none'}; links without a part: {', '.join(unused) or 'none'}")
        with quiet_stdout():
            scene = ImportedScene(asset, hag)
        with scene:
            for pid, part in scene.parts.items():
                for node in part.nodes if part.stateful else ():
                    scene.set_state({pid: node.id})
                    if scene.read_state()[pid] != node.id:
                        print(f"  FAIL: {pid} set to {node.id} reads back {scene.read_state()[pid]}")
                        failures += 1
        if not mapping:
            failures += 1
    return failures


def main() -> int:
    """Report per manual and per asset; exit 0 (skipped) when the shared folders are absent."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shared", type=Path, default=Path(__file__).resolve().parents[2] / "shared")
    args = parser.parse_args()
    failures = 0
    assets = args.shared / "assets"
    if assets.is_dir():
        failures += check_assets(assets)
    else:
        print(f"skipped: {assets} not found (the real assets are not shipped with mage)")
    folder = args.shared / "manuals"
    if not folder.is_dir():
        print(f"skipped: {folder} not found (the real manuals are not shipped with mage)")
        return 1 if failures else 0
    for path in sorted(folder.iterdir()):
        category = next((c for c in sorted(ALL_CATEGORIES, key=len, reverse=True) if path.name.startswith(c)), None)
        if category is None or path.suffix not in (".pdf", ".txt"):
            continue
        text = manual_text(path)
        ours = control_words(category)
        found = sorted(w for w in ours if w in text)
        share = len(found) / max(1, len(ours))
        print(f"{path.name}: {len(text):,} chars; {len(found)}/{len(ours)} of our {category} control words occur "
              f"({share:.0%}): {', '.join(found[:20])}")
        print(f"  not in this manual: {', '.join(sorted(set(ours) - set(found))[:20])}")
        if share < 0.3:
            failures += 1
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
