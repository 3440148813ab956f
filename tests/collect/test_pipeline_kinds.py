"""The other kinds of manual a user holds: an HTML manual, a plain-text manual, a folder of photographed
pages (OCR), a photo too coarse to read; each becomes a draft (or a drop) like a PDF does."""

from __future__ import annotations

import io
import json

import yaml
from PIL import Image

from mage_cli.collect.extract import ExtractOptions
from mage_cli.collect.model import Limits
from mage_cli.collect.pipeline import CollectOptions, Collector
from mage_cli.collect.sources import iter_local
from mage_cli.hag.validate import check_hag
from tests.collect.docs_fixtures import text_image

HTML = """<!doctype html><html><head><title>Aurel AK-310 kettle: user manual</title>
<style>h2 { page-break-before: always; }</style></head><body>
<h1>Aurel AK-310 kettle</h1><p>Instructions for use. Read these instructions before using the kettle.</p>
<h2>Safety</h2><p>Warning: never immerse the base in water. Keep the kettle out of reach of children.
Do not open the lid while the water is boiling.</p>
<h2>Using the kettle</h2><p>Fill the kettle to at least the MIN mark. Place it on the base and press the
switch. The light comes on; the kettle switches off by itself when the water boils.</p>
<h2>Cleaning and descaling</h2><p>Unplug the kettle and let it cool. Wipe the outside with a damp cloth.
Descale the kettle every month with a descaling agent, then rinse it twice.</p>
</body></html>"""

TEXT = ("AUREL AK-410 TOASTER\nInstructions for use\n\f"
        "Safety\nWarning: do not insert metal objects into the slots. Unplug the toaster before cleaning it.\n\f"
        "Toasting\nPut the bread in the slots, choose a browning level from 1 to 6 and press the lever down.\n\f"
        "Cleaning\nEmpty the crumb tray after use. Wipe the outside with a dry cloth.\n")

PAGES = ("Cleaning the filter\nTurn the filter anticlockwise and lift it out.\nRinse it under running water.",
         "Troubleshooting\nThe appliance does not start: check that the plug is in the socket.\nThe door does not open: wait two minutes.")


def _png(image: Image.Image) -> bytes:
    buffer = io.BytesIO()
    image.save(buffer, format="PNG")
    return buffer.getvalue()


def _collect(tmp_path, *paths):
    collector = Collector(CollectOptions(out=tmp_path / "out", extract=ExtractOptions(dpi=60, limits=Limits(max_seconds=60))))
    return {src.rsplit("/", 1)[-1]: collector.collect(doc) if hasattr(doc, "data") else collector.drop_unfetched(src, doc)
            for src, doc in iter_local([str(p) for p in paths], collector.options.extract.limits)}


def _draft(outcome) -> dict:
    draft = yaml.safe_load((outcome.folder / "hag.yaml").read_text())
    assert check_hag(draft) == []
    return draft


def test_html_and_plain_text_manuals_become_drafts_page_by_page(tmp_path) -> None:
    (tmp_path / "ak310.html").write_text(HTML)
    (tmp_path / "ak410.txt").write_text(TEXT)
    got = _collect(tmp_path, tmp_path / "ak310.html", tmp_path / "ak410.txt")
    html, text = got["ak310.html"], got["ak410.txt"]
    assert html.kept and text.kept, (html.record, text.record)
    draft = _draft(html)
    assert [p["text_source"] for p in draft["pages"]] == ["html"] * 4 and all("file" not in p for p in draft["pages"])
    assert draft["document"]["model"] == "AK-310" and draft["category"] == "kettle"
    assert "Descale the kettle" in (html.folder / "pages" / "page-004.txt").read_text()
    draft = _draft(text)
    assert len(draft["pages"]) == 4 and draft["category"] == "toaster" and draft["document"]["model"] == "AK-410"
    assert (text.folder / "source.txt").read_bytes() == TEXT.encode()


def test_a_folder_of_photographed_pages_is_one_manual_read_by_ocr(tmp_path) -> None:
    photos = tmp_path / "photos"
    photos.mkdir()
    for number, text in enumerate(PAGES, 1):
        (photos / f"IMG_{number:04d}.png").write_bytes(_png(text_image(text)))
    [(name, outcome)] = _collect(tmp_path, photos).items()
    assert name == "photos" and outcome.kept, outcome.record
    assert outcome.record["ocr_pages"] == 2
    rows = [json.loads(line) for line in (outcome.folder / "pages.jsonl").read_text().splitlines()]
    assert [r["text_source"] for r in rows] == ["ocr", "ocr"] and all(r["ocr_confidence"] > 0.5 for r in rows)
    assert "running water" in (outcome.folder / "pages" / "page-001.txt").read_text()
    assert _draft(outcome)["pages"][1]["file"] == "pages/page-002.png"


def test_a_photo_too_coarse_to_read_is_dropped(tmp_path) -> None:
    small = tmp_path / "small"
    small.mkdir()
    (small / "page.jpg").write_bytes(_png(text_image(PAGES[0]).resize((200, 260))))
    [(_, outcome)] = _collect(tmp_path, small).items()
    assert (outcome.record["status"], outcome.record["reason"]) == ("dropped", "low_resolution")
