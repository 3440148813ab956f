""""Try it": the symbolic simulator on the draft as reviewed so far, to see that the appliance behaves.

`TryIt.load` builds `Simulator(load_hag_dict(...))` on the current document whenever it changed, keeping
the state it was in where the new simulator still has those values. A draft's missing `split` does not
matter to the simulator, but its state layer does, so the draft is checked as one that lacks nothing;
until it passes, `error` says what is missing. Actions are the simulator's candidates in the current
state grouped by part (`mage sim` applies the same texts), and a goal is planned as `mage plan` does:
clauses `name=value` joined by `;`, resolved by `Simulator.resolve_condition`, then `shortest_plan`.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import Any

from mage_cli.errors import GoalUnreachableError, MageError, PlanBudgetError, ReviewError
from mage_cli.hag.display import display_lines
from mage_cli.hag.io import load_hag_dict
from mage_cli.hag.validate import check_hag
from mage_cli.review.outcome import where
from mage_cli.plan.text import format_action
from mage_cli.sim.symbolic.engine import Simulator
from mage_cli.sim.symbolic.search import shortest_plan

MAX_ACTIONS_PER_PART = 12  # a keypad field offers a press count per digit: the first ones are enough to try
PLAN_MAX_STATES = 20_000
PLAN_TIME_LIMIT_S = 5.0  # the page waits for the answer


@dataclass(frozen=True)
class PlanResult:
    """A goal's verdict: `plan` (the lines), `unreachable`, `unknown` (the budget ran out) or `error`."""

    goal: str
    verdict: str
    lines: tuple[str, ...] = ()
    message: str = ""


@dataclass(frozen=True)
class TryView:
    """What the Try-it panel shows."""

    error: str | None
    state: tuple[tuple[str, Any], ...] = ()
    displays: tuple[tuple[str, str, str], ...] = ()
    actions: tuple[tuple[str, tuple[str, ...]], ...] = ()
    message: str = ""
    plan: PlanResult | None = None
    steps: tuple[str, ...] = field(default_factory=tuple)


def simulator_for(data: dict[str, Any]) -> Simulator:
    """The simulator of a document under review (ReviewError naming the first gap while its layers are not
    complete yet)."""
    doc = copy.deepcopy(data)
    if isinstance(doc.get("draft"), dict):
        doc["draft"]["lacks"] = []  # the simulator needs every layer: check the draft as one that lacks none
    doc.setdefault("split", "train")  # hag_from_dict reads a split; the simulator never uses it
    problems = check_hag(doc)
    if problems:
        more = f" (and {len(problems) - 1} more)" if len(problems) > 1 else ""
        raise ReviewError(problems[0].message + more, where=where(doc, problems[0].path),
                          fix="complete that item (Edit, e.g. its states), then try again")
    return Simulator(load_hag_dict(doc, source="the draft"))


def split_goal(text: str) -> list[str]:
    """The clauses of a goal typed as `door=open; status=running` (or one per line)."""
    return [c.strip() for c in text.replace("\n", ";").split(";") if c.strip()]


class TryIt:
    """The simulator, its current state and the last message, kept across requests of one page."""

    def __init__(self) -> None:
        self._data: dict[str, Any] | None = None
        self._sim: Simulator | None = None
        self._state: Any = None
        self._error: str | None = None
        self._message = ""
        self._plan: PlanResult | None = None
        self._steps: list[str] = []

    def load(self, data: dict[str, Any]) -> None:
        """Follow the document (rebuilt only when it is another object than last time)."""
        if data is self._data:
            return
        self._data = data
        old = self._sim.to_dict(self._state) if self._sim is not None else {}
        try:
            sim = simulator_for(data)
        except MageError as err:
            self._sim, self._state, self._error = None, None, err.one_line()
            return
        self._sim, self._error = sim, None
        try:
            self._state = sim.from_dict({k: v for k, v in old.items() if k in sim.index})
        except MageError:  # a value the edited part no longer has: start over
            self._state, self._steps = sim.initial_state(), []
        self._plan = None

    def reset(self) -> None:
        """Back to the initial state."""
        if self._sim is not None:
            self._state = self._sim.initial_state()
        self._message, self._plan, self._steps = "back to the initial state", None, []

    def apply(self, text: str) -> str:
        """Apply one action (plan text, e.g. `open(oven door)`); the message says what happened."""
        if self._sim is None:
            self._message = self._error or "nothing to try yet"
            return self._message
        try:
            result = self._sim.apply(self._state, text)
        except MageError as err:
            self._message = f"{text}: {err.one_line()}"
            return self._message
        if result.ok:
            changed = self._sim.diff(self._state, result.state)
            self._state = result.state
            self._steps.append(text)
            what = ", ".join(f"{k}={v}" for k, v in changed.items()) or "nothing changed"
            self._message = f"{text}: {what}"
        else:
            self._message = f"{text} refused ({result.refusal.kind}): {result.refusal.message}"
        return self._message

    def plan(self, goal: str) -> PlanResult:
        """A shortest plan from the current state to `goal`, or the verdict why there is none."""
        if self._sim is None:
            self._plan = PlanResult(goal, "error", message=self._error or "nothing to try yet")
            return self._plan
        clauses = split_goal(goal)
        if not clauses:
            self._plan = PlanResult(goal, "error", message="write a goal such as door=open; status=running")
            return self._plan
        try:
            target = dict(self._sim.resolve_condition(c) for c in clauses)
            actions = shortest_plan(self._sim, self._state, target, max_expansions=PLAN_MAX_STATES,
                                    time_limit=PLAN_TIME_LIMIT_S)
        except GoalUnreachableError as err:
            self._plan = PlanResult(goal, "unreachable", message=f"{err.condition}: {err.why}")
        except PlanBudgetError as err:
            self._plan = PlanResult(goal, "unknown", message=f"the {err.budget} budget ran out after {err.states} "
                                                             f"expanded states and {err.seconds:.1f} s")
        except MageError as err:
            self._plan = PlanResult(goal, "error", message=err.one_line())
        else:
            lines = tuple(format_action(a) for a in actions)
            self._plan = PlanResult(goal, "plan", lines, "the goal holds already" if not lines
                                    else f"{len(lines)} step(s) from the current state")
        return self._plan

    def view(self) -> TryView:
        """The panel's content now."""
        sim = self._sim
        if sim is None:
            return TryView(error=self._error or "nothing to try yet", message=self._message, plan=self._plan)
        values = sim.to_dict(self._state)
        displays = tuple((p.name, *display_lines(sim.hag, p, values)) for p in sim.hag.parts if p.type == "display")
        groups: dict[str, list[str]] = {}
        for action in sim.candidate_actions(self._state):
            owner = "time" if action.name == "wait" or not action.args else str(action.args[0])
            texts = groups.setdefault(owner, [])
            if len(texts) < MAX_ACTIONS_PER_PART:
                texts.append(format_action(action))
        return TryView(error=None, state=tuple(values.items()), displays=displays,
                       actions=tuple((k, tuple(v)) for k, v in groups.items()), message=self._message,
                       plan=self._plan, steps=tuple(self._steps))
