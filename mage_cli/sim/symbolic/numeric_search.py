"""Shortest plans in presses for schema_version 2 HAGs: numeric variables are reached by arithmetic.

A v2 plan is measured in presses, as a user counts them: `press(part, N)` is N presses, every other
action one; among plans with the fewest presses the one with the fewest lines wins. The search is A*
over the simulator's own successors, with three additions that keep it small without losing optimality:

- **Jumps**: for a key whose effect moves a numeric variable (inc/dec/add), `press(key, N)` with N
  computed from the numeric distance to each value that matters (the goal's value or range, the bounds
  of every condition on the variable), walking the range both ways with wrap or clamp. One successor,
  N presses.
- **Typed entries**: for a keypad field, the digits that turn the field into a value that matters are
  computed (shortest digit string extending what is typed), and pressed as one successor.
- **A numeric heuristic**: presses still needed for each numeric goal clause, as a breadth-first search
  over that one variable's values with every effect any control has on it and no guard (a relaxation, so
  the bound is admissible), cut off at a budget of values (the depth reached is still a lower bound).

Single presses stay among the successors, so every plan the appliance allows is still in the search
space: jumps and typed entries are shortcuts with exactly the cost of their presses.
"""

from __future__ import annotations

import heapq
import itertools
from collections import deque
from functools import lru_cache
from typing import Any, Callable, Hashable, Iterator, Mapping, Sequence

from mage_cli.errors import SearchLimitError
from mage_cli.hag.conditions import value_matches
from mage_cli.hag.numeric import Numeric, NumericValueError
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import Relevance, Simulator, State

PRESS = 1024  # the cost of one press; each plan line adds 1, so fewer lines break ties between equal presses
BOUND_BUDGET = 600  # values one heuristic search may visit before it settles for the depth reached

BIG = 10 ** 6  # "no bound known"
Spec = Any  # a goal or condition spec: a value, or a numeric comparison mapping


def presses(action: Action) -> int:
    """How many presses an action is: N for `press(part, N)`, one for every other action."""
    return int(action.args[1]) if action.name == "press" else 1


def _matches(value: Any, spec: Spec) -> bool:
    return value_matches(value, spec) if spec.__class__ is dict else value == spec


def _spec_key(spec: Spec) -> Hashable:
    if isinstance(spec, dict):
        return tuple(sorted((k, _spec_key(v)) for k, v in spec.items()))
    if isinstance(spec, (list, tuple)):
        return tuple(_spec_key(v) for v in spec)
    return spec


