"""HAG drafts (`draft:`): what a draft may lack, and that finished-HAG readers refuse one."""

from __future__ import annotations

import copy

import pytest

from mage_cli.errors import HagError
from mage_cli.fileio import dump_yaml
from mage_cli.hag.io import load_hag, problems_in_file
from mage_cli.hag.validate import check_hag

DRAFT = {
    "schema_version": 2,
    "id": "kelvor_kx2150_0123abcd",
    "category": "dishwasher",
    "draft": {"stage": "collected", "by": "mage-collect", "lacks": ["parts", "states", "logic"]},
    "document": {"id": "manual_kelvor_kx2150", "brand": "Kelvor", "model": "KX-2150", "language": "en",
                 "source": "https://example.com/kx2150.pdf", "page_count": 6, "sha256": "ab" * 32,
                 "languages": {"en": [1, 2, 3], "fr": [4, 5, 6]}},
    "pages": [
        {"number": 1, "type": "cover", "language": "en", "text_source": "text_layer", "type_confidence": 0.93,
         "type_evidence": "position 0.00", "provenance": {"page": 1, "status": "proposed", "by": "mage-collect"}},
        {"number": 3, "type": "safety", "language": "en", "text_source": "ocr", "ocr_confidence": 0.88},
    ],
    "parts": [],
}


def test_a_collected_draft_is_valid_without_parts_or_split() -> None:
    assert check_hag(copy.deepcopy(DRAFT)) == []


def test_without_the_draft_key_the_same_file_says_what_a_hag_needs(tmp_path) -> None:
    data = copy.deepcopy(DRAFT)
    del data["draft"]
    path = tmp_path / "x.yaml"
    path.write_text(dump_yaml(data), encoding="utf-8")
    problems = "\n".join(problems_in_file(path))
    assert "'split' is a required property" in problems and "unless the file is a draft" in problems
    assert "only a draft" in problems and "may have none" in problems


@pytest.mark.parametrize("pages, message", [
    ([{"number": 2, "type": "cover"}, {"number": 1, "type": "safety"}], "follows page 2"),
    ([{"number": 7, "type": "cover"}], "past the manual's page_count 6"),
])
def test_draft_pages_are_in_order_and_within_the_manual(pages, message) -> None:
    data = copy.deepcopy(DRAFT)
    data["pages"] = pages
    assert any(message in p.message for p in check_hag(data))


def test_a_draft_is_schema_version_2_and_its_stage_is_known() -> None:
    data = copy.deepcopy(DRAFT)
    data["draft"]["stage"] = "finished"
    assert any("draft.stage" in p.message for p in check_hag(data))
    data = copy.deepcopy(DRAFT)
    data["draft"]["lacks"] = ["wheels"]
    assert check_hag(data)


def test_finished_hag_readers_refuse_a_draft_with_the_fix(tmp_path) -> None:
    path = tmp_path / "draft.yaml"
    path.write_text(dump_yaml(DRAFT), encoding="utf-8")
    with pytest.raises(HagError) as err:
        load_hag(path)
    assert "is a HAG draft (stage collected; lacks parts, states, logic)" in err.value.one_line()
    assert "remove its `draft:` key" in err.value.one_line()


def test_a_draft_without_a_split_is_a_clear_error_in_memory() -> None:
    from mage_cli.annotate.agreement import simulatable
    from mage_cli.errors import HagError
    from mage_cli.hag.io import load_hag_dict
    from mage_cli.library.variants import build_instance

    data = {k: v for k, v in build_instance("kettle", 1).items() if k != "split"}
    data["schema_version"] = 2
    data["draft"] = {"stage": "annotated", "by": "test", "lacks": ["boxes"]}
    with pytest.raises(HagError) as caught:
        load_hag_dict(data)
    assert "without a split" in caught.value.message and caught.value.fix
    assert load_hag_dict(simulatable(data)).split == "bench"
