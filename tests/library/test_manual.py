"""The manual renderer: page files, determinism, PDF text, overview legend and wording variation.

Microwave instances 0..11 cover its three panel styles (mechanical, dial, keypad).
"""

from __future__ import annotations

import copy
import re
from pathlib import Path

import pytest
from PIL import Image

from mage_cli.library.manual import IMAGE_H, IMAGE_W, build_pages, page_texts, render_manual
from mage_cli.library.variants import PAGE_TITLES, build_instance

INDICES = range(12)
_HAGS: dict[int, dict] = {}


def hag(index: int) -> dict:
    if index not in _HAGS:
        _HAGS[index] = build_instance("microwave", index)
    return _HAGS[index]


def style_pair(style: str) -> tuple[int, int]:
    found = [i for i in INDICES if hag(i)["instance"]["style"] == style]
    assert len(found) >= 2, f"need two {style} microwaves"
    return found[0], found[1]


def files(root: Path) -> dict[str, bytes]:
    return {str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def rendered(tmp_path_factory: pytest.TempPathFactory) -> tuple[dict, Path, object]:
    h = hag(3)
    out = tmp_path_factory.mktemp("manual")
    return h, out, render_manual(h, out)


def test_every_page_type_present() -> None:
    for index in INDICES:
        h = hag(index)
        pages = build_pages(h)
        assert [p.type for p in pages] == [p["type"] for p in h["pages"]]
        assert {p.type for p in pages} == set(PAGE_TITLES), f"#{index}: a page type is missing"
        texts = page_texts(h)
        assert len(texts) == h["document"]["page_count"]
        for page, text in zip(h["pages"], texts):
            body = text.strip().splitlines()
            assert body[0] == page["title"]
            assert len(text) > 80, f"#{index} page {page['number']} ({page['type']}) is nearly empty"


def test_one_txt_and_png_per_page(rendered: tuple) -> None:
    h, out, result = rendered
    assert result.pdf.path == out / "manual.pdf" and result.pdf.path.stat().st_size == result.pdf.size
    assert len(result.texts) == len(result.images) == len(h["pages"])
    texts = page_texts(h)
    for page, text in zip(h["pages"], texts):
        txt, png = out / page["text_file"], out / page["file"]
        assert txt.read_text(encoding="utf-8") == text
        assert png.exists()
    written = {f.path for f in result.files}
    on_disk = {p for p in out.rglob("*") if p.is_file()}
    assert written == on_disk, "stray or temporary files left behind"
    assert result.total_bytes == sum(p.stat().st_size for p in on_disk)


def test_images_as_designed(rendered: tuple) -> None:
    _, _, result = rendered
    for written in result.images:
        with Image.open(written.path) as image:
            assert image.size == (IMAGE_W, IMAGE_H) == (800, 1035)
            assert image.mode in ("P", "L")
            assert image.format == "PNG"
        assert written.size < 80_000


def test_images_false_writes_no_png(tmp_path: Path) -> None:
    result = render_manual(hag(0), tmp_path, images=False)
    assert not result.images and not list(tmp_path.rglob("*.png"))
    assert len(list(tmp_path.rglob("*.txt"))) == len(hag(0)["pages"])


def test_deterministic(tmp_path: Path) -> None:
    for index in (0, 5):
        h = hag(index)
        before = copy.deepcopy(h)
        render_manual(h, tmp_path / f"a{index}")
        render_manual(copy.deepcopy(h), tmp_path / f"b{index}")
        a, b = files(tmp_path / f"a{index}"), files(tmp_path / f"b{index}")
        assert a.keys() == b.keys()
        for name in a:
            assert a[name] == b[name], f"#{index}: {name} differs between two renders"
        assert h == before, "rendering must not modify the HAG"
        assert page_texts(h) == page_texts(before)


def test_pdf_pages_and_text(rendered: tuple) -> None:
    pypdf = pytest.importorskip("pypdf")
    h, _, result = rendered
    reader = pypdf.PdfReader(str(result.pdf.path))
    assert len(reader.pages) == h["document"]["page_count"]
    text = " ".join(" ".join(page.extract_text().split()) for page in reader.pages).lower()
    for part in h["parts"]:
        assert part["name"].lower() in text, f"{part['name']} not found in the PDF text"
    assert h["document"]["model"].lower() in text
    assert result.pdf.size < 60_000


def test_overview_lists_every_part_with_its_number() -> None:
    for index in INDICES:
        h = hag(index)
        number = next(p["number"] for p in h["pages"] if p["type"] == "product_overview")
        lines = page_texts(h)[number - 1].splitlines()
        for k, part in enumerate(h["parts"], start=1):
            pattern = re.compile(rf"^{k}\D.*\b{re.escape(part['name'])}")
            assert any(pattern.search(line) for line in lines), f"#{index}: no legend line '{k} {part['name']}'"


def test_operating_pages_describe_their_parts() -> None:
    for index in INDICES:
        h = hag(index)
        texts = page_texts(h)
        for page in h["pages"]:
            if page["type"] != "operating_instructions":
                continue
            text = texts[page["number"] - 1].lower()
            for part in h["parts"]:
                if page["number"] in part["pages"]:
                    assert part["name"].lower() in text
    mechanical = hag(style_pair("mechanical")[0])
    timer = next(p for p in mechanical["parts"] if p["states"]["type"] == "continuous")
    text = page_texts(mechanical)[timer["pages"][1] - 1]
    assert re.search(r"from 0 to \d+ minutes in \d+-minute steps", text)
    assert "clockwise" in text and "°" in text
    keypad = hag(style_pair("keypad")[0])
    stop = next(p for p in keypad["parts"] if p["id"] == "stop_button")
    assert "3 seconds" in page_texts(keypad)[stop["pages"][1] - 1]


def test_troubleshooting_derived_from_guards() -> None:
    h = hag(style_pair("dial")[0])
    door = next(p["name"] for p in h["parts"] if p["id"] == "door")
    pages = [t for p, t in zip(h["pages"], page_texts(h)) if p["type"] == "troubleshooting"]
    joined = "\n".join(pages)
    assert f"The {door} is open | Close the {door}" in joined
    assert "The child lock is on" in joined


def _normalised(h: dict, text: str) -> str:
    names = [p["name"] for p in h["parts"]] + [h["document"]["brand"], h["document"]["model"]]
    names += [o["name"] for o in h.get("objects", [])]
    for name in sorted(names, key=len, reverse=True):
        text = re.sub(re.escape(name), "X", text, flags=re.I)
    text = re.sub(r"\d+", "N", text)
    return re.sub(r"\s+", " ", text)


def test_wording_varies_between_instances() -> None:
    for style in ("mechanical", "dial"):
        a, b = style_pair(style)
        ta, tb = page_texts(hag(a)), page_texts(hag(b))
        ops_a = [t for p, t in zip(hag(a)["pages"], ta) if p["type"] == "operating_instructions"]
        ops_b = [t for p, t in zip(hag(b)["pages"], tb) if p["type"] == "operating_instructions"]
        assert _normalised(hag(a), " ".join(ops_a)) != _normalised(hag(b), " ".join(ops_b))
        sa = set(re.split(r"(?<=\.) ", _normalised(hag(a), " ".join(ta))))
        sb = set(re.split(r"(?<=\.) ", _normalised(hag(b), " ".join(tb))))
        assert len(sa ^ sb) > 10, f"{style}: the two manuals share almost every sentence"
    a, b = hag(3), hag(9)
    assert _normalised(a, "".join(page_texts(a))) != _normalised(b, "".join(page_texts(b)))


def test_rules_that_name_no_part_are_told_among_the_automatic_functions() -> None:
    h = build_instance("ice_maker", 100, seed=0)
    partless = [r for r in h["logic"]["rules"] if not set(r["when"]) & {p["id"] for p in h["parts"]}]
    assert partless  # the tank filled at the sink, the basket emptied: told by no part's section
    operating = [t for p, t in zip(h["pages"], page_texts(h)) if p["type"] == "operating_instructions"]
    joined = " ".join(" ".join(operating).split())
    assert "Automatic functions" in joined or "What the appliance does by itself" in joined
    tank = next(o["name"] for o in h["objects"])
    assert re.search(rf"when the {tank} is on the sink", joined, re.I)


def test_a_stepped_setting_is_told_as_the_display_shows_it() -> None:
    h = build_instance("air_fryer", 101, seed=0)
    joined = " ".join(" ".join(page_texts(h)).split())
    assert re.search(r"by \d+ °C \((?:up|down) to \d+ °C\)", joined)
    assert not re.search(r"\(up to t\d+\)", joined)  # never a value's id
    assert re.search(r"Selecting \w+ sets the set temperature to \d+ °C", joined)