class NumericPlanner:
    """What the v2 search knows about a HAG's numeric variables: the keys that move them, the values that
    matter to its conditions, and the relaxed per-variable distances."""

    def __init__(self, sim: Simulator) -> None:
        self.sim = sim
        self.numerics = sim.numerics
        # variable -> relaxed one-press operations ("shift", k) | ("add", a) | ("digit", d) | ("const", c)
        self.ops: dict[str, list[tuple[str, Any]]] = {v: [] for v in self.numerics}
        # values a rule or the program's end gives a variable without a press of their own
        self.free: dict[str, set[Any]] = {v: set() for v in self.numerics}
        for part in sim.hag.parts:
            for edge in part.edges:
                effects = edge.effects
                for comp, value in effects.set.items():
                    if comp in self.ops:
                        self.ops[comp].append(("const", value))
                for comp, steps in effects.shift.items():
                    self.ops[comp].append(("shift", steps))
                for comp, amount in effects.add.items():
                    self.ops[comp].append(("add", amount))
                for comp, digits in effects.append.items():
                    if comp in self.ops:
                        self.ops[comp].append(("digit", digits))
                for comp in effects.clear:
                    if comp in self.ops:
                        self.ops[comp].append(("const", sim.variables[comp].initial))
        others = [rule.effects for rule in sim.hag.rules]
        if sim.hag.program is not None:
            others.append(sim.hag.program.on_finish)
        for effects in others:
            for comp in effects.touched() & set(self.numerics):
                if comp in effects.set:
                    self.free[comp].add(effects.set[comp])
                elif comp in effects.clear:
                    self.free[comp].add(sim.variables[comp].initial)
                else:
                    self.free[comp].add(None)  # arithmetic in a rule: no value to start from, bound 0
        self.ops = {comp: list(dict.fromkeys(ops)) for comp, ops in self.ops.items()}
        self.thresholds: dict[str, list[Spec]] = {v: [] for v in self.numerics}
        for cond in _conditions(sim):
            for comp, spec in cond.items():
                if comp in self.thresholds:
                    self.thresholds[comp] += [spec, {"not": spec}]
        self._bounds: dict[tuple, int] = {}
        self._suffixes: dict[tuple, str | None] = {}
        self.group = _independent_groups(sim)

    # ----- the heuristic
    def bound(self, state: State, goal: Mapping[str, Spec]) -> int:
        """Presses still needed for the numeric clauses of `goal` (a lower bound: the max over clauses)."""
        best = 0
        for comp, spec in goal.items():
            if comp not in self.numerics:
                continue
            value = state[self.sim.index[comp]]
            if _matches(value, spec):
                continue
            key = (comp, value, _spec_key(spec))
            need = self._bounds.get(key)
            if need is None:
                need = self._relaxed_distance(comp, value, spec, self._restart(comp, spec))
                if len(self._bounds) > 200_000:
                    self._bounds.clear()
                self._bounds[key] = need
            best = max(best, need)
        return best

    def _apply_op(self, numeric: Numeric, value: Any, op: tuple[str, Any]) -> Any:
        kind, arg = op
        if kind == "shift":
            return numeric.shift(value, arg)
        if kind == "add":
            return numeric.add(value, arg)
        if kind == "digit":
            try:
                return numeric.type_digits(value, arg)
            except NumericValueError:
                return value
        return arg

    def _restart(self, comp: str, spec: Spec) -> int:
        """The fewest presses to meet `spec` after some effect set the variable to a constant (a clear, a
        set, a rule, the program's end): no plan needs more than one more press than this from any value,
        and none through a free value (a rule's) needs fewer than this."""
        key = ("restart", comp, _spec_key(spec))
        cached = self._bounds.get(key)
        if cached is not None:
            return cached
        free = self.free[comp]
        consts = [arg for kind, arg in self.ops[comp] if kind == "const"]
        best = BIG
        if None in free:
            best = 0
        else:
            for value in free:
                best = min(best, 0 if _matches(value, spec) else self._relaxed_distance(comp, value, spec, BIG))
            for value in consts:
                best = min(best, 1 + (0 if _matches(value, spec) else self._relaxed_distance(comp, value, spec, BIG)))
        self._bounds[key] = best
        return best

    def _relaxed_distance(self, comp: str, value: Any, spec: Spec, cap: int) -> int:
        """Presses from `value` to a value meeting `spec` using every operation on `comp` without guards,
        at most `cap` (a bound known by other means); when the budget of values runs out, the depth fully
        searched (still a lower bound)."""
        numeric, ops = self.numerics[comp], self.ops[comp]
        if not ops:
            return 1  # nothing presses it: only rules move it, or the goal is unreachable (search says which)
        seen = {value}
        layer = [value]
        depth = 0
        while layer:
            depth += 1
            if depth >= cap:
                return cap
            nxt: list[Any] = []
            for current in layer:
                for op in ops:
                    new = self._apply_op(numeric, current, op)
                    if new in seen:
                        continue
                    if _matches(new, spec):
                        return depth
                    seen.add(new)
                    nxt.append(new)
            if len(seen) > BOUND_BUDGET:
                return depth
            layer = nxt
        return depth  # unreachable in the relaxation: any bound is admissible; keep it finite

    # ----- the shortcuts
    def targets(self, comp: str, goal: Mapping[str, Spec]) -> list[Spec]:
        """The specs whose first satisfying value is worth jumping to: the goal's, then every condition's."""
        out = [goal[comp]] if comp in goal else []
        return out + self.thresholds[comp]

    def jumps(self, state: State, part_id: str, goal: Mapping[str, Spec]) -> Iterator[int]:
        """Press counts N >= 2 for `part_id` whose arithmetic lands on a value meeting a target spec."""
        sim = self.sim
        part = sim.parts[part_id]
        work = list(state)
        edge = sim._select(work, part, "press")  # the edge a press fires now
        if edge is None or not (edge.effects.shift or edge.effects.add):
            return
        counts: set[int] = set()
        for comp in {*edge.effects.shift, *edge.effects.add}:
            numeric = self.numerics[comp]
            specs = self.targets(comp, goal)
            if not specs:
                continue
            start = state[sim.index[comp]]
            cycle = int(round((numeric.max - numeric.min) / numeric.step)) + 2
            value, found = start, [False] * len(specs)
            for n in range(1, cycle + 1):
                new = value
                if comp in edge.effects.shift:
                    new = numeric.shift(new, edge.effects.shift[comp])
                if comp in edge.effects.add:
                    new = numeric.add(new, edge.effects.add[comp])
                if new == value or (n > 1 and new == start):
                    break  # clamped at an end, or round the ring
                value = new
                for i, spec in enumerate(specs):
                    if not found[i] and _matches(value, spec):
                        found[i] = True
                        if n >= 2:
                            counts.add(n)
                if all(found):
                    break
        yield from sorted(counts)

    def entries(self, state: State, relevant_parts: frozenset[str], goal: Mapping[str, Spec]) -> Iterator[tuple[Action, ...]]:
        """Digit sequences (two or more presses) that turn a keypad field into a value meeting a target spec."""
        sim = self.sim
        for comp, numeric in self.numerics.items():
            if numeric.entry is None:
                continue
            keys = self._digit_keys(comp, relevant_parts)
            if not keys:
                continue
            typed = numeric.digits_of(state[sim.index[comp]])
            # only the goal's value: a condition's bound is met by a shorter entry or single presses,
            # which stay in the search anyway (these sequences are shortcuts, not the only way)
            for spec in ([goal[comp]] if comp in goal else []):
                memo = (comp, typed, _spec_key(spec), tuple(sorted(keys)))
                if memo not in self._suffixes:
                    self._suffixes[memo] = _shortest_suffix(numeric, typed, spec, sorted(keys))
                suffix = self._suffixes[memo]
                if suffix is not None and len(suffix) >= 2:
                    yield tuple(Action("press", (sim.parts[keys[d]].name, 1)) for d in suffix)

    @lru_cache(maxsize=256)
    def _digit_keys(self, comp: str, relevant_parts: frozenset[str]) -> dict[str, str]:
        keys: dict[str, str] = {}
        for part in self.sim.hag.parts:
            if part.id not in relevant_parts or part.stateful:
                continue
            for edge in part.edges:
                digits = edge.effects.append.get(comp)
                if edge.action == "press" and digits is not None and len(digits) == 1:
                    keys.setdefault(digits, part.id)
        return keys


