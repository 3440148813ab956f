"""pdf: text layers with layout match the library manual's page texts, renders have the expected size,
cues are set, and each hostile or damaged input is refused with its reason."""

from __future__ import annotations

import re

import pytest

from mage_cli.collect.model import Limits
from mage_cli.collect.pdf import blank_text_layer, extract_pdf, pdf_page_count
from mage_cli.errors import CollectError
from tests.collect.docs_fixtures import (encrypted_pdf, image_only_pdf, library_manual_pdf, library_page_texts,
                                         page_bomb_pdf, text_pdf, truncated_pdf)


def _words(text: str) -> list[str]:
    """Whitespace-separated tokens, without the " | " column separators of the plain-text tables."""
    return [w for w in re.split(r"\s+", text) if w and w != "|"]


def _unmatched(got: list[str], want: list[str]) -> list[str] | None:
    """The words of `got` left over once `want` is matched in order as a subsequence (None: no match)."""
    extra: list[str] = []
    index = 0
    for word in got:
        if index < len(want) and word == want[index]:
            index += 1
        else:
            extra.append(word)
    return extra if index == len(want) else None


@pytest.fixture(scope="module")
def manual() -> bytes:
    return library_manual_pdf("dishwasher", 0)


@pytest.fixture(scope="module")
def pages(manual: bytes) -> list:
    return extract_pdf(manual, where="dishwasher.pdf", dpi=100)


def test_text_layer_matches_the_manual_page_texts(pages: list) -> None:
    texts = library_page_texts("dishwasher", 0)
    assert len(pages) == len(texts)
    for record, source in zip(pages, texts):
        assert record.text_source == "text_layer"
        got, want = _words(record.text), _words(source)
        # The PDF also holds the figures' callout numbers as text: the source words must come out in
        # order, and whatever else there is must be a callout.
        extra = _unmatched(got, want)
        assert extra is not None, (record.number, got, want)
        assert all(word.isdigit() for word in extra), (record.number, extra)
        if not record.cues["image_area"]:
            assert got == want, record.number
        assert record.text_layer_score is not None and record.text_layer_score >= 0.9


def test_text_keeps_lines(pages: list) -> None:
    chart = next(p for p in pages if p.text.startswith("Programme chart"))
    lines = chart.text.split("\n")
    assert len(lines) >= 10 and all(line == line.rstrip() for line in lines)
    assert "\r" not in chart.text
    assert chart.cues["lines"] == len([line for line in lines if line.strip()])
    assert chart.cues["chars"] == len("".join(chart.text.split()))


def test_renders_have_the_page_size_in_pixels(manual: bytes, pages: list) -> None:
    from PIL import Image
    import io

    # Letter: 612 x 792 pt -> 850 x 1100 px at 100 dpi.
    for record in pages:
        assert (record.width, record.height) == (850, 1100)
        with Image.open(io.BytesIO(record.png)) as image:
            assert image.format == "PNG" and image.size == (850, 1100)
    first = extract_pdf(manual, where="m", dpi=50, limits=Limits())[0]
    assert (first.width, first.height) == (425, 550)


def test_cues(pages: list) -> None:
    overview = next(p for p in pages if "Product overview" in p.text.split("\n")[0])
    assert overview.cues["image_area"] > 0.1  # the appliance drawing (vector shapes)
    assert overview.cues["raster_area"] == 0.0
    safety = pages[1]
    assert safety.cues["image_area"] == 0.0
    title = pages[0]
    assert title.cues["font_ratio"] > 2.0  # the cover's big title over body text
    for record in pages:
        assert 0.0 <= record.cues["image_area"] <= 1.0 and record.cues["font_ratio"] >= 1.0


def test_image_only_page_has_no_text_and_full_raster_area() -> None:
    record = extract_pdf(image_only_pdf(["Some text drawn as pixels."]), where="scan.pdf", dpi=30)[0]
    assert record.text == "" and record.text_source == "none" and record.text_layer_score is None
    assert record.cues["image_area"] == record.cues["raster_area"] == 1.0


def test_render_false_gives_no_image(manual: bytes) -> None:
    records = extract_pdf(manual, where="m", render=False)
    assert all(r.png is None and r.width == 0 for r in records)


def test_page_count(manual: bytes) -> None:
    assert pdf_page_count(manual, where="m") == 14
    assert pdf_page_count(page_bomb_pdf(), where="bomb.pdf") == 1_000_000


def _reason(fn, *args, **kwargs) -> CollectError:  # type: ignore[no-untyped-def]
    with pytest.raises(CollectError) as info:
        fn(*args, **kwargs)
    return info.value


def test_encrypted_is_refused() -> None:
    err = _reason(extract_pdf, encrypted_pdf(), where="locked.pdf")
    assert err.reason == "encrypted" and err.where == "locked.pdf" and "unencrypted" in (err.fix or "")
    assert _reason(pdf_page_count, encrypted_pdf(), where="locked.pdf").reason == "encrypted"


def test_truncated_is_refused() -> None:
    assert _reason(extract_pdf, truncated_pdf(), where="t.pdf").reason == "truncated"
    assert _reason(extract_pdf, b"%PDF-1.7\nnot a pdf at all", where="t.pdf").reason == "truncated"


def test_page_bomb_is_refused_from_the_declared_count() -> None:
    err = _reason(extract_pdf, page_bomb_pdf(), where="bomb.pdf")
    assert err.reason == "too_many_pages" and "1000000" in err.message
    assert _reason(extract_pdf, text_pdf(["a", "b", "c"]), where="x", limits=Limits(max_pages=2)).reason \
        == "too_many_pages"


def test_file_size_limit(manual: bytes) -> None:
    err = _reason(extract_pdf, manual, where="m", limits=Limits(max_file_bytes=1000))
    assert err.reason == "too_large"


def test_page_too_large_is_decided_before_rendering(manual: bytes) -> None:
    # 850 x 1100 = 935,000 px at 100 dpi.
    err = _reason(extract_pdf, manual, where="m", dpi=100, limits=Limits(max_image_pixels=900_000))
    assert err.reason == "page_too_large" and err.where == "m#page=1"
    assert len(extract_pdf(manual, where="m", render=False, limits=Limits(max_image_pixels=900_000))) == 14


def test_blank_text_layer(manual: bytes) -> None:
    blanked = blank_text_layer(manual, {2, 6}, dpi=100)
    before = extract_pdf(manual, where="m", render=False)
    after = extract_pdf(blanked, where="b", render=False)
    assert len(after) == len(before)
    for old, new in zip(before, after):
        if new.number in (2, 6):
            assert new.text == "" and new.text_source == "none"
            assert new.cues["raster_area"] == 1.0
        else:
            assert new.text == old.text and new.text_source == "text_layer"
