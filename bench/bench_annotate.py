"""Offline drafts (`mage annotate FOLDER`, mage_cli.annotate) against the library's HAGs on held-out
generated manuals: part precision/recall/F1, state-set accuracy, edge F1, guard recall and plan agreement.

For each of the 22 categories and instance indices (default 100-102, never used for anything else), the
manual is built as a PDF and its text layer read as `mage collect` reads it; the draft is proposed from that
text and scored against the instance's HAG (mage_cli.annotate.score). Plan agreement: tasks synthesized on
the truth (`mage synth-plans`, 25 per appliance), planned on the draft, run in the truth's simulator
(mage_cli.annotate.agreement). Prints figures, the disagreement reasons, and the seconds the drafting took.

    PYTHONPATH=. python bench/bench_annotate.py [--indices 100,101,102] [--categories microwave,oven]
"""

from __future__ import annotations

import argparse
import time
from collections import Counter
from pathlib import Path
from typing import Any

from mage_cli.annotate.agreement import Agreement, plan_agreement
from mage_cli.annotate.draft import annotate_collected
from mage_cli.annotate.score import Counts, edge_counts, guard_counts, matched_parts, state_sets_right
from mage_cli.annotate.source import CollectedManual
from mage_cli.collect import pagetype as pt
from mage_cli.hag.io import load_hag_dict
from mage_cli.library.manual import build_pages
from mage_cli.library.manual.pdf import manual_pdf
from mage_cli.library.registry import categories
from mage_cli.library.variants import build_instance
from mage_cli.synth.plans import SynthConfig, tasks_for_hag


def collected(hag: dict[str, Any]) -> CollectedManual:
    """The manual of `hag` as `mage collect` would hand it over: page texts and types, a bare draft."""
    pages = pt._pdf_page_inputs(manual_pdf(build_pages(hag), hag))
    numbers = tuple(range(1, len(pages) + 1))
    types = tuple(p["type"] for p in hag["pages"])
    draft = {"schema_version": 2, "id": hag["id"], "category": hag["category"], "document": hag["document"],
             "pages": [{"number": n, "type": t, "file": f"pages/page-{n:03d}.png", "text_file": f"pages/page-{n:03d}.txt",
                        "provenance": {"page": n, "status": "proposed", "by": "mage-collect"}}
                       for n, t in zip(numbers, types)],
             "draft": {"stage": "collected", "by": "mage-collect", "lacks": ["parts", "states", "logic", "boxes"]},
             "parts": []}
    return CollectedManual(Path("."), draft, tuple(p.text for p in pages), types, numbers)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--indices", default="100,101,102")
    parser.add_argument("--categories", default="")
    parser.add_argument("--tasks", type=int, default=25)
    args = parser.parse_args()
    indices = [int(i) for i in args.indices.split(",")]
    chosen = args.categories.split(",") if args.categories else categories.names()
    parts = edges = guards = Counts()
    sets_right = matched = 0
    agreement = Agreement()
    per_category: dict[str, float] = {}
    drafting = 0.0
    for category in chosen:
        cat_agree = Agreement()
        for index in indices:
            truth = build_instance(category, index, seed=0)
            manual = collected(truth)
            tick = time.perf_counter()
            draft, _ = annotate_collected(manual)
            drafting += time.perf_counter() - tick
            pairs = matched_parts(draft, truth)
            controls = [p for p in truth["parts"] if p["states"].get("type") != "display"]
            parts += Counts(len(pairs), len(draft["parts"]) - len(pairs), len(controls) - len(pairs))
            matched += len(pairs)
            sets_right += state_sets_right(pairs)
            edges += edge_counts(draft, truth)
            guards += guard_counts(draft, truth)
            tasks = tasks_for_hag(load_hag_dict(truth), SynthConfig(tasks_per_appliance=args.tasks))
            result = plan_agreement(draft, truth, tasks)
            for reason, n in result.reasons.items():
                cat_agree.reasons[reason] = cat_agree.reasons.get(reason, 0) + n
            cat_agree.tasks += result.tasks
            cat_agree.agreed += result.agreed
        per_category[category] = cat_agree.rate
        agreement.tasks += cat_agree.tasks
        agreement.agreed += cat_agree.agreed
        for reason, n in cat_agree.reasons.items():
            agreement.reasons[reason] = agreement.reasons.get(reason, 0) + n
    n_drafts = len(chosen) * len(indices)
    print(f"held-out generated manuals: {len(chosen)} categories x indices {indices} ({n_drafts} drafts)")
    print(f"  parts: precision {parts.precision:.4f} recall {parts.recall:.4f} F1 {parts.f1:.4f}")
    print(f"  state sets right: {sets_right}/{matched} matched parts ({sets_right / max(1, matched):.4f})")
    print(f"  edges: precision {edges.precision:.4f} recall {edges.recall:.4f} F1 {edges.f1:.4f} "
          f"({edges.tp} right, {edges.fp} extra, {edges.fn} missed)")
    print(f"  guards: recall {guards.recall:.4f} precision {guards.precision:.4f} ({guards.tp}/{guards.tp + guards.fn})")
    print(f"  plan agreement: {agreement.agreed}/{agreement.tasks} ({agreement.rate:.4f})")
    for reason, n in Counter(agreement.reasons).most_common():
        print(f"    {n:5d}  {reason}")
    print("  per category: " + ", ".join(f"{c} {r:.2f}" for c, r in sorted(per_category.items(), key=lambda x: x[1])))
    print(f"  drafting: {drafting:.2f} s for {n_drafts} drafts ({drafting / max(1, n_drafts) * 1000:.0f} ms each)")


if __name__ == "__main__":
    main()
