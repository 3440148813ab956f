"""Landmark bound for the v2 press search: which keys must still be pressed, each press counted once.

A *landmark* is a fact every plan from the current state must make true: each goal clause that does not
hold yet, and each condition that every way of meeting such a clause needs and that does not hold now (the
+/- keys edit the preset only after Timer chose it, so `hr_field=preset_h` is one). Its *achievers* are the
keys (parts, chords), waiting, or object moves whose effects can make it true, with every other condition
ignored. A plan presses some achiever of every landmark; a press that may achieve k landmarks counts 1/k
for each (uniform cost partitioning, Karpas & Domshlak 2009), so the sum over landmarks of the cheapest
achiever's share is a lower bound on the presses left. A landmark a rule can make true (rules cost nothing)
is dropped, and so is anything the model cannot name achievers for (the time left, the clock).
"""

from __future__ import annotations

from collections import Counter
from functools import lru_cache
from typing import Any, Callable, Hashable, Mapping, Sequence

from mage_cli.hag.conditions import holds, spec_key
from mage_cli.hag.model import Edge, Effects
from mage_cli.sim.symbolic.engine import Simulator, State

WAIT = ("wait",)  # the achiever id of waiting (the program's end, keep-warm, timers)
Achievers = frozenset[Hashable]
Fact = tuple[str, tuple[Any, ...]]  # a finite-domain component and the values that make the fact true
Move = tuple[Any, Any, Hashable, int]  # (from value, to value, achiever id or None for a rule, presses)


