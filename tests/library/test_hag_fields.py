"""The typed Hag carries what readers used to take from its raw dict: instance, appearance, display
name and the per-view part boxes."""

from __future__ import annotations

import copy

from mage_cli.hag.io import load_hag_dict
from mage_cli.library.variants import build_instance


def test_instance_appearance_and_display_name_come_from_the_document() -> None:
    data = build_instance("rice_cooker", 3)
    hag = load_hag_dict(data)
    assert hag.instance == data["instance"]
    assert hag.appearance == data["appearance"]
    assert hag.display_name == data["instance"]["display_name"]


def test_display_name_falls_back_to_the_category_in_words() -> None:
    data = build_instance("washing_machine", 0)
    del data["instance"]
    hag = load_hag_dict(data)
    assert hag.instance == {}
    assert hag.display_name == "washing machine"


def test_part_boxes_are_typed_fields() -> None:
    data = copy.deepcopy(build_instance("kettle", 1))
    data["parts"][0]["boxes"] = {"front": {"box": [1.0, 2.0, 30.0, 40.0], "hidden": False}}
    hag = load_hag_dict(data)
    assert hag.parts[0].boxes == {"front": {"box": [1.0, 2.0, 30.0, 40.0], "hidden": False}}
    assert all(part.boxes == {} for part in hag.parts[1:])
