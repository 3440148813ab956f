"""Tracks, one registry: part grounding, open-loop planning, closed-loop adjustment, sequential planning
and adjustment.

A track is a small object (`Track`) that owns the benchmark list it walks (its items: tasks, steps or
grounding queries), the scores its records carry (its metrics), and the function that turns a
benchmark and a planner into per-query records (input ids, output, parsed actions, scores, failure
reason); `summarize` averages the scores per category and in total, and
adds the ranked mAP@0.5 for grounding. Planner answers are parsed leniently and scored; garbage is
a failure with a reason, never a crash. With an `Observations` in the context, planning queries
carry rendered observation images (the initial state, the disturbed state, the state after every
executed step); without, `observation` stays None and planners read the state as text.
"""

from __future__ import annotations

import random
import re
from collections import defaultdict
from dataclasses import dataclass
from typing import Any, Callable, Iterator

from mage_cli.errors import MageError, PlanSyntaxError
from mage_cli.eval.bench import Bench
from mage_cli.eval.images import Observations
from mage_cli.eval.metrics import authors_box, execute, metrics
from mage_cli.eval.planners import GroundQuery, Planner, PlanQuery, StepQuery
from mage_cli.hag.manual import read_page_texts
from mage_cli.hag.model import Hag
from mage_cli.plan.action import Action
from mage_cli.plan.goal import GOAL_KEY, Goal, Monitor, step_states
from mage_cli.plan.text import find_actions, format_call, parse_action
from mage_cli.registry import Registry
from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.sim.symbolic.search import distance
from mage_cli.synth.inject import Injector

class _Context:
    """Per-run caches: one simulator, injector and manual text per appliance; observation images."""

    def __init__(self, bench: Bench, tasks_by_id: dict[str, dict[str, Any]] | None = None,
                 observations: Observations | None = None) -> None:
        self.bench = bench
        self.tasks_by_id = tasks_by_id or {t["id"]: t for t in bench.tasks}
        self.observations = observations
        self._sims: dict[str, Simulator] = {}
        self._pages: dict[str, tuple[str, ...]] = {}
        self._page_images: dict[str, tuple[str, ...]] = {}
        self._injectors: dict[str, Injector] = {}

    def sim(self, appliance: str) -> Simulator:
        if appliance not in self._sims:
            self._sims[appliance] = Simulator(self.bench.hags[appliance])
        return self._sims[appliance]

    def pages(self, appliance: str) -> tuple[str, ...]:
        if appliance not in self._pages:
            # the text the benchmark's manual files hold, as written (checked by the bench checksums)
            self._pages[appliance] = read_page_texts(self.bench.hags[appliance], self.bench.root / "manuals" / appliance)
        return self._pages[appliance]

    def images(self, appliance: str) -> tuple[str, ...]:
        if appliance not in self._page_images:
            folder = self.bench.root / "manuals" / appliance / "pages"
            self._page_images[appliance] = tuple(str(p) for p in sorted(folder.glob("page-*.png")))
        return self._page_images[appliance]

    def injector(self, appliance: str) -> Injector:
        if appliance not in self._injectors:
            self._injectors[appliance] = Injector(self.bench.hags[appliance])
        return self._injectors[appliance]

    def observe(self, hag: Hag, state: dict[str, Any]) -> str | None:
        """The image of `hag` in `state`, or None when images are off."""
        return None if self.observations is None else self.observations.image(hag, state)

    def stored(self, path: str | None) -> str | None:
        """How a record names an observation image: relative to the image folder."""
        return None if path is None or self.observations is None else self.observations.relative(path)


Records = Callable[..., Iterator[dict[str, Any]]]  # (bench, planner, context, **options) -> records


