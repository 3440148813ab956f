"""Brand, model and category read off a manual's pages."""

from __future__ import annotations

import pytest

from mage_cli.collect.identify import Identity, guess_brand, guess_category, guess_model, identify
from mage_cli.library.manual import page_texts
from mage_cli.library.variants import ALL_CATEGORIES, build_instance


@pytest.mark.parametrize("category", ALL_CATEGORIES)
def test_generated_manuals_are_identified(category: str) -> None:
    for index in (0, 3):
        hag = build_instance(category, index)
        found = identify(list(page_texts(hag)))
        assert found == Identity(hag["document"]["brand"], hag["document"]["model"], category)


def test_brands_are_matched_as_printed_not_as_words() -> None:
    assert guess_brand(["Keep sharp knives pointing down.", "Use the Samsung app"], None) == "Samsung"
    assert guess_brand(["De\u2019Longhi ESAM3300"], "ESAM3300") == "De'Longhi"
    assert guess_brand(["User Manual ZDLN5521"], "ZDLN5521") is None
    assert guess_brand(["sharp edges"], None) is None


def test_model_numbers_and_not_norms() -> None:
    assert guess_model(["Conforms to EN 60335 and IEC 60335-2-7", "Model KX-2150", "KX-2150 spare parts"]) == "KX-2150"
    assert guess_model(["no model here", "230 V 50 Hz"]) is None


def test_a_microwave_is_not_an_oven_and_no_words_is_no_category() -> None:
    pages = ["Microwave oven\nOwner's manual", "Open the oven door.", "Clean the oven cavity.", "The oven beeps."]
    assert guess_category(pages) == "microwave"
    assert guess_category(["Nothing to see", "230 V"]) is None
