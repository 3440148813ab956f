"""Part-layer proposals (mage_cli.annotate.parts) against the library's HAGs on held-out generated manuals.

For each of the 22 categories and instance indices (default 100-102, never used for anything else), the
manual is built as a PDF, its text layer read as `mage collect` reads it, and the proposed parts matched to
the true ones by name (lowercase, spaces collapsed). Prints part precision, recall and F1, and the kind
accuracy over matched parts, overall and per category where not perfect. Figures only; nothing asserted.

    PYTHONPATH=. python bench/bench_annotate_parts.py [--indices 100,101,102]
"""

from __future__ import annotations

import argparse
import time

from mage_cli.annotate.parts import propose_parts
from mage_cli.collect import pagetype as pt
from mage_cli.library.manual import build_pages
from mage_cli.library.manual.pdf import manual_pdf
from mage_cli.library.registry import categories
from mage_cli.library.variants import build_instance


def _key(name: str) -> str:
    return " ".join(name.lower().split())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--indices", default="100,101,102")
    args = parser.parse_args()
    indices = [int(i) for i in args.indices.split(",")]
    started = time.time()
    tp = fp = fn = kinds_right = 0
    for category in categories.names():
        c_tp = c_fp = c_fn = 0
        for index in indices:
            hag = build_instance(category, index, seed=0)
            pages = pt._pdf_page_inputs(manual_pdf(build_pages(hag), hag))
            types = [p["type"] for p in hag["pages"]]
            proposed = {_key(p.name): p for p in propose_parts([p.text for p in pages], types)}
            truth = {_key(p["name"]): p for p in hag["parts"]}
            matched = set(proposed) & set(truth)
            c_tp += len(matched)
            c_fp += len(set(proposed) - matched)
            c_fn += len(set(truth) - matched)
            kinds_right += sum(proposed[k].kind == truth[k]["kind"] for k in matched)
            if set(proposed) != set(truth):
                print(f"  {category} #{index}: missed {sorted(set(truth) - matched)}, extra {sorted(set(proposed) - matched)}")
        tp, fp, fn = tp + c_tp, fp + c_fp, fn + c_fn
    precision = tp / max(1, tp + fp)
    recall = tp / max(1, tp + fn)
    f1 = 2 * precision * recall / max(1e-9, precision + recall)
    print(f"parts on held-out generated manuals (indices {indices}, 22 categories): precision {precision:.4f}, "
          f"recall {recall:.4f}, F1 {f1:.4f} ({tp} matched, {fp} extra, {fn} missed); kind right on "
          f"{kinds_right}/{tp} matched ({kinds_right / max(1, tp):.4f}); {time.time() - started:.1f}s")


if __name__ == "__main__":
    main()
