"""Plan metrics on quoted labels (`set(program, "Cottons, 40 °C")`): a quoted argument is one argument for the
paper scorers and for mage's own, so a right answer scores 1 and a wrong one 0; quote-free text scores as
before (tests/eval/test_authors_metrics.py)."""

from __future__ import annotations

import pytest

from mage_cli.eval.metrics import (authors_actions, closed_loop_rule, closed_loop_rule_strict, exact_match,
                                   exact_match_strict, step_match, step_match_strict)

REF = 'set(program, "Cottons, 40 °C")\npress("Start (quick)", 1)\nrotate(temp knob, "Pizza (12\\")", clockwise 30°)'


def test_authors_reader_keeps_a_quoted_argument_whole() -> None:
    assert authors_actions(REF) == [("set", ["program", "cottons, 40 °c"]), ("press", ["start (quick)", "1"]),
                                    ("rotate", ["temp knob", 'pizza (12")', "clockwise 30°"])]


@pytest.mark.parametrize("answer, success, completion", [
    (REF, 1.0, 1.0),
    (REF.replace('"Start (quick)", 1', '"Start (quick)", 2'), 0.0, 1 / 3),  # the count after a quoted `)` counts
    (REF.replace("Cottons, 40", "Cottons, 60"), 0.0, 0.0),
    (REF.replace('"Cottons, 40 °C"', '"cottons,40 °c"'), 1.0, 0.0),  # whitespace folded for success only
])
def test_open_loop_scores_on_quoted_labels(answer: str, success: float, completion: float) -> None:
    assert exact_match(answer, REF) == success
    assert step_match(answer, REF) == pytest.approx(completion)
    assert exact_match_strict(answer, REF) == success
    assert step_match_strict(answer, REF) == pytest.approx(completion)


def test_closed_loop_compares_first_and_last_of_three_arguments() -> None:
    ref = 'rotate(temp knob, "Pizza (12\\")", clockwise 30°)'
    other_label = 'rotate(temp knob, "Cottons, 40 °C", clockwise 30°)'  # the middle label is free
    assert closed_loop_rule(other_label, ref) == 1.0
    assert closed_loop_rule_strict(other_label, ref) == 1.0
    assert closed_loop_rule(other_label.replace("30°", "60°"), ref) == 0.0
    assert closed_loop_rule('press("Start (quick)", 1)', 'press("Start (quick)", 1)') == 1.0
    assert closed_loop_rule('press("Start (quick)", 2)', 'press("Start (quick)", 1)') == 0.0
