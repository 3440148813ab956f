"""Per track, on re-styled oracle answers: how many records mage's old scorer and the new one score as the
authors' released evaluation code would.

    python scripts/authors_agreement.py --bench /tmp/metrics-bench          # 100 answers per track
    python scripts/authors_agreement.py --bench /tmp/metrics-bench --count 300 --seed 1
    python scripts/authors_agreement.py                                       # builds mage-bench first

The answers are mage-bench's reference answers (the plan, the corrective action, the true box), each
re-written in one of the styles API models use (extra spaces, prose, numbered lists, code fences, trailing
commas, `close (door)`, line breaks inside arguments, JSON boxes, points, reversed corners, boxes past the
image, a fifth number, ...), chosen deterministically from the record id and `--seed`. They go through the
real tracks (`run_track`), so the new figures are the records' own scores; the old scorer is mage's earlier
reading, kept as the `*_strict` scores. The authors' rules are scored by `Authors` below: a second, separate
implementation written from the rules of their `eval/test.py`, `test_close_loop.py` and `test_bbox.py`
(plan actions found by scanning characters, not by a regular expression; the box formats
written afresh), so that the comparison does not grade mage's
code with itself. A grounding record agrees when both leave it out of the averages or both give the same
IoU. The sequential track is scored in the simulator; the authors released no string scorer for it.
Prints the table; nothing is asserted.
"""

from __future__ import annotations

import argparse
import json
import math
import random
import re
import string
import sys
import tempfile
from pathlib import Path
from typing import Any, Callable, Iterator, Sequence

from mage_cli.eval.bench import Bench, build_bench, load_bench
from mage_cli.eval.tracks import run_track, select, summarize

LETTERS = set(string.ascii_letters)


