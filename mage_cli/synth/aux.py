"""Auxiliary-objective samples (paper section 5.2.2): key steps, part-state judgement, manual-part alignment.

Three families of question/answer records, one schema (`schemas/aux.schema.json`):

- **key steps**, from task records, at steps whose parameters matter (rotation angles, press counts):
  the next step given the executed history, the remaining steps, and the parameter itself
  (`How many times must the X be pressed ...?` -> `2`, `By how many degrees ...?` -> `clockwise 60°`);
- **part-state judgement**, from task initial/goal states and closed-loop observed states:
  `What state is the X in?` -> a node label, and yes/no questions with a balanced mix of answers;
- **manual-part alignment**, from the boxes a renderer filled into HAG parts (`boxes: {view: {box}}`):
  box -> name, point -> name and name -> point. A HAG without boxes yields none of these.

Part-state records carry the `state` they ask about, so that a renderer can draw it later and set `image`.
"""

from __future__ import annotations

import json
import math
import random
from collections import Counter
from dataclasses import dataclass
from typing import Any, Iterable

from mage_cli.errors import ResolveError
from mage_cli.hag.model import Hag, Part
from mage_cli.plan.action import Action
from mage_cli.plan.values import format_degrees
from mage_cli.sim.symbolic.engine import Simulator, State

AUX_VERSION = 1
KEY_STEP_KINDS = ("next_step", "remaining_steps", "press_count", "rotation")
STATE_KINDS = ("part_state", "part_state_yes_no")
ALIGNMENT_KINDS = ("box_to_name", "point_to_name", "name_to_point")
KINDS = KEY_STEP_KINDS + STATE_KINDS + ALIGNMENT_KINDS


@dataclass(frozen=True)
class AuxConfig:
    """How many samples of each family to draw per task or state."""

    key_steps_per_task: int = 2  # key steps drawn per task (each gives next/remaining/parameter samples)
    state_questions: int = 2  # "what state" questions per distinct state
    yes_no_questions: int = 1  # yes/no questions per distinct state


def is_key_step(action: Action, part: Part | None) -> bool:
    """Whether an action's parameter carries information: every rotation, and presses that count."""
    if action.name == "rotate":
        return True
    if action.name == "press":
        return int(action.args[1]) > 1 or (part is not None and part.type == "discrete")
    return False


def _history_text(history: list[str]) -> str:
    if not history:
        return "Steps done so far: none."
    return "Steps done so far:\n" + "\n".join(f"{i}. {step}" for i, step in enumerate(history, 1))


def _num(value: float) -> str:
    return format_degrees(float(value))


def _centre(box: list[float]) -> tuple[int, int]:
    x1, y1, x2, y2 = box
    return math.floor((x1 + x2) / 2 + 0.5), math.floor((y1 + y2) / 2 + 0.5)


class _Builder:
    """Collects records with ids unique per (source, kind)."""

    def __init__(self, hag: Hag) -> None:
        self.hag = hag
        self.records: list[dict[str, Any]] = []
        self._counts: Counter[tuple[str, str]] = Counter()

    def add(self, kind: str, source: str, split: str, question: str, answer: str, *,
            image: str | None = None, state: dict[str, str] | None = None) -> None:
        n = self._counts[(source, kind)]
        self._counts[(source, kind)] += 1
        record: dict[str, Any] = {
            "schema_version": AUX_VERSION, "id": f"{source}-{kind}-{n:02d}", "kind": kind,
            "appliance": self.hag.id, "category": self.hag.category, "split": split,
            "question": question, "answer": answer, "source": source, "image": image,
        }
        if state is not None:
            record["state"] = state
        self.records.append(record)


