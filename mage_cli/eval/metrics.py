"""Metrics, one registry: the authors' string scoring, exactly as their code computes it, and ours.

String metrics follow the released evaluation code (anchors.md): actions are found with the pattern
`name(args)`, arguments split on commas and stripped, text lower-cased. Simulator metrics execute the
predicted plan from the task's initial state and compare states, so equivalent plans count.
"""

from __future__ import annotations

import re
from typing import Any, Callable, Mapping, Sequence

from mage_cli.errors import PlanSyntaxError
from mage_cli.plan.text import find_actions, parse_action
from mage_cli.registry import Registry
from mage_cli.sim.symbolic.engine import Simulator

Metric = Callable[..., float]
metrics: Registry[Metric] = Registry("metrics", "metric")
_SPACE = re.compile(r"\s+")


def _fold(args: list[str]) -> list[str]:
    return [_SPACE.sub("", a) for a in args]


@metrics.decorator("exact_match")
def exact_match(prediction: str, reference: str) -> float:
    """The paper's task success: same actions in order, arguments equal ignoring all whitespace."""
    pred, ref = find_actions(prediction), find_actions(reference)
    if len(pred) != len(ref):
        return 0.0
    return float(all(p[0] == r[0] and _fold(p[1]) == _fold(r[1]) for p, r in zip(pred, ref)))


@metrics.decorator("step_match")
def step_match(prediction: str, reference: str) -> float:
    """The paper's task completion: leading actions equal to the reference (no folding) / reference length."""
    pred, ref = find_actions(prediction), find_actions(reference)
    if not ref:
        return 0.0
    count = 0
    for p, r in zip(pred, ref):
        if p != r:
            break
        count += 1
    return count / len(ref)


@metrics.decorator("closed_loop_rule")
def closed_loop_rule(prediction: str, reference: str) -> float:
    """The paper's step-wise success: first predicted action; name and argument count match, and for
    three-argument actions arguments 1 and 3 (the middle state label is not compared)."""
    pred, ref = find_actions(prediction), find_actions(reference)
    if not pred or not ref:
        return 0.0
    (pname, pargs), (rname, rargs) = pred[0], ref[0]
    if pname != rname or len(pargs) != len(rargs):
        return 0.0
    if len(rargs) == 3:
        return float(pargs[0] == rargs[0] and pargs[2] == rargs[2])
    return float(pargs == rargs)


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


@metrics.decorator("sim_success")
def sim_success(sim: Simulator, initial: Mapping[str, Any], goal: Mapping[str, Any], prediction: str) -> float:
    """1 when executing the prediction from the initial state meets every goal condition."""
    end, _, _ = execute(sim, initial, prediction)
    return float(all(end.get(c) == v for c, v in goal.items()))


@metrics.decorator("sim_completion")
def sim_completion(sim: Simulator, initial: Mapping[str, Any], goal: Mapping[str, Any], prediction: str) -> float:
    """Share of goal conditions met where execution ends (at the first invalid action, if any)."""
    end, _, _ = execute(sim, initial, prediction)
    return sum(end.get(c) == v for c, v in goal.items()) / len(goal) if goal else 1.0


def iou(box: list[float] | None, reference: list[float]) -> float:
    """Intersection over union of two [x1, y1, x2, y2] boxes; an unparseable answer (None) scores 0."""
    if box is None or len(box) != 4:
        return 0.0
    x1, y1 = max(box[0], reference[0]), max(box[1], reference[1])
    x2, y2 = min(box[2], reference[2]), min(box[3], reference[3])
    inter = max(0.0, x2 - x1) * max(0.0, y2 - y1)
    area = lambda b: max(0.0, b[2] - b[0]) * max(0.0, b[3] - b[1])  # noqa: E731
    union = area(box) + area(reference) - inter
    return inter / union if union > 0 else 0.0


metrics.register("iou", iou)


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
