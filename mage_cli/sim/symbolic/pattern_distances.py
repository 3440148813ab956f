"""A pattern-database bound for the v2 search: exact fewest presses in an abstraction of the appliance.

The unreachability prover's abstraction (`reachability`) tracks a few components jointly (the goal's, then
those the guards of what changes them read) and lets every other component hold any value of its set. Its
joint values reachable from the start contain the projection of every state the search can reach. Here
each of its moves gets the cost a plan pays for it, and one backward search from the joint values that meet
the goal gives, for every reachable joint value, the fewest presses an abstract plan needs: a lower bound
on what any real plan from a state with that projection needs (the heuristic stays admissible).

What a move costs (`_Source.step`):
- "action": one press or other action (a press of `press(key, N)` is one of N), each time;
- "rotate": a rotation walks several edges of one part in one action, so the first costs one and the next
  ones of the same part cost nothing;
- "wait": one wait may apply several of the clock's events (the program's end, then keep-warm, a
  timer), so the first costs one and those right after cost nothing;
- "free": rules, the clock's writes when a status changes, the firings of a hold-to-repeat after its touch.
An abstract node is (joint values, the macro in progress); ending a macro is free, so the bound of a
state is its joint values' distance with no macro in progress.

Why it matters: a key that needs another key between two of its presses (a cup button that starts a
coffee and stops it; the next start needs the machine ready again) is counted exactly here, where the
per-variable bounds see one press per step. A joint value from which no abstract plan meets the goal is
a dead end for the search (its bound is `DEAD`).
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Any, Callable, Mapping, Sequence

from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.sim.symbolic.reachability import Explorer, _clause_holds, prover

PATTERN_PRODUCT = 2_000  # the product of the tracked components' domains, for the whole goal's pattern
CLAUSE_PRODUCT = 200_000  # and for one clause's (its reachable joint values are far fewer)
PATTERN_STATES = 6_000  # abstract nodes (joint values x macro) explored before a bound is given up
CLAUSE_STATES = 20_000  # the same for one clause's pattern
DEAD = 10 ** 6  # presses: no abstract plan reaches the goal from here

Macro = tuple[str, str | None] | None  # ("rotate", part) or ("wait", None) in progress, or none


@dataclass(frozen=True)
class PatternBound:
    """Fewest presses from a state to the goal in the abstraction: `table` maps the joint values of the
    state indices `indices` to presses (DEAD: none; a projection not in the table: 0, no bound)."""

    indices: tuple[int, ...]
    table: dict[tuple, int]

    def __call__(self, state: State) -> int:
        return self.table.get(tuple([state[i] for i in self.indices]), 0)


def _step(step: str, part: str | None, macro: Macro) -> tuple[int, Macro]:
    """(cost, macro after) of one abstract move of kind `step` (on `part`) taken while `macro` is in progress."""
    if step == "free":
        return 0, macro
    if step == "wait":
        return (0 if macro == ("wait", None) else 1), ("wait", None)
    if step == "rotate":
        key = ("rotate", part)
        return (0 if macro == key else 1), key
    return 1, None


def choose_pattern(sim: Simulator, seeds: Sequence[str], limit: int) -> list[str]:
    """The components tracked jointly: the `seeds` (goal components), then one at a time the one the guards
    of what changes the tracked ones read most, those the same sources also write first (a key that starts
    a coffee needs the machine ready and leaves it busy: the status), while the product of the domains
    stays within `limit`."""
    proofs = prover(sim)
    pattern: list[str] = []
    size = 1
    for comp in seeds:
        if proofs._trackable(comp) and size * proofs._size(comp) <= limit:
            pattern.append(comp)
            size *= proofs._size(comp)
    order = {c: i for i, c in enumerate(sim.components)}
    while True:
        scores: dict[str, list[int]] = {}
        for src in proofs.sources:
            written = {c for c, _ in src.assigns} | {c for c, _, _ in src.moves}
            if not written & set(pattern):
                continue
            reads = {c for c, _ in src.guard} | {c for lock in src.locks for c in lock.when}
            for comp in reads - set(pattern):
                score = scores.setdefault(comp, [0, 0])
                score[0] += comp in written
                score[1] += 1
        fitting = [c for c in scores if c in order and proofs._trackable(c) and size * proofs._size(c) <= limit]
        if not fitting:
            return pattern
        best = max(fitting, key=lambda c: (scores[c][0], scores[c][1], -order[c]))
        pattern.append(best)
        size *= proofs._size(best)


def pattern_bound(sim: Simulator, start: State, goal: Mapping[str, Any], *,
                  clauses: bool = False) -> Callable[[State], int] | None:
    """The pattern-database bound of `goal` for searches from `start`, over a pattern grown from all the
    goal's components; with `clauses`, the largest of the bounds over patterns grown from each clause
    alone instead (its keys and what they need, tracked more closely, with more joint values). None when
    none could be built."""
    proofs = prover(sim)
    if proofs.unmodelled is not None or not goal:
        return None
    comps = [c for c in sim.components if c in goal]
    seeds = [([c], CLAUSE_PRODUCT, CLAUSE_STATES) for c in comps] if clauses else \
        [(comps, PATTERN_PRODUCT, PATTERN_STATES)]
    tried: list[list[str]] = []
    bounds = []
    for seed, product, states in seeds:
        pattern = choose_pattern(sim, seed, product)
        while pattern and pattern not in tried:  # too many joint values: drop the last component added
            tried.append(pattern)
            bound = _pattern_bound(sim, start, goal, pattern, states)
            if bound is not None:
                bounds.append(bound)
                break
            pattern = pattern[:-1] if len(pattern) > len(seed) else []
    if not bounds:
        return None
    if len(bounds) == 1:
        return bounds[0]
    return lambda state: max(bound(state) for bound in bounds)


def _pattern_bound(sim: Simulator, start: State, goal: Mapping[str, Any], pattern: list[str],
                   states: int) -> PatternBound | None:
    """The bound over one pattern, or None when it tracks none of the goal's clauses or has more than
    `states` nodes."""
    proofs = prover(sim)
    tracked = [(i, spec) for i, comp in enumerate(pattern) for c, spec in goal.items() if c == comp]
    if not tracked:
        return None
    value_set = proofs.value_sets(start)
    explorer = Explorer(proofs.compile(pattern, value_set))
    kinds = [(move.source.step, move.source.part) for move in explorer.moves]
    first = (tuple(start[sim.index[c]] for c in pattern), None)
    ids: dict[tuple, int] = {first: 0}
    nodes: list[tuple] = [first]
    preds: list[list[tuple[int, int]]] = [[]]  # node -> (predecessor, cost)
    for here, (values, macro) in enumerate(nodes):
        targets = [((values, None), 0)] if macro is not None else []  # ending the macro costs nothing
        for nxt, k in explorer.successors(values):
            cost, after = _step(*kinds[k], macro)
            if nxt != values or after != macro:
                targets.append(((nxt, after), cost))
        for key, cost in targets:
            there = ids.get(key)
            if there is None:
                if len(nodes) >= states:
                    return None
                there = ids[key] = len(nodes)
                nodes.append(key)
                preds.append([])
            preds[there].append((here, cost))
    at = {c: i for i, c in enumerate(pattern)}
    reached = list(dict.fromkeys(values for values, _ in nodes))
    settled = set(proofs.settled(reached, at, value_set))
    dist = [DEAD] * len(nodes)
    queue: deque[int] = deque()
    for i, (values, _) in enumerate(nodes):
        if values in settled and all(_clause_holds(values[j], spec) for j, spec in tracked):
            dist[i] = 0
            queue.append(i)
    while queue:  # 0-1 breadth-first, backwards
        here = queue.popleft()
        for prev, cost in preds[here]:
            total = dist[here] + cost
            if total < dist[prev]:
                dist[prev] = total
                (queue.append if cost else queue.appendleft)(prev)
    table = {values: dist[i] for i, (values, macro) in enumerate(nodes) if macro is None}
    return PatternBound(tuple(sim.index[c] for c in pattern), table)
