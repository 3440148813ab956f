"""`mage collect` on the real manuals in ../shared/manuals (issue #13), read only, never copied.

1. Collects all of them (the three PDFs and the text manual) into a temporary folder (or --out) and
   prints per manual: pages kept, the other-language pages recorded (and dropped), the page types.
2. OCR against the text layer: for the --ocr-pages kept pages of each PDF with the most text, the
   character error rate of OCR (Tesseract at --ocr-dpi) against the text layer, and OCR seconds per page.
3. The fallback: page 2 of each PDF with its text layer blanked out (an image-only copy of the page) is
   collected again, and its text must come from OCR.
4. Page types against the hand labels in bench/data/real_page_types.yaml (when present): accuracy.

Exit status: 0 when every manual is kept and the fallback triggers, 1 otherwise; 0 with a
"skipped: ..." line when the folder is absent (the test suite never needs it).

    python scripts/check_collect_real.py [--shared ../shared] [--ocr-pages 3] [--out DIR]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from mage_cli.collect.pipeline import page_ranges  # noqa: E402 (after the path)


def _collect(paths: list[Path], out: Path, ocr: str = "auto") -> list:
    from mage_cli.collect.extract import ExtractOptions
    from mage_cli.collect.pipeline import CollectOptions, Collector
    from mage_cli.collect.sources import iter_local

    collector = Collector(CollectOptions(out=out, extract=ExtractOptions(dpi=100, ocr=ocr)))
    outcomes = []
    for source, doc in iter_local([str(p) for p in paths], collector.options.extract.limits):
        outcomes.append(collector.drop_unfetched(source, doc) if not hasattr(doc, "data") else collector.collect(doc))
    return outcomes


def _report(outcome) -> bool:
    record = outcome.record
    name = Path(record["source"]).name
    if not outcome.kept:
        print(f"{name}: DROPPED {record['reason']}: {record.get('message', '')}")
        return False
    others = {lang: nums for lang, nums in record.get("languages", {}).items() if lang != "en"}
    dropped = sum(len(nums) for nums in others.values())
    other_text = ", ".join(f"{lang} {page_ranges(nums)}" for lang, nums in sorted(others.items())) or "none"
    types = ", ".join(f"{t} {n}" for t, n in sorted(outcome.types.items(), key=lambda kv: (-kv[1], kv[0])))
    print(f"{name}: kept {record['pages_kept']} of {record['page_count']} pages as {record['manual']}; "
          f"other-language pages dropped {dropped} ({other_text}); OCR pages {record.get('ocr_pages', 0)}")
    print(f"  page types: {types}")
    return True


def _word_recall(reference: str, hypothesis: str) -> float:
    """Share of the reference's words (a multiset, case folded) that OCR read, in any order: CER also counts
    a different reading order of columns and boxes, this counts only what was read."""
    import re

    ref = Counter(re.findall(r"\w+", reference.lower()))
    hyp = Counter(re.findall(r"\w+", hypothesis.lower()))
    total = sum(ref.values())
    return sum((ref & hyp).values()) / total if total else 1.0


def _ocr_against_layer(pdf: Path, pages: list[int], dpi: int) -> tuple[list[float], list[float], list[float]]:
    """CER and words read per page against the text layer, and OCR seconds per page one at a time
    (`bench/bench_collect.py` times pages read together, as `mage collect` reads them)."""
    from mage_cli.collect.ocr import cer, ocr_png
    from mage_cli.collect.pdf import extract_pdf

    records = {p.number: p for p in extract_pdf(pdf.read_bytes(), where=str(pdf), dpi=dpi, render=True)}
    rates, seconds, recalls = [], [], []
    if pages:
        ocr_png(records[pages[0]].png)  # the engine's load (once per document) is not a page's time
    for number in pages:
        page = records[number]
        if not page.text.strip():
            continue
        tick = time.perf_counter()
        result = ocr_png(page.png)
        seconds.append(time.perf_counter() - tick)
        rates.append(cer(page.text, result.text))
        recalls.append(_word_recall(page.text, result.text))
    return rates, seconds, recalls


def _texty_pages(outcome, count: int) -> list[int]:
    """The `count` kept pages with the most text-layer characters (CER compares reading orders too, so
    covers and figure pages with scattered labels say little about the engine), in page order."""
    import json

    rows = [json.loads(line) for line in (outcome.folder / "pages.jsonl").read_text().splitlines()]
    rows = [r for r in rows if r.get("text_source") == "text_layer"]
    best = sorted(rows, key=lambda r: (-r.get("cues", {}).get("chars", 0), r["number"]))[:count]
    return sorted(r["number"] for r in best)


def _fallback(pdf: Path, work: Path) -> bool:
    from mage_cli.collect.pdf import blank_text_layer

    blanked = work / f"blanked-{pdf.name}"
    blanked.write_bytes(blank_text_layer(pdf.read_bytes(), {2}))
    [outcome] = _collect([blanked], work / "fallback")
    if not outcome.kept:
        print(f"  fallback {pdf.name}: the blanked copy was dropped ({outcome.record['reason']})")
        return False
    import json

    rows = {r["number"]: r for r in map(json.loads, (outcome.folder / "pages.jsonl").read_text().splitlines())}
    row = rows.get(2)
    ok = row is not None and row["text_source"] == "ocr"
    others = sum(r["text_source"] == "text_layer" for n, r in rows.items() if n != 2)
    print(f"  fallback {pdf.name}: page 2 blanked -> text from {row['text_source'] if row else 'missing'}"
          f" (confidence {row.get('ocr_confidence', 0):.2f}); {others} other page(s) kept their text layer")
    return ok


def _type_accuracy(outcomes: list) -> None:
    labels_path = ROOT / "bench" / "data" / "real_page_types.yaml"
    if not labels_path.exists():
        return
    labels = yaml.safe_load(labels_path.read_text(encoding="utf-8")) or {}
    right = total = 0
    for outcome in outcomes:
        if not outcome.kept:
            continue
        truth = labels.get(Path(outcome.record["source"]).name)
        if not truth:
            continue
        draft = yaml.safe_load((outcome.folder / "hag.yaml").read_text(encoding="utf-8"))
        for page in draft["pages"]:
            if page["number"] in truth:
                total += 1
                right += page["type"] == truth[page["number"]]
    if total:
        print(f"page types against the hand labels: {right}/{total} = {right / total:.1%} (kept pages)")


def main() -> int:
    """Run the checks; 0 when they pass or the folder is absent."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shared", type=Path, default=ROOT.parent / "shared")
    parser.add_argument("--ocr-pages", type=int, default=3)
    parser.add_argument("--ocr-dpi", type=int, default=150)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    folder = args.shared / "manuals"
    if not folder.is_dir():
        print(f"skipped: {folder} is absent")
        return 0
    manuals = sorted(p for p in folder.iterdir() if p.suffix in (".pdf", ".txt"))
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        out = args.out or work / "collected"
        tick = time.perf_counter()
        outcomes = _collect(manuals, out)
        print(f"collected {len(manuals)} manuals in {time.perf_counter() - tick:.1f} s -> {out}")
        ok = all([_report(o) for o in outcomes])
        _type_accuracy(outcomes)
        for pdf, outcome in zip(manuals, outcomes):
            if pdf.suffix != ".pdf" or not outcome.kept or args.ocr_pages <= 0:
                continue
            english = _texty_pages(outcome, args.ocr_pages)
            rates, seconds, recalls = _ocr_against_layer(pdf, english, args.ocr_dpi)
            if rates:
                print(f"  OCR vs text layer {pdf.name}, pages {page_ranges(english)} at {args.ocr_dpi} dpi: CER mean "
                      f"{statistics.mean(rates):.3f} (min {min(rates):.3f}, max {max(rates):.3f}); words read "
                      f"{statistics.mean(recalls):.1%}; {statistics.mean(seconds):.2f} s per page one at a time")
            ok = _fallback(pdf, work) and ok
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