@dataclass(frozen=True)
class Track:
    """One track: the benchmark list it walks, the scores of its records, and how it makes them."""

    name: str
    items: str                 # the Bench attribute it walks: "tasks", "steps" or "grounding"
    metrics: tuple[str, ...]   # the keys of every record's `scores`, in report order
    records: Records

    def queries(self, bench: Bench) -> list[dict[str, Any]]:
        """The benchmark records this track turns into one record each."""
        return getattr(bench, self.items)

    def only(self, bench: Bench, ids: set[str] | frozenset[str]) -> Bench:
        """The benchmark with only the queries `ids` in the list this track walks."""
        lists = {"tasks": bench.tasks, "steps": bench.steps, "grounding": bench.grounding}
        lists[self.items] = [i for i in lists[self.items] if i["id"] in ids]
        return Bench(bench.root, bench.hags, lists["tasks"], lists["steps"], lists["grounding"])

    def __call__(self, bench: Bench, planner: Planner, ctx: _Context, **options: Any) -> Iterator[dict[str, Any]]:
        return self.records(bench, planner, ctx, **options)


tracks: Registry[Track] = Registry("tracks", "track")


def track(name: str, *, items: str, metrics: tuple[str, ...]) -> Callable[[Records], Track]:
    """`@track(name, items=..., metrics=...)` registers the decorated record function as a Track."""
    def register(records: Records) -> Track:
        made = Track(name, items, metrics, records)
        tracks.register(name, made)
        return made

    return register


def _ask(call: Callable[[], str]) -> tuple[str, str | None]:
    """A planner's answer, or the reason it gave none (recorded, never raised)."""
    try:
        return call(), None
    except MageError as err:
        return "", f"planner error: {err.one_line()}"


def _parsed(text: str) -> list[str]:
    return [format_call(name, args) for name, args in find_actions(text)]


def first_action(text: str) -> tuple[Action | None, str | None]:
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
                        return parse_action(format_call(name, args)), None
                    except PlanSyntaxError as inner:
                        return None, inner.message
                return None, err.message
    return None, "empty answer"


@track("open_loop", items="tasks", metrics=("task_success", "task_completion", "sim_success", "sim_completion",
                                             "task_success_strict", "task_completion_strict"))
def open_loop(bench: Bench, planner: Planner, ctx: _Context) -> Iterator[dict[str, Any]]:
    """A full plan from manual and instruction: the paper's string metrics and our simulator metrics."""
    for task in bench.tasks:
        hag = bench.hags[task["appliance"]]
        observation = ctx.observe(hag, task["initial"])
        query = PlanQuery(hag=hag, instruction=task["instruction"], manual_pages=ctx.pages(hag.id),
                          manual_images=ctx.images(hag.id), observation=observation, initial=task["initial"],
                          goal=task["goal_conditions"])
        output, error = _ask(lambda: planner.plan(query))
        sim = ctx.sim(hag.id)
        _, _, failure = execute(sim, task["initial"], output)
        yield {"track": "open_loop", "id": task["id"], "appliance": hag.id, "category": task["category"],
               "observation": ctx.stored(observation), "output": output, "parsed": _parsed(output),
               "scores": {"task_success": metrics.get("exact_match")(output, task["plan_text"]),
                          "task_completion": metrics.get("step_match")(output, task["plan_text"]),
                          "sim_success": metrics.get("sim_success")(sim, task["initial"], task["goal_conditions"], output),
                          "sim_completion": metrics.get("sim_completion")(sim, task["initial"], task["goal_conditions"],
                                                                          output),
                          "task_success_strict": metrics.get("exact_match_strict")(output, task["plan_text"]),
                          "task_completion_strict": metrics.get("step_match_strict")(output, task["plan_text"])},
               "failure": error or failure}


