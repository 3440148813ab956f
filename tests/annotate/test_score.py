"""mage_cli.annotate.score: one-to-one name matching, precision, recall, F1 and kinds."""

from __future__ import annotations

from mage_cli.annotate.score import name_similarity, score_parts


def test_similarity_is_exact_then_shared_words() -> None:
    assert name_similarity("On/off  Button", "on/off button") == 1.0
    assert name_similarity("Coffee quantity selector dial", "coffee quantity dial") == 0.75
    assert name_similarity("Drip tray", "Steam knob") == 0.0


def test_each_reference_part_is_matched_once_best_pair_first() -> None:
    proposed = [("Water tank", "other"), ("Removable water tank lid", "lid"), ("Power button", "button"),
                ("Drip tray", "tray")]
    reference = [("water tank", "tray"), ("power button", "button"), ("door", "door")]
    score = score_parts(proposed, reference)
    assert score.matched == (("Water tank", "water tank"), ("Power button", "power button"))
    assert score.extra == ("Removable water tank lid", "Drip tray") and score.missed == ("door",)
    assert score.kinds_right == 1
    assert (score.precision, round(score.recall, 4), round(score.f1, 4)) == (0.5, 0.6667, 0.5714)


def test_an_alias_can_make_the_match() -> None:
    score = score_parts([("Patented Cappuccino System Frother", "other", "Milk Frother")], [("milk frother", "lever")])
    assert score.matched == (("Patented Cappuccino System Frother", "milk frother"),)
    assert score_parts([], [("door", "door")]).f1 == 0.0
