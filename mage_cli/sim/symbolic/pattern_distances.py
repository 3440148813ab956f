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
- "touch" and "repeat": a hold-to-repeat is one action, its touch (a press of the part, one) and then its
  firings (nothing more), or its firings alone (the first one);
- "free": rules, the clock's writes when a status changes.
An abstract node is (joint values, the macro in progress); ending a macro is free, so the bound of a
state is its joint values' distance with no macro in progress.

Patterns: one grown from the whole goal; later (`clauses=True`) one grown from each goal clause alone,
whose bounds add up under a cost partition: a move that several of these patterns see (the same edge of
the same key) costs each of them its share, so no press is counted twice (a wait or a rotation of one
part is shared as one move). So setting the clock and then a cooking time counts both.

Why it matters: a key that needs another key between two of its presses (a cup button that starts a
coffee and stops it; the next start needs the machine ready again) is counted exactly here, where the
per-variable bounds see one press per step. A joint value from which no abstract plan meets the goal is
a dead end for the search (its bound is `DEAD`).
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass
from typing import Any, Callable, Hashable, Mapping, Sequence

from mage_cli.sim.symbolic.engine import Simulator, State
from mage_cli.sim.symbolic.reachability import Explorer, Move, _clause_holds, prover

PATTERN_PRODUCT = 2_000  # the product of the tracked components' domains, for the whole goal's pattern
CLAUSE_PRODUCT = 200_000  # and for one clause's (its reachable joint values are far fewer)
PATTERN_STATES = 6_000  # abstract nodes (joint values x macro) explored before a bound is given up
CLAUSE_STATES = 8_000  # the same for one clause's pattern
DEAD = 10 ** 6  # presses: no abstract plan reaches the goal from here
SHARES = 60  # a press split among patterns, in whole parts (60 divides among 1 to 6 patterns evenly)

Macro = tuple[str, str | None] | None  # ("rotate" | "repeat", part) or ("wait", None) in progress, or none


@dataclass(frozen=True)
class PatternBound:
    """Fewest presses from a state to the goal in the abstraction: `table` maps the joint values of the
    state indices `indices` to presses, in the units the moves were costed in (whole presses, or shares of
    one under a cost partition; DEAD: none; a projection not in the table: 0, no bound)."""

    indices: tuple[int, ...]
    table: dict[tuple, int]

    def __call__(self, state: State) -> int:
        return self.table.get(tuple([state[i] for i in self.indices]), 0)


@dataclass
class _Graph:
    """The abstract nodes of one pattern reachable from the start, with their incoming moves."""

    pattern: list[str]
    nodes: list[tuple]  # (joint values, macro)
    preds: list[list[tuple[int, int, Hashable]]]  # node -> (predecessor, unit cost, the move's share key)
    goals: list[int]  # the nodes meeting the goal (settled)


def _step(step: str, part: str | None, macro: Macro) -> tuple[int, Macro]:
    """(cost, macro after) of one abstract move of kind `step` (on `part`) taken while `macro` is in progress."""
    if step == "free":
        return 0, macro
    if step == "wait":
        return (0 if macro == ("wait", None) else 1), ("wait", None)
    if step in ("rotate", "repeat"):  # the edges of one rotation, the firings of one hold: one action
        key = (step, part)
        return (0 if macro == key else 1), key
    if step == "touch":  # a press that may begin a hold: its firings come with it
        return 1, ("repeat", part)
    return 1, None


def _share_key(move: Move) -> Hashable:
    """What a cost partition splits as one: a wait (its events chain in one action), a rotation of one part
    (its edges chain in one action), the presses and holds of a part that repeats while held (a hold is its
    touch and its firings), or one source."""
    src = move.source
    if src.step == "wait":
        return "wait"
    if src.step in ("rotate", "repeat", "touch"):  # a hold: its touch and its firings are one action
        return ("rotate" if src.step == "rotate" else "repeat", src.part)
    return id(src)


def choose_pattern(sim: Simulator, seeds: Sequence[str], limit: int) -> list[str]:
    """The components tracked jointly: the `seeds` (goal components), then breadth first what the guards of
    the sources changing the last layer read; within a layer, those the same sources also write first (a
    key that starts a coffee needs the machine ready and leaves it busy: the status), then those read by
    more of them; each while the product of the domains stays within `limit`."""
    proofs = prover(sim)
    pattern: list[str] = []
    size = 1

    def add(comp: str) -> bool:
        nonlocal size
        if comp in pattern or not proofs._trackable(comp) or size * proofs._size(comp) > limit:
            return False
        pattern.append(comp)
        size *= proofs._size(comp)
        return True

    layer = [c for c in seeds if add(c)]
    order = {c: i for i, c in enumerate(sim.components)}
    while layer:
        scores: dict[str, list[int]] = {}
        for src in proofs.sources:
            written = {c for c, _ in src.assigns} | {c for c, _, _ in src.moves}
            if not written & set(layer):
                continue
            reads = {c for c, _ in src.guard} | {c for lock in src.locks for c in lock.when}
            for comp in reads - set(pattern):
                if comp in order:
                    score = scores.setdefault(comp, [0, 0])
                    score[0] += comp in written
                    score[1] += 1
        ranked = sorted(scores, key=lambda c: (-scores[c][0], -scores[c][1], order[c]))
        layer = [c for c in ranked if add(c)]
    return pattern