class Authors:
    """The authors' scoring rules, written again from their scripts, independently of mage_cli.eval.metrics."""

    @staticmethod
    def actions(text: str) -> list[tuple[str, list[str]]]:
        """Every ASCII-letters name directly followed by `(`, its text up to the next `)`, split on commas,
        stripped, empty pieces dropped; scanned left to right (what their `re.findall` finds)."""
        out, pos = [], 0
        while True:
            opening = text.find("(", pos)
            if opening < 0:
                return out
            start = opening
            while start > pos and text[start - 1] in LETTERS:
                start -= 1
            if start == opening:  # no letter right before this `(`
                pos = opening + 1
                continue
            closing = text.find(")", opening + 1)
            if closing < 0:  # no `)` anywhere later: nothing more can match
                return out
            args = [piece.strip() for piece in text[opening + 1:closing].split(",")]
            out.append((text[start:opening], [a for a in args if a]))
            pos = closing + 1

    @staticmethod
    def squeeze(args: list[str]) -> list[str]:
        return ["".join(a.split()) for a in args]

    @classmethod
    def plan(cls, answer: str, reference: str) -> tuple[float, float]:
        """(exact match, step match) of eval/test.py."""
        answer, reference = answer.strip().lower(), reference.strip().lower()
        pred, ref = cls.actions(answer), cls.actions(reference)
        if not answer or not reference or not pred or not ref:
            return 0.0, 0.0
        exact = len(pred) == len(ref) and all(
            p[0] == r[0] and cls.squeeze(p[1]) == cls.squeeze(r[1]) for p, r in zip(pred, ref))
        steps = 0
        while steps < min(len(pred), len(ref)) and pred[steps] == ref[steps]:
            steps += 1
        return float(exact), steps / len(ref)

    @classmethod
    def step(cls, answer: str, reference: str) -> float:
        """Step success of eval/test_close_loop.py (their exact-match accuracy)."""
        line = answer.strip().lower().split("\n")[0].strip()
        found = cls.actions(line)
        if found:
            line = f"{found[0][0]}({', '.join(found[0][1])})"
        reference = reference.strip().lower()
        pred, ref = cls.actions(line), cls.actions(reference)
        if not line or not reference or not pred or not ref or len(pred) != len(ref):
            return 0.0
        for (pn, pa), (rn, ra) in zip(pred, ref):
            pa, ra = cls.squeeze(pa), cls.squeeze(ra)
            if pn != rn or len(pa) != len(ra):
                return 0.0
            if len(ra) == 3 and (pa[0], pa[2]) != (ra[0], ra[2]):
                return 0.0
            if len(ra) != 3 and pa != ra:
                return 0.0
        return 1.0

    @staticmethod
    def _floats(body: str) -> list[float] | None:
        try:
            return [float(x.strip()) for x in body.split(",")]
        except ValueError:
            return None

    @classmethod
    def coordinates(cls, text: str) -> tuple[list[list[float]], str | None]:
        """Their four formats, in their order (see eval/test_bbox.py parse_coordinates_from_text)."""
        head = re.search(r'\{"bbox_2d":\s*\[([^\]]+)\]\}', text)
        if head and (nums := cls._floats(head.group(1))) is not None and len(nums) == 4:
            return [nums], "bbox"
        found: list[list[float]] = []
        kind = None
        tuples = re.search(r"\[(\([^)]+\)(?:,\s*\([^)]+\))*)\]", text)
        if tuples:
            for body in re.findall(r"\(([^)]+)\)", tuples.group(1)):
                nums = cls._floats(body)
                if nums is not None and len(nums) in (2, 4):
                    found.append(nums)
                    kind = kind or {2: "points", 4: "bbox"}[len(nums)]
            if found:
                return found, kind
        for body in re.findall(r"\[([0-9.,\s-]+)\]", text):
            nums = cls._floats(body)
            if nums is not None and len(nums) in (2, 4):
                found.append(nums)
                kind = kind or {2: "points", 4: "bbox"}[len(nums)]
        tail = re.search(r"bbox_2d\s*[:=]\s*\[([^\]]+)\]", text)
        if tail and (nums := cls._floats(tail.group(1))) is not None and len(nums) == 4:
            return [nums], "bbox"
        return found, kind

    @staticmethod
    def resized(h: int, w: int) -> tuple[int, int]:
        """Their smart_resize with its defaults (factor 28, 3136 to 1,003,520 pixels)."""
        if min(h, w) < 28 or max(h, w) / min(h, w) > 200:
            raise ValueError("image refused")
        nh, nw = round(h / 28) * 28, round(w / 28) * 28
        if nh * nw > 1003520:
            b = math.sqrt(h * w / 1003520)
            nh, nw = math.floor(h / b / 28) * 28, math.floor(w / b / 28) * 28
        elif nh * nw < 3136:
            b = math.sqrt(3136 / (h * w))
            nh, nw = math.ceil(h * b / 28) * 28, math.ceil(w * b / 28) * 28
        return nh, nw

    @classmethod
    def back(cls, box: Sequence[float], w: int, h: int) -> list[int]:
        nh, nw = cls.resized(h, w)
        xs = sorted(min(max(round(v / (nw / w)), 0), w - 1) for v in (box[0], box[2]))
        ys = sorted(min(max(round(v / (nh / h)), 0), h - 1) for v in (box[1], box[3]))
        return [xs[0], ys[0], xs[1], ys[1]]

    @classmethod
    def box(cls, answer: str, truth: Sequence[float], size: Sequence[int]) -> float | None:
        """IoU of eval/test_bbox.py, or None where it leaves the query out of its averages."""
        coords, kind = cls.coordinates(answer.strip())
        if not coords or kind != "bbox":
            return None
        w, h = size
        try:
            a, b = cls.back(coords[0], w, h), cls.back(truth, w, h)
        except (ValueError, OverflowError):
            return None
        iw, ih = min(a[2], b[2]) - max(a[0], b[0]), min(a[3], b[3]) - max(a[1], b[1])
        if iw <= 0 or ih <= 0:
            return 0.0
        union = (a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - iw * ih
        return iw * ih / union if union > 0 else 0.0


# ------------------------------------------------------------------ re-styling transforms

Action = tuple[str, list[str]]


def _split(text: str) -> list[Action]:
    out = []
    for line in text.splitlines():
        if line.strip():
            name, _, rest = line.strip().partition("(")
            out.append((name, [a.strip() for a in rest[:-1].split(",")] if rest[:-1].strip() else []))
    return out


def _fmt(action: Action, *, sep: str = ", ", before: str = "", inside: tuple[str, str] = ("", ""),
         name: Callable[[str], str] = str, tail: str = "") -> str:
    return f"{name(action[0])}{before}({inside[0]}{sep.join(action[1])}{tail}{inside[1]})"


PLAN_STYLES: dict[str, Callable[[list[Action], random.Random], str]] = {
    "canonical": lambda acts, rng: "\n".join(_fmt(a) for a in acts),
    "extra spaces": lambda acts, rng: "\n".join(_fmt(a, sep=" ,  ", inside=("  ", " ")) for a in acts),
    "double space in args": lambda acts, rng: "\n".join(
        _fmt((n, [x.replace(" ", "  ") for x in args])) for n, args in acts),
    "prose around": lambda acts, rng: "Sure! Here is the plan:\n" + "\n".join(_fmt(a) for a in acts)
    + "\nThis should do it.",
    "numbered list": lambda acts, rng: "\n".join(f"{k}. {_fmt(a)}" for k, a in enumerate(acts, 1)),
    "bullets": lambda acts, rng: "\n".join(f"- {_fmt(a)}" for a in acts),
    "code fence": lambda acts, rng: "```\n" + "\n".join(_fmt(a) for a in acts) + "\n```",
    "trailing commas": lambda acts, rng: "\n".join(_fmt(a, tail=",") for a in acts),
    "space before (": lambda acts, rng: "\n".join(_fmt(a, before=" ") if k == 0 else _fmt(a) for k, a in enumerate(acts)),
    "line breaks in args": lambda acts, rng: "\n".join(_fmt(a, sep=",\n    ") for a in acts),
    "Title Case": lambda acts, rng: "\n".join(_fmt((n.title(), [x.title() for x in args])) for n, args in acts),
    "one line; semicolons": lambda acts, rng: "; ".join(_fmt(a) for a in acts),
    "Plan (...) prose": lambda acts, rng: f"Plan ({len(acts)} steps): " + " ".join(_fmt(a) for a in acts),
    "JSON list": lambda acts, rng: json.dumps([_fmt(a) for a in acts], ensure_ascii=False),
}

STEP_STYLES: dict[str, Callable[[list[Action], random.Random], str]] = {
    "canonical": lambda acts, rng: _fmt(acts[0]),
    "extra spaces": lambda acts, rng: _fmt(acts[0], sep=" ,  ", inside=("  ", " ")),
    "no spaces in args": lambda acts, rng: _fmt((acts[0][0], [x.replace(" ", "") for x in acts[0][1]])),
    "lead-in line": lambda acts, rng: "The next action is:\n" + _fmt(acts[0]),
    "same-line prose": lambda acts, rng: f"Next: {_fmt(acts[0])}.",
    "code fence": lambda acts, rng: "```\n" + _fmt(acts[0]) + "\n```",
    "trailing comma": lambda acts, rng: _fmt(acts[0], tail=","),
    "space before (": lambda acts, rng: _fmt(acts[0], before=" "),
    "line breaks in args": lambda acts, rng: _fmt(acts[0], sep=",\n"),
    "UPPER": lambda acts, rng: _fmt(acts[0]).upper(),
    "then more steps": lambda acts, rng: _fmt(acts[0]) + "\nwait(1min)\npress(start button, 1)",
    "numbered": lambda acts, rng: "1. " + _fmt(acts[0]),
}


def _box(values: Sequence[float]) -> str:
    return "[" + ", ".join(f"{v:g}" for v in values) + "]"


BOX_STYLES: dict[str, Callable[[list[float], tuple[int, int], random.Random], str]] = {
    "canonical": lambda b, size, rng: _box(b),
    "JSON bbox_2d": lambda b, size, rng: json.dumps({"bbox_2d": b}),
    "JSON list with label": lambda b, size, rng: "```json\n" + json.dumps([{"bbox_2d": b, "label": "part"}]) + "\n```",
    "reversed corners": lambda b, size, rng: _box([b[2], b[3], b[0], b[1]]),
    "past the image": lambda b, size, rng: _box([b[0] - 30, b[1] - 30, b[2] + 30, b[3] + 30]),
    "decimals": lambda b, size, rng: _box([round(v + rng.uniform(-0.6, 0.6), 2) for v in b]),
    "fifth number": lambda b, size, rng: _box([*b, 0.9]),
    "points": lambda b, size, rng: f"[({b[0]:g}, {b[1]:g}), ({b[2]:g}, {b[3]:g})]",
    "centre point": lambda b, size, rng: _box([(b[0] + b[2]) / 2, (b[1] + b[3]) / 2]),
    "parentheses": lambda b, size, rng: "(" + ", ".join(f"{v:g}" for v in b) + ")",
    "bare numbers": lambda b, size, rng: "The box is " + ", ".join(f"{v:g}" for v in b),
    "trailing comma": lambda b, size, rng: _box(b)[:-1] + ",]",
    "tuple list": lambda b, size, rng: "[(" + ", ".join(f"{v:g}" for v in b) + ")]",
    "labelled": lambda b, size, rng: "bbox_2d: " + _box(b),
    "prose": lambda b, size, rng: f"The part is at {_box(b)} in the image.",
}


class _Scripted:
    """A planner that gives prepared answers in query order (the tracks ask once per record, in order)."""

    name = "restyled"
    uses_images = False

    def __init__(self, answers: list[str]) -> None:
        self._answers: Iterator[str] = iter(answers)

    def plan(self, query: Any) -> str:
        return next(self._answers)

    def next_action(self, query: Any) -> str:
        return next(self._answers)

    def ground(self, query: Any) -> str:
        return next(self._answers)


def _style(styles: dict[str, Any], seed: int, rid: str) -> tuple[str, Any]:
    rng = random.Random(f"{seed}:{rid}")
    name = rng.choice(sorted(styles))
    return name, (styles[name], rng)


def measure(bench: Bench, count: int, seed: int) -> list[dict[str, Any]]:
    """One row per track: records, agreement of the old and the new scorer with the authors' rules, means."""
    subset = select(bench, limit=count)
    rows = []

    def string_row(track: str, items: list[dict[str, Any]], styles_of: dict, reference: str, rule: Callable,
                   old_key: str, new_key: str, metric: str) -> dict[str, Any]:
        """Score re-styled references of a string track; count agreement of both scorers with `rule`."""
        answers, styles = [], []
        for item in items:
            name, (make, rng) = _style(styles_of, seed, item["id"])
            answers.append(make(_split(item[reference]), rng))
            styles.append(name)
        records = run_track(track, bench, _Scripted(answers), limit=count)
        old = new = 0
        sums = {"old": 0.0, "authors": 0.0, "new": 0.0}
        misses: dict[str, int] = {}
        for record, item, style in zip(records, items, styles):
            truth = rule(record["output"], item[reference])
            scores = record["scores"]
            old_ok = tuple(scores[k] for k in old_key) == truth
            old += old_ok
            new += tuple(scores[k] for k in new_key) == truth
            misses[style] = misses.get(style, 0) + (not old_ok)
            sums["old"] += scores[old_key[0]]
            sums["authors"] += truth[0]
            sums["new"] += scores[new_key[0]]
        return {"track": track, "records": len(records), "agree_old": old, "agree_new": new, "metric": metric,
                **{f"{k}_value": 100 * v / len(records) for k, v in sums.items()}, "old_misses": misses}

    rows.append(string_row("open_loop", subset.tasks, PLAN_STYLES, "plan_text", Authors.plan,
                           ("task_success_strict", "task_completion_strict"), ("task_success", "task_completion"),
                           "task success"))
    rows.append(string_row("closed_loop", subset.steps, STEP_STYLES, "corrective_text",
                           lambda output, ref: (Authors.step(output, ref),),
                           ("step_success_strict",), ("step_success",), "step success"))

    answers, styles = [], []
    for query in subset.grounding:
        name, (make, rng) = _style(BOX_STYLES, seed, query["id"])
        answers.append(make(list(query["box"]), tuple(query.get("size", (224, 224))), rng))
        styles.append(name)
    records = run_track("grounding", bench, _Scripted(answers), limit=count)
    old = new = 0
    misses = {}
    authors_scores: list[float] = []
    for record, query, style in zip(records, subset.grounding, styles):
        truth = Authors.box(record["output"], query["box"], query.get("size", (224, 224)))
        s = record["scores"]
        old_ok = truth is not None and math.isclose(s["iou_strict"], truth, abs_tol=1e-9)
        old += old_ok
        new += (s["iou"] is None and truth is None) or (
            s["iou"] is not None and truth is not None and math.isclose(s["iou"], truth, abs_tol=1e-9))
        misses[style] = misses.get(style, 0) + (not old_ok)
        if truth is not None:
            authors_scores.append(truth)
    summary = summarize(records)["total"]
    rows.append({"track": "grounding", "records": len(records), "agree_old": old, "agree_new": new,
                 "metric": "IoU>=0.5 share",
                 "old_value": summary["iou_50_strict"], "new_value": summary.get("iou_50"),
                 "authors_value": 100 * sum(v >= 0.5 for v in authors_scores) / max(1, len(authors_scores)),
                 "scored": summary["n_scored"], "left_out": summary["n_left_out"], "old_misses": misses})
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", type=Path, help="a built mage-bench folder (default: build one into a temp folder)")
    parser.add_argument("--count", type=int, default=100, help="answers per track (spread over the benchmark)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the style chosen for each record")
    args = parser.parse_args()
    if args.bench is None:
        folder = Path(tempfile.mkdtemp(prefix="mage-bench-"))
        build_bench(folder)
        args.bench = folder
    rows = measure(load_bench(args.bench), args.count, args.seed)
    print("| track | records | old scorer agrees | new scorer agrees | metric: old / authors / new |")
    print("|---|---:|---:|---:|---|")
    for row in rows:
        extra = f" (scored {row['scored']}, left out {row['left_out']})" if "scored" in row else ""
        print(f"| {row['track']} | {row['records']} | {row['agree_old']} | {row['agree_new']} | {row['metric']}: "
              f"{row['old_value']:.1f} / {row['authors_value']:.1f} / {row['new_value']:.1f}{extra} |")
    print("| sequential | - | - | - | scored in the simulator; the authors have no string scorer for it |")
    for row in rows:
        worst = sorted(((n, s) for s, n in row["old_misses"].items() if n), reverse=True)
        print(f"{row['track']}: old-scorer disagreements by style: " + (", ".join(f"{s} {n}" for n, s in worst) or "none"))
    sys.stdout.flush()


if __name__ == "__main__":
    main()
