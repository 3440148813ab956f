"""The collection pipeline end to end on documents the tests make: generated manuals, a bilingual one, a
scan, a near-duplicate, and every hostile document, in one collection folder."""

from __future__ import annotations

import io
import json
from pathlib import Path

import pytest
import yaml
from PIL import Image

from mage_cli.collect.extract import ExtractOptions
from mage_cli.collect.model import Limits
from mage_cli.collect.pipeline import PARTIAL_PREFIX, CollectOptions, Collector
from mage_cli.collect.sources import iter_local
from mage_cli.hag.validate import check_hag
from mage_cli.library.manual import page_texts
from mage_cli.library.variants import build_instance
from tests.collect import docs_fixtures as fx

FRENCH = [
    "Consignes de sécurité\nNe laissez pas les enfants jouer avec l'appareil. Débranchez la fiche avant le nettoyage. "
    "Les couteaux doivent être placés pointe vers le bas dans le panier.",
    "Nettoyage et entretien\nNettoyez le filtre une fois par semaine. Retirez le bras de lavage et rincez-le sous "
    "l'eau courante. N'utilisez pas de produits abrasifs sur la porte.",
]
LIMITS = Limits(max_seconds=20.0, max_memory_bytes=3 * 2**30, max_pages=200, max_image_pixels=40_000_000)


def _options(out: Path, **extra) -> CollectOptions:
    return CollectOptions(out=out, extract=ExtractOptions(dpi=60, ocr="auto", limits=LIMITS), **extra)


def _png_page(text: str) -> bytes:
    pdf = fx.image_only_pdf([text])  # reuse the fixture's drawing, then take the page image back out
    from mage_cli.collect.pdf import extract_pdf

    [page] = extract_pdf(pdf, where="scan", dpi=150, render=True)
    image = Image.open(io.BytesIO(page.png))
    buffer = io.BytesIO()
    image.save(buffer, format="PNG")
    return buffer.getvalue()


@pytest.fixture(scope="module")
def collected(tmp_path_factory):
    """One collection run over every kind of input, and its outcomes by file name."""
    root = tmp_path_factory.mktemp("inputs")
    hag = build_instance("dishwasher", 0)
    texts = list(page_texts(hag))
    edited = list(texts)
    edited[3] = edited[3].replace("Installation", "Installing the appliance", 1) + "\nKeep the packaging for transport."
    files = {
        "manual.pdf": fx.library_manual_pdf("dishwasher", 0),
        "copy-of-manual.pdf": fx.library_manual_pdf("dishwasher", 0),
        "reupload.pdf": fx.text_pdf(edited),
        "kettle.pdf": fx.library_manual_pdf("kettle", 1),
        "bilingual.pdf": fx.text_pdf(list(page_texts(build_instance("toaster", 2))) + FRENCH),
        "french-only.pdf": fx.text_pdf(FRENCH),
        "scan.pdf": fx.image_only_pdf(["Cleaning and care\nWipe the outside with a damp cloth.\nNever immerse the base in water.",
                                       "Troubleshooting\nThe appliance does not start: check the plug."]),
        "encrypted.pdf": fx.encrypted_pdf(),
        "truncated.pdf": fx.truncated_pdf(),
        "empty.pdf": b"",
        "pages-bomb.pdf": fx.page_bomb_pdf(),
        "inflate-bomb.pdf": fx.deflate_bomb_pdf(),
        "huge.png": fx.huge_png(),
        "not-a-pdf.pdf": b"<!DOCTYPE html><html><head><title>Login</title></head><body><p>Please sign in</p></body></html>",
    }
    for name, data in files.items():
        (root / name).write_bytes(data)
    out = tmp_path_factory.mktemp("collected")
    collector = Collector(_options(out))
    order = list(files)
    outcomes = {}
    for source, doc in iter_local([str(root / name) for name in order], LIMITS):
        outcome = collector.drop_unfetched(source, doc) if not hasattr(doc, "data") else collector.collect(doc)
        outcomes[Path(source).name] = outcome
    return root, out, outcomes, hag


def test_a_generated_manual_becomes_a_valid_draft_with_every_page(collected) -> None:
    _, out, outcomes, hag = collected
    outcome = outcomes["manual.pdf"]
    assert outcome.kept, outcome.record
    draft = yaml.safe_load((outcome.folder / "hag.yaml").read_text())
    assert check_hag(draft) == []
    assert draft["draft"]["stage"] == "collected"
    assert draft["document"]["brand"] == hag["document"]["brand"] and draft["document"]["model"] == hag["document"]["model"]
    assert draft["category"] == "dishwasher"
    assert [p["number"] for p in draft["pages"]] == list(range(1, len(hag["pages"]) + 1))
    right = sum(p["type"] == truth["type"] for p, truth in zip(draft["pages"], hag["pages"]))
    assert right >= 0.9 * len(hag["pages"])
    for page in draft["pages"]:
        assert page["provenance"] == {"page": page["number"], "status": "proposed", "by": "mage-collect"}
        assert page["text_source"] == "text_layer" and 0 <= page["type_confidence"] <= 1 and page["type_evidence"]
        assert (outcome.folder / page["file"]).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    first = (outcome.folder / draft["pages"][0]["text_file"]).read_text()
    assert hag["document"]["model"] in first