def pattern_bound(sim: Simulator, start: State, goal: Mapping[str, Any], *,
                  clauses: bool = False) -> Callable[[State], int] | None:
    """The pattern-database bound of `goal` (whole presses) for searches from `start`: over a pattern grown
    from all the goal's components, or with `clauses` over patterns grown from each clause alone (its keys
    and what they need, tracked more closely): the largest of their bounds and of their sum under a cost
    partition. None when none was built."""
    proofs = prover(sim)
    if proofs.unmodelled is not None or not goal:
        return None
    comps = [c for c in sim.components if c in goal]
    seeds = [([c], CLAUSE_PRODUCT, CLAUSE_STATES) for c in comps] if clauses else \
        [(comps, PATTERN_PRODUCT, PATTERN_STATES)]
    value_set = proofs.value_sets(start)
    graphs: list[_Graph] = []
    for seed, product, states in seeds:
        pattern = choose_pattern(sim, seed, product)
        for _ in range(2):  # too many joint values: drop the last component added, once
            if not pattern:
                break
            graph = _explore(sim, start, goal, pattern, states, value_set)
            if graph is not None:
                if all(graph.pattern != other.pattern for other in graphs):
                    graphs.append(graph)
                break
            pattern = pattern[:-1] if len(pattern) > len(seed) else []
    if not graphs:
        return None
    if len(graphs) == 1:
        return _solve(sim, graphs[0], lambda key: 1)
    seen_by: dict[Hashable, int] = {}
    for graph in graphs:
        for key in {key for preds in graph.preds for _, _, key in preds}:
            seen_by[key] = seen_by.get(key, 0) + 1
    shared = [_solve(sim, graph, lambda key: SHARES // seen_by[key]) for graph in graphs]
    whole = [_solve(sim, graph, lambda key: 1) for graph in graphs]

    def total(state: State) -> int:
        best = max(bound(state) for bound in whole)
        if best >= DEAD:
            return DEAD
        # whole presses: a plan's presses are at least the shares' sum, rounded up, and each pattern's own
        return max(best, -(-sum(bound(state) for bound in shared) // SHARES))

    return total


def _explore(sim: Simulator, start: State, goal: Mapping[str, Any], pattern: list[str], states: int,
             value_set: Callable[[str], Any]) -> _Graph | None:
    """The abstract nodes of `pattern` reachable from `start`, or None when the pattern tracks none of the
    goal's clauses or has more than `states` nodes."""
    proofs = prover(sim)
    tracked = [(i, spec) for i, comp in enumerate(pattern) for c, spec in goal.items() if c == comp]
    if not tracked:
        return None
    explorer = Explorer(proofs.compile(pattern, value_set))
    kinds = [(move.source.step, move.source.part) for move in explorer.moves]
    keys = [_share_key(move) for move in explorer.moves]
    first = (tuple(start[sim.index[c]] for c in pattern), None)
    ids: dict[tuple, int] = {first: 0}
    nodes: list[tuple] = [first]
    preds: list[list[tuple[int, int, Hashable]]] = [[]]
    for here, (values, macro) in enumerate(nodes):
        targets = [((values, None), 0, None)] if macro is not None else []  # ending the macro costs nothing
        for nxt, k in explorer.successors(values):
            cost, after = _step(*kinds[k], macro)
            if nxt != values or after != macro:
                targets.append(((nxt, after), cost, keys[k]))
        for node, cost, key in targets:
            there = ids.get(node)
            if there is None:
                if len(nodes) >= states:
                    return None
                there = ids[node] = len(nodes)
                nodes.append(node)
                preds.append([])
            preds[there].append((here, cost, key))
    at = {c: i for i, c in enumerate(pattern)}
    settled = set(proofs.settled(list(dict.fromkeys(values for values, _ in nodes)), at, value_set))
    goals = [i for i, (values, _) in enumerate(nodes)
             if values in settled and all(_clause_holds(values[j], spec) for j, spec in tracked)]
    return _Graph(pattern, nodes, preds, goals)


def _solve(sim: Simulator, graph: _Graph, weight: Callable[[Hashable], int]) -> PatternBound:
    """Each node's cheapest way to a goal node (a move costs its unit cost times `weight` of its share key),
    by Dijkstra backwards; the table keeps the nodes with no macro in progress."""
    dist = [DEAD] * len(graph.nodes)
    heap: list[tuple[int, int]] = []
    for i in graph.goals:
        dist[i] = 0
        heap.append((0, i))
    heapq.heapify(heap)
    while heap:
        d, here = heapq.heappop(heap)
        if d > dist[here]:
            continue
        for prev, cost, key in graph.preds[here]:
            total = d + (cost * weight(key) if cost else 0)
            if total < dist[prev]:
                dist[prev] = total
                heapq.heappush(heap, (total, prev))
    table = {values: dist[i] for i, (values, macro) in enumerate(graph.nodes) if macro is None}
    return PatternBound(tuple(sim.index[c] for c in graph.pattern), table)