@track("closed_loop", items="steps", metrics=("step_success", "sim_step_success", "step_success_strict"))
def closed_loop(bench: Bench, planner: Planner, ctx: _Context) -> Iterator[dict[str, Any]]:
    """The next action after a disturbance: the paper's rule, and ours (on a shortest way back to the plan)."""
    tasks = ctx.tasks_by_id
    for step in bench.steps:
        hag = bench.hags[step["appliance"]]
        task = tasks[step["task"]]
        observation = ctx.observe(hag, step["state"])  # the disturbed state the planner must react to
        query = StepQuery(hag=hag, instruction=step["instruction"], reference_plan=step["reference_plan"],
                          history=tuple(step["history"]), manual_pages=ctx.pages(hag.id),
                          manual_images=ctx.images(hag.id), observation=observation, initial=task["initial"],
                          state=step["state"], goal=task["goal_conditions"])
        output, error = _ask(lambda: planner.next_action(query))
        action, why = first_action(output)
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
               "observation": ctx.stored(observation), "output": output, "parsed": _parsed(output)[:1],
               "scores": {"step_success": metrics.get("closed_loop_rule")(output, step["corrective_text"]),
                          "sim_step_success": on_path,
                          "step_success_strict": metrics.get("closed_loop_rule_strict")(output, step["corrective_text"])},
               "failure": error or (why if not on_path else None)}


class EpisodeGoal:
    """A task's goal judged along an episode: a plain goal on the current state (`Simulator.satisfies`,
    as always), an extended one (`{"$goal": 2, ...}`) on every state visited so far (its ordering
    constraints follow the monitor's flags)."""

    def __init__(self, sim: Simulator, goal: dict[str, Any], start: State) -> None:
        self.sim, self.goal = sim, goal
        self.monitor = Monitor(sim, Goal.from_json(goal)) if GOAL_KEY in goal else None
        self.flags = self.monitor.step(self.monitor.none_pending, start) if self.monitor else ()

    def visit(self, state: State, action: Action, reached: State, disturbed: bool) -> None:
        """The episode moved from `state` by `action` to `reached` (a disturbance: no states in between)."""
        if self.monitor is None:
            return
        for here in ([reached] if disturbed else step_states(self.sim, state, action, reached)):
            self.flags = self.monitor.step(self.flags, here)

    def met(self, state: State) -> bool:
        """Whether the episode, now in `state`, meets the goal."""
        if self.monitor is None:
            return self.sim.satisfies(state, self.goal)
        return self.monitor.accepts(self.flags, state)

    def progress(self, state: State) -> float:
        """Share of the goal met now (best alternative, ordering constraints counted)."""
        if self.monitor is None:
            return self.sim.goal_progress(state, self.goal)
        return max(self.monitor.share(i, self.flags, state) for i in range(len(self.monitor.slots)))


