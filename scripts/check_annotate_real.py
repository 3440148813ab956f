"""Part proposals (mage_cli.annotate.parts) on the real manuals in ../shared/manuals, against the hand-written
HAGs of examples/hag_v2 (the HAG v2 dev set: written for planning, so they hold the parts a plan works and
not every part a manual names). Skips when the folder is absent.

Each manual is collected as `mage collect` does (page types included), then per manual: the proposals, the
matched pairs, what was proposed beyond the reference and what the reference has that was missed, part
precision / recall / F1 and kind accuracy (mage_cli.annotate.score). Figures only.

    python scripts/check_annotate_real.py [--shared DIR]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from mage_cli.annotate.parts import propose_parts  # noqa: E402 (after the path)
from mage_cli.annotate.score import score_parts  # noqa: E402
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
    args = parser.parse_args()
    folder = args.shared / "manuals"
    if not folder.is_dir():
        print(f"skipped: {folder} is absent")
        return 0
    from mage_cli.collect.extract import ExtractOptions
    from mage_cli.collect.pipeline import CollectOptions, Collector
    from mage_cli.collect.sources import iter_local

    manuals = [folder / name for name in REFERENCES if (folder / name).exists()]
    totals = [0, 0, 0]
    with tempfile.TemporaryDirectory() as tmp:
        collector = Collector(CollectOptions(out=Path(tmp), extract=ExtractOptions(dpi=50)))
        for (source, doc), path in zip(iter_local([str(p) for p in manuals], collector.options.extract.limits), manuals):
            outcome = collector.collect(doc)
            if not outcome.kept or outcome.folder is None:
                print(f"{path.name}: not collected ({outcome.record.get('reason')})")
                return 1
            manual = read_collected(outcome.folder)
            parts = propose_parts(manual.texts, manual.types, manual.numbers)
            reference = yaml.safe_load((ROOT / "examples" / "hag_v2" / REFERENCES[path.name]).read_text())
            score = score_parts([(p.name, p.kind, *p.aliases) for p in parts],
                                [(p["name"], p["kind"], *p.get("aliases", [])) for p in reference["parts"]])
            totals = [totals[0] + len(score.matched), totals[1] + len(score.extra), totals[2] + len(score.missed)]
            print(f"{path.name}: {len(parts)} proposed, reference {len(reference['parts'])}: precision "
                  f"{score.precision:.2f}, recall {score.recall:.2f}, F1 {score.f1:.2f}, kinds right "
                  f"{score.kinds_right}/{len(score.matched)}")
            print(f"  matched: {'; '.join(f'{a} = {b}' if a != b else a for a, b in score.matched) or '-'}")
            print(f"  beyond the reference: {'; '.join(score.extra) or '-'}")
            print(f"  missed: {'; '.join(score.missed) or '-'}")
    matched, extra, missed = totals
    precision, recall = matched / max(1, matched + extra), matched / max(1, matched + missed)
    print(f"all: precision {precision:.2f}, recall {recall:.2f}, F1 "
          f"{2 * precision * recall / max(1e-9, precision + recall):.2f} ({matched} matched, {extra} beyond, {missed} missed)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
