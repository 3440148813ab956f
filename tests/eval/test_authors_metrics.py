"""A corpus of re-styled answers scored by the paper metrics, each expectation derived by hand from the rules
of the authors' released evaluation code (Niko-kang/AppliancePlan eval/test.py, test_close_loop.py,
test_bbox.py), not from mage's code. The rules, in short:

Plans (open loop): answer and reference are stripped and lower-cased; actions are `letters(` + anything up
to the first `)` (line breaks allowed, no space before `(`); arguments split on commas, stripped, empty ones
dropped. Task success: same number of actions, same names, arguments equal with all whitespace removed.
Task completion: leading actions equal (names and stripped arguments, whitespace kept) / reference length.
An answer or reference without actions scores 0 on both.

Closed loop: the stripped, lower-cased answer is cut at its first "\\n"; the first action on that line is the
answer. Success when the reference holds exactly one action with the same name and argument count (whitespace
removed); three-argument actions compare arguments 1 and 3 only.

Grounding: formats tried in order: `{"bbox_2d":[..]}` (that spacing), `[(..), (..)]`, every `[..]` of plain
numbers (digits . , space - only; pairs are points, quadruples boxes, the first kind found wins),
`bbox_2d: [..]` (wins over the plain lists). Points or nothing: the query is left out (None). Boxes, answer
and reference alike, are mapped back from the smart-resized frame (224 px stays 224), rounded to whole
pixels, clipped to [0, W-1] x [0, H-1], corners sorted; IoU of the pixel boxes.
"""

from __future__ import annotations

import pytest

from mage_cli.eval.metrics import (closed_loop_rule, closed_loop_rule_strict, exact_match, exact_match_strict,
                                   grounding_iou, iou, metrics, smart_resize, step_match, step_match_strict)
from mage_cli.eval.tracks import parse_box

REF = "open(oven door)\nrotate(timer knob, 5min, clockwise 30°)\npress(start button, 1)"
OPEN = "open(oven door)"
ROT = "rotate(timer knob, 5min, clockwise 30°)"
PRESS = "press(start button, 1)"