@track("sequential", items="tasks", metrics=("task_success", "task_completion"))
def sequential(bench: Bench, planner: Planner, ctx: _Context, *, seed: int = 0) -> Iterator[dict[str, Any]]:
    """Plan, execute in the simulator with disturbances injected at sampled steps, re-plan after every step."""
    for task in bench.tasks:
        hag = bench.hags[task["appliance"]]
        sim = ctx.sim(hag.id)
        rng = random.Random(f"sequential:{seed}:{task['id']}")
        first = ctx.observe(hag, task["initial"])
        observations = [ctx.stored(first)]
        query = PlanQuery(hag=hag, instruction=task["instruction"], manual_pages=ctx.pages(hag.id),
                          manual_images=ctx.images(hag.id), observation=first, initial=task["initial"],
                          goal=task["goal_conditions"])
        plan_text, error = _ask(lambda: planner.plan(query))
        state = sim.from_dict(task["initial"])
        episode = EpisodeGoal(sim, task["goal_conditions"], state)
        history: list[str] = []
        budget = 2 * task["steps"] + 4
        disturb_at = set(rng.sample(range(1, task["steps"] + 1), k=min(2, task["steps"]))) if task["steps"] > 1 else set()
        failure = error
        for turn in range(1, budget + 1):
            if episode.met(state):
                break
            current = sim.to_dict(state)
            seen = ctx.observe(hag, current) if turn > 1 else first  # the state after the last executed step
            if turn > 1:
                observations.append(ctx.stored(seen))
            step = StepQuery(hag=hag, instruction=task["instruction"], reference_plan=plan_text, history=tuple(history),
                             manual_pages=ctx.pages(hag.id), manual_images=ctx.images(hag.id), observation=seen,
                             initial=task["initial"], state=current, goal=task["goal_conditions"])
            output, error = _ask(lambda: planner.next_action(step))
            action, why = first_action(output)
            if action is None:
                failure = error or why
                break
            result = sim.apply(state, action)
            if not result.ok:
                failure = f"{action}: {result.refusal.kind}: {result.refusal.message}"
                break
            history.append(str(action))
            expected = result.state
            before, state = state, expected
            if turn in disturb_at:  # the world does not do what was asked
                options = list(ctx.injector(hag.id).disturbances(sim.from_dict(step.state), action, expected))
                if options:
                    state = rng.choice(options)[3]
            episode.visit(before, action, state, state != expected)
        success = float(episode.met(state))
        yield {"track": "sequential", "id": task["id"], "appliance": hag.id, "category": task["category"],
               "observations": observations if ctx.observations is not None else [], "plan": plan_text,
               "output": "\n".join(history), "parsed": history,
               "scores": {"task_success": success,
                          "task_completion": episode.progress(state)},
               "failure": None if success else (failure or "step budget used up")}


