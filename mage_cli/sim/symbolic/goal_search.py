"""Shortest plans for extended goals (alternatives, value lists, free components, ordering constraints).

A plain goal (one set of end conditions) goes to `search.shortest_plan` unchanged. Any other goal is
planned by A* (`search.best_first`) over the product of the simulator's states and the goal's
`Monitor` flags (which ordering constraints are still pending, met or broken): a product state is
(state, flags), a step's flags follow every state the step passes through (each press of a
`press(key, N)`, each action of a typed entry), and a product state whose every alternative is broken is
dropped. The goal test is `Monitor.accepts`. So the search is exact on the goal's semantics, and the
cost measure is the planner's: lines for v1 HAGs, presses (then lines) for schema_version 2.

The heuristic is the minimum over the alternatives still alive of the largest of: the planner's bound
for the alternative's end conditions, and for each pending constraint `A before B` the bound for A and B
together (some later state must meet both). Every one of these states is still ahead of the plan, so each
bound is a lower bound and the heuristic stays admissible. Value lists and other specs the bounds do not
read (lists off numeric variables, `not`) are left out of the bounds, which only weakens them.

Successors are every candidate action (`Simulator.candidate_actions` restricted to what can influence the
goal's components) and, for v2, the numeric planner's jumps (`press(key, N)`) and typed entries;
several actions reaching the same state are all kept when they reach it with different flags.
"""

from __future__ import annotations

import time

from typing import Any, Hashable, Iterator, Mapping

from mage_cli.errors import SearchLimitError
from mage_cli.plan.action import Action
from mage_cli.plan.goal import BROKEN, PENDING, Goal, GoalError, Monitor, merge_conditions, step_states
from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.sim.symbolic.numeric_search import (PRESS, NumericPlanner, _merge_presses, independent_groups,
                                                  numeric_moves, numeric_planner, press_bound, presses)
from mage_cli.sim.symbolic.search import DEFAULT_MAX_EXPANSIONS, _abstraction, _heuristic_for, best_first, shortest_plan

Node = tuple[State, tuple[int, ...]]  # (simulator state, monitor flags)
Step = tuple[Action, ...]


def plan_for_goal(sim: Simulator, start: State, goal: Goal | Mapping[str, Any], *,
                  max_expansions: int = DEFAULT_MAX_EXPANSIONS, time_limit: float | None = None) -> list[Action]:
    """A shortest plan from `start` whose trajectory meets `goal` (a Goal or its JSON form); deterministic.
    The verdicts are `shortest_plan`'s: a plan, `GoalUnreachableError` or `PlanBudgetError`."""
    goal = Goal.from_json(goal, where=sim.hag.id)
    plain = goal.plain
    if plain is not None:
        return shortest_plan(sim, start, plain, max_expansions=max_expansions, time_limit=time_limit)
    try:
        monitor = Monitor(sim, goal)
    except GoalError as err:  # the planner's error for an unknown component, as shortest_plan raises it
        raise SearchLimitError(err.message, where=err.where, fix=err.fix) from None
    flags = monitor.step(monitor.none_pending, start)
    if monitor.accepts(flags, start):
        return []
    if not monitor.alive(flags):
        raise SearchLimitError("the goal's ordering is already broken in the start state", where=sim.hag.id,
                               fix="an 'A before B' whose B holds at the start needs A there too")
    search = _GoalSearch(sim, goal, monitor)
    deadline = None if time_limit is None else time.monotonic() + time_limit
    steps = best_first(sim, (start, flags), search.is_goal, search.h, search.successors, search.abstract,
                       max_expansions, deadline=deadline)
    actions = [action for step in steps for action in step]
    if sim.hag.counts_presses:  # one line per run of presses of one key: the same presses, so the same states
        return _merge_presses(sim, start, actions)
    return actions


