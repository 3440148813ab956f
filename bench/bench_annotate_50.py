"""`mage annotate FOLDER` on a 50-page collected manual, offline: wall time of the command (a fresh Python
process, as a user runs it) and of the drafting alone, in one run. Target (issue #14): <= 30 s on 2 cores.

The manual is the text layer of generated manuals (the PDFs built from library HAGs, read as `mage collect`
reads them) run together to 50 pages, written as a `mage collect` folder (hag.yaml of stage collected,
pages/page-NNN.txt, and a small stand-in image per page: the offline annotator only checks that each is there).

    PYTHONPATH=. python bench/bench_annotate_50.py [--pages 50]
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml
from PIL import Image

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_annotate import collected  # noqa: E402 (after the path)
from mage_cli.annotate.draft import annotate_collected  # noqa: E402
from mage_cli.annotate.source import read_collected  # noqa: E402
from mage_cli.library.variants import build_instance  # noqa: E402

SOURCES = (("washing_machine", 103), ("oven", 103), ("microwave", 103), ("dishwasher", 103), ("coffee_machine", 103))


def write_manual(folder: Path, pages: int) -> None:
    """A collected manual of `pages` pages from the generated manuals of SOURCES, in order."""
    texts: list[str] = []
    types: list[str] = []
    draft = None
    for category, index in SOURCES:
        manual = collected(build_instance(category, index, seed=0))
        draft = draft or manual.draft
        texts += list(manual.texts)
        types += list(manual.types)
    texts, types = texts[:pages], types[:pages]
    assert draft is not None and len(texts) == pages, f"only {len(texts)} pages from {len(SOURCES)} manuals"
    (folder / "pages").mkdir(parents=True)
    image = Image.new("L", (8, 8), 255)
    for number, text in enumerate(texts, start=1):
        (folder / "pages" / f"page-{number:03d}.txt").write_text(text, encoding="utf-8")
        image.save(folder / "pages" / f"page-{number:03d}.png")
    draft = dict(draft, pages=[{"number": n, "type": t, "file": f"pages/page-{n:03d}.png",
                                "text_file": f"pages/page-{n:03d}.txt",
                                "provenance": {"page": n, "status": "proposed", "by": "mage-collect"}}
                               for n, t in enumerate(types, start=1)])
    draft["document"] = dict(draft["document"], page_count=pages)
    (folder / "hag.yaml").write_text(yaml.safe_dump(draft, sort_keys=False), encoding="utf-8")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pages", type=int, default=50)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "manual"
        write_manual(folder, args.pages)
        tick = time.perf_counter()
        draft, parts = annotate_collected(read_collected(folder))
        drafting = time.perf_counter() - tick
        env = dict(os.environ, PYTHONPATH=str(ROOT))
        tick = time.perf_counter()
        done = subprocess.run([sys.executable, "-m", "mage_cli", "annotate", str(folder)], capture_output=True,
                              text=True, env=env)
        command = time.perf_counter() - tick
        if done.returncode != 0:
            raise SystemExit(f"mage annotate failed: {done.stderr.strip()}")
        rules = len((draft.get("logic") or {}).get("rules", []))
        print(f"{args.pages}-page manual: {len(parts)} parts, {len(draft.get('variables', []))} variables, {rules} rules")
        print(f"  mage annotate FOLDER (a fresh process): {command:.2f} s  (target <= 30 s: "
              f"{'met' if command <= 30 else 'missed'}, {30 / command:.1f}x under)")
        print(f"  drafting alone (in process): {drafting:.2f} s; {drafting / args.pages * 1000:.0f} ms a page")
        print(f"  machine: {os.cpu_count()} CPU(s)")


if __name__ == "__main__":
    main()
