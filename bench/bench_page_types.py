"""Page-type accuracy of the default page typer (mage_cli.collect.pagetype) with 9x9 confusion matrices:
on held-out generated manuals (instance indices never trained on, all 22 categories) and on the English
pages of the real manuals in /work/shared/manuals (hand labels: bench/data/real_page_types.yaml), plus
pages per second of typing (embedding included, model load excluded).

The real part is skipped with a "skipped: ..." line when the folder (or --shared DIR) is absent. The
English pages of a file are typed as one document in page order, numbered 1..n among themselves (what
`mage collect --language en` passes on after dropping the other languages).

    PYTHONPATH=. python bench/bench_page_types.py [--shared DIR] [--indices 100,101,102] [--no-generated]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
import yaml

from mage_cli.collect import pagetype as pt

HERE = Path(__file__).resolve().parent
LABELS = HERE / "data" / "real_page_types.yaml"
SHORT = ["cov", "saf", "ovw", "ins", "ope", "prg", "cln", "trb", "spc"]
# The one real manual used for design decisions (the dev manual); the other two are reported apart: no
# setting was tuned on them, but their figures were seen once, when the larger hand-written training set
# (160 pages, dev 22/24) was chosen over the smaller one (106 pages, dev 23/24).
DEV_MANUAL = "washing_machine_samsung_sw75v9w_en.pdf"


def confusion_text(truth: list[str], pred: list[str]) -> str:
    m = np.zeros((9, 9), dtype=int)
    for t, p in zip(truth, pred):
        m[pt.PAGE_TYPES.index(t), pt.PAGE_TYPES.index(p)] += 1
    lines = ["true\\pred " + " ".join(f"{s:>4}" for s in SHORT)]
    for i, row in enumerate(m):
        lines.append(f"{pt.PAGE_TYPES[i][:9]:>9} " + " ".join(f"{v:>4}" for v in row))
    return "\n".join(lines)


def report(label: str, truth: list[str], pred: list[str], raw: list[str]) -> float:
    acc = float(np.mean([t == p for t, p in zip(truth, pred)])) if truth else 0.0
    raw_acc = float(np.mean([t == p for t, p in zip(truth, raw)])) if truth else 0.0
    print(f"\n{label}: {len(truth)} pages, accuracy {acc:.4f} (classifier alone, no smoothing: {raw_acc:.4f})")
    print(confusion_text(truth, pred))
    return acc


def generated(typer: pt.EmbeddingPageTyper, indices: list[int]) -> tuple[int, float]:
    from mage_cli.library.manual import build_pages
    from mage_cli.library.manual.pdf import manual_pdf
    from mage_cli.library.registry import categories
    from mage_cli.library.variants import build_instance

    truth: list[str] = []
    pred: list[str] = []
    raw: list[str] = []
    seconds = 0.0
    for category in categories.names():
        for index in indices:
            hag = build_instance(category, index, seed=0)
            pages = pt._pdf_page_inputs(manual_pdf(build_pages(hag), hag))
            started = time.perf_counter()
            out = typer.predict(pages)
            seconds += time.perf_counter() - started
            raw.extend(pt.PAGE_TYPES[i] for i in typer.probabilities(pages).argmax(axis=1))
            truth.extend(p["type"] for p in hag["pages"])
            pred.extend(o.type for o in out)
    report(f"generated manuals, held-out instances {indices}, {len(categories.names())} categories", truth, pred, raw)
    return len(truth), seconds


def real(typer: pt.EmbeddingPageTyper, shared: Path, verbose: bool) -> tuple[int, float]:
    labels = yaml.safe_load(LABELS.read_text(encoding="utf-8"))
    truth: list[str] = []
    pred: list[str] = []
    raw: list[str] = []
    split: dict[bool, tuple[list[str], list[str], list[str]]] = {True: ([], [], []), False: ([], [], [])}
    seconds = 0.0
    for name, pages_labels in labels.items():
        path = shared / name
        if not path.exists():
            print(f"skipped: {name} (not in {shared})")
            continue
        all_pages = pt._pdf_page_inputs(path.read_bytes())
        numbers = sorted(int(n) for n in pages_labels)
        kept = [all_pages[n - 1] for n in numbers]
        pages = [pt.PageInput(p.text, i + 1, len(kept), p.image_area, p.font_ratio) for i, p in enumerate(kept)]
        started = time.perf_counter()
        out = typer.predict(pages)
        seconds += time.perf_counter() - started
        file_raw = [pt.PAGE_TYPES[i] for i in typer.probabilities(pages).argmax(axis=1)]
        file_truth = [pages_labels[n] for n in numbers]
        ok = sum(t == o.type for t, o in zip(file_truth, out))
        print(f"{name}: {ok}/{len(out)} pages right")
        if verbose:
            for n, t, o in zip(numbers, file_truth, out):
                mark = "  " if t == o.type else "XX"
                print(f"  {mark} p{n:>2} {t:>22} -> {o.type:<22} {o.confidence:.2f} | {o.evidence[:110]}")
        truth.extend(file_truth)
        pred.extend(o.type for o in out)
        raw.extend(file_raw)
        for bucket, values in zip(split[name == DEV_MANUAL], (file_truth, [o.type for o in out], file_raw)):
            bucket.extend(values)
    if truth:
        report("real manuals, English pages (hand labels)", truth, pred, raw)
        if split[True][0] and split[False][0]:
            report(f"dev manual only ({DEV_MANUAL})", *split[True])
            report("the other real manuals (nothing tuned on them)", *split[False])
    return len(truth), seconds


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--shared", type=Path, default=Path("/work/shared/manuals"))
    parser.add_argument("--indices", default="100,101,102", help="held-out instance indices of generated manuals")
    parser.add_argument("--weights", type=Path, default=None)
    parser.add_argument("--no-generated", action="store_true")
    parser.add_argument("--verbose", "-v", action="store_true", help="one line per real page")
    args = parser.parse_args(argv)
    started = time.perf_counter()
    typer = pt.EmbeddingPageTyper.load(args.weights)
    pt._Embedder.get()
    print(f"model load: {time.perf_counter() - started:.1f}s")
    pages, seconds = 0, 0.0
    if not args.no_generated:
        n, s = generated(typer, [int(i) for i in args.indices.split(",") if i.strip()])
        pages, seconds = pages + n, seconds + s
    if args.shared.is_dir():
        n, s = real(typer, args.shared, args.verbose)
        pages, seconds = pages + n, seconds + s
    else:
        print(f"\nskipped: real manuals ({args.shared} is absent; pass --shared DIR)")
    if pages:
        print(f"\ntyping speed: {pages / seconds:.1f} pages/s ({pages} pages, {seconds:.1f}s, CPU)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
