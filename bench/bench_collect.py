"""`mage collect` throughput: pages per second for render + text + page typing on this machine, with and
without OCR, and the wall time for a 50-page manual (issue #13 targets: <= 15 s without OCR, OCR <= 2 s
per page). Figures only; nothing here asserts a time.

The 50-page manual is four generated manuals joined into one PDF (text, tables and figures); with
--shared, the real manuals in ../shared/manuals are timed too (read only).

    python bench/bench_collect.py [--pages 50] [--ocr-pages 6] [--dpi 100] [--shared ../shared]
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _joined_manual(pages: int) -> bytes:
    """A PDF of `pages` pages made of generated manuals joined end to end."""
    import pypdfium2

    from mage_cli.library.manual import build_pages
    from mage_cli.library.manual.pdf import manual_pdf
    from mage_cli.library.variants import ALL_CATEGORIES, build_instance

    joined = pypdfium2.PdfDocument.new()
    index = 0
    while len(joined) < pages:
        hag = build_instance(ALL_CATEGORIES[index % len(ALL_CATEGORIES)], index)
        part = pypdfium2.PdfDocument(manual_pdf(build_pages(hag), hag))
        take = min(len(part), pages - len(joined))
        joined.import_pages(part, list(range(take)))
        index += 1
    import io

    buffer = io.BytesIO()
    joined.save(buffer)
    return buffer.getvalue()


def _time_collect(data: bytes, name: str, out: Path, ocr: str, dpi: int) -> tuple[float, int, int]:
    """Seconds to collect one document (fresh collector, the page typer already loaded), pages kept, OCR pages."""
    from mage_cli.collect.extract import ExtractOptions
    from mage_cli.collect.model import SourceDoc
    from mage_cli.collect.pipeline import CollectOptions, Collector
    from mage_cli.collect.sniff import sniff
    from mage_cli.fileio import sha256_hex

    collector = Collector(CollectOptions(out=out, near_duplicates=False, extract=ExtractOptions(dpi=dpi, ocr=ocr)))
    doc = SourceDoc(data=data, name=name, source=name, sha256=sha256_hex(data), kind=sniff(data, name))
    tick = time.perf_counter()
    outcome = collector.collect(doc)
    seconds = time.perf_counter() - tick
    if not outcome.kept:
        raise SystemExit(f"{name} was dropped: {outcome.record['reason']}: {outcome.record.get('message')}")
    return seconds, outcome.record["pages_kept"], outcome.record.get("ocr_pages", 0)


def main() -> None:
    """Print the figures."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pages", type=int, default=50)
    parser.add_argument("--ocr-pages", type=int, default=6, help="pages of the joined manual timed with --ocr always")
    parser.add_argument("--dpi", type=int, default=100)
    parser.add_argument("--shared", type=Path, default=ROOT.parent / "shared")
    args = parser.parse_args()
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}; dpi {args.dpi}")
    tick = time.perf_counter()
    from mage_cli.collect.pipeline import make_page_typer

    make_page_typer("embedding").predict([])  # the model load, timed apart: once per process
    from mage_cli.collect.pagetype import PageInput

    make_page_typer("embedding").predict([PageInput(text="warm up", number=1, page_count=1)])
    print(f"page typer load: {time.perf_counter() - tick:.1f} s (once per process)")
    data = _joined_manual(args.pages)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        seconds, kept, _ = _time_collect(data, "joined.pdf", work / "a", "never", args.dpi)
        print(f"{args.pages}-page manual, no OCR: {seconds:.2f} s ({kept / seconds:.1f} pages/s; target <= 15 s)")
        seconds, kept, _ = _time_collect(data, "joined.pdf", work / "b", "auto", args.dpi)
        print(f"{args.pages}-page manual, OCR auto (text layer fine -> no OCR): {seconds:.2f} s")
        (work / "joined.pdf").write_bytes(data)
        tick = time.perf_counter()
        subprocess.run([sys.executable, "-m", "mage_cli", "collect", str(work / "joined.pdf"), "--out", str(work / "cli"),
                        "--dpi", str(args.dpi)], check=True, capture_output=True)
        print(f"{args.pages}-page manual, `mage collect` in a fresh process (imports and model load included): "
              f"{time.perf_counter() - tick:.2f} s")
        short = _joined_manual(args.ocr_pages)
        base, _, _ = _time_collect(short, "short.pdf", work / "c", "never", args.dpi)
        seconds, kept, ocr_pages = _time_collect(short, "short.pdf", work / "d", "always", args.dpi)
        per_page = (seconds - base) / max(1, ocr_pages)
        print(f"{args.ocr_pages}-page manual, OCR always: {seconds:.2f} s; OCR {per_page:.2f} s per page "
              f"({ocr_pages} pages; target <= 2 s)")
        folder = args.shared / "manuals"
        if folder.is_dir():
            for pdf in sorted(folder.glob("*.pdf")):
                seconds, kept, ocr_pages = _time_collect(pdf.read_bytes(), pdf.name, work / pdf.stem, "auto", args.dpi)
                print(f"real {pdf.name}: {seconds:.2f} s, {kept} pages kept, {ocr_pages} OCR")
            for pdf in sorted(folder.glob("*.pdf")):
                _real_ocr(pdf, args.ocr_pages)
        else:
            print(f"real manuals: skipped ({folder} absent)")


def _real_ocr(pdf: Path, count: int, dpi: int = 150) -> None:
    """OCR seconds per page on a real manual's densest text pages (the first `count` with at least 1,500
    characters in the text layer), one page at a time and `ocr_workers` at a time, from 150-dpi renders."""
    from mage_cli.collect.model import Limits
    from mage_cli.collect.ocr import ocr_pngs, ocr_workers
    from mage_cli.collect.pdf import extract_pdf, render_pages

    data = pdf.read_bytes()
    dense = [p.number for p in extract_pdf(data, where=pdf.name, render=False) if len(p.text) >= 1500][:count]
    if not dense:
        return
    renders = render_pages(data, dense, where=pdf.name, dpi=dpi, limits=Limits())
    pngs = [renders[number][0] for number in dense]
    ocr_pngs(pngs[:ocr_workers("tesseract", len(pngs))])  # the engines' load (one per worker), not timed
    tick = time.perf_counter()
    serial = ocr_pngs(pngs, workers=1)
    one = (time.perf_counter() - tick) / len(pngs)
    tick = time.perf_counter()
    together = ocr_pngs(pngs)
    many = (time.perf_counter() - tick) / len(pngs)
    same = [r.text for r in serial] == [r.text for r in together]
    print(f"real {pdf.name}: OCR of {len(pngs)} dense pages at {dpi} dpi: {one:.2f} s per page one at a time, "
          f"{many:.2f} s per page {ocr_workers('tesseract', len(pngs))} at a time ({one / many:.2f}x; same text: {same}; "
          "target <= 2 s)")


if __name__ == "__main__":
    main()
