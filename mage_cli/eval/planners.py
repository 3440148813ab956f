"""Planners, one registry: the small interface every track uses, and the built-in random and oracle.

A planner answers three kinds of query with text, as a model would: a full plan (open loop), the next
action (closed loop and sequential), a box (part grounding). Answers are parsed and scored by the
tracks, so a planner never needs to be well-formed to be evaluated.

A grounding answer is `[x1, y1, x2, y2]` in pixels of the query image, optionally with a confidence for
the ranked mAP@0.5: a fifth number, `[x1, y1, x2, y2, 0.83]`, or a number right after the box on the same
line, `[x1, y1, x2, y2] 0.83`. Without one the confidence is 1.0, and boxes of equal confidence rank in
query order. An answer without a box scores IoU 0 and counts as a missed part.

A planner that reads observation images sets `uses_images = True` (the default when the attribute is
missing); the tracks then render the states it is shown. Random and oracle read the true state instead,
so they set it False and evaluation never renders for them.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol, runtime_checkable

from mage_cli.errors import MageError
from mage_cli.hag.model import Hag
from mage_cli.plan.action import Action
from mage_cli.plan.goal import GOAL_KEY
from mage_cli.plan.text import format_plan, parse_plan
from mage_cli.registry import Registry
from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.sim.symbolic.goal_search import plan_for_goal
from mage_cli.sim.symbolic.search import shortest_plan


@dataclass(frozen=True)
class PlanQuery:
    """Open-loop input: the manual, the first observation, the instruction, the action set."""

    hag: Hag
    instruction: str
    manual_pages: tuple[str, ...] = ()      # page text, one string per page
    manual_images: tuple[str, ...] = ()     # page image paths
    observation: str | None = None          # image path of the initial state, when rendered
    initial: dict[str, Any] = field(default_factory=dict)  # the true state (for simulator-backed planners)
    goal: dict[str, Any] = field(default_factory=dict)     # hidden goal (only the oracle may read it)


@dataclass(frozen=True)
class StepQuery:
    """Closed-loop input: the task, the reference plan, what was executed, the current observation."""

    hag: Hag
    instruction: str
    reference_plan: str
    history: tuple[str, ...]
    manual_pages: tuple[str, ...] = ()
    manual_images: tuple[str, ...] = ()
    observation: str | None = None
    initial: dict[str, Any] = field(default_factory=dict)
    state: dict[str, Any] = field(default_factory=dict)    # the true current state
    goal: dict[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class GroundQuery:
    """Part-grounding input: manual pages, an observation image and a part name; answer a box."""

    hag: Hag
    part: str                                # the part's name, as the manual calls it
    image: str                               # observation image path
    size: tuple[int, int] = (224, 224)
    manual_pages: tuple[str, ...] = ()
    manual_images: tuple[str, ...] = ()
    truth: tuple[float, ...] = ()            # the true box (only the oracle may read it)


@runtime_checkable
class Planner(Protocol):
    """What a planner implements; `ground` may raise PlannerError when unsupported."""

    name: str
    uses_images: bool

    def plan(self, query: PlanQuery) -> str: ...

    def next_action(self, query: StepQuery) -> str: ...


class PlannerError(MageError):
    """A planner cannot serve a query (not supported, endpoint down, ...)."""


planners: Registry[Callable[..., Planner]] = Registry("planners", "planner")


def get_planner(name: str, **options: Any) -> Planner:
    """The planner called `name`, built with `options` (did-you-mean on unknown names)."""
    return planners.get(name)(**options)


class _Cache:
    def __init__(self) -> None:
        self._sims: dict[str, Simulator] = {}

    def sim(self, hag: Hag) -> Simulator:
        if hag.id not in self._sims:
            self._sims[hag.id] = Simulator(hag)
        return self._sims[hag.id]


class RandomPlanner(_Cache):
    """Valid random actions: a random walk as long as the reference (open loop), one valid action (closed loop)."""

    name = "random"
    uses_images = False

    def __init__(self, seed: int = 0, length: int = 8) -> None:
        super().__init__()
        self.seed = seed
        self.length = length

    def _rng(self, *key: Any) -> random.Random:
        return random.Random(f"random-planner:{self.seed}:{key}")

    def plan(self, query: PlanQuery) -> str:
        """A random valid action sequence from the initial state."""
        sim = self.sim(query.hag)
        rng = self._rng(query.hag.id, query.instruction)
        state, actions = sim.from_dict(query.initial), []
        for _ in range(self.length):
            options = list(sim.successors(state))
            if not options:
                break
            action, state = options[rng.randrange(len(options))]
            actions.append(action)
        return format_plan(actions)

    def ground(self, query: GroundQuery) -> str:
        """A random box inside the image."""
        # the image's file name, not its path: a seed must not depend on where the bench folder lies
        rng = self._rng(query.hag.id, query.part, query.image.replace("\\", "/").rsplit("/", 1)[-1])
        w, h = query.size
        x1, y1 = rng.uniform(0, w * 0.8), rng.uniform(0, h * 0.8)
        return f"[{x1:.0f}, {y1:.0f}, {rng.uniform(x1 + 1, w):.0f}, {rng.uniform(y1 + 1, h):.0f}]"

    def next_action(self, query: StepQuery) -> str:
        """One random valid action from the current state."""
        sim = self.sim(query.hag)
        options = list(sim.successors(sim.from_dict(query.state)))
        if not options:
            return "wait(1s)"
        rng = self._rng(query.hag.id, query.instruction, len(query.history))
        return str(options[rng.randrange(len(options))][0])


class OraclePlanner(_Cache):
    """The simulator's shortest plans from the true state: scores 100% on every simulator metric.

    Searches are memoised per appliance: a repeated query (the sequential track asks the open-loop
    plans again) is answered from memory, and every state along a computed plan remembers the rest of
    it, so `next_action` keeps following a plan it already found (any suffix of a shortest plan is a
    shortest plan from where it starts). `plan` answers only from exact repeats, so open-loop answers
    never depend on which other queries ran before."""

    name = "oracle"
    uses_images = False

    def __init__(self) -> None:
        super().__init__()
        self._exact: dict[tuple[Any, ...], tuple[Action, ...]] = {}
        self._suffix: dict[tuple[Any, ...], tuple[Action, ...]] = {}

    def shortest(self, sim: Simulator, state: State, goal: dict[str, Any], *, continuing: bool = False) -> list[Action]:
        """A shortest plan from `state` to `goal` (memoised; `continuing` also accepts a remembered suffix)."""
        if GOAL_KEY in goal:  # an extended goal (docs/hag-format.md, Goals): planned afresh from `state`
            return plan_for_goal(sim, state, goal)
        key = (sim.hag.id, state, tuple(sorted(goal.items(), key=lambda kv: kv[0])))
        found = self._exact.get(key)
        if found is None and continuing:
            found = self._suffix.get(key)
        if found is None:
            found = self._exact[key] = tuple(shortest_plan(sim, state, goal))
            for k, here in enumerate(sim.trajectory(state, found).states[1:]):
                self._suffix.setdefault(key[:1] + (here,) + key[2:], found[k + 1:])
        return list(found)

    def ground(self, query: GroundQuery) -> str:
        """The true box."""
        return "[" + ", ".join(f"{v:g}" for v in query.truth) + "]"

    def plan(self, query: PlanQuery) -> str:
        """A shortest plan from the initial state to the hidden goal."""
        sim = self.sim(query.hag)
        return format_plan(self.shortest(sim, sim.from_dict(query.initial), query.goal))

    def next_action(self, query: StepQuery) -> str:
        """While the history follows the reference plan: back onto it if the state left it, else its next
        step. Otherwise (execution already diverged): the first step of a shortest plan to the goal."""
        sim = self.sim(query.hag)
        state = sim.from_dict(query.state)
        reference = [str(a) for a in parse_plan(query.reference_plan)]
        done = len(query.history)
        if list(query.history) == reference[:done] and done < len(reference):
            expected, _, refusal = sim.run(sim.from_dict(query.initial), parse_plan("\n".join(reference[:done])))
            if refusal is None:
                if state == expected:
                    return reference[done]
                return str(self.shortest(sim, state, sim.to_dict(expected), continuing=True)[0])
        rest = self.shortest(sim, state, query.goal, continuing=True)
        return str(rest[0]) if rest else "wait(1s)"


planners.register("random", RandomPlanner)
planners.register("oracle", OraclePlanner)
# Lazy references: those modules import this one (for the query types), and `hf` needs torch, so they
# are imported only when asked for.
planners.register("openai", "mage_cli.eval.openai_planner:OpenAIPlanner")
planners.register("hf", "mage_cli.train.planner:HFPlanner")
