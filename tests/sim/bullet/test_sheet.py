"""The contact sheet: one PNG with every canonical view side by side."""

from __future__ import annotations

from PIL import Image

from mage_cli.library.variants import build_instance
from mage_cli.sim.bullet.sheet import contact_sheet


def test_sheet_has_the_expected_size(tmp_path):
    out = contact_sheet(build_instance("microwave", 3), tmp_path / "sheet.png", size=96)
    assert out.exists()
    with Image.open(out) as image:
        assert image.size == (3 * 96, 96) and image.mode == "RGB"


def test_sheet_of_chosen_views_and_state(tmp_path):
    out = contact_sheet(build_instance("kettle", 0), tmp_path / "k.png", views=("front",), size=64, state={})
    with Image.open(out) as image:
        assert image.size == (64, 64)
