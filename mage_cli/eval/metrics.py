"""Metrics, one registry: the paper's string metrics exactly as the authors' released code computes them,
mage's own stricter readings of the same answers (`*_strict`), and simulator metrics.

The paper metrics (`exact_match`, `step_match`, `closed_loop_rule`, `iou`) reproduce, per answer, the rules of
the authors' evaluation scripts (Niko-kang/AppliancePlan: `eval/test.py`, `eval/test_close_loop.py`,
`eval/test_bbox.py`); each function's docstring lists the rules it follows. The `*_strict` metrics are
mage's earlier reading (lenient action pattern, no box means IoU 0): kept, named, for comparison. Simulator
metrics execute the predicted plan from the task's initial state and compare states, so equivalent plans
count.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

from mage_cli.errors import PlanSyntaxError
from mage_cli.plan.goal import GOAL_KEY, Goal
from mage_cli.plan.quoting import scan_arguments
from mage_cli.plan.text import find_actions, format_call, parse_action
from mage_cli.registry import Registry
from mage_cli.sim.symbolic.engine import Simulator, Trajectory

Metric = Callable[..., Any]
metrics: Registry[Metric] = Registry("metrics", "metric")
Actions = list[tuple[str, list[str]]]
_SPACE = re.compile(r"\s+")

# ---------------------------------------------------------------------------------------------------------
# The authors' plan-text rules (eval/test.py, eval/test_close_loop.py)
# ---------------------------------------------------------------------------------------------------------

# Their action pattern: ASCII letters, then `(` at once (so `close (door)` and the prose `Plan (...)` are not
# actions), then anything up to the first `)`, line breaks included. Digits or `_` end a name: in
# `set_state(x)` they read the action `state`.
_AUTHORS_ACTION = re.compile(r"([A-Za-z]+)\(([^)]*)\)")
_AUTHORS_START = re.compile(r"([A-Za-z]+)\(")


def authors_actions(text: str) -> Actions:
    """`(name, args)` of every action in `text` as the authors' parser reads it: text lower-cased first (their
    inference lower-cases the answer and the reference before any parsing), arguments split on commas and
    stripped, empty arguments dropped (`press(x, 1,)` has two arguments).

    One addition for labels their appliances never had: a quoted argument (`set(program, "cottons, 40 °c")`,
    mage's plan text for a label with a comma or a parenthesis) is one argument, unescaped, and its `)` does
    not end the action. Text without a well-formed quoted argument reads exactly as theirs."""
    lowered = text.lower()
    found: Actions = []
    if '"' not in lowered:
        for name, body in _AUTHORS_ACTION.findall(lowered):
            found.append((name, [a.strip() for a in body.split(",") if a.strip()]))
        return found
    pos = 0
    while (match := _AUTHORS_START.search(lowered, pos)) is not None:
        got = scan_arguments(lowered, match.end(), inner_parens=True, line_breaks=True)
        if got is None:  # no `)` after this start: their pattern finds no action here or later
            return found
        found.append((match.group(1), [a for a in got[0] if a.strip()]))
        pos = got[1]
    return found


def _folded(args: list[str]) -> list[str]:
    """Arguments with all whitespace removed, as their exact-match comparison sees them."""
    return [_SPACE.sub("", a) for a in args]


def _both(prediction: str, reference: str) -> tuple[Actions, Actions]:
    """Parsed prediction and reference; either list empty when the authors score the record 0 outright
    (an empty answer or reference, or one without any action)."""
    pred_text, ref_text = prediction.strip().lower(), reference.strip().lower()
    if not pred_text or not ref_text:
        return [], []
    return authors_actions(pred_text), authors_actions(ref_text)


@metrics.decorator("exact_match")
def exact_match(prediction: str, reference: str) -> float:
    """The paper's task success, as `eval/test.py` scores it: 1 when the answer holds as many actions as the
    reference and each has the same name and the same arguments in order, all whitespace inside arguments
    ignored; 0 for an answer or reference without actions."""
    pred, ref = _both(prediction, reference)
    if not pred or not ref or len(pred) != len(ref):
        return 0.0
    return float(all(pn == rn and _folded(pa) == _folded(ra) for (pn, pa), (rn, ra) in zip(pred, ref)))


@metrics.decorator("step_match")
def step_match(prediction: str, reference: str) -> float:
    """The paper's task completion, as `eval/test.py` scores it: the leading actions equal to the reference's
    (name and stripped arguments; unlike exact match, whitespace inside arguments is NOT folded, so
    `press(start  button, 1)` passes exact match and fails here) before the first mismatch, divided by the
    reference's length."""
    pred, ref = _both(prediction, reference)
    return _leading_share(pred, ref) if pred else 0.0


def _leading_share(pred: list, ref: list) -> float:
    """The number of leading actions of `pred` equal to `ref`'s, before the first mismatch, over len(ref)."""
    if not ref:
        return 0.0
    count = 0
    for p, r in zip(pred, ref):
        if p != r:
            break
        count += 1
    return count / len(ref)


def _same_step(pred: tuple[str, list[str]], ref: tuple[str, list[str]]) -> bool:
    """The closed-loop comparison of one action: same name, same number of arguments after folding
    whitespace; three-argument actions compare the first and last only (the middle state label is free)."""
    (pname, pargs), (rname, rargs) = pred, ref
    pargs, rargs = _folded(pargs), _folded(rargs)
    if pname != rname or len(pargs) != len(rargs):
        return False
    if len(rargs) == 3:
        return pargs[0] == rargs[0] and pargs[2] == rargs[2]
    return pargs == rargs


@metrics.decorator("closed_loop_rule")
def closed_loop_rule(prediction: str, reference: str) -> float:
    """The paper's step-wise success, as `eval/test_close_loop.py` scores it. Only the first line of the
    stripped answer counts (a code fence or a lead-in sentence on line one scores 0, and an argument list
    broken over lines is cut); its first action, rewritten as `name(a, b)`, is the answer. Success when the
    reference holds exactly one action and the two match under `_same_step` (their exact-match score; with a
    one-action reference their step score is the same number)."""
    text = prediction.strip().lower()
    first_line = text.split("\n")[0].strip()  # they split on "\n" only, after stripping the whole answer
    found = authors_actions(first_line)
    if found:  # they store the first action re-written, then parse that text again when scoring
        name, args = found[0]
        # a quoted label stays quoted in the re-written action (else its commas would split it)
        first_line = format_call(name, args) if '"' in first_line else f"{name}({', '.join(args)})"
    pred, ref = _both(first_line, reference)
    if not pred or not ref or len(pred) != len(ref):
        return 0.0
    return float(all(_same_step(p, r) for p, r in zip(pred, ref)))


# ---------------------------------------------------------------------------------------------------------
# The authors' grounding rules (eval/test_bbox.py)
# ---------------------------------------------------------------------------------------------------------

_JSON_BOX = re.compile(r'\{"bbox_2d":\s*\[([^\]]+)\]\}')          # only this exact spacing of the JSON object
_TUPLE_LIST = re.compile(r"\[((?:\([^)]+\))(?:,\s*\([^)]+\))*)\]")  # [(x1, y1, x2, y2)] or [(x, y), (x, y)]
_TUPLE = re.compile(r"\(([^)]+)\)")
_PLAIN_LIST = re.compile(r"\[([\d.,\s-]+)\]")                       # digits, dots, commas, spaces, minus only
_LABELLED = re.compile(r"bbox_2d\s*[:=]\s*\[([^\]]+)\]")


def _numbers(text: str) -> list[float]:
    """Comma-separated numbers as Python's float reads them; ValueError when one is not a number."""
    return [float(x.strip()) for x in text.split(",")]


def _readable(text: str) -> list[float]:
    """The comma-separated numbers of `text`, or [] where one is not a number (the authors skip those)."""
    try:
        return _numbers(text)
    except ValueError:
        return []


def authors_coordinates(text: str) -> tuple[list[list[float]] | None, str | None]:
    """(coordinates, "bbox" | "points") in a grounding answer, read in the authors' order of formats, or
    (None, None). 1: `{"bbox_2d": [..]}` with four numbers; 2: a bracketed list of tuples, pairs as points and
    quadruples as boxes (other lengths skipped); 3: every `[..]` of plain numbers, pairs and quadruples kept
    (a fifth number, a trailing comma or words inside the brackets make one unreadable); 4: `bbox_2d: [..]`
    with four numbers wins over what 3 found. The kind is the kind of the first coordinates found."""
    match = _JSON_BOX.search(text)
    if match and len(_readable(match.group(1))) == 4:
        return [_readable(match.group(1))], "bbox"
    found: list[list[float]] = []
    kind: str | None = None

    def keep(inner: str) -> None:
        nonlocal kind
        coords = _readable(inner)
        if len(coords) in (2, 4):
            found.append(coords)
            kind = kind or ("points" if len(coords) == 2 else "bbox")

    match = _TUPLE_LIST.search(text)
    if match:
        for inner in _TUPLE.findall(match.group(1)):
            keep(inner)
        if found:
            return found, kind
    for inner in _PLAIN_LIST.findall(text):
        keep(inner)
    match = _LABELLED.search(text)
    if match and len(_readable(match.group(1))) == 4:
        return [_readable(match.group(1))], "bbox"
    return (found, kind) if found else (None, None)


def smart_resize(height: int, width: int, factor: int = 28, min_pixels: int = 56 * 56,
                 max_pixels: int = 14 * 14 * 4 * 1280) -> tuple[int, int]:
    """(height, width) of the frame the authors assume the model's coordinates are in: each side rounded to
    a multiple of `factor` (Python's round, halves to even) and the area brought into [min_pixels,
    max_pixels]. ValueError for a side under `factor` or an aspect ratio over 200, as in their code."""
    if height < factor or width < factor:
        raise ValueError(f"height {height} or width {width} is under {factor} px")
    if max(height, width) / min(height, width) > 200:
        raise ValueError("aspect ratio over 200")
    h_bar, w_bar = round(height / factor) * factor, round(width / factor) * factor
    if h_bar * w_bar > max_pixels:
        beta = math.sqrt(height * width / max_pixels)
        h_bar, w_bar = math.floor(height / beta / factor) * factor, math.floor(width / beta / factor) * factor
    elif h_bar * w_bar < min_pixels:
        beta = math.sqrt(min_pixels / (height * width))
        h_bar, w_bar = math.ceil(height * beta / factor) * factor, math.ceil(width * beta / factor) * factor
    return h_bar, w_bar


def to_original(box: Sequence[float], size: tuple[int, int]) -> list[int]:
    """A box mapped back as the authors map both answer and reference: from the resized frame to the image
    of `size` = (width, height), rounded to whole pixels, clipped to [0, W-1] x [0, H-1], reversed corners
    swapped. Degenerate boxes stay (they score IoU 0, they are not left out)."""
    width, height = size
    new_h, new_w = smart_resize(height, width)
    scale_w, scale_h = new_w / width, new_h / height
    x1, y1 = round(box[0] / scale_w), round(box[1] / scale_h)
    x2, y2 = round(box[2] / scale_w), round(box[3] / scale_h)
    x1, x2 = (max(0, min(v, width - 1)) for v in (x1, x2))
    y1, y2 = (max(0, min(v, height - 1)) for v in (y1, y2))
    return [min(x1, x2), min(y1, y2), max(x1, x2), max(y1, y2)]


def pixel_iou(a: Sequence[float], b: Sequence[float]) -> float:
    """IoU of two [x1, y1, x2, y2] pixel boxes, 0 when they do not overlap (the authors' formula)."""
    x1, y1, x2, y2 = max(a[0], b[0]), max(a[1], b[1]), min(a[2], b[2]), min(a[3], b[3])
    if x2 <= x1 or y2 <= y1:
        return 0.0
    inter = (x2 - x1) * (y2 - y1)
    union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter
    return inter / union if union > 0 else 0.0


@dataclass(frozen=True)
class AuthorsBox:
    """A grounding answer as the authors read it: the box in image pixels, or why it is left out."""

    box: list[int] | None
    left_out: str | None


def authors_box(answer: str, size: tuple[int, int] = (224, 224)) -> AuthorsBox:
    """The answer's box in pixels of the `size` = (width, height) image, or the reason the authors' code
    leaves the query out of both averages (no coordinates, points instead of a box, an image their resize
    refuses, a number their rounding cannot take)."""
    coords, kind = authors_coordinates(answer.strip())
    if coords is None:
        return AuthorsBox(None, "no box the authors' parser reads")
    if kind != "bbox":  # the reference is a box: a kind mismatch drops the query
        return AuthorsBox(None, "points, not a box")
    try:
        return AuthorsBox(to_original(coords[0], size), None)
    except (ValueError, OverflowError) as err:  # their per-sample exception handler drops the sample
        return AuthorsBox(None, f"cannot map the box back ({err})")


@metrics.decorator("iou")
def grounding_iou(answer: str, reference: Sequence[float], size: tuple[int, int] = (224, 224)) -> float | None:
    """The paper's grounding IoU, as `eval/test_bbox.py` scores it: answer and reference boxes both mapped
    back to the image (`to_original`), IoU of the pixel boxes; None when the authors leave the query out of
    the averages (`authors_box`). The paper's "mAP@0.5" is the share of scored queries with IoU >= 0.5."""
    answer_box = authors_box(answer, size).box
    if answer_box is None:
        return None
    try:
        truth = to_original(reference, size)
    except (ValueError, OverflowError):
        return None
    return pixel_iou(answer_box, truth)


# ---------------------------------------------------------------------------------------------------------
# mage's own readings (`*_strict`): kept for comparison with earlier figures
# ---------------------------------------------------------------------------------------------------------

@metrics.decorator("exact_match_strict")
def exact_match_strict(prediction: str, reference: str) -> float:
    """mage's task success: actions found by `find_actions` (a space before `(` allowed, `_` in names, no line
    break and no `(` inside arguments, empty arguments kept); same actions in order, whitespace folded."""
    pred, ref = find_actions(prediction), find_actions(reference)
    if len(pred) != len(ref):
        return 0.0
    return float(all(p[0] == r[0] and _folded(p[1]) == _folded(r[1]) for p, r in zip(pred, ref)))


@metrics.decorator("step_match_strict")
def step_match_strict(prediction: str, reference: str) -> float:
    """mage's task completion: leading actions (by `find_actions`) equal to the reference / reference length."""
    return _leading_share(find_actions(prediction), find_actions(reference))


@metrics.decorator("closed_loop_rule_strict")
def closed_loop_rule_strict(prediction: str, reference: str) -> float:
    """mage's step success: the first action anywhere in the answer (by `find_actions`); name and argument
    count match, and for three-argument actions arguments 1 and 3, without whitespace folding."""
    pred, ref = find_actions(prediction), find_actions(reference)
    if not pred or not ref:
        return 0.0
    (pname, pargs), (rname, rargs) = pred[0], ref[0]
    if pname != rname or len(pargs) != len(rargs):
        return 0.0
    if len(rargs) == 3:
        return float(pargs[0] == rargs[0] and pargs[2] == rargs[2])
    return float(pargs == rargs)


@metrics.decorator("iou_strict")
def iou(box: list[float] | None, reference: list[float]) -> float:
    """mage's grounding IoU of two [x1, y1, x2, y2] boxes as given (no rounding or clipping); an answer
    without a box (None) scores 0 and stays in the averages."""
    if box is None or len(box) != 4:
        return 0.0
    x1, y1 = max(box[0], reference[0]), max(box[1], reference[1])
    x2, y2 = min(box[2], reference[2]), min(box[3], reference[3])
    inter = max(0.0, x2 - x1) * max(0.0, y2 - y1)
    area = lambda b: max(0.0, b[2] - b[0]) * max(0.0, b[3] - b[1])  # noqa: E731
    union = area(box) + area(reference) - inter
    return inter / union if union > 0 else 0.0


# ---------------------------------------------------------------------------------------------------------
# Simulator metrics and the ranked AP
# ---------------------------------------------------------------------------------------------------------

def execute(sim: Simulator, initial: Mapping[str, Any], text: str) -> tuple[dict[str, Any], int, str | None]:
    """Run predicted plan text from `initial`: (end state, actions applied, failure reason or None).
    Execution stops at the first line that does not parse or is refused."""
    state = sim.from_dict(initial)
    lines = [line for line in text.splitlines() if line.strip()]
    for done, line in enumerate(lines):
        try:
            action = parse_action(line)
        except PlanSyntaxError as err:
            return sim.to_dict(state), done, f"line {done + 1}: {err.message}"
        result = sim.apply(state, action)
        if not result.ok:
            return sim.to_dict(state), done, f"line {done + 1}: {result.refusal.kind}: {result.refusal.message}"
        state = result.state
    return sim.to_dict(state), len(lines), None


def executed(sim: Simulator, initial: Mapping[str, Any], text: str) -> Trajectory:
    """The trajectory `execute` walks: the prediction's lines from `initial` up to the first line that
    does not parse or is refused."""
    actions = []
    for line in (line for line in text.splitlines() if line.strip()):
        try:
            actions.append(parse_action(line))
        except PlanSyntaxError:
            break
    return sim.trajectory(sim.from_dict(initial), actions)


@metrics.decorator("sim_success")
def sim_success(sim: Simulator, initial: Mapping[str, Any], goal: Mapping[str, Any], prediction: str) -> float:
    """1 when executing the prediction from the initial state meets every goal condition (an extended
    goal, `{"$goal": 2, ...}`: met by the states the execution visits, ordering constraints included)."""
    if GOAL_KEY in goal:
        return float(Goal.from_json(goal).met_by(sim, executed(sim, initial, prediction)))
    end, _, _ = execute(sim, initial, prediction)
    return float(all(end.get(c) == v for c, v in goal.items()))


@metrics.decorator("sim_completion")
def sim_completion(sim: Simulator, initial: Mapping[str, Any], goal: Mapping[str, Any], prediction: str) -> float:
    """Share of goal conditions met where execution ends (at the first invalid action, if any); for an
    extended goal, the best alternative's share of end conditions and ordering constraints met."""
    if GOAL_KEY in goal:
        return Goal.from_json(goal).progress(sim, executed(sim, initial, prediction))
    end, _, _ = execute(sim, initial, prediction)
    return sum(end.get(c) == v for c, v in goal.items()) / len(goal) if goal else 1.0


@metrics.decorator("average_precision")
def average_precision(predictions: Sequence[tuple[float | None, float]], threshold: float = 0.5) -> float:
    """Ranked average precision at an IoU threshold (VOC/COCO style, all-point interpolation), in [0, 1].

    `predictions` has one (confidence, IoU) pair per query, in query order; confidence None means the
    answer held no box: it ranks nowhere but its ground truth still counts as missed (recall is over all
    queries). Boxes rank by confidence, highest first; equal confidences keep query order (a stable sort),
    so with no confidences at all the ranking is the query order. A box is a true positive when its
    IoU >= `threshold` (each query has one ground-truth box and at most one answer). AP is the area under
    the precision-recall curve with precision made monotone: the sum over true positives of the recall
    step (1 / number of queries) times the best precision at that rank or any later rank.
    """
    total = len(predictions)
    ranked = sorted((i for i, (conf, _) in enumerate(predictions) if conf is not None),
                    key=lambda i: -float(predictions[i][0]))  # type: ignore[arg-type]
    hits, precision, recall = 0, [], []
    for rank, i in enumerate(ranked, start=1):
        hits += predictions[i][1] >= threshold
        precision.append(hits / rank)
        recall.append(hits / total)
    ap, best = 0.0, 0.0
    for k in range(len(ranked) - 1, -1, -1):  # from the lowest rank up: best precision at rank >= k
        best = max(best, precision[k])
        before = recall[k - 1] if k else 0.0
        ap += (recall[k] - before) * best
    return ap
