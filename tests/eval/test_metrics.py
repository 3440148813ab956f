"""The paper's string metrics behave as the authors' code does; simulator metrics accept equivalent plans."""

from __future__ import annotations

from pathlib import Path

import pytest

from mage_cli.errors import ResolveError
from mage_cli.eval.bench import Bench
from mage_cli.eval.metrics import (average_precision, closed_loop_rule, exact_match, execute, iou, metrics,
                                   sim_completion, sim_success, step_match)
from mage_cli.eval.tracks import parse_answer, run_track, summarize
from mage_cli.hag.io import load_hag
from mage_cli.sim.symbolic.engine import Simulator

REFERENCE = "open(oven door)\nrotate(timer knob, 5min, clockwise 30°)\nclose(oven door)"


def test_exact_match_folds_whitespace_and_case() -> None:
    assert exact_match("Open(oven  door)\nrotate(timer knob,5min,clockwise 30°)\nclose(oven door)", REFERENCE) == 1.0
    assert exact_match("Sure! open(oven door) rotate(timer knob, 5min, clockwise 30°) close(oven door)", REFERENCE) == 1.0
    assert exact_match("open(oven door)\nclose(oven door)", REFERENCE) == 0.0


def test_step_match_counts_the_correct_prefix_without_folding() -> None:
    assert step_match("open(oven door)\nrotate(timer knob, 5min, clockwise 60°)\nclose(oven door)", REFERENCE) == 1 / 3
    assert step_match("open(oven  door)", REFERENCE) == 0.0  # no whitespace folding here, as in the authors' code
    assert step_match(REFERENCE, REFERENCE) == 1.0


def test_closed_loop_rule_ignores_the_middle_argument() -> None:
    ref = "rotate(timer knob, 5min, clockwise 30°)"
    assert closed_loop_rule("rotate(timer knob, 10min, clockwise 30°)\nwait(5min)", ref) == 1.0
    assert closed_loop_rule("rotate(timer knob, 5min, clockwise 60°)", ref) == 0.0
    assert closed_loop_rule("press(start button, 1)", "press(start button, 2)") == 0.0
    assert closed_loop_rule("garbage", ref) == 0.0


def test_simulator_metrics_accept_equivalent_plans(tiny_oven_path: Path) -> None:
    sim = Simulator(load_hag(tiny_oven_path))
    initial = sim.to_dict(sim.initial_state())
    goal = {"timer": "t5", "tray": "rack"}
    reference = "pick(baking tray)\nopen(door)\nmove(baking tray, counter, oven rack)\nplace(baking tray, oven rack)\n" \
                "rotate(timer knob, 5min, clockwise 30°)"
    reordered = "rotate(timer knob, 5min, clockwise 30°)\nopen(door)\npick(baking tray)\n" \
                "move(baking tray, counter, oven rack)\nplace(baking tray, oven rack)"
    assert sim_success(sim, initial, goal, reference) == sim_success(sim, initial, goal, reordered) == 1.0
    assert exact_match(reordered, reference) == 0.0
    assert sim_completion(sim, initial, goal, "rotate(timer knob, 5min, clockwise 30°)\npress(start button, 1)") == 0.5
    end, done, why = execute(sim, initial, "open(door)\nfly(away)\nclose(door)")
    assert done == 1 and end["door"] == "open" and "unknown action 'fly'" in why


def test_iou_and_registry() -> None:
    assert iou([0, 0, 10, 10], [0, 0, 10, 10]) == 1.0
    assert iou([0, 0, 10, 10], [5, 0, 15, 10]) == pytest.approx(1 / 3)
    assert iou(None, [0, 0, 1, 1]) == 0.0
    assert metrics.get("exact_match") is exact_match and metrics.get("iou_strict") is iou
    with pytest.raises(ResolveError) as info:
        metrics.get("step_mach")
    assert "did you mean 'step_match'" in info.value.one_line()


def test_exact_and_step_match_follow_the_authors_rules_on_hand_worked_plans() -> None:
    # Reference of 3 actions. Prediction: first action right, second differs only by whitespace inside
    # an argument, third right. Exact match folds whitespace -> 1; step match does not -> 1/3.
    pred = "open(oven door)\nrotate(timer knob, 5 min, clockwise 30°)\nclose(oven door)"
    ref = "open(oven door)\nrotate(timer knob, 5min, clockwise 30°)\nclose(oven door)"
    assert exact_match(pred, ref) == 1.0
    assert step_match(pred, ref) == pytest.approx(1 / 3)
    # One extra action: exact match needs equal length, step match still counts the 3 leading actions.
    assert exact_match(ref + "\nwait(5min)", ref) == 0.0 and step_match(ref + "\nwait(5min)", ref) == 1.0
    # Closed loop: only the first action counts; two-argument actions compare all arguments.
    assert closed_loop_rule("press(start button, 1)\nopen(oven door)", "press(start button, 1)") == 1.0
    assert closed_loop_rule("open(oven door)\npress(start button, 1)", "press(start button, 1)") == 0.0