class Landmarks:
    """The landmark bound of one simulator's HAG (achievers and shared conditions cached per clause)."""

    def __init__(self, sim: Simulator) -> None:
        self.sim = sim
        program = sim.hag.program
        self.status = program.status if program is not None else None
        # what the clock writes on a press (a start sets the first stage, the time left follows the status):
        # no effect names it, so no achievers can be named for it
        self.clock_written = {c for c in (getattr(program, "remaining", None), getattr(program, "stage", None))
                              if c is not None} if program is not None else set()
        delay = getattr(program, "delay", None) if program is not None else None
        self.delay_status = delay.status if delay is not None else None
        self.edges: list[tuple[Hashable, Edge, bool]] = []  # (achiever id, edge, whether its part is stateful)
        for part in sim.parts.values():  # with v2 chords (pseudo-parts)
            for edge in part.edges:
                self.edges.append((part.id, edge, part.stateful))
        self.stateful = {p.id for p in sim.parts.values() if p.stateful}
        self.domains: dict[str, tuple[Any, ...]] = {p.id: tuple(n.id for n in p.nodes) for p in sim.parts.values()
                                                    if p.stateful}
        self.domains.update({v.id: tuple(v.values) for v in sim.hag.variables
                             if v.numeric is None and v.type != "digits" and v.id not in self.clock_written})
        self._moves: dict[str, list[Move]] | None = None
        self._weights: dict[tuple, int] = {}
        self._clauses: dict[tuple[str, Hashable], tuple[Achievers, tuple[tuple[Fact, Achievers], ...]] | None] = {}
        self._facts: dict[Fact, Achievers | None] = {}
        self._reads: dict[Hashable, tuple[int, ...]] = {}
        self._counts: dict[Hashable, float] = {}  # (goal, values read) -> count: states share them

    # ----- the bound
    def count(self, state: State, goal: Mapping[str, Any],
              weight: Callable[[str, Any, Any], int] | None = None) -> float:
        """Presses still needed for the landmarks of `goal` from `state` (a lower bound, possibly fractional).
        `weight(comp, value, spec)`: how many presses of its achievers a numeric clause needs at least (each
        counts its share; default one)."""
        goal_key = (weight is not None, tuple(sorted((c, spec_key(v)) for c, v in goal.items())))
        reads = self._reads.get(goal_key)
        if reads is None:
            reads = self._reads[goal_key] = self._read_indices(goal)
        memo = (goal_key, tuple([state[i] for i in reads]))
        known = self._counts.get(memo)
        if known is None:
            if len(self._counts) > 200_000:
                self._counts.clear()
            known = self._counts[memo] = self._count(state, goal, weight)
        return known

    def _read_indices(self, goal: Mapping[str, Any]) -> tuple[int, ...]:
        """The state indices the count for `goal` reads: its components and its clauses' shared conditions."""
        index = self.sim.index
        comps = {c for c in goal if c in index}
        for comp, spec in goal.items():
            clause = self._clause(comp, spec) if comp in index else None
            if clause is not None:
                comps |= {fact[0] for fact, _ in clause[1]}
        return tuple(sorted(index[c] for c in comps))

    def _count(self, state: State, goal: Mapping[str, Any], weight: Callable[[str, Any, Any], int] | None) -> float:
        index = self.sim.index
        get = lambda c: state[index[c]]  # noqa: E731
        landmarks: dict[Hashable, Achievers] = {}
        weights: dict[Hashable, int] = {}
        for comp, spec in goal.items():
            if comp not in index or holds({comp: spec}, get):
                continue
            clause = self._clause(comp, spec)
            if clause is None:
                continue
            achievers, facts = clause
            landmarks[("goal", comp)] = achievers
            if weight is not None and comp in self.sim.numerics:
                weights[("goal", comp)] = weight(comp, get(comp), spec)
            elif comp in self.domains:
                weights[("goal", comp)] = self._weight(comp, get(comp), spec, achievers)
            for fact, fact_achievers in facts:
                if state[index[fact[0]]] not in fact[1]:
                    landmarks.setdefault(fact, fact_achievers)
        if not landmarks:
            return 0.0
        needs = [(weights.get(name, 1), achievers) for name, achievers in landmarks.items() if achievers]
        return max(_uniform(needs), _saturated(needs))

    def _weight(self, comp: str, value: Any, spec: Any, achievers: Achievers) -> int:
        """Presses of `achievers` any walk of `comp` from `value` to a value meeting `spec` makes (the other
        moves free): a menu key pressed three times round to Porridge is three presses of it."""
        key = (comp, value, spec_key(spec))
        cached = self._weights.get(key)
        if cached is None:
            from collections import deque

            out: dict[Any, list[tuple[Any, int]]] = {}
            for src, dst, aid, _ in self.moves().get(comp, ()):
                out.setdefault(src, []).append((dst, 1 if aid in achievers else 0))
            dist = {value: 0}
            queue = deque([value])
            cached = 1
            while queue:
                here = queue.popleft()
                if here != value and holds({comp: spec}, lambda _, v=here: v):
                    cached = max(1, dist[here])
                    break
                for dst, cost in out.get(here, ()):
                    if dist[here] + cost < dist.get(dst, 1 << 30):
                        dist[dst] = dist[here] + cost
                        (queue.append if cost else queue.appendleft)(dst)
            self._weights[key] = cached
        return cached

    def moves(self) -> dict[str, list[Move]]:
        """Per stateful part and non-numeric variable, every value-to-value move one action may make, every
        other component's conditions ignored (a relaxation): a part along one of its edges (a turn or a
        repeated hold reaches, in one action, all its own walks reach), an effect setting a value from each
        value its edge's conditions allow (a rule's for free, a wait's as one action), `next` moving a
        focus on to its next field."""
        if self._moves is None:
            self._moves = self._compute_moves()
        return self._moves

    def _compute_moves(self) -> dict[str, list[Move]]:
        sim, domains = self.sim, self.domains
        moves: dict[str, dict[tuple[Any, Any, Hashable], int]] = {c: {} for c in domains}

        def add(comp: str, src: Any, dst: Any, aid: Hashable, cost: int) -> None:
            if src != dst:
                table = moves[comp]
                table[(src, dst, aid)] = min(table.get((src, dst, aid), cost), cost)

        def allowed(comp: str, conds: Sequence[Mapping[str, Any]]) -> list[Any]:
            return [v for v in domains[comp] if all(comp not in c or holds({comp: c[comp]}, lambda _, v=v: v) for c in conds)]

        def effect_moves(effects: Effects, conds: Sequence[Mapping[str, Any]], aid: Hashable, cost: int) -> None:
            targets = dict(effects.set)
            targets.update({c: sim.variables[c].initial for c in effects.clear if c in sim.variables})
            for comp, value in targets.items():
                if comp in domains:
                    for src in allowed(comp, conds):
                        add(comp, src, value, aid, cost)
            for focus in effects.next:
                if focus in domains:
                    fields = sim.variables[focus].fields
                    for src in allowed(focus, conds):
                        add(focus, src, fields[(fields.index(src) + 1) % len(fields)] if src in fields else fields[0], aid, cost)

        for part in sim.parts.values():  # with v2 chords
            for edge in part.edges:
                effect_moves(edge.effects, (edge.when, edge.requires), part.id, 1)
            if part.id not in domains:
                continue
            for action in dict.fromkeys(e.action for e in part.edges):
                walks = _action_walks(part, action)
                for src, targets in walks.items():
                    for dst in targets:
                        add(part.id, src, dst, part.id, 1)
        for rule in sim.hag.rules:
            effect_moves(rule.effects, (rule.when,), None, 0)
        for effects in sim.wait_effects():
            effect_moves(effects, (), WAIT, 1)
        return {comp: [(src, dst, aid, cost) for (src, dst, aid), cost in table.items()] for comp, table in moves.items()}

    # ----- achievers
    def _clause(self, comp: str, spec: Any) -> tuple[Achievers, tuple[tuple[Fact, Achievers], ...]] | None:
        key = (comp, spec_key(spec))
        if key not in self._clauses:
            self._clauses[key] = self._compute_clause(comp, spec)
        return self._clauses[key]

    def _compute_clause(self, comp: str, spec: Any) -> tuple[Achievers, tuple[tuple[Fact, Achievers], ...]] | None:
        sim = self.sim
        if comp in self.clock_written or comp not in sim.index:
            return None
        if comp in sim.objects:
            return frozenset({("object", comp)}), ()
        found = self._achieving(comp, lambda value: holds({comp: spec}, lambda _: value))
        if found is None:
            return None  # a rule may meet it for free
        edges, waits = found
        achievers = {aid for aid, _ in edges} | ({WAIT} if waits else set())
        facts: list[tuple[Fact, Achievers]] = []
        if edges and not waits:
            for fact in self._shared_conditions([edge for _, edge in edges], [aid for aid, _ in edges]):
                fact_achievers = self._fact(fact)
                if fact_achievers is not None:
                    facts.append((fact, fact_achievers))
        return frozenset(achievers), tuple(facts)

    def _through_clock(self, comp: str, meets: Callable[[Any], bool]) -> Callable[[Any], bool]:
        """`meets` for what an effect writes: on the program's status, a start (`running`) with a delay set
        becomes the delayed status, so setting `running` may meet a clause on that one too."""
        if comp != self.status or self.delay_status is None:
            return meets
        return lambda value: meets(value) or (value == "running" and meets(self.delay_status))

    def _edge_meets(self, aid: Hashable, edge: Edge, stateful: bool, comp: str, meets: Any) -> bool:
        if stateful and aid == comp and edge.target is not None and meets(edge.target):
            return True
        return self._may_meet(edge.effects, comp, meets)

    def _may_meet(self, effects: Effects, comp: str, meets: Any) -> bool:
        """Whether `effects` may leave `comp` at a value `meets` accepts (arithmetic, typing and the focused
        field's effects: always)."""
        if comp not in effects.touched():
            return False
        focused = (*effects.focus_shift, *effects.focus_append, *effects.focus_clear)
        if any(comp in effects.focus_fields.get(focus, ()) for focus in focused):
            return True
        if comp in effects.shift or comp in effects.add or comp in effects.append or comp in effects.next:
            return True if comp not in effects.next else any(meets(f) for f in self.sim.variables[comp].fields)
        if comp in effects.clear:
            variable = self.sim.variables.get(comp)
            return bool(meets(variable.initial if variable is not None else ""))
        if comp in effects.set:
            return bool(meets(effects.set[comp]))
        return True

    def _shared_conditions(self, edges: Sequence[Edge], aids: Sequence[Hashable]) -> list[Fact]:
        """Facts on finite-domain components that every edge in `edges` needs: for each component every
        edge constrains, the values some edge allows (a stateful part's own edge constrains its position)."""
        allowed: dict[str, set[Any]] | None = None
        for aid, edge in zip(aids, edges):
            conds: dict[str, list[Any]] = {}
            for cond in (edge.when, edge.requires):
                for comp, spec in cond.items():
                    conds.setdefault(comp, []).append(spec)
            if aid in self.stateful and edge.source is not None:
                conds.setdefault(aid, []).append(edge.source)
            mine = {comp: {v for v in self.domains[comp] if all(holds({comp: s}, lambda _, v=v: v) for s in specs)}
                    for comp, specs in conds.items() if comp in self.domains}
            if allowed is None:
                allowed = mine
            else:
                allowed = {comp: values | mine[comp] for comp, values in allowed.items() if comp in mine}
        return [(comp, tuple(v for v in self.domains[comp] if v in values))
                for comp, values in sorted((allowed or {}).items()) if values and len(values) < len(self.domains[comp])]

    def _fact(self, fact: Fact) -> Achievers | None:
        if fact[0] in self.clock_written:
            return None
        if fact not in self._facts:
            comp, values = fact
            inside = set(values)
            self._facts[fact] = self._fact_achievers(comp, lambda value: value in inside)
        return self._facts[fact]

    def _fact_achievers(self, comp: str, meets: Any) -> Achievers | None:
        found = self._achieving(comp, meets)
        if found is None:
            return None
        edges, waits = found
        return frozenset({aid for aid, _ in edges} | ({WAIT} if waits else set()))

    def _achieving(self, comp: str, meets: Callable[[Any], bool]) -> tuple[list[tuple[Hashable, Edge]], bool] | None:
        """The edges whose effects may make `meets` true of `comp`, and whether waiting may (always for the
        program's status: the clock moves it); None when a rule may, for free."""
        sim = self.sim
        meets = self._through_clock(comp, meets)
        if any(self._may_meet(rule.effects, comp, meets) for rule in sim.hag.rules):
            return None
        edges = [(aid, edge) for aid, edge, stateful in self.edges if self._edge_meets(aid, edge, stateful, comp, meets)]
        waits = comp == self.status or any(self._may_meet(effects, comp, meets) for effects in sim.wait_effects())
        return edges, waits


