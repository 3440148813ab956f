"""Tracks, one registry: open-loop planning, closed-loop adjustment, sequential planning and adjustment.

Each track turns a benchmark and a planner into per-query records (input ids, output, parsed
actions, scores, failure reason); `summarize` averages the scores per category and in total.
Planner answers are parsed leniently and scored; garbage is a failure with a reason, never a crash.
"""

from __future__ import annotations

import random
import re
from collections import defaultdict
from typing import Any, Callable, Iterator

from mage_cli.errors import MageError, PlanSyntaxError
from mage_cli.eval.bench import Bench
from mage_cli.eval.metrics import closed_loop_rule, exact_match, execute, iou, sim_completion, sim_success, step_match
from mage_cli.eval.planners import GroundQuery, Planner, PlanQuery, StepQuery
from mage_cli.library.manual import page_texts
from mage_cli.plan.action import Action
from mage_cli.plan.text import find_actions, parse_action
from mage_cli.registry import Registry
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import distance
from mage_cli.synth.inject import Injector

Track = Callable[..., Iterator[dict[str, Any]]]
tracks: Registry[Track] = Registry("tracks", "track")


class _Context:
    """Per-run caches: one simulator, injector and manual text per appliance."""

    def __init__(self, bench: Bench, tasks_by_id: dict[str, dict[str, Any]] | None = None) -> None:
        self.bench = bench
        self.tasks_by_id = tasks_by_id or {t["id"]: t for t in bench.tasks}
        self._sims: dict[str, Simulator] = {}
        self._pages: dict[str, tuple[str, ...]] = {}
        self._injectors: dict[str, Injector] = {}

    def sim(self, appliance: str) -> Simulator:
        if appliance not in self._sims:
            self._sims[appliance] = Simulator(self.bench.hags[appliance])
        return self._sims[appliance]

    def pages(self, appliance: str) -> tuple[str, ...]:
        if appliance not in self._pages:
            self._pages[appliance] = tuple(page_texts(dict(self.bench.hags[appliance].raw)))
        return self._pages[appliance]

    def images(self, appliance: str) -> tuple[str, ...]:
        folder = self.bench.root / "manuals" / appliance / "pages"
        return tuple(str(p) for p in sorted(folder.glob("page-*.png")))

    def injector(self, appliance: str) -> Injector:
        if appliance not in self._injectors:
            self._injectors[appliance] = Injector(self.bench.hags[appliance])
        return self._injectors[appliance]


def _ask(call: Callable[[], str]) -> tuple[str, str | None]:
    """A planner's answer, or the reason it gave none (recorded, never raised)."""
    try:
        return call(), None
    except MageError as err:
        return "", f"planner error: {err.one_line()}"


def _parsed(text: str) -> list[str]:
    return [f"{name}({', '.join(args)})" for name, args in find_actions(text)]


def _first_action(text: str) -> tuple[Action | None, str | None]:
    """The first well-formed action in an answer, or why there is none."""
    for line in text.splitlines():
        if line.strip():
            try:
                return parse_action(line.strip()), None
            except PlanSyntaxError as err:
                found = find_actions(line)
                if found:
                    try:
                        name, args = found[0]
                        return parse_action(f"{name}({', '.join(args)})"), None
                    except PlanSyntaxError as inner:
                        return None, inner.message
                return None, err.message
    return None, "empty answer"


