"""`mage view`: a headless contact sheet of the canonical views."""

from __future__ import annotations

from pathlib import Path

from PIL import Image

from mage_cli.cli.app import main


def test_view_writes_a_contact_sheet(tiny_oven_path: Path, tmp_path: Path) -> None:
    out = tmp_path / "sheet.png"
    assert main(["view", str(tiny_oven_path), "--sheet", str(out), "--size", "96", "-s", "door=open"]) in (0, None)
    assert Image.open(out).size == (3 * 96, 96)