def test_duplicates_and_near_duplicates_are_dropped_with_what_they_duplicate(collected) -> None:
    _, _, outcomes, _ = collected
    kept_id = outcomes["manual.pdf"].record["manual"]
    copy = outcomes["copy-of-manual.pdf"].record
    assert (copy["status"], copy["reason"], copy["duplicate_of"]) == ("dropped", "duplicate", kept_id)
    again = outcomes["reupload.pdf"].record
    assert (again["status"], again["reason"], again["duplicate_of"]) == ("dropped", "near_duplicate", kept_id)
    assert outcomes["kettle.pdf"].kept  # a different manual made from the same templates is not a duplicate


def test_other_language_pages_are_recorded_not_kept(collected) -> None:
    _, _, outcomes, _ = collected
    bilingual = outcomes["bilingual.pdf"]
    assert bilingual.kept
    english = len(page_texts(build_instance("toaster", 2)))
    assert bilingual.record["pages_kept"] == english and bilingual.record["page_count"] == english + 2
    assert bilingual.record["languages"]["fr"] == [english + 1, english + 2]
    draft = yaml.safe_load((bilingual.folder / "hag.yaml").read_text())
    assert draft["document"]["languages"]["fr"] == [english + 1, english + 2]
    assert all(p["language"] == "en" for p in draft["pages"])
    french = outcomes["french-only.pdf"].record
    assert (french["status"], french["reason"]) == ("dropped", "language") and "fr 1-2" in french["message"]


def test_a_scan_is_read_by_ocr_with_a_confidence(collected) -> None:
    _, _, outcomes, _ = collected
    scan = outcomes["scan.pdf"]
    assert scan.kept, scan.record
    assert scan.record["ocr_pages"] == 2
    rows = [json.loads(line) for line in (scan.folder / "pages.jsonl").read_text().splitlines()]
    assert all(r["text_source"] == "ocr" and 0 < r["ocr_confidence"] <= 1 for r in rows)
    assert "damp cloth" in (scan.folder / "pages" / "page-001.txt").read_text().lower()


@pytest.mark.parametrize("name, reason", [
    ("encrypted.pdf", "encrypted"), ("truncated.pdf", "truncated"), ("empty.pdf", "empty"),
    ("pages-bomb.pdf", "too_many_pages"), ("huge.png", "image_too_large"), ("not-a-pdf.pdf", "not_a_pdf"),
])
def test_hostile_documents_are_dropped_with_their_reason(collected, name, reason) -> None:
    _, _, outcomes, _ = collected
    record = outcomes[name].record
    assert (record["status"], record["reason"]) == ("dropped", reason), record
    assert record["message"] and "\n" not in record["message"]


def test_an_inflate_bomb_is_bounded_in_time_or_memory(collected) -> None:
    _, _, outcomes, _ = collected
    record = outcomes["inflate-bomb.pdf"].record
    assert record["status"] == "dropped" and record["reason"] in ("timeout", "too_much_memory", "crashed"), record
    assert "memory" in record["message"] or record["reason"] == "timeout"


def test_nothing_partial_is_left_and_a_rerun_decides_nothing_again(collected) -> None:
    root, out, outcomes, _ = collected
    assert not list(out.glob(f"{PARTIAL_PREFIX}*"))
    before = (out / "manifest.jsonl").read_text()
    collector = Collector(_options(out))
    for source, doc in iter_local([str(root / name) for name in outcomes if name not in ("empty.pdf",)], LIMITS):
        if hasattr(doc, "data"):
            assert collector.collect(doc).resumed, source
    assert (out / "manifest.jsonl").read_text() == before


def test_the_same_manual_collected_twice_gives_byte_identical_folders(collected, tmp_path) -> None:
    root, out, outcomes, _ = collected
    again = Collector(_options(tmp_path))
    [(_, doc)] = list(iter_local([str(root / "manual.pdf")], LIMITS))
    second = again.collect(doc)
    first = outcomes["manual.pdf"].folder
    names = sorted(p.relative_to(first) for p in first.rglob("*") if p.is_file())
    assert names == sorted(p.relative_to(second.folder) for p in second.folder.rglob("*") if p.is_file())
    for name in names:
        assert (first / name).read_bytes() == (second.folder / name).read_bytes(), name