def _action_walks(part: Any, action: str) -> dict[Any, set[Any]]:
    """Positions one `action` of a stateful part may take it to from each position: one edge for a press
    (unless a hold repeats on the part), every position its own walks reach for a turn or a hold."""
    import networkx as nx

    from mage_cli.sim.symbolic.search import _Heuristic

    graph = _Heuristic._action_graph(part, action)
    if action == "press" and not any(e.repeat is not None for e in part.edges):
        return {u: set(graph.successors(u)) for u in graph.nodes}
    return {u: nx.descendants(graph, u) for u in graph.nodes}


def _uniform(needs: Sequence[tuple[int, Achievers]]) -> float:
    """Uniform cost partitioning: each achiever's press is split evenly among the landmarks it may achieve."""
    shares = Counter(a for _, achievers in needs for a in achievers)
    return sum(weight * min(1 / shares[a] for a in achievers) for weight, achievers in needs)


def _saturated(needs: Sequence[tuple[int, Achievers]]) -> float:
    """Greedy saturated cost partitioning, heaviest landmark first: a landmark needing `weight` presses takes
    as much of each achiever's press as the cheapest of them has left, and the rest stays for the others."""
    left: dict[Hashable, float] = {}
    total = 0.0
    for weight, achievers in sorted(needs, key=lambda need: (-need[0], len(need[1]), sorted(map(repr, need[1])))):
        share = min(left.get(a, 1.0) for a in achievers)
        if share <= 0:
            continue
        total += weight * share
        for a in achievers:
            left[a] = left.get(a, 1.0) - share
    return total


@lru_cache(maxsize=64)
def landmarks_for(sim: Simulator) -> Landmarks:
    """The (cached) landmark bound of a simulator."""
    return Landmarks(sim)