def _shortest_suffix(numeric: Numeric, typed: str, spec: Any, digits: Sequence[str]) -> str | None:
    """The shortest digits that, typed after `typed`, give a value meeting `spec` (None if none fit).
    Typing several digits at once is what typing them one by one gives: a keypad accepts each prefix of
    an entry that reads as a value in the end."""
    want = spec["eq"] if spec.__class__ is dict and set(spec) == {"eq"} else spec
    if want.__class__ is not dict:  # one value: its digits, if they extend what is typed
        if isinstance(want, str) or not numeric.holds_value(want):
            return None
        full = numeric.digits_of(want)
        if not full.startswith(typed) or len(full) == len(typed):
            return None
        suffix = full[len(typed):]
        return suffix if set(suffix) <= set(digits) else None
    frontier = [""]
    for _ in range(min(numeric.max_digits, 3)):  # a range: the shortest entry, searched up to 3 digits
        grown: list[str] = []
        for suffix in frontier:
            for d in digits:
                try:
                    value = numeric.type_digits(typed or 0, suffix + d)
                except NumericValueError:
                    continue
                if not isinstance(value, str) and _matches(value, spec):
                    return suffix + d
                grown.append(suffix + d)
        frontier = grown
    return None


def _independent_groups(sim: Simulator) -> dict[str, int]:
    """Component -> group, such that no action changes components of two groups: a part's own state and
    everything its edges' effects touch are one group; a rule joins what it touches with what it reads (an
    action that changes what a rule reads may fire it); the program's end joins its status and effects.
    An object is its own group (an object action moves one object)."""
    parent = {c: c for c in sim.components}

    def find(c: str) -> str:
        while parent[c] != c:
            parent[c] = parent[parent[c]]
            c = parent[c]
        return c

    def join(comps: set[str]) -> None:
        comps = {c for c in comps if c in parent}
        if comps:
            first = find(next(iter(sorted(comps))))
            for c in comps:
                parent[find(c)] = first

    for part in sim.hag.parts:
        touched = {part.id} if part.stateful else set()
        for edge in part.edges:
            touched |= edge.effects.touched()
        join(touched)
    for rule in sim.hag.rules:
        join(rule.effects.touched() | set(rule.when))
    program = sim.hag.program
    if program is not None:
        join(program.on_finish.touched() | {program.status})
    roots = {c: find(c) for c in sim.components}
    ids = {root: i for i, root in enumerate(dict.fromkeys(roots.values()))}
    return {c: ids[root] for c, root in roots.items()}


def _conditions(sim: Simulator) -> Iterator[Mapping[str, Any]]:
    for part in sim.hag.parts:
        for edge in part.edges:
            yield edge.when
            yield edge.requires
        yield part.lit
    for lock in sim.hag.interlocks:
        yield lock.when
    for rule in sim.hag.rules:
        yield rule.when
    for loc in sim.hag.locations:
        yield loc.access


@lru_cache(maxsize=64)
def numeric_planner(sim: Simulator) -> NumericPlanner:
    """The (cached) NumericPlanner of a simulator."""
    return NumericPlanner(sim)