# (answer, task success, task completion, derivation)
OPEN_LOOP = [
    (REF, 1.0, 1.0, "canonical: 3 equal actions"),
    (REF.upper(), 1.0, 1.0, "all lower-cased before parsing ('5MIN' -> '5min', '°' unchanged)"),
    ("open( oven door )\nrotate( timer knob ,5min,  clockwise 30° )\npress(start button,1)", 1.0, 1.0,
     "spaces around arguments are stripped, so even the unfolded comparison matches"),
    ("open(oven  door)\n" + ROT + "\n" + PRESS, 1.0, 0.0,
     "'oven  door': equal once whitespace is removed (success) but not as stripped text (first step fails)"),
    (OPEN + "\nrotate(timer knob, 5 min, clockwise 30°)\n" + PRESS, 1.0, 1 / 3,
     "'5 min' folds to '5min' for success; completion stops at step 2"),
    ("open (oven door)\n" + ROT + "\n" + PRESS, 0.0, 0.0,
     "'open (' has a space: not an action; 2 actions found (length differs), first is rotate != open"),
    ("1. " + OPEN + "\n2. " + ROT + "\n3. " + PRESS, 1.0, 1.0, "numbers before the actions are not letters+("),
    ("- " + OPEN + "\n- " + ROT + "\n- " + PRESS, 1.0, 1.0, "bullets are ignored"),
    ("```\n" + REF + "\n```", 1.0, 1.0, "a code fence holds no action"),
    ("```python\n" + REF + "\n```", 1.0, 1.0, "'python' is not followed by '('"),
    ("Sure! Here is the plan:\n" + REF + "\nLet me know if you need more.", 1.0, 1.0, "prose without 'x(' around"),
    ("Plan (3 steps): " + OPEN + " " + ROT + " " + PRESS, 1.0, 1.0, "'Plan (' has a space: prose, not an action"),
    ("Plan(3 steps): " + OPEN + " " + ROT + " " + PRESS, 0.0, 0.0,
     "'Plan(' is an action 'plan': 4 actions (length differs) and the first is plan != open"),
    (OPEN + "\n" + ROT + "\npress(start button, 1,)", 1.0, 1.0, "the empty argument after the comma is dropped"),
    ("open(, oven door)\n" + ROT + "\npress(start button, 1, )", 1.0, 1.0, "empty arguments dropped anywhere"),
    (OPEN + "\nrotate(timer knob,\n    5min,\n    clockwise 30°)\n" + PRESS, 1.0, 1.0,
     "line breaks between arguments: [^)]* spans lines; each argument is stripped"),
    ("open(oven\ndoor)\n" + ROT + "\n" + PRESS, 1.0, 0.0,
     "a line break inside an argument: 'oven\\ndoor' folds to 'ovendoor' (success) but != 'oven door'"),
    (OPEN + "; " + ROT + "; " + PRESS, 1.0, 1.0, "one line, semicolons: actions are found anywhere"),
    (OPEN + ", " + ROT + ", " + PRESS, 1.0, 1.0, "commas between actions are outside the parentheses"),
    (OPEN + " -> " + ROT + " -> " + PRESS, 1.0, 1.0, "arrows are ignored"),
    ('["' + OPEN + '", "' + ROT + '", "' + PRESS + '"]', 1.0, 1.0, "a JSON list of strings: quotes are outside"),
    ("`" + OPEN + "`\n`" + ROT + "`\n`" + PRESS + "`", 1.0, 1.0, "inline code ticks are outside"),
    ("**open**(oven door)\n" + ROT + "\n" + PRESS, 0.0, 0.0,
     "'**(' has no letter before '(': open is lost; 2 actions, first rotate != open"),
    (OPEN + "\n" + ROT, 0.0, 2 / 3, "last action missing: length differs; 2 leading matches of 3"),
    (REF + "\nwait(1min)", 0.0, 1.0, "one extra action: length differs; all 3 reference steps matched"),
    (OPEN + "\nrotate(timer knob, 10min, clockwise 30°)\n" + PRESS, 0.0, 1 / 3, "wrong middle argument at step 2"),
    (OPEN + "\n" + ROT + "\npress(start button, 1 time)", 0.0, 2 / 3, "'1 time' != '1' even folded"),
    (OPEN + "\nrotate(timer knob, 5min, clockwise 30° (a quarter turn))\n" + PRESS, 0.0, 1 / 3,
     "the argument list ends at the first ')': third argument 'clockwise 30° (a quarter turn'; press still found"),
    ("Check the door(s) first.\n" + REF, 0.0, 0.0, "'door(s)' is an action 'door': 4 actions, first door != open"),
    ("First open the oven door (it sticks).\n" + REF, 1.0, 1.0, "'door (' has a space: prose"),
    ("oven_open(oven door)\n" + ROT + "\n" + PRESS, 1.0, 1.0,
     "names are letters only: in 'oven_open(' the action is 'open', which is right"),
    ("open(\toven door\t)\r\n" + ROT + "\r\n" + PRESS, 1.0, 1.0, "tabs and CR are whitespace: stripped"),
    ("", 0.0, 0.0, "empty answer"),
    ("   \n\t ", 0.0, 0.0, "whitespace only: empty once stripped"),
    ("I would open the oven door, set the timer and press start.", 0.0, 0.0, "no action at all"),
]


@pytest.mark.parametrize("answer, success, completion, why", OPEN_LOOP, ids=[c[3][:40] for c in OPEN_LOOP])
def test_open_loop_corpus(answer: str, success: float, completion: float, why: str) -> None:
    assert exact_match(answer, REF) == success, why
    assert step_match(answer, REF) == pytest.approx(completion), why


RREF = ROT  # a three-argument reference: the middle (state label) is not compared
PREF = PRESS

# (answer, reference, step success, derivation)
CLOSED_LOOP = [
    (ROT, RREF, 1.0, "canonical"),
    ("rotate(timer knob, 10min, clockwise 30°)", RREF, 1.0, "three arguments: the middle one is not compared"),
    ("rotate(timer knob, 5min, clockwise 60°)", RREF, 0.0, "third argument differs"),
    ("rotate(timerknob, 5min, clockwise30°)", RREF, 1.0, "whitespace inside arguments is removed on both sides"),
    ("rotate(timer  knob, 5min, clockwise 30°)", RREF, 1.0, "double space folded"),
    (ROT + "\n" + OPEN, RREF, 1.0, "only the first line counts"),
    ("The next action is:\n" + ROT, RREF, 0.0, "first line holds no action: 0 although line 2 is right"),
    ("Next: " + ROT + ".", RREF, 1.0, "prose on the same line: the first action on line one is taken"),
    ("```\n" + ROT + "\n```", RREF, 0.0, "a code fence is line one: no action"),
    ("\n\n   " + ROT + "\n", RREF, 1.0, "the whole answer is stripped before the cut"),
    ("rotate(timer knob,\n5min, clockwise 30°)", RREF, 0.0, "line one 'rotate(timer knob,' has no ')': no action"),
    ("rotate (timer knob, 5min, clockwise 30°)", RREF, 0.0, "space before '(': not an action"),
    ("press(start button, 1,)", PREF, 1.0, "trailing comma: empty argument dropped, 2 arguments"),
    ("press( Start Button , 1 )", PREF, 1.0, "stripped and lower-cased"),
    ("press(start button, 2)", PREF, 0.0, "two arguments: all compared"),
    (OPEN + "; " + ROT, RREF, 0.0, "two actions on line one: the first (open) is the answer"),
    (ROT + "; " + OPEN, RREF, 1.0, "two actions on line one: the first (rotate) is right"),
    ("1. " + ROT, RREF, 1.0, "a list number before the action"),
    ("", RREF, 0.0, "empty answer"),
    ("rotate(timer knob, clockwise 30°)", RREF, 0.0, "two arguments against three"),
    ("rotate(timer knob, 5min, clockwise 30°, now)", RREF, 0.0, "four arguments against three"),
    ("ROTATE(TIMER KNOB, 12MIN, CLOCKWISE 30°)", RREF, 1.0, "lower-cased; middle argument free"),
    (OPEN, OPEN + "\nclose(oven door)", 0.0, "a two-action reference never equals the one-action answer"),
    (ROT + "\r\n" + OPEN, RREF, 1.0, "CRLF: the cut leaves a CR, which the strip removes"),
    ("wait(5min)", "wait(5 min)", 1.0, "one argument: equal once whitespace is removed"),
]


