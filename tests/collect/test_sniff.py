"""sniff: the kind of a file from its bytes; the name never beats the content."""

from __future__ import annotations

import pytest

from mage_cli.collect.sniff import sniff
from tests.collect.docs_fixtures import huge_png, text_pdf


@pytest.mark.parametrize("data,kind", [
    (b"", "empty"),
    (b"%PDF-1.7\n...", "pdf"),
    (b"\r\n" + b"x" * 500 + b"%PDF-1.4\n", "pdf"),  # junk before the header, within 1 KB
    (b"\xff\xd8\xff\xe0\x00\x10JFIF", "jpeg"),
    (b"<!DOCTYPE html><html><body>x</body></html>", "html"),
    (b"\xef\xbb\xbf  \n<html lang='de'>", "html"),
    (b"<head><title>t</title></head>", "html"),
    (b"  <BODY>hello", "html"),
    (b"<!-- generated -->\n<html>", "html"),
    ("<!doctype html><p>Spülmaschine</p>".encode("utf-16"), "html"),
    ("Bedienungsanleitung: Temperatur 60 °C, 2,5 kg\n".encode("utf-8"), "text"),
    ("Lave-vaisselle – mode d'emploi".encode("cp1252"), "text"),  # not UTF-8, but printable
    (bytes(range(256)) * 4, "unknown"),
    (b"\x00\x01\x02\x03binary", "unknown"),
])
def test_kinds(data: bytes, kind: str) -> None:
    assert sniff(data) == kind


def test_real_files() -> None:
    assert sniff(text_pdf(["A page."])) == "pdf"
    assert sniff(huge_png()) == "png"


def test_pdf_header_past_1024_bytes_is_not_pdf() -> None:
    assert sniff(b"a" * 1100 + b"%PDF-1.4") == "text"


def test_name_does_not_beat_content() -> None:
    assert sniff(b"%PDF-1.7\n", "manual.html") == "pdf"
    assert sniff(b"<html><body>", "manual.pdf") == "html"
    assert sniff(b"plain words", "manual.pdf") == "text"


def test_name_breaks_a_tie_for_a_markup_fragment() -> None:
    fragment = b"<div><p>Clean the filter</p></div>"
    assert sniff(fragment) == "text"
    assert sniff(fragment, "page.html") == "html"