def shortest_plan_in_presses(sim: Simulator, start: State, goal: Mapping[str, Spec], *, max_expansions: int,
                             lines_bound: Callable[[State, Mapping[str, Any]], int],
                             abstract: Callable[[State], Hashable]) -> list[Action]:
    """A plan from `start` meeting `goal` with the fewest presses (then the fewest lines); deterministic."""
    if sim.satisfies(start, goal):
        return []
    planner = numeric_planner(sim)
    relevant = sim.relevance(goal)
    by_group: dict[int, dict[str, Spec]] = {}
    for comp, spec in goal.items():
        by_group.setdefault(planner.group[comp], {})[comp] = spec
    groups = list(by_group.values())

    def h(state: State) -> int:
        # No action changes components of two groups, so the groups' bounds add up; within a group one
        # action may serve several clauses, so the max.
        total_presses = total_lines = 0
        for part in groups:
            plain = {c: v for c, v in part.items() if c not in planner.numerics}
            lines = lines_bound(state, plain) if plain else 0
            need = planner.bound(state, part)
            total_presses += max(lines, need)
            total_lines += max(lines, 1 if need else 0)
        return PRESS * total_presses + total_lines

    counter = itertools.count()
    best_g = {abstract(start): 0}
    parent: dict[State, tuple[State, tuple[Action, ...]]] = {}
    frontier = [(h(start), 0, next(counter), start)]
    expansions = 0
    while frontier:
        _, neg_g, _, state = heapq.heappop(frontier)
        g = -neg_g
        if g > best_g.get(abstract(state), g):
            continue
        if sim.satisfies(state, goal):
            return _merge_presses(sim, start, _path(parent, state))
        expansions += 1
        if expansions > max_expansions:
            raise SearchLimitError(f"no plan found within {max_expansions} expanded states", where=sim.hag.id,
                                   fix="raise max_expansions, or check that the goal is reachable")
        for actions, nxt, cost in _successors(sim, planner, state, relevant, goal):
            total = g + cost
            key = abstract(nxt)
            if total < best_g.get(key, total + 1):
                best_g[key] = total
                parent[nxt] = (state, actions)
                heapq.heappush(frontier, (total + h(nxt), -total, next(counter), nxt))
    raise SearchLimitError("the goal is unreachable from this state", where=sim.hag.id,
                           fix="check irreversible edges and guards, or pick another goal")


def _successors(sim: Simulator, planner: NumericPlanner, state: State, relevant: Relevance,
                goal: Mapping[str, Spec]) -> Iterator[tuple[tuple[Action, ...], State, int]]:
    """(actions, next state, cost) with the cheapest way to each next state (costs differ, so the first
    action found is not always the one to keep)."""
    best: dict[State, tuple[int, tuple[Action, ...]]] = {}

    def offer(actions: tuple[Action, ...], nxt: State) -> None:
        cost = sum(PRESS * presses(a) + 1 for a in actions)
        if nxt != state and (nxt not in best or cost < best[nxt][0]):
            best[nxt] = (cost, actions)

    for action in sim.candidate_actions(state, relevant):
        result = sim.apply(state, action)
        if result.ok:
            offer((action,), result.state)
    for part_id in relevant.parts:
        part = sim.parts[part_id]
        if part.stateful:
            continue
        for count in planner.jumps(state, part_id, goal):
            action = Action("press", (part.name, count))
            result = sim.apply(state, action)
            if result.ok:
                offer((action,), result.state)
    for actions in planner.entries(state, relevant.parts, goal):
        current = state
        for action in actions:
            result = sim.apply(current, action)
            if not result.ok:
                break
            current = result.state
        else:
            offer(actions, current)
    for nxt, (cost, actions) in best.items():
        yield actions, nxt, cost


def _path(parent: Mapping[State, tuple[State, tuple[Action, ...]]], state: State) -> list[Action]:
    steps: list[tuple[Action, ...]] = []
    while state in parent:
        state, actions = parent[state]
        steps.append(actions)
    return [action for actions in reversed(steps) for action in actions]


def _merge_presses(sim: Simulator, start: State, actions: Sequence[Action]) -> list[Action]:
    """Join consecutive presses of one part into one line when the simulator agrees it is the same plan
    (same presses, fewer lines)."""
    out: list[Action] = []
    for action in actions:
        if out and action.name == "press" and out[-1].name == "press" and out[-1].args[0] == action.args[0]:
            out[-1] = Action("press", (action.args[0], int(out[-1].args[1]) + int(action.args[1])))
        else:
            out.append(action)
    if len(out) == len(actions):
        return list(actions)
    merged, plain = sim.trajectory(start, out), sim.trajectory(start, actions)
    return out if merged.ok and merged.end == plain.end else list(actions)