class _AuxSampler:
    def __init__(self, hag: Hag, rng: random.Random, config: AuxConfig) -> None:
        self.hag = hag
        self.sim = Simulator(hag)
        self.rng = rng
        self.config = config
        self.out = _Builder(hag)
        self.answers: Counter[str] = Counter()
        self._seen_states: set[str] = set()

    def _part_of(self, name: str) -> Part | None:
        try:
            return self.sim.resolve_part(name)
        except ResolveError:  # object actions and unknown names have no part
            return None

    # ----- key steps
    def key_steps(self, task: dict[str, Any]) -> None:
        actions = [Action.from_json(a) for a in task["plan"]]
        texts = [str(a) for a in actions]
        path = self.sim.trajectory(self.sim.from_dict(task["initial"]), actions)
        if not path.ok:
            return  # a plan the simulator refuses teaches nothing reliable
        states = path.states
        keys = [i for i, a in enumerate(actions) if is_key_step(a, self._part_of(a.target))]
        if not keys:
            return
        chosen = sorted(self.rng.sample(keys, min(self.config.key_steps_per_task, len(keys))))
        head = f"Task: {task['instruction']}\n"
        for i in chosen:
            history = _history_text(texts[:i])
            source, split = task["id"], task["split"]
            self.out.add("next_step", source, split, f"{head}{history}\nWhat is the next step?", texts[i])
            self.out.add("remaining_steps", source, split, f"{head}{history}\nWhich steps remain, in order?",
                         "\n".join(texts[i:]))
            question = self._parameter_question(actions[i], states[i], states[i + 1], task["instruction"])
            if question is not None:
                kind, text, answer = question
                self.out.add(kind, source, split, text, answer)

    def _parameter_question(self, action: Action, before: State, after: State,
                            instruction: str) -> tuple[str, str, str] | None:
        part = self._part_of(action.target)
        if part is None:
            return None
        if action.name == "rotate":
            rotation = action.args[2]
            start = before[self.sim.index[part.id]] if part.stateful else None
            where = f"The {part.name} is at {part.node(start).label}. " if start is not None else ""
            return ("rotation", f"{where}By how many degrees and in which direction should the {part.name} "
                                f"be turned to reach {action.args[1]}?", str(rotation))
        count = str(int(action.args[1]))
        changes = self.sim.diff(before, after)
        if part.stateful and part.id in changes:
            start = part.node(before[self.sim.index[part.id]]).label
            target = part.node(changes[part.id]).label
            return ("press_count", f"The {part.name} is at {start}. How many times must the {part.name} be "
                                   f"pressed to reach {target}?", count)
        for comp, value in changes.items():
            if comp in self.sim.variables and self.sim.variables[comp].type == "digits":
                name = self.sim.variables[comp].name
                return ("press_count", f"How many times must the {part.name} be pressed to set the {name} "
                                       f"to {value or 'empty'}?", count)
        return ("press_count", f"How many times must the {part.name} be pressed in this step of the task "
                               f"\"{instruction}\"?", count)

    # ----- part states
    def _askable(self) -> list[Part]:
        return [p for p in self.hag.parts if p.stateful and len(p.nodes) >= 2]

    def states(self, state: dict[str, Any], source: str, split: str, first: Iterable[str] = ()) -> None:
        parts_only = {p.id: str(state[p.id]) for p in self._askable() if p.id in state}
        key = json.dumps(parts_only, sort_keys=True)
        if not parts_only or key in self._seen_states:
            return
        self._seen_states.add(key)
        askable = [p for p in self._askable() if p.id in parts_only]
        preferred = [p for p in askable if p.id in set(first)]
        rest = [p for p in askable if p not in preferred]
        self.rng.shuffle(rest)
        order = preferred + rest
        full = {str(k): str(v) for k, v in state.items()}
        for part in order[:self.config.state_questions]:
            label = part.node(parts_only[part.id]).label
            self.out.add("part_state", source, split, f"What state is the {part.name} in?", label, state=full)
        for part in order[:self.config.yes_no_questions]:
            current = part.node(parts_only[part.id])
            yes, no = self.answers["yes"], self.answers["no"]
            want = self.rng.choice(("yes", "no")) if yes == no else ("yes" if yes < no else "no")
            if want == "yes":
                label = current.label
            else:
                label = self.rng.choice([n.label for n in part.nodes if n.id != current.id])
            self.answers[want] += 1
            phrase = label if part.type == "binary" else f"set to {label}"
            self.out.add("part_state_yes_no", source, split, f"Is the {part.name} {phrase}?", want, state=full)

    # ----- manual-part alignment
    def alignment(self) -> None:
        for part in self.hag.parts:
            boxes = part.boxes
            for view in sorted(boxes):
                entry = boxes[view] or {}
                box = entry.get("box")
                if entry.get("hidden") or not box or len(box) != 4:
                    continue
                x, y = _centre(box)
                coords = ", ".join(_num(v) for v in box)
                where = f"In the {view} view"
                self.out.add("box_to_name", self.hag.id, self.hag.split,
                             f"{where}, which part is inside the box [{coords}]?", part.name, image=view)
                self.out.add("point_to_name", self.hag.id, self.hag.split,
                             f"{where}, which part is at the point ({x}, {y})?", part.name, image=view)
                self.out.add("name_to_point", self.hag.id, self.hag.split,
                             f"{where}, where is the {part.name}? Answer with a point (x, y).", f"({x}, {y})",
                             image=view)


def aux_samples(hag: Hag, tasks: list[dict[str, Any]], closed_loop: list[dict[str, Any]], rng: random.Random,
                *, config: AuxConfig | None = None) -> list[dict[str, Any]]:
    """Auxiliary samples of one appliance from its task and closed-loop records (others' records are skipped).

    Deterministic for the same inputs and rng state. Alignment samples take `source` = the appliance id.
    """
    sampler = _AuxSampler(hag, rng, config or AuxConfig())
    own_tasks = [t for t in tasks if t.get("appliance") == hag.id]
    own_loops = [r for r in closed_loop if r.get("appliance") == hag.id]
    for task in own_tasks:
        sampler.key_steps(task)
    for task in own_tasks:
        sampler.states(task["initial"], task["id"], task["split"])
        sampler.states(task["goal"], task["id"], task["split"], first=task.get("goal_conditions", {}))
    for record in own_loops:
        disturbed = record.get("disturbance", {}).get("part")
        first = [sampler._part_of(disturbed).id] if disturbed and sampler._part_of(disturbed) else []
        sampler.states(record["state"], record["id"], record["split"], first=first)
    sampler.alignment()
    return sampler.out.records