class _GoalSearch:
    """The product search's functions for one goal (bounds, successors, abstraction)."""

    def __init__(self, sim: Simulator, goal: Goal, monitor: Monitor) -> None:
        self.sim, self.goal, self.monitor = sim, goal, monitor
        self.presses = sim.hag.counts_presses
        comps = goal.components()
        self.relevant = sim.relevance(comps)
        self.key = _abstraction(sim, {c: None for c in comps})
        self.lines = _heuristic_for(sim)
        self.planner: NumericPlanner | None = numeric_planner(sim) if self.presses else None
        # per alternative: the condition sets whose bounds the heuristic takes: the end conditions, and
        # per distinct B of its constraints `A before B`, B with every such A (they are judged in one
        # state, B's first; where they cannot be merged, B alone)
        self.targets: list[list[tuple[int | None, dict[str, Any]]]] = []
        for i, alt in enumerate(goal.alternatives):
            sets: list[tuple[int | None, dict[str, Any]]] = [(None, self._readable(alt.conditions))]
            groups: dict[tuple, tuple[int, dict[str, Any]]] = {}
            for slot, item in zip(monitor.slots[i], alt.order):
                key = tuple(sorted((c, repr(v)) for c, v in item.before.items()))
                first, conds = groups.get(key, (slot, dict(item.before)))
                try:
                    conds = merge_conditions(conds, item.holds)
                except GoalError:
                    pass
                groups[key] = (first, conds)
            sets += [(slot, self._readable(conds)) for slot, conds in groups.values()]
            self.targets.append(sets)
        # goal mappings for the numeric shortcuts (one spec per component each)
        self.shortcut_goals = _spec_layers([conds for sets in self.targets for _, conds in sets])

    def _readable(self, conds: Mapping[str, Any]) -> dict[str, Any]:
        """The clauses the bounds can read: values, and any spec on a numeric variable."""
        numerics = self.sim.numerics
        out = {}
        for comp, spec in conds.items():
            if comp in numerics:  # the numeric planner reads a list as a comparison: one of
                out[comp] = {"in": list(spec)} if isinstance(spec, (list, tuple)) else spec
            elif spec.__class__ not in (dict, list, tuple):
                out[comp] = spec
        return out

    # ----- best_first's functions
    def is_goal(self, node: Node) -> bool:
        """Whether the product state meets the goal."""
        return self.monitor.accepts(node[1], node[0])

    def abstract(self, node: Node) -> Hashable:
        """The search key: the simulator state's abstraction and the flags."""
        return self.key(node[0]), node[1]

    def h(self, node: Node) -> float:
        """Admissible bound on the cost still needed (see the module docstring)."""
        state, flags = node
        best = None
        for i in self.monitor.alive(flags):
            need = 0
            for slot, conds in self.targets[i]:
                if slot is None or flags[slot] == PENDING:
                    need = max(need, self._bound(state, conds))
            best = need if best is None else min(best, need)
        return best if best is not None else float("inf")

    def _bound(self, state: State, conds: dict[str, Any]) -> int:
        if not conds:
            return 0
        if self.planner is None:
            return self.lines(state, conds)
        return press_bound(self.planner, self.lines, state, independent_groups(self.planner.touch, conds), conds)

    def successors(self, node: Node) -> Iterator[tuple[Step, Node, int]]:
        """(actions, next product state, cost): the cheapest way found to each next product state."""
        state, flags = node
        best: dict[Node, tuple[int, Step]] = {}
        for actions, nxt in self._moves(state):
            after = self._advance(flags, state, actions, nxt)
            if (nxt, after) == node or not self.monitor.alive(after):
                continue
            cost = sum(PRESS * presses(a) + 1 for a in actions) if self.presses else len(actions)
            if (nxt, after) not in best or cost < best[(nxt, after)][0]:
                best[(nxt, after)] = (cost, actions)
        for nxt_node, (cost, actions) in best.items():
            yield actions, nxt_node, cost

    def _moves(self, state: State) -> Iterator[tuple[Step, State]]:
        sim = self.sim
        for action in sim.candidate_actions(state, self.relevant):
            result = sim.apply(state, action)
            if result.ok:
                yield (action,), result.state
        if self.planner is None:
            return
        for goal in self.shortcut_goals:
            yield from numeric_moves(sim, self.planner, state, self.relevant, goal)

    def _advance(self, flags: tuple[int, ...], state: State, actions: Step, end: State) -> tuple[int, ...]:
        """The flags after a step, following every state it passes through."""
        if PENDING not in flags:
            return flags
        step = self.monitor.step
        current = state
        for k, action in enumerate(actions):
            last = end if k == len(actions) - 1 else None
            for visited in step_states(self.sim, current, action, last):
                flags = step(flags, visited)
                if BROKEN in flags and not self.monitor.alive(flags):
                    return flags
            current = visited
        return flags


def _spec_layers(condition_sets: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """Goal mappings for the numeric shortcuts: layer k holds each component's k-th distinct spec (the
    shortcut finders read one spec per component)."""
    specs: dict[str, list[Any]] = {}
    for conds in condition_sets:
        for comp, spec in conds.items():
            if spec not in specs.setdefault(comp, []):
                specs[comp].append(spec)
    depth = max((len(v) for v in specs.values()), default=0)
    return [{c: v[k] for c, v in specs.items() if k < len(v)} for k in range(depth)] or [{}]


def goal_distance(sim: Simulator, start: State, goal: Goal | Mapping[str, Any], **kwargs: Any) -> int:
    """Length (lines) of a shortest plan for `goal` from `start`."""
    return len(plan_for_goal(sim, start, goal, **kwargs))