@tracks.decorator("open_loop")
def open_loop(bench: Bench, planner: Planner, ctx: _Context) -> Iterator[dict[str, Any]]:
    """A full plan from manual and instruction: the paper's string metrics and our simulator metrics."""
    for task in bench.tasks:
        hag = bench.hags[task["appliance"]]
        query = PlanQuery(hag=hag, instruction=task["instruction"], manual_pages=ctx.pages(hag.id),
                          manual_images=ctx.images(hag.id), initial=task["initial"], goal=task["goal_conditions"])
        output, error = _ask(lambda: planner.plan(query))
        sim = ctx.sim(hag.id)
        _, _, failure = execute(sim, task["initial"], output)
        yield {"track": "open_loop", "id": task["id"], "appliance": hag.id, "category": task["category"],
               "output": output, "parsed": _parsed(output),
               "scores": {"task_success": exact_match(output, task["plan_text"]),
                          "task_completion": step_match(output, task["plan_text"]),
                          "sim_success": sim_success(sim, task["initial"], task["goal_conditions"], output),
                          "sim_completion": sim_completion(sim, task["initial"], task["goal_conditions"], output)},
               "failure": error or failure}


@tracks.decorator("closed_loop")
def closed_loop(bench: Bench, planner: Planner, ctx: _Context) -> Iterator[dict[str, Any]]:
    """The next action after a disturbance: the paper's rule, and ours (on a shortest way back to the plan)."""
    tasks = ctx.tasks_by_id
    for step in bench.steps:
        hag = bench.hags[step["appliance"]]
        task = tasks[step["task"]]
        query = StepQuery(hag=hag, instruction=step["instruction"], reference_plan=step["reference_plan"],
                          history=tuple(step["history"]), manual_pages=ctx.pages(hag.id),
                          manual_images=ctx.images(hag.id), initial=task["initial"],
                          state=step["state"], goal=task["goal_conditions"])
        output, error = _ask(lambda: planner.next_action(query))
        action, why = _first_action(output)
        sim = ctx.sim(hag.id)
        on_path = 0.0
        if action is not None:
            state = sim.from_dict(step["state"])
            result = sim.apply(state, action)
            if result.ok:
                before = len(step["recovery"])
                try:
                    on_path = float(distance(sim, result.state, step["expected_state"]) == before - 1)
                except MageError as err:
                    why = err.message
            else:
                why = f"{result.refusal.kind}: {result.refusal.message}"
        yield {"track": "closed_loop", "id": step["id"], "appliance": hag.id, "category": step["category"],
               "output": output, "parsed": _parsed(output)[:1],
               "scores": {"step_success": closed_loop_rule(output, step["corrective_text"]), "sim_step_success": on_path},
               "failure": error or (why if not on_path else None)}


@tracks.decorator("sequential")
def sequential(bench: Bench, planner: Planner, ctx: _Context, *, seed: int = 0) -> Iterator[dict[str, Any]]:
    """Plan, execute in the simulator with disturbances injected at sampled steps, re-plan after every step."""
    for task in bench.tasks:
        hag = bench.hags[task["appliance"]]
        sim = ctx.sim(hag.id)
        rng = random.Random(f"sequential:{seed}:{task['id']}")
        query = PlanQuery(hag=hag, instruction=task["instruction"], manual_pages=ctx.pages(hag.id),
                          initial=task["initial"], goal=task["goal_conditions"])
        plan_text, error = _ask(lambda: planner.plan(query))
        state = sim.from_dict(task["initial"])
        history: list[str] = []
        budget = 2 * task["steps"] + 4
        disturb_at = set(rng.sample(range(1, task["steps"] + 1), k=min(2, task["steps"]))) if task["steps"] > 1 else set()
        failure = error
        for turn in range(1, budget + 1):
            if sim.satisfies(state, task["goal_conditions"]):
                break
            step = StepQuery(hag=hag, instruction=task["instruction"], reference_plan=plan_text, history=tuple(history),
                             manual_pages=ctx.pages(hag.id), initial=task["initial"], state=sim.to_dict(state),
                             goal=task["goal_conditions"])
            output, error = _ask(lambda: planner.next_action(step))
            action, why = _first_action(output)
            if action is None:
                failure = error or why
                break
            result = sim.apply(state, action)
            if not result.ok:
                failure = f"{action}: {result.refusal.kind}: {result.refusal.message}"
                break
            history.append(str(action))
            expected = result.state
            state = expected
            if turn in disturb_at:  # the world does not do what was asked
                options = list(ctx.injector(hag.id).disturbances(sim.from_dict(step.state), action, expected))
                if options:
                    state = rng.choice(options)[3]
        success = float(sim.satisfies(state, task["goal_conditions"]))
        yield {"track": "sequential", "id": task["id"], "appliance": hag.id, "category": task["category"],
               "output": "\n".join(history), "parsed": history,
               "scores": {"task_success": success,
                          "task_completion": sim.goal_progress(state, task["goal_conditions"])},
               "failure": None if success else (failure or "step budget used up")}