def test_average_precision_hand_worked() -> None:
    # Four queries, (confidence, IoU); query 4's answer had no box.
    #   ranked by confidence: q1 (0.9, FP), q2 (0.8, TP), q3 (0.3, TP); q4 missed.
    #   rank 1: TP=0 precision 0    recall 0
    #   rank 2: TP=1 precision 1/2  recall 1/4
    #   rank 3: TP=2 precision 2/3  recall 2/4
    #   monotone precision: rank 2 -> max(1/2, 2/3) = 2/3, rank 3 -> 2/3
    #   AP = (1/4 - 0) * 2/3 + (2/4 - 1/4) * 2/3 = 1/3
    # The paper's "mAP@0.5" (share with IoU >= 0.5) is 2/4 here.
    queries = [(0.9, 0.2), (0.8, 0.7), (0.3, 0.9), (None, 0.0)]
    assert average_precision(queries) == pytest.approx(1 / 3)
    # Confidences order the boxes, not the query order: the same boxes listed differently give the same AP.
    assert average_precision([queries[3], queries[2], queries[0], queries[1]]) == pytest.approx(1 / 3)
    # The confident box being the right one: TP (p 1, r 1/4), TP (p 1, r 2/4), FP -> AP = 1/4 + 1/4 = 1/2.
    assert average_precision([(0.2, 0.2), (0.8, 0.7), (0.9, 0.9), (None, 0.0)]) == pytest.approx(1 / 2)
    # IoU exactly 0.5 is a hit; a stricter threshold turns it into a miss.
    assert average_precision([(1.0, 0.5)]) == 1.0 and average_precision([(1.0, 0.5)], threshold=0.75) == 0.0


def test_average_precision_ties_keep_query_order_and_missing_answers_count() -> None:
    # Equal confidences (the default 1.0): ranked in query order.
    # FP then TP: rank 2 precision 1/2, recall 1/2 -> AP = 1/2 * 1/2 = 1/4; TP then FP: AP = 1/2 * 1 = 1/2.
    assert average_precision([(1.0, 0.1), (1.0, 0.9)]) == pytest.approx(0.25)
    assert average_precision([(1.0, 0.9), (1.0, 0.1)]) == pytest.approx(0.5)
    # Every box right but half the answers unparseable: recall stops at 1/2 -> AP 1/2.
    assert average_precision([(1.0, 1.0), (None, 0.0), (1.0, 0.8), (None, 0.0)]) == pytest.approx(0.5)
    assert average_precision([(None, 0.0)] * 3) == 0.0 and average_precision([]) == 0.0
    assert average_precision([(0.5, 0.6), (0.1, 0.99)]) == 1.0


@pytest.mark.parametrize("answer, box, confidence", [
    ("[10, 20, 30, 40]", [10, 20, 30, 40], 1.0),
    ("The door is at [10, 20, 30, 40, 0.83].", [10, 20, 30, 40], 0.83),
    ("[10.5, 20, 30, 40] 0.4", [10.5, 20, 30, 40], 0.4),
    ("(10, 20, 30, 40), confidence: .25", [10, 20, 30, 40], 0.25),
    ("[10, 20, 30, 40] score=0.9 (fairly sure)", [10, 20, 30, 40], 0.9),
    ("[10, 20, 30, 40]\n0.7 is my guess", [10, 20, 30, 40], 1.0),   # the next line is not a confidence
    ("[10, 20, 30, 40] 3px wide", [10, 20, 30, 40], 1.0),            # nor is a measurement
    ("the door is on the left", None, 0.0),
    ("[10, 20, 30]", None, 0.0),
])
def test_parse_answer_reads_box_and_optional_confidence(answer: str, box, confidence: float) -> None:
    parsed, conf = parse_answer(answer)
    assert parsed == (None if box is None else [float(v) for v in box]) and conf == confidence


class _Answers:
    name = "fixed"
    uses_images = False

    def __init__(self, answers: dict[str, str]) -> None:
        self.answers = answers

    def plan(self, query) -> str:
        return ""

    def next_action(self, query) -> str:
        return ""

    def ground(self, query) -> str:
        return self.answers[query.part]


def _grounding_bench(root: Path, hag, queries: list[dict]) -> Bench:
    """A grounding-only benchmark of one appliance, with the manual files the tracks read page text from."""
    from mage_cli.library.manual import render_manual

    render_manual(dict(hag.raw), root / "manuals" / hag.id, images=False)
    return Bench(root, {hag.id: hag}, [], [], queries)


