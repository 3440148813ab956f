"""mage_cli.annotate.source: a `mage collect` folder read back, and the clear errors of a broken one."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.annotate.source import read_collected
from mage_cli.errors import HagError


def _folder(tmp_path: Path, pages: list[tuple[int, str, str | None]]) -> Path:
    folder = tmp_path / "manual"
    (folder / "pages").mkdir(parents=True)
    lines = ["schema_version: 2", "id: m", "draft: {stage: collected, by: mage-collect}", "pages:"]
    for number, kind, text in pages:
        lines += [f"- number: {number}", f"  type: {kind}", f"  text_file: pages/page-{number:03d}.txt"]
        if text is not None:
            (folder / "pages" / f"page-{number:03d}.txt").write_text(text, encoding="utf-8")
    (folder / "hag.yaml").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return folder


def test_pages_come_back_in_order_with_their_numbers(tmp_path: Path) -> None:
    manual = read_collected(_folder(tmp_path, [(1, "cover", "User manual"), (3, "product_overview", "1 Lid")]))
    assert manual.texts == ("User manual", "1 Lid") and manual.types == ("cover", "product_overview")
    assert manual.numbers == (1, 3) and manual.draft["draft"]["stage"] == "collected"


def test_a_missing_page_text_or_draft_is_named_with_its_fix(tmp_path: Path) -> None:
    folder = _folder(tmp_path, [(1, "cover", "User manual"), (2, "safety", None)])
    with pytest.raises(HagError) as err:
        read_collected(folder)
    assert "pages[1]" in err.value.one_line() and "page 2's text file" in err.value.message
    with pytest.raises(HagError) as err:
        read_collected(tmp_path)
    assert "not a folder `mage collect` wrote" in err.value.message and err.value.fix