def _spread(items: list[dict[str, Any]], limit: int | None) -> list[dict[str, Any]]:
    """`limit` queries spread evenly over the list (so every category is represented), in order."""
    if limit is None or limit >= len(items):
        return items
    return [items[k * len(items) // limit] for k in range(limit)]


_BOX = re.compile(r"\[?\(?\s*(-?\d+(?:\.\d+)?)\s*,\s*(-?\d+(?:\.\d+)?)\s*,\s*(-?\d+(?:\.\d+)?)\s*,"
                  r"\s*(-?\d+(?:\.\d+)?)\s*[\])]?")


def parse_box(text: str) -> list[float] | None:
    """The first [x1, y1, x2, y2] in an answer, or None (scored as IoU 0, never dropped)."""
    match = _BOX.search(text or "")
    return [float(v) for v in match.groups()] if match else None


@tracks.decorator("grounding")
def grounding(bench: Bench, planner: Planner, ctx: _Context) -> Iterator[dict[str, Any]]:
    """A box for a named part in a rendered view: IoU, and IoU >= 0.5 (the paper's "mAP@0.5")."""
    for query in bench.grounding:
        hag = bench.hags[query["appliance"]]
        ask = GroundQuery(hag=hag, part=query["name"], image=str(bench.root / "views" / query["image"]),
                          size=tuple(query.get("size", (224, 224))), manual_pages=ctx.pages(hag.id),
                          manual_images=ctx.images(hag.id), truth=tuple(query["box"]))
        if not hasattr(planner, "ground"):
            output, error = "", f"planner {planner.name} does not ground parts"
        else:
            output, error = _ask(lambda: planner.ground(ask))
        box = parse_box(output)
        score = iou(box, query["box"])
        yield {"track": "grounding", "id": query["id"], "appliance": hag.id, "category": query["category"],
               "output": output, "parsed": [box] if box else [],
               "scores": {"iou": score, "iou_50": float(score >= 0.5)},
               "failure": error or (None if box else "no box in the answer")}


def run_track(name: str, bench: Bench, planner: Planner, *, limit: int | None = None,
              categories: tuple[str, ...] = ()) -> list[dict[str, Any]]:
    """All records of one track, optionally limited to some categories and `limit` evenly spread queries."""
    subset = Bench(bench.root, bench.hags,
                   _spread([t for t in bench.tasks if not categories or t["category"] in categories], limit),
                   _spread([s for s in bench.steps if not categories or s["category"] in categories], limit),
                   _spread([g for g in bench.grounding if not categories or g["category"] in categories], limit))
    return list(tracks.get(name)(subset, planner, _Context(subset, {t["id"]: t for t in bench.tasks})))


def summarize(records: list[dict[str, Any]]) -> dict[str, dict[str, float]]:
    """Mean of every score, in percent, per category and in total (key `total`)."""
    groups: dict[str, list[dict[str, float]]] = defaultdict(list)
    for record in records:
        groups[record["category"]].append(record["scores"])
        groups["total"].append(record["scores"])
    out = {}
    for name in sorted(groups, key=lambda g: (g == "total", g)):
        rows = groups[name]
        out[name] = {k: round(100 * sum(r[k] for r in rows) / len(rows), 2) for k in rows[0]} | {"n": len(rows)}
    return out
