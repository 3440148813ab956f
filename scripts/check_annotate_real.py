"""Offline drafts (`mage annotate`) of the real manuals in ../shared/manuals, against the hand-written reference
HAGs of examples/reference (every part each manual names, with states and logic; our own work). Skips when
the folder is absent.

Each manual is collected as `mage collect` does (page types included) and drafted as `mage annotate FOLDER`
does; per manual: part precision / recall / F1 and kind accuracy, what was proposed beyond the reference and
what was missed, state sets right on matched parts, edge F1, guard recall, and plan agreement (tasks
synthesized on the reference, planned on the draft, run in the reference's simulator; mage_cli.annotate).
Figures only.

    python scripts/check_annotate_real.py [--shared DIR] [--tasks 25]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from mage_cli.annotate.agreement import plan_agreement  # noqa: E402 (after the path)
from mage_cli.annotate.draft import annotate_collected  # noqa: E402
from mage_cli.annotate.score import (Counts, edge_counts, guard_counts, matched_parts, score_parts,  # noqa: E402
                                     state_sets_right)
from mage_cli.annotate.source import read_collected  # noqa: E402

REFERENCES = {
    "coffee_machine_delonghi_esam3300_en_fr_es_it.pdf": "delonghi_esam3300.yaml",
    "dishwasher_zanussi_zdln5521_en_de.pdf": "zanussi_zdln5521.yaml",
    "microwave_dw395hcg_manual_en.txt": "microwave_dw395hcg.yaml",
    "washing_machine_samsung_sw75v9w_en.pdf": "samsung_sw75v9w.yaml",
}


def main() -> int:
    """Collect, propose, score; 0 unless collecting fails."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shared", type=Path, default=ROOT.parent / "shared")
    parser.add_argument("--tasks", type=int, default=25, help="tasks synthesized per reference HAG")
    args = parser.parse_args()
    folder = args.shared / "manuals"
    if not folder.is_dir():
        print(f"skipped: {folder} is absent")
        return 0
    from mage_cli.collect.extract import ExtractOptions
    from mage_cli.collect.pipeline import CollectOptions, Collector
    from mage_cli.collect.sources import iter_local

    from mage_cli.hag.io import load_hag_dict
    from mage_cli.synth.plans import SynthConfig, tasks_for_hag

    manuals = [folder / name for name in REFERENCES if (folder / name).exists()]
    totals = [0, 0, 0]
    edges = guards = Counts()
    agreed = tasks_total = sets = pairs_total = 0
    with tempfile.TemporaryDirectory() as tmp:
        collector = Collector(CollectOptions(out=Path(tmp), extract=ExtractOptions(dpi=50)))
        for (source, doc), path in zip(iter_local([str(p) for p in manuals], collector.options.extract.limits), manuals):
            outcome = collector.collect(doc)
            if not outcome.kept or outcome.folder is None:
                print(f"{path.name}: not collected ({outcome.record.get('reason')})")
                return 1
            draft, parts = annotate_collected(read_collected(outcome.folder))
            reference = yaml.safe_load((ROOT / "examples" / "reference" / REFERENCES[path.name]).read_text())
            controls = [p for p in reference["parts"] if (p.get("states") or {}).get("type") != "display"]
            score = score_parts([(p["name"], p["kind"], *p.get("aliases", [])) for p in draft["parts"]],
                                [(p["name"], p["kind"], *p.get("aliases", [])) for p in controls])
            totals = [totals[0] + len(score.matched), totals[1] + len(score.extra), totals[2] + len(score.missed)]
            pairs = matched_parts(draft, reference)
            right = state_sets_right(pairs)
            edge, guard = edge_counts(draft, reference), guard_counts(draft, reference)
            tasks = tasks_for_hag(load_hag_dict(reference), SynthConfig(tasks_per_appliance=args.tasks))
            result = plan_agreement(draft, reference, tasks)
            edges, guards = edges + edge, guards + guard
            sets, pairs_total = sets + right, pairs_total + len(pairs)
            agreed, tasks_total = agreed + result.agreed, tasks_total + result.tasks
            print(f"{path.name}: {len(draft['parts'])} proposed, reference {len(controls)} (displays left out): "
                  f"precision {score.precision:.2f}, recall {score.recall:.2f}, F1 {score.f1:.2f}, kinds right "
                  f"{score.kinds_right}/{len(score.matched)}")
            print(f"  matched: {'; '.join(f'{a} = {b}' if a != b else a for a, b in score.matched) or '-'}")
            print(f"  beyond the reference: {'; '.join(score.extra) or '-'}")
            print(f"  missed: {'; '.join(score.missed) or '-'}")
            print(f"  state sets right {right}/{len(pairs)}; edges F1 {edge.f1:.2f} ({edge.tp} right, {edge.fp} extra, "
                  f"{edge.fn} missed); guards recall {guard.recall:.2f} ({guard.tp}/{guard.tp + guard.fn}); plan "
                  f"agreement {result.agreed}/{result.tasks} ({result.rate:.2f})")
            if result.reasons:
                print("  disagreements: " + "; ".join(f"{n} {r}" for r, n in sorted(result.reasons.items(), key=lambda x: -x[1])))
    matched, extra, missed = totals
    precision, recall = matched / max(1, matched + extra), matched / max(1, matched + missed)
    print(f"all: parts precision {precision:.2f}, recall {recall:.2f}, F1 "
          f"{2 * precision * recall / max(1e-9, precision + recall):.2f} ({matched} matched, {extra} beyond, {missed} missed); "
          f"state sets right {sets}/{pairs_total}; edges F1 {edges.f1:.2f}; guards recall {guards.recall:.2f}; "
          f"plan agreement {agreed}/{tasks_total} ({agreed / max(1, tasks_total):.2f})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