@pytest.mark.parametrize("answer, reference, success, why", CLOSED_LOOP, ids=[c[3][:40] for c in CLOSED_LOOP])
def test_closed_loop_corpus(answer: str, reference: str, success: float, why: str) -> None:
    assert closed_loop_rule(answer, reference) == success, why


TRUTH = [48, 65, 177, 188]  # area 129 x 123 = 15867 px
# (answer, reference box, image size (W, H), IoU or None when left out, derivation)
GROUNDING = [
    ("[48, 65, 177, 188]", TRUTH, (224, 224), 1.0, "canonical"),
    ('{"bbox_2d": [48, 65, 177, 188]}', TRUTH, (224, 224), 1.0, "their JSON form"),
    ('{"bbox_2d":[48,65,177,188], "label": "door"}', TRUTH, (224, 224), 1.0,
     "JSON with a label: not their exact JSON form, but the plain list inside is read"),
    ('```json\n[{"bbox_2d": [48, 65, 177, 188], "label": "door"}]\n```', TRUTH, (224, 224), 1.0,
     "Qwen-style JSON in a fence: the inner plain list"),
    ("[177, 188, 48, 65]", TRUTH, (224, 224), 1.0, "reversed corners are swapped"),
    ("[47.6, 65.4, 176.5, 188.2]", TRUTH, (224, 224), 15744 / 15867,
     "rounded to [48, 65, 176, 188] (176.5 rounds half to even): 128 x 123 = 15744 inside the truth"),
    ("[-20, 65, 300, 188]", TRUTH, (224, 224), 15867 / 27429,
     "clipped to [0, 65, 223, 188]: 223 x 123 = 27429 contains the truth: 0.578 (>= 0.5)"),
    ("[100, 100, 250, 250]", [100, 100, 224, 224], (224, 224), 1.0,
     "answer and reference both clipped to 223: [100, 100, 223, 223] twice"),
    ("[48, 65, 177, 188, 0.9]", TRUTH, (224, 224), None, "a fifth number: no pair, no quadruple: left out"),
    ("[48, 65, 177, 188,]", TRUTH, (224, 224), None, "trailing comma: an empty number fails float(): left out"),
    ("[(100, 120)]", TRUTH, (224, 224), None, "a point: kind mismatch with the box reference: left out"),
    ("[100, 120]", TRUTH, (224, 224), None, "a plain pair is a point: left out"),
    ("[(48, 65), (177, 188)]", TRUTH, (224, 224), None, "two points, not a box: left out"),
    ("[(48, 65, 177, 188)]", TRUTH, (224, 224), 1.0, "a list of one quadruple tuple is a box"),
    ("(48, 65, 177, 188)", TRUTH, (224, 224), None, "parentheses without brackets: nothing read: left out"),
    ("48, 65, 177, 188", TRUTH, (224, 224), None, "bare numbers: nothing read: left out"),
    ("The door is at x1=48, y1=65, x2=177, y2=188.", TRUTH, (224, 224), None, "prose numbers: left out"),
    ("", TRUTH, (224, 224), None, "empty answer: left out"),
    ("bbox_2d: [48, 65, 177, 188]", TRUTH, (224, 224), 1.0, "the labelled form"),
    ("[100, 120] then [48, 65, 177, 188]", TRUTH, (224, 224), None,
     "the first plain list is a pair, so the kind is points: left out"),
    ("[100, 120] bbox_2d: [48, 65, 177, 188]", TRUTH, (224, 224), 1.0, "the labelled box wins over the pair"),
    ("[48, 65, 177, 188] or maybe [0, 0, 10, 10]", TRUTH, (224, 224), 1.0, "two boxes: the first is scored"),
    ("[48 65 177 188]", TRUTH, (224, 224), None, "no commas: one unreadable number: left out"),
    ("[48, 65, 48, 188]", TRUTH, (224, 224), 0.0, "a degenerate box is scored (IoU 0), not left out"),
    ("[0, 0, 10, 10]", TRUTH, (224, 224), 0.0, "no overlap"),
    ("[48, 65, 112, 188]", TRUTH, (224, 224), 7872 / 15867, "64 x 123 = 7872 inside: 0.496, under 0.5"),
    ('{"bbox_2d": [nan, 65, 177, 188]}', TRUTH, (224, 224), None,
     "their JSON form takes 'nan'; rounding it raises, their handler drops the sample: left out"),
    ("[0, 0, 644, 476]", [0, 0, 640, 480], (640, 480), 636 / 639,
     "640x480 resizes to 644x476; answer maps to [0, 0, 640, 480] -> clipped [0, 0, 639, 479]; the reference "
     "maps to [0, 0, 636, 484] -> [0, 0, 636, 479]: 636/639"),
    ("[5, 5, 15, 15]", [5, 5, 15, 15], (20, 20), None, "an image under 28 px: their resize raises: left out"),
    ("[48.0, 65.0, 177.0, 188.0]", TRUTH, (224, 224), 1.0, "decimals round to the same pixels"),
]


