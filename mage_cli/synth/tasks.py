"""Open-loop task synthesis: sample a start state and attributes, fill a template, compile, verify.

Every plan is executed in the simulator from its initial state before it is returned; a plan that
does not reach its goal raises TemplateError naming the template.
"""

from __future__ import annotations

import random
from dataclasses import dataclass
from typing import Any

from mage_cli.hag.model import Hag
from mage_cli.hag.numeric import Numeric
from mage_cli.plan.action import Action
from mage_cli.plan.text import format_plan
from mage_cli.plan.values import format_duration
from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.synth.compile import CompileError, Compiler
from mage_cli.synth.roles import DIGIT_TIMES, Roles, roles_of, round_values
from mage_cli.synth.templates import Template, TemplateError, TemplateSet

TASK_VERSION = 1
PROGRAM_OPS = {"start", "wait", "duration"}


class NotApplicable(Exception):
    """This template cannot be used on this appliance or from this state."""


@dataclass
class Draft:
    """A task being built: the state so far, the actions, and the placeholder values."""

    state: State
    actions: list[Action]
    fill: dict[str, Any]
    conditions: dict[str, Any]


class TaskSynthesizer:
    """Synthesizes tasks for one appliance from its category's templates."""

    def __init__(self, hag: Hag, templates: TemplateSet) -> None:
        self.hag = hag
        self.sim = Simulator(hag)
        self.compiler = Compiler(self.sim)
        self.roles: Roles = roles_of(self.sim)
        self.templates = templates
        self.display = hag.display_name

    # ----- applicability
    def applicable(self, template: Template) -> bool:
        """Whether the appliance has what the template's skeleton needs."""
        r, ops = self.roles, set(template.skeleton)
        if ops & {"load", "unload"} and not any(r.inside.values()):
            return False
        if ops & PROGRAM_OPS and self.hag.program is None:
            return False
        if "duration" in ops and not (r.duration_part or r.duration_var):
            return False
        if "settings" in ops and template.settings[0] > len(r.settings):
            return False
        if ops & {"set_part", "adjust"} and not self._candidate_parts(template):
            return False
        if "toggle" in ops and not r.toggles:
            return False
        if ops & {"lock", "unlock"} and not r.lock:
            return False
        if ops & {"open_access", "close_access"} and not r.access:
            return False
        return True

    def _candidate_parts(self, template: Template) -> list[str]:
        pool = [p for p in template.parts if p in self.sim.parts] or list(self.roles.settings)
        return [p for p in pool if p in self.roles.settings or p in self.roles.toggles or p == self.roles.duration_part]

    # ----- sampling
    def sample(self, rng: random.Random, template: Template) -> dict[str, Any]:
        """One verified task record (without ids) from `template`; raises NotApplicable to redraw."""
        start = self._start_state(rng, template)
        draft = Draft(start, [], {"appliance": self.display, **{k: rng.choice(v) for k, v in self.templates.words.items()}},
                      {})
        obj = rng.choice([o for o, locs in self.roles.inside.items() if locs]) if any(self.roles.inside.values()) else None
        for op in template.skeleton:
            getattr(self, f"_op_{op}")(rng, template, draft, obj)
        if not draft.actions:
            raise NotApplicable("nothing to do")
        return self._record(template, rng, start, draft)

    def _start_state(self, rng: random.Random, template: Template) -> State:
        sim = self.sim
        program = self.hag.program
        for _ in range(20):
            state = sim.random_steps(rng, rng.randint(0, 5))
            if program is not None and set(template.skeleton) & PROGRAM_OPS:
                if state[sim.index[program.status]] not in ("idle", "finished"):
                    continue
            if self.roles.lock and state[sim.index[self.roles.lock]] == "on" and "unlock" not in template.skeleton:
                continue
            if sim.held_object(state) is not None:
                continue
            return state
        raise NotApplicable("no suitable start state")

    def _go(self, draft: Draft, comp: str, value: Any, *, keep: bool = True) -> None:
        try:
            actions, draft.state = self.compiler.achieve(draft.state, comp, value)
        except CompileError as err:
            raise NotApplicable(err.message) from None
        draft.actions += actions
        if keep:
            draft.conditions[comp] = value
        if not self.sim.satisfies(draft.state, draft.conditions):
            raise NotApplicable("a later step undid an earlier one (the attributes conflict)")

    def _label(self, part: str, node: Any) -> str:
        numeric = self.sim.numerics.get(part)
        if numeric is not None:
            return numeric_words(numeric, node)
        return self.sim.parts[part].node(node).label

    def _name(self, part: str) -> str:
        if part in self.sim.numerics:
            return self.sim.variables[part].name
        return self.sim.parts[part].name

    def _options(self, comp: str, current: Any) -> list[Any]:
        """Values a task may ask `comp` for, other than `current`: a part's states, or round values of a
        numeric variable (v2)."""
        numeric = self.sim.numerics.get(comp)
        if numeric is not None:
            return [v for v in round_values(numeric) if v != current]
        return [n.id for n in self.sim.parts[comp].nodes if n.id != current]

    def _positions(self, comp: str) -> list[Any]:
        """The ordered positions `adjust` steps through: a part's states, or a stepped variable's grid."""
        numeric = self.sim.numerics.get(comp)
        if numeric is None:
            return [n.id for n in self.sim.parts[comp].nodes]
        if numeric.entry is not None:
            raise NotApplicable("a keypad field is typed, not stepped")
        return list(numeric.grid())

    # ----- ops
    def _outside(self, obj: str) -> list[str]:
        spec = self.sim.objects[obj]
        return [loc for loc in spec.locations if not self.sim.locations[loc].inside] or list(spec.locations)

    def _op_load(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        assert obj is not None
        spec = self.sim.objects[obj]
        where = draft.state[self.sim.index[obj]]
        inside = [loc for loc in spec.locations if self.sim.locations[loc].inside]
        if where in inside:  # already loaded (a rice cooker's inner pot): nothing to carry
            draft.fill.update(object=spec.name, location=self.sim.locations[where].name,
                              source=self.sim.locations[self._outside(obj)[0]].name)
            draft.conditions[obj] = where
            return
        destination = rng.choice([loc for loc in (inside or spec.locations) if loc != where])
        draft.fill.update(object=spec.name, source=self.sim.locations[where].name,
                          location=self.sim.locations[destination].name)
        opened = [c for c in self.sim.locations[destination].access if c in self.sim.parts]
        self._go(draft, obj, destination)
        for comp in opened:  # close what was opened to reach inside (a means, not part of the goal)
            self._go(draft, comp, self.sim.parts[comp].initial, keep=False)

    def _op_unload(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        assert obj is not None
        spec = self.sim.objects[obj]
        outside = self._outside(obj)
        back = spec.initial if spec.initial in outside else outside[0]
        draft.fill.setdefault("object", spec.name)
        draft.fill.setdefault("source", self.sim.locations[back].name)
        self._go(draft, obj, back)

    def _op_settings(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        low, high = template.settings
        parts = rng.sample(list(self.roles.settings), k=rng.randint(low, min(high, len(self.roles.settings))))
        phrases = []
        for part in parts:
            current = draft.state[self.sim.index[part]]
            target = rng.choice(self._options(part, current))
            self._go(draft, part, target)
            phrases.append(f"the {self._name(part)} at {self._label(part, target)}")
        text = " and ".join(phrases)
        draft.fill["settings"] = text
        draft.fill["with_settings"] = f" with {text}" if text else ""

    def _op_duration(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        r = self.roles
        if r.duration_part:
            nodes = self.sim.parts[r.duration_part].nodes[1:]
            target = rng.choice(nodes).id
            self._go(draft, r.duration_part, target, keep=False)
            part = self.sim.parts[r.duration_part]
            label = self._label(r.duration_part, target)
            timed = part.unit in ("s", "sec", "min", "h") or part.quantity == "time"
            draft.fill["duration"] = label if timed else f"the {label} programme"
        elif r.duration_var in self.sim.numerics:
            numeric = self.sim.numerics[r.duration_var]
            current = draft.state[self.sim.index[r.duration_var]]
            target = rng.choice([v for v in duration_values(numeric) if v != current] or [None])
            if target is None:
                raise NotApplicable("no cooking time to set")
            self._go(draft, r.duration_var, target, keep=False)
            draft.fill["duration"] = format_duration(int(target))
        else:
            var = self.sim.variables[r.duration_var]
            digits = rng.choice([d for d in DIGIT_TIMES if len(d) <= var.max_length])
            self._go(draft, r.duration_var, digits, keep=False)
            draft.fill["duration"] = format_duration(int(digits[:-2] or "0") * 60 + int(digits[-2:]))

    def _op_start(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        status = self.hag.program.status
        if draft.state[self.sim.index[status]] != "running":
            self._go(draft, status, "running", keep=False)

    def _op_wait(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        self._go(draft, self.hag.program.status, "finished")

    def _op_set_part(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        part = rng.choice(self._candidate_parts(template))
        current = draft.state[self.sim.index[part]]
        target = rng.choice(self._options(part, current))
        self._go(draft, part, target)
        draft.fill.update(part=self._name(part), value=self._label(part, target))

    def _op_toggle(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        part = rng.choice(list(self.roles.toggles))
        current = draft.state[self.sim.index[part]]
        target = next(n.id for n in self.sim.parts[part].nodes if n.id != current)
        self._go(draft, part, target)
        draft.fill.update(part=self._name(part), value=self._label(part, target))

    def _op_adjust(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        part = rng.choice(self._candidate_parts(template))
        nodes = self._positions(part)
        if draft.state[self.sim.index[part]] not in nodes:
            raise NotApplicable("the setting is between positions (a partial entry)")
        here = nodes.index(draft.state[self.sim.index[part]])
        low, high = template.adjust.get("steps", [1, 2])
        steps = rng.randint(low, high)
        there = here + steps if template.adjust["direction"] == "up" else here - steps
        if not 0 <= there < len(nodes):
            raise NotApplicable("cannot move that far")
        self._go(draft, part, nodes[there])
        draft.fill.update(part=self._name(part), value=self._label(part, nodes[there]), steps=steps)

    def _op_lock(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        draft.fill["lock"] = self.sim.variables[self.roles.lock].name
        self._go(draft, self.roles.lock, "on")

    def _op_unlock(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        draft.fill["lock"] = self.sim.variables[self.roles.lock].name
        self._go(draft, self.roles.lock, "off")

    def _op_open_access(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        part = rng.choice(list(self.roles.access))
        target = next(n.id for n in self.sim.parts[part].nodes if n.id != self.sim.parts[part].initial)
        self._go(draft, part, target)
        draft.fill.update(part=self._name(part), value=self._label(part, target))

    def _op_close_access(self, rng: random.Random, template: Template, draft: Draft, obj: str | None) -> None:
        part = rng.choice(list(self.roles.access))
        self._go(draft, part, self.sim.parts[part].initial)
        draft.fill.update(part=self._name(part), value=self._label(part, self.sim.parts[part].initial))

    # ----- the record
    def _record(self, template: Template, rng: random.Random, start: State, draft: Draft) -> dict[str, Any]:
        sim = self.sim
        end, done, refusal = sim.run(start, draft.actions)
        goal = dict(draft.conditions)
        if refusal is not None or end != draft.state or not sim.satisfies(end, goal):
            reason = refusal.message if refusal else "the plan does not reach its goal"
            raise TemplateError(f"template {template.id} made a failing plan on {self.hag.id}: {reason}",
                                where=template.source, fix="fix the template's skeleton")
        text = rng.choice(template.task)
        try:
            instruction = text.format_map(draft.fill)
        except KeyError as err:
            raise NotApplicable(f"placeholder {err} unfilled") from None
        return {
            "template": template.id,
            "instruction": instruction[0].upper() + instruction[1:],
            "instruction_template": text,
            "attributes": {k: v for k, v in draft.fill.items() if k != "appliance"},
            "initial": sim.to_record(start),
            "goal": sim.to_record(end),
            "goal_conditions": {**sim.diff(start, end), **goal},
            "plan": [a.to_json() for a in draft.actions],
            "plan_text": format_plan(draft.actions),
            "steps": len(draft.actions),
        }


def duration_values(numeric: Numeric) -> list[Any]:
    """Program times a task may ask a duration variable for: the usual keypad times (30 s .. 10 min) where
    the field takes m:ss digits, else its round values above the lowest."""
    if numeric.entry == "mmss":
        values = [numeric.from_digits(d) for d in DIGIT_TIMES if len(d) <= numeric.max_digits]
        return [v for v in values if numeric.holds_value(v)]
    return [v for v in round_values(numeric) if v > numeric.min]


def numeric_words(numeric: Numeric, value: Any) -> str:
    """A numeric value as a task text says it: '60%', '350°F', '1min30s', '8:00'."""
    if isinstance(value, str):  # a partial keypad entry
        return numeric.display_text(value)
    if numeric.type == "number":
        unit = numeric.unit or ""
        return f"{numeric.text(value)}{unit}" if unit in ("%", "°C", "°F") or not unit else f"{numeric.text(value)} {unit}"
    return numeric.text(value)