def test_grounding_track_scores_hand_worked_answers(tiny_oven_path: Path, tmp_path: Path) -> None:
    hag = load_hag(tiny_oven_path)
    truth = [0, 0, 100, 100]
    parts = ["oven door", "timer knob", "start button", "baking tray"]
    queries = [{"id": f"q{k}", "appliance": hag.id, "category": "oven" if k < 3 else "kettle", "image": "x.png",
                "name": name, "box": truth} for k, name in enumerate(parts)]
    bench = _grounding_bench(tmp_path, hag, queries)
    planner = _Answers({"oven door": "[0, 0, 100, 50] 0.9",          # IoU 0.5: a hit
                        "timer knob": "[0, 0, 100, 100, 0.2]",        # IoU 1: a hit, least confident
                        "start button": "[50, 50, 150, 150] 0.95",    # IoU 2500/17500 = 1/7: most confident miss
                        "baking tray": "I cannot see it"})            # no box: IoU 0, a missed part
    records = run_track("grounding", bench, planner)
    assert [r["confidence"] for r in records] == [0.9, 0.2, 0.95, None]
    assert records[3]["failure"] == "no box in the answer" and records[3]["scores"]["iou_strict"] == 0.0
    # The authors' parser reads no box in a five-number list nor in prose: both queries are left out.
    assert [r["scored"] for r in records] == [True, False, True, False]
    assert records[1]["scores"]["iou"] is None and records[3]["left_out"] == "no box the authors' parser reads"
    summary = summarize(records)
    # mage's reading: avg IoU = (0.5 + 1 + 1/7 + 0) / 4; share IoU >= 0.5 = 2/4.
    assert summary["total"]["iou_strict"] == round(100 * (0.5 + 1 + 1 / 7) / 4, 2)
    assert summary["total"]["iou_50_strict"] == 50.0
    # The authors': over the 2 scored queries, avg IoU = (0.5 + 1/7) / 2, share IoU >= 0.5 = 1/2.
    assert summary["total"]["iou"] == round(100 * (0.5 + 1 / 7) / 2, 2) and summary["total"]["iou_50"] == 50.0
    assert summary["total"]["n_scored"] == 2 and summary["total"]["n_left_out"] == 2
    # Kettle's only query is left out: no paper figure at all for it (as their script prints none).
    assert "iou" not in summary["kettle"] and summary["kettle"]["n_left_out"] == 1
    # Ranked: start (0.95, FP) p 0; door (0.9, TP) p 1/2 r 1/4; timer (0.2, TP) p 2/3 r 2/4 -> AP 1/3 (all 4 queries).
    assert summary["total"]["map_50"] == round(100 / 3, 2)
    # Oven only (3 queries, none missing): same ranking -> (1/3)(2/3) + (1/3)(2/3) = 4/9. Kettle: only a miss -> 0.
    assert summary["oven"]["map_50"] == round(400 / 9, 2) and summary["kettle"]["map_50"] == 0.0
    assert summary["oven"]["iou_50_strict"] == round(200 / 3, 2) and summary["kettle"]["n"] == 1
    # Oven under the authors' rules: door (hit) and start button (miss) scored, timer knob left out -> 1/2.
    assert summary["oven"]["iou_50"] == 50.0 and summary["oven"]["n_scored"] == 2


def test_tracks_look_their_metrics_up_in_the_registry(tiny_oven_path: Path, tmp_path: Path) -> None:
    """A metric registered under a paper metric's name is the one the track scores with."""
    hag = load_hag(tiny_oven_path)
    queries = [{"id": "q0", "appliance": hag.id, "category": "oven", "image": "x.png", "name": "oven door",
                "box": [0, 0, 100, 100]}]
    bench = _grounding_bench(tmp_path, hag, queries)
    original = metrics.get("iou")
    try:
        metrics.register("iou", lambda answer, reference, size: 0.25)
        record = run_track("grounding", bench, _Answers({"oven door": "[0, 0, 100, 100]"}))[0]
    finally:
        metrics.register("iou", original)
    assert record["scores"]["iou"] == 0.25 and record["scores"]["iou_strict"] == 1.0


def test_summarize_averages_paper_scores_over_scored_records_only() -> None:
    records = [{"category": "oven", "scored": s is not None, "confidence": 1.0,
                "scores": {"iou": s, "iou_50": None if s is None else float(s >= 0.5), "iou_strict": s or 0.0}}
               for s in (1.0, None, 0.25, None)]
    row = summarize(records)["total"]
    # Paper: (1 + 0.25) / 2 scored; mage's reading: (1 + 0 + 0.25 + 0) / 4.
    assert row["iou"] == 62.5 and row["iou_50"] == 50.0 and row["iou_strict"] == 31.25
    assert (row["n_scored"], row["n_left_out"], row["n"]) == (2, 2, 4)