@pytest.mark.parametrize("answer, truth, size, expected, why", GROUNDING, ids=[c[4][:40] for c in GROUNDING])
def test_grounding_corpus(answer: str, truth: list[float], size: tuple[int, int], expected: float | None,
                          why: str) -> None:
    got = grounding_iou(answer, truth, size)
    if expected is None:
        assert got is None, why
    else:
        assert got == pytest.approx(expected), why


def test_smart_resize_hand_worked() -> None:
    # 224 = 8 x 28 stays; 480 / 28 = 17.1 -> 476, 640 / 28 = 22.9 -> 644; 3000 x 4000 is over 1,003,520 px:
    # beta = sqrt(12e6 / 1003520) = 3.458, floor(3000 / 3.458 / 28) = 30 -> 840, floor(4000 / 3.458 / 28) = 41 -> 1148.
    assert smart_resize(224, 224) == (224, 224)
    assert smart_resize(480, 640) == (476, 644)
    assert smart_resize(3000, 4000) == (840, 1148)
    with pytest.raises(ValueError):
        smart_resize(20, 300)


def test_the_corpus_separates_the_authors_rules_from_mages_reading() -> None:
    """The corpus has teeth: mage's own reading (`*_strict`), which an earlier release reported as the paper
    metric, disagrees with the hand-derived expectations on many cases."""
    open_loop = sum(exact_match_strict(a, REF) != s or step_match_strict(a, REF) != pytest.approx(c)
                    for a, s, c, _ in OPEN_LOOP)
    closed = sum(closed_loop_rule_strict(a, r) != s for a, r, s, _ in CLOSED_LOOP)
    grounding = sum(e is None or iou(parse_box(a), t) != pytest.approx(e)
                    for a, t, size, e, _ in GROUNDING if size == (224, 224))
    assert open_loop >= 5 and closed >= 5 and grounding >= 8
    # Examples named in the issue: `close (door)` and `Plan (...)`, trailing commas, prose first lines.
    assert exact_match_strict("open (oven door)\n" + ROT + "\n" + PRESS, REF) == 1.0
    assert closed_loop_rule_strict("press(start button, 1,)", PREF) == 0.0
    assert closed_loop_rule_strict("The next action is:\n" + ROT, RREF) == 1.0
    assert iou(parse_box("[48, 65, 177, 188, 0.9]"), TRUTH) == 1.0  # mage reads a confidence; the authors leave it out


def test_paper_metrics_are_registered_under_the_record_names_and_strict_ones_beside_them() -> None:
    assert metrics.get("exact_match") is exact_match and metrics.get("step_match") is step_match
    assert metrics.get("closed_loop_rule") is closed_loop_rule and metrics.get("iou") is grounding_iou
    for name in ("exact_match_strict", "step_match_strict", "closed_loop_rule_strict", "iou_strict"):
        assert name in metrics
