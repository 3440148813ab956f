"""Local inputs: files, folders of page images, globs, missing paths, the size cap."""

from __future__ import annotations

import io

from PIL import Image

from mage_cli.collect.model import Limits
from mage_cli.collect.sources import iter_local
from mage_cli.errors import CollectError


def _png(text: str) -> bytes:
    image = Image.new("L", (40, 20), 255)
    buffer = io.BytesIO()
    image.save(buffer, format="PNG", pnginfo=None)
    return buffer.getvalue() + text.encode()  # distinct bytes per page (trailing data is ignored by decoders)


def test_a_folder_of_page_images_is_one_manual_in_natural_order(tmp_path) -> None:
    scans = tmp_path / "scans"
    scans.mkdir()
    for n in (10, 2, 1):
        (scans / f"page-{n}.png").write_bytes(_png(str(n)))
    [(source, doc)] = list(iter_local([str(scans)], Limits()))
    assert source == str(scans) and doc.kind == "images"
    assert [name for name, _ in doc.members] == ["page-1.png", "page-2.png", "page-10.png"]


def test_files_are_sniffed_by_content_and_globs_expand(tmp_path) -> None:
    (tmp_path / "a.pdf").write_bytes(b"<!doctype html><html><body>not a pdf</body></html>")
    (tmp_path / "b.txt").write_text("Cleaning\nWipe the door.\n")
    found = dict(iter_local([str(tmp_path / "*.pdf"), str(tmp_path / "b.txt")], Limits()))
    assert found[str(tmp_path / "a.pdf")].kind == "html"
    assert found[str(tmp_path / "b.txt")].kind == "text"


def test_missing_inputs_and_oversized_files_are_errors_for_that_input_only(tmp_path) -> None:
    big = tmp_path / "big.pdf"
    big.write_bytes(b"%PDF-1.4\n" + b"0" * 5000)
    ok = tmp_path / "ok.txt"
    ok.write_text("text")
    found = list(iter_local([str(tmp_path / "nope.pdf"), str(big), str(ok), str(tmp_path / "none*.pdf")],
                            Limits(max_file_bytes=1000)))
    kinds = [(src.rsplit("/", 1)[-1], item.reason if isinstance(item, CollectError) else item.kind) for src, item in found]
    assert kinds == [("nope.pdf", "not_found"), ("big.pdf", "too_large"), ("ok.txt", "text"), ("none*.pdf", "not_found")]