def _spread(items: list[dict[str, Any]], limit: int | None) -> list[dict[str, Any]]:
    """`limit` queries spread evenly over the list (so every category is represented), in order."""
    if limit is None or limit >= len(items):
        return items
    return [items[k * len(items) // limit] for k in range(limit)]


_NUM = r"[-+]?(?:\d+(?:\.\d*)?|\.\d+)"
_BOX = re.compile(rf"[\[(]?\s*({_NUM})\s*,\s*({_NUM})\s*,\s*({_NUM})\s*,\s*({_NUM})\s*(?:,\s*({_NUM})\s*)?[\])]?")
_TRAILING = re.compile(rf"[ \t]*[,;:]?[ \t]*(?:(?:confidence|conf|score)[ \t]*[:=]?[ \t]*)?({_NUM})(?!\w)", re.I)


def parse_answer(text: str) -> tuple[list[float] | None, float]:
    """(box, confidence) of a grounding answer; (None, 0.0) when it holds no box.

    The box is the first `[x1, y1, x2, y2]` (brackets or parentheses optional). A confidence may follow
    as a fifth number inside the brackets, `[x1, y1, x2, y2, 0.83]`, or as a number right after them on
    the same line, `[x1, y1, x2, y2] 0.83` (also `, 0.83`, `confidence: 0.83`, `score=0.83`); any
    number works, only the order matters. Without one the confidence is 1.0."""
    match = _BOX.search(text or "")
    if match is None:
        return None, 0.0
    box = [float(v) for v in match.groups()[:4]]
    if match.group(5) is not None:
        return box, float(match.group(5))
    trailing = _TRAILING.match(text, match.end())
    return box, float(trailing.group(1)) if trailing else 1.0


def parse_box(text: str) -> list[float] | None:
    """The first [x1, y1, x2, y2] in an answer, or None (scored as IoU 0, never dropped)."""
    return parse_answer(text)[0]


@track("grounding", items="grounding", metrics=("iou", "iou_50", "iou_strict", "iou_50_strict"))
def grounding(bench: Bench, planner: Planner, ctx: _Context) -> Iterator[dict[str, Any]]:
    """A box for a named part in a rendered view: IoU, IoU >= 0.5 (the paper's "mAP@0.5") and, over all
    records (`summarize`), the ranked mAP@0.5 from each answer's confidence."""
    for query in bench.grounding:
        hag = bench.hags[query["appliance"]]
        ask = GroundQuery(hag=hag, part=query["name"], image=str(bench.root / "views" / query["image"]),
                          size=tuple(query.get("size", (224, 224))), manual_pages=ctx.pages(hag.id),
                          manual_images=ctx.images(hag.id), truth=tuple(query["box"]))
        if not hasattr(planner, "ground"):
            output, error = "", f"planner {planner.name} does not ground parts"
        else:
            output, error = _ask(lambda: planner.ground(ask))
        box, confidence = parse_answer(output)
        # The paper's IoU is None where the authors' code leaves the query out of both averages; `scored`
        # and `left_out` say so, and `summarize` averages the paper metrics over scored queries only.
        paper = metrics.get("iou")(output, query["box"], ask.size)
        strict = metrics.get("iou_strict")(box, query["box"])
        yield {"track": "grounding", "id": query["id"], "appliance": hag.id, "category": query["category"],
               "output": output, "parsed": [box] if box else [], "confidence": confidence if box else None,
               "scored": paper is not None,
               "left_out": None if paper is not None else authors_box(output, ask.size).left_out,
               "scores": {"iou": paper, "iou_50": None if paper is None else float(paper >= 0.5),
                          "iou_strict": strict, "iou_50_strict": float(strict >= 0.5)},
               "failure": error or (None if box else "no box in the answer")}


def select(bench: Bench, *, limit: int | None = None, categories: tuple[str, ...] = ()) -> Bench:
    """The benchmark restricted to some categories and to `limit` evenly spread queries per list."""
    def pick(items: list[dict[str, Any]]) -> list[dict[str, Any]]:
        return _spread([i for i in items if not categories or i["category"] in categories], limit)

    return Bench(bench.root, bench.hags, pick(bench.tasks), pick(bench.steps), pick(bench.grounding))


def run_track(name: str, bench: Bench, planner: Planner, *, limit: int | None = None,
              categories: tuple[str, ...] = (), observations: Observations | None = None) -> list[dict[str, Any]]:
    """All records of one track, optionally limited to some categories and `limit` evenly spread queries;
    with `observations`, planning queries carry rendered images."""
    subset = select(bench, limit=limit, categories=categories)
    ctx = _Context(subset, {t["id"]: t for t in bench.tasks}, observations)
    return list(tracks.get(name)(subset, planner, ctx))


def summarize(records: list[dict[str, Any]]) -> dict[str, dict[str, float]]:
    """Mean of every score, in percent, per category and in total (key `total`), over the records where
    the score is not None (a score left out everywhere in a group is absent from its row); for grounding
    records also `n_scored` and `n_left_out` (queries the authors' rules score or leave out of the paper's
    averages) and `map_50`, the ranked average precision at IoU 0.5 from mage's reading (`iou_strict`) over
    the group's queries in record order (the total pools every query; it is not a mean of the categories' APs)."""
    groups: dict[str, list[dict[str, Any]]] = defaultdict(list)
    for record in records:
        groups[record["category"]].append(record)
        groups["total"].append(record)
    out = {}
    for name in sorted(groups, key=lambda g: (g == "total", g)):
        rows = groups[name]
        scores = [r["scores"] for r in rows]
        row = {}
        for key in scores[0]:
            values = [s[key] for s in scores if s.get(key) is not None]
            if values:
                row[key] = round(100 * sum(values) / len(values), 2)
        if all("scored" in r for r in rows):
            row["n_scored"] = sum(bool(r["scored"]) for r in rows)
            row["n_left_out"] = len(rows) - row["n_scored"]
        if all("confidence" in r for r in rows):
            # Records written before the paper IoU followed the authors' rules hold mage's reading as `iou`.
            ranked = [(r["confidence"], r["scores"].get("iou_strict", r["scores"].get("iou") or 0.0)) for r in rows]
            row["map_50"] = round(100 * metrics.get("average_precision")(ranked), 2)
        out[name] = row | {"n": len(rows)}
    return out
