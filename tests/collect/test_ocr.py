"""ocr: both engines read an image-only PDF page; reading order; cer values; the missing-extra messages."""

from __future__ import annotations

import sys

import pytest

from mage_cli.collect import ocr
from mage_cli.collect.ocr import OcrResult, _reading_order, cer, ocr_available, ocr_png, ocr_pngs, ocr_workers
from mage_cli.collect.pdf import extract_pdf
from mage_cli.errors import MissingExtraError
from tests.collect.docs_fixtures import image_only_pdf

SOURCE = ("Cleaning the filter\n"
          "Turn the filter anticlockwise and lift it out. Rinse it under running water at 40 °C.\n"
          "Refit the filter and turn it clockwise until it clicks.\n"
          "Programme ECO: 227 minutes, 1.2 kWh")


@pytest.mark.parametrize("ref,hyp,value", [
    ("", "", 0.0),
    ("", "abc", 1.0),
    ("abc", "", 1.0),
    ("abc", "abc", 0.0),
    ("kitten", "sitting", 0.5),  # 3 edits / 6
    ("flaw", "lawn", 0.5),
    ("a  b\n\nc", "a b c", 0.0),  # whitespace runs fold to one space
    ("the door", "thedoor", 1 / 8),
])
def test_cer_known_values(ref: str, hyp: str, value: float) -> None:
    assert cer(ref, hyp) == pytest.approx(value)


def test_cer_is_fast_on_a_long_page() -> None:
    ref = ("Turn the filter anticlockwise and lift it out. " * 110)[:5000]
    hyp = ref.replace("filter", "fi1ter").replace(" it ", " lt ")
    assert 0.0 < cer(ref, hyp) < 0.1


def test_reading_order_rows_then_left_to_right() -> None:
    items = [("right", 0.9, (300.0, 102.0, 400.0, 122.0)), ("second", 0.9, (10.0, 150.0, 100.0, 170.0)),
             ("left", 0.9, (10.0, 100.0, 100.0, 120.0))]
    rows = _reading_order(items)
    assert [[item[0] for item in row] for row in rows] == [["left", "right"], ["second"]]


@pytest.mark.parametrize("engine, module, extra", [("tesseract", "tesserocr", "ocr"),
                                                  ("rapidocr", "rapidocr_onnxruntime", "ocr-rapid")])
def test_a_missing_engine_names_its_extra(monkeypatch: pytest.MonkeyPatch, engine: str, module: str, extra: str) -> None:
    monkeypatch.setattr(ocr, "_ENGINES", {})
    monkeypatch.setitem(sys.modules, module, None)  # an import of it now fails
    with pytest.raises(MissingExtraError) as info:
        ocr_png(b"", engine=engine)
    assert info.value.extra == extra and f'pip install "mage-cli[{extra}]"' in info.value.one_line()
    assert "\n" not in info.value.one_line()


def test_a_language_without_a_tesseract_model_says_how_to_get_one(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(ocr, "_ENGINES", {})
    with pytest.raises(MissingExtraError, match="needs Tesseract's 'tlh' model"):
        ocr_png(b"", language="tlh")


@pytest.mark.parametrize("engine, dpi, limit", [("tesseract", 150, 0.05), ("rapidocr", 150, 0.15)])
def test_ocr_reads_an_image_only_pdf_page(engine: str, dpi: int, limit: float) -> None:
    assert ocr_available(engine)
    page = extract_pdf(image_only_pdf([SOURCE]), where="scan.pdf", dpi=dpi)[0]
    assert page.text_source == "none"
    result = ocr_png(page.png, engine=engine)
    assert isinstance(result, OcrResult)
    assert cer(SOURCE, result.text) < limit, result.text
    assert 0.5 < result.confidence <= 1.0
    assert result.text.split("\n")[0].replace(" ", "") == "Cleaningthefilter"  # first row first
    assert all(0.0 <= score <= 1.0 and box[2] > box[0] and box[3] > box[1] for _, score, box in result.lines)
    with ocr._engine(engine, "en") as first:
        pass
    with ocr._engine(engine, "en") as again:
        pass
    assert first is again  # created once, then reused


def test_pages_read_together_match_pages_read_one_at_a_time() -> None:
    texts = [SOURCE, "Descaling\nFill the tank with water and descaler.", "Error E3: the door is open."]
    pngs = [page.png for page in extract_pdf(image_only_pdf(texts), where="scan.pdf", dpi=150)]
    together = ocr_pngs(pngs, workers=3)
    assert together == ocr_pngs(pngs, workers=1)
    assert [cer(text, result.text) < 0.1 for text, result in zip(texts, together)] == [True, True, True]


def test_only_tesseract_reads_pages_in_parallel() -> None:
    assert ocr_workers("rapidocr", 10) == 1 and ocr_workers("tesseract", 1) == 1
    assert 1 <= ocr_workers("tesseract", 10) <= 10


def test_an_engine_in_use_is_never_handed_out_again() -> None:
    with ocr._engine("tesseract", "en") as busy, ocr._engine("tesseract", "en") as other:
        assert busy is not other
    with ocr._engine("tesseract", "en") as reused:
        assert reused in (busy, other)
