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
  the bound is admissible), cut off at a budget of values (the depth reached is still a lower bound). A
  keypad field (thousands of values) is answered by distance tables instead: one backward search over
  its whole value graph from the values meeting the clause gives every value's distance at once.
- **Merged clauses**: a key that changes several goal components at once (Stop/Clear resets the time,
  the power and the status) puts their clauses in one group, where bounds only combine by max; the
  group also gets a cost-partitioned sum (each edge's presses charged to one clause, free for the
  others, so no press counts twice), and the larger of the two is the bound.

- **A pattern-database bound** (`pattern_distances`): exact fewest presses in the unreachability prover's
  abstraction, over a pattern grown from the whole goal once a search has expanded `PATTERN_AFTER`
  states, and over one per clause (their sum under a cost partition) after `CLAUSE_PATTERNS_AFTER`; the
  largest of these and the bounds above is the heuristic (all are lower bounds). It is what counts a key
  that needs another key between two of its presses (start a coffee, stop it).

Single presses stay among the successors, so every plan the appliance allows is still in the search
space: jumps and typed entries are shortcuts with exactly the cost of their presses.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any, Callable, Hashable, Iterator, Mapping, Sequence

from mage_cli.hag.conditions import holds, spec_key, value_matches
from mage_cli.hag.numeric import Numeric, NumericValueError
from mage_cli.plan.action import Action
from mage_cli.sim.symbolic.engine import REPEAT_LIMIT, Relevance, Simulator, State
from mage_cli.sim.symbolic.landmarks import landmarks_for
from mage_cli.sim.symbolic.pattern_distances import pattern_bound
from mage_cli.sim.symbolic.search import _Heuristic, best_first

PRESS = 1024  # the cost of one press; each plan line adds 1, so fewer lines break ties between equal presses
BOUND_BUDGET = 600  # values one heuristic search may visit before it settles for the depth reached

BIG = 10 ** 6  # "no bound known"
PATTERN_AFTER = 64  # expansions before the search pays for the pattern-database bound (`pattern_distances`)
CLAUSE_PATTERNS_AFTER = 256  # and for the larger bounds, one pattern per goal clause
OPEN: frozenset[int] = frozenset()  # no gate shut
Spec = Any  # a goal or condition spec: a value, or a numeric comparison mapping


def presses(action: Action) -> int:
    """How many presses an action is: N for `press(part, N)`, one for every other action."""
    return int(action.args[1]) if action.name == "press" else 1


def _matches(value: Any, spec: Spec) -> bool:
    return value_matches(value, spec) if spec.__class__ is dict else value == spec


class NumericPlanner:
    """What the v2 search knows about a HAG's numeric variables: the keys that move them, the values that
    matter to its conditions, and the relaxed per-variable distances."""

    def __init__(self, sim: Simulator) -> None:
        self.sim = sim
        self.numerics = sim.numerics
        # variable -> relaxed one-press operations (kind, argument, gate, enables): kind "shift" | "add" |
        # "digit" | "const"; gate: index into self.gates[variable], the conditions under which the edge
        # fires (other components only); enables: the edge also changes other components (it may open gates)
        self.ops: dict[str, list[tuple[str, Any, int, bool]]] = {v: [] for v in self.numerics}
        self.gates: dict[str, list[tuple[str, tuple[Mapping[str, Any], ...]]]] = {v: [] for v in self.numerics}
        # a hold-to-repeat key (v2) does many of its part's steps in one action: its op is "repeat", and
        # part_ops[(variable, part)] are that part's single steps, whose closure one hold may reach
        self.part_ops: dict[tuple[str, str], list[tuple[str, Any]]] = {}
        # (variable, part) -> how many single steps one hold may make: each whole-second hold's firings, and
        # one more for the touch (a press, when the part's press edge fires)
        self.repeat_counts: dict[tuple[str, str], set[int]] = {}
        for part in sim.parts.values():  # with v2 chords (pseudo-parts)
            for edge in part.edges:
                effects = edge.effects
                moves: list[tuple[str, str, Any]] = []
                moves += [(comp, "const", value) for comp, value in effects.set.items() if comp in self.ops]
                moves += [(comp, "shift", steps) for comp, steps in effects.shift.items()]
                moves += [(comp, "add", amount) for comp, amount in effects.add.items()]
                moves += [(comp, "digit", d) for comp, d in effects.append.items() if comp in self.ops]
                moves += [(comp, "const", sim.variables[comp].initial) for comp in effects.clear if comp in self.ops]
                # v2 focus: `inc: "@f"` moves each field of f, gated on f pointing at it
                focused = [(fld, kind, arg, {focus: fld}) for focus, fld, kind, arg in sim.focus_moves(effects)
                           if fld in self.ops]
                for comp, kind, arg, *extra in moves + focused:
                    gate = (part.id, tuple({k: v for k, v in cond.items() if k != comp}
                                           for cond in (edge.when, edge.requires, *extra)))
                    if edge.repeat is not None:  # the touch (a press) may open the edge's gate within the hold
                        gate = (part.id, ())
                    if gate not in self.gates[comp]:
                        self.gates[comp].append(gate)
                    enables = part.stateful or bool(effects.touched() - {comp})
                    self.part_ops.setdefault((comp, part.id), []).append((kind, arg))
                    if edge.repeat is not None:
                        kind, arg = "repeat", part.id
                        counts = self.repeat_counts.setdefault((comp, part.id), set())
                        start, touch = edge.duration or 0, _touch_steps(part, edge)
                        for held in range(start, start + REPEAT_LIMIT):
                            fired = edge.repeat.firings(start, held)
                            counts.update(fired + t for t in touch)
                    self.ops[comp].append((kind, arg, self.gates[comp].index(gate), enables))
        # values a rule gives a variable without a press of its own (free), and those the program's end
        # gives it (one wait: one action, so one press in the count)
        self.free: dict[str, set[Any]] = {v: set() for v in self.numerics}
        self.ends: dict[str, set[Any]] = {v: set() for v in self.numerics}
        # what waiting applies (the program's end, keep-warm, timers: one wait action each) is an end value
        others = [(rule.effects, self.free) for rule in sim.hag.rules] + [(e, self.ends) for e in sim.wait_effects()]
        for effects, table in others:
            for comp in effects.touched() & set(self.numerics):
                if comp in effects.set:
                    table[comp].add(effects.set[comp])
                elif comp in effects.clear:
                    table[comp].add(sim.variables[comp].initial)
                else:
                    self.free[comp].add(None)  # arithmetic in a rule: no value to start from, bound 0
        self.ops = {comp: list(dict.fromkeys(ops)) for comp, ops in self.ops.items()}
        self.thresholds: dict[str, list[Spec]] = {v: [] for v in self.numerics}
        for cond in sim.hag.conditions(with_lit=True):
            for comp, spec in cond.items():
                if comp in self.thresholds:
                    self.thresholds[comp] += [spec, {"not": spec}]
        self._bounds: dict[tuple, int] = {}
        self._tables: dict[tuple, dict[Any, int]] = {}
        self._group_specs: dict[tuple, dict[str, Spec]] = {}  # a merged group's key -> its clauses
        self._gate_reads: dict[str, tuple[int, ...]] = {}  # variable -> state indices its gates read
        self._shut: dict[tuple, frozenset[int]] = {}
        self._suffixes: dict[tuple, str | None] = {}
        self._reach: dict[tuple, tuple[Any, ...]] = {}
        self._jumps: dict[tuple, tuple[int, ...]] = {}  # (variable, value, step, amount, goal spec) -> counts
        self.touch = _touch_sets(sim)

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
            shut = self._shut_gates(state, comp)
            key = (comp, value, spec_key(spec), shut)
            need = self._bounds.get(key)
            if need is None:
                need = self._relaxed_distance(comp, value, spec, self._restart(comp, spec), shut)
                if len(self._bounds) > 200_000:
                    self._bounds.clear()
                self._bounds[key] = need
            best = max(best, need)
        return best

    def achiever_presses(self, comp: str, value: Any, spec: Spec) -> int:
        """The fewest operations on `comp` that take it from `value` (or from a constant some effect, rule or
        wait sets) to one meeting `spec`, every gate open: a plan has at least this many presses of the
        keys that may meet the clause (the landmark bound's weight; at least one)."""
        key = ("achievers", comp, value, spec_key(spec))
        cached = self._bounds.get(key)
        if cached is None:
            # a press that sets a constant the clause does not accept is no achiever: walks from there count
            consts = {op[1] for op in self.ops[comp] if op[0] == "const"}
            starts = [value, *sorted((v for v in self.free[comp] | self.ends[comp] | consts if v is not None), key=repr)]
            best = min(0 if _matches(v, spec) else self._relaxed_distance(comp, v, spec, BIG, OPEN) for v in starts)
            cached = self._bounds[key] = max(1, best if best < BIG else 1)
        return cached

    def _shut_gates(self, state: State, comp: str) -> frozenset[int]:
        """The gates of `comp`'s operations that are shut in `state` (a condition fails or an interlock blocks),
        memoised on the values of the components the gates read."""
        sim = self.sim
        reads = self._gate_reads.get(comp)
        if reads is None:
            names = {c for part_id, conds in self.gates[comp] for cond in conds for c in cond}
            names |= {c for part_id, _ in self.gates[comp] for lock in sim._locks[part_id] for c in lock.when}
            reads = self._gate_reads[comp] = tuple(sim.index[c] for c in sim.components if c in names)
        key = (comp, tuple(state[i] for i in reads))
        shut_now = self._shut.get(key)
        if shut_now is not None:
            return shut_now
        get = lambda c: state[sim.index[c]]  # noqa: E731
        shut = set()
        for i, (part_id, conds) in enumerate(self.gates[comp]):
            if not all(holds(cond, get) for cond in conds) or any(holds(lock.when, get) for lock in sim._locks[part_id]):
                shut.add(i)
        if len(self._shut) > 100_000:
            self._shut.clear()
        shut_now = self._shut[key] = frozenset(shut)
        return shut_now

    def _apply_op(self, numeric: Numeric, value: Any, op: tuple[str, Any, int, bool]) -> Any:
        try:
            return numeric.move(value, op[0], op[1])
        except NumericValueError:  # a refused digit leaves the field as it was
            return value

    def _repeat_reach(self, comp: str, part_id: str, value: Any) -> tuple[Any, ...]:
        """Values one hold of a hold-to-repeat key may leave `comp` at (relaxed: any of its part's single
        steps at each firing, guards ignored, as many steps as some whole-second hold makes), in a fixed
        order; a superset of what the hold reaches."""
        key = (comp, part_id, value)
        cached = self._reach.get(key)
        if cached is None:
            cached = self._reach[key] = tuple(sorted((v for v in self._hold_landings(comp, part_id, value) if v != value),
                                                     key=repr))
            if len(self._reach) > 200_000:
                self._reach.clear()
        return cached

    def _hold_landings(self, comp: str, part_id: str, value: Any) -> set[Any]:
        numeric = self.numerics[comp]
        steps = sorted(set(self.part_ops.get((comp, part_id), ())), key=repr)
        counts = self.repeat_counts.get((comp, part_id), set())
        layers: list[frozenset[Any]] = [frozenset({value})]  # layers[i]: the values after exactly i steps
        first: dict[frozenset[Any], int] = {layers[0]: 0}
        cycle = None
        top = max(counts, default=0)
        while len(layers) <= top:
            nxt = frozenset(self._apply_op(numeric, v, (kind, arg, 0, False)) for v in layers[-1] for kind, arg in steps)
            if nxt in first or len(nxt) > BOUND_BUDGET or len(layers) > 4 * BOUND_BUDGET:
                cycle = (first.get(nxt), len(layers))
                break
            first[nxt] = len(layers)
            layers.append(nxt)
        if cycle is not None and cycle[0] is None:  # too many values to walk: any number of steps
            return self._closure(numeric, steps, value)
        out: set[Any] = set()
        for count in counts:
            if count < len(layers):
                out |= layers[count]
            elif cycle is not None:
                begin, length = cycle[0], cycle[1] - cycle[0]
                out |= layers[begin + (count - begin) % length]
        return out

    def _closure(self, numeric: Numeric, steps: Sequence[tuple[str, Any]], value: Any) -> set[Any]:
        seen, todo = {value}, [value]
        while todo and len(seen) <= BOUND_BUDGET:
            current = todo.pop()
            for kind, arg in steps:
                nxt = self._apply_op(numeric, current, (kind, arg, 0, False))
                if nxt not in seen:
                    seen.add(nxt)
                    todo.append(nxt)
        return seen

    def _restart(self, comp: str, spec: Spec) -> int:
        """The fewest presses to meet `spec` after some effect set the variable to a constant (a clear, a
        set, a rule, the program's end): no plan needs more than one more press than this from any value,
        and none through a free value (a rule's) needs fewer than this."""
        key = ("restart", comp, spec_key(spec))
        cached = self._bounds.get(key)
        if cached is not None:
            return cached
        free = self.free[comp]
        consts = [op[1] for op in self.ops[comp] if op[0] == "const"]
        best = BIG
        if None in free:
            best = 0
        else:
            for value in free:
                best = min(best, 0 if _matches(value, spec) else self._relaxed_distance(comp, value, spec, BIG, OPEN))
            for value in [*sorted(self.ends[comp], key=repr), *consts]:  # one action (a wait, a press) first
                best = min(best, 1 + (0 if _matches(value, spec) else
                                      self._relaxed_distance(comp, value, spec, BIG, OPEN)))
        self._bounds[key] = best
        return best

    def _relaxed_distance(self, comp: str, value: Any, spec: Spec, cap: int, shut: frozenset[int]) -> int:
        """Presses from `value` to a value meeting `spec` using every operation on `comp`, at most `cap` (a
        bound known by other means); when the budget of values runs out, the depth fully searched (still a
        lower bound).

        The relaxation keeps one thing of the guards: an operation whose gate is `shut` now needs one press
        first that opens it, either an operation on `comp` that changes other components too (Time Cook
        clears the time and selects the field) or one press of something else (the search state then
        carries `opened`). After that, every gate counts as open."""
        numeric, ops = self.numerics[comp], self.ops[comp]
        if not ops:
            return 1  # nothing presses it: only rules move it, or the goal is unreachable (search says which)
        if self._graph(comp) is not None:
            return min(cap, self._table_bound(comp, value, spec, shut))
        start = (value, not shut)
        seen = {start}
        layer = [start]
        depth = 0
        while layer:
            depth += 1
            if depth >= cap:
                return cap
            nxt: list[tuple[Any, bool]] = []
            for current, opened in layer:
                moves = [((current, True), False)] if not opened else []  # one press of something else
                for op in ops:
                    if not opened and op[2] in shut:
                        continue
                    if op[0] == "repeat":
                        moves += [((value, opened or op[3]), True) for value in self._repeat_reach(comp, op[1], current)]
                        continue
                    moves.append(((self._apply_op(numeric, current, op), opened or op[3]), True))
                for node, changed in moves:
                    if node in seen:
                        continue
                    if changed and _matches(node[0], spec):
                        return depth
                    seen.add(node)
                    nxt.append(node)
            if len(seen) > BOUND_BUDGET:
                return depth
            layer = nxt
        return depth  # unreachable in the relaxation: any bound is admissible; keep it finite

    def _graph(self, comp: str) -> dict[Any, list[tuple[Any, int]]] | None:
        """The value graph of a variable, whose distance tables answer every value at once (None: a
        hold-to-repeat moves it, searched forward per value)."""
        return _value_graph(self.numerics[comp], self._pairs(comp))

    @lru_cache(maxsize=256)
    def _pairs(self, comp: str) -> tuple[tuple[str, Any], ...]:
        return tuple(sorted({(op[0], op[1]) for op in self.ops[comp]}, key=repr))

    def _table_bound(self, comp: str, value: Any, spec: Spec, shut: frozenset[int]) -> int:
        """The relaxation's bound from distance tables (one backward search from the values meeting `spec`
        answers every value). A path that never opens a shut gate uses only the operations open now (table
        `now`); one that opens it by a press of something else costs that press more than the distance with
        every gate open (table `all`); an open operation that also changes other components may open it
        for free."""
        pairs = self._pairs(comp)
        everything = self._table(comp, spec, None).get(value, BIG)
        if not shut:
            return everything
        open_ops = [op for op in self.ops[comp] if op[2] not in shut]
        if any(op[3] for op in open_ops):
            return everything
        allowed = frozenset(pairs.index((op[0], op[1])) for op in open_ops)
        return min(self._table(comp, spec, allowed).get(value, BIG), everything + 1)

    def _table(self, comp: str, spec: Spec, allowed: frozenset[int] | None) -> dict[Any, int]:
        key = ("table", comp, spec_key(spec), allowed)
        table = self._tables.get(key)
        if table is None:
            if len(self._tables) > 256:
                self._tables.clear()
            table = self._tables[key] = _distances_to(self._graph(comp), spec, allowed)
        return table

    # ----- the bound of a merged group: cost partitioning
    def partitioned_bound(self, state: State, group: Mapping[str, Spec], goal: Mapping[str, Spec]) -> int:
        """Presses the group's numeric clauses need, summed: a press of an edge that changes several of the
        group's components is charged to one of them (its owner) and costs nothing to the others, so no
        press is counted twice and the sum is a lower bound (guards ignored, every gate open)."""
        total = 0
        gkey = tuple((c, spec_key(v)) for c, v in group.items())
        self._group_specs.setdefault(gkey, dict(group))
        for comp, spec in group.items():
            if comp not in self.numerics:
                # a plain clause not met needs one press of its own, when it owns every edge that changes it,
                # and one more when each edge that would meet it waits for a guard no goal component shares
                if not self.sim.satisfies(state, {comp: spec}) and self._owns_all(comp, gkey, spec_key(spec), spec):
                    total += 1 + self._guard_press(state, comp, spec, tuple(goal))
                continue
            value = state[self.sim.index[comp]]
            if _matches(value, spec) or None in self.free[comp]:
                continue
            graph = _value_graph(self.numerics[comp], self._pairs(comp))
            if graph is None:
                continue
            charged = self._charged(comp, gkey)
            key = ("partitioned", comp, spec_key(spec), charged)
            table = self._tables.get(key)
            if table is None:
                if len(self._tables) > 256:
                    self._tables.clear()
                consts = sorted(self.free[comp] | self.ends[comp], key=repr)
                table = self._tables[key] = _zero_one_distances(graph, spec, charged, consts)
            total += table.get(value, 0)
        return total

    def _owner(self, part: Any, edge: Any, group: tuple[tuple[str, Hashable], ...]) -> str | None:
        """The group component an edge's presses are charged to (None: it changes none): a plain clause it
        meets (Start meets status=running), else the first numeric variable it moves by arithmetic, else the
        first it sets or clears (Time Cook clears the time it enables), else the first component it changes."""
        specs = self._group_specs[group]
        effects = edge.effects
        order = [c for c in self.sim.components if c in specs]
        touched = (effects.touched() | ({part.id} if part.stateful else set())) & set(specs)
        for comp in order:
            if comp in touched and comp not in self.numerics:
                value = edge.target if part.stateful and part.id == comp else self._set_value(effects, comp)
                if value is not None and _matches(value, specs[comp]):
                    return comp
        moved = [c for c in order if c in effects.shift or c in effects.add]
        numeric = [c for c in order if c in touched and c in self.numerics]
        return (moved or numeric or [c for c in order if c in touched] or [None])[0]

    def _guard_press(self, state: State, comp: str, spec: Spec, goal: tuple[str, ...]) -> int:
        """1 when every edge that would meet `comp`'s clause has a guard clause failing now on a component
        outside the goal that only edges touching no goal component change (closing the lid before Start):
        such a press is charged to no clause, so this one may count it. 0 otherwise."""
        makers = self._makers(comp, spec_key(spec), spec)
        if not makers:
            return 0
        get = lambda c: state[self.sim.index[c]]  # noqa: E731
        for guard in makers:
            if not any(c not in goal and self._outside_only(c, goal) and not holds({c: s}, get)
                       for c, s in guard):
                return 0
        return 1 if self._single_plain(goal) else 0

    def _single_plain(self, goal: tuple[str, ...]) -> bool:
        # only one plain clause in the whole goal may count such a press (no two clauses count the same one)
        return sum(c not in self.numerics for c in goal) == 1

    @lru_cache(maxsize=256)
    def _makers(self, comp: str, key: Hashable, spec: Spec) -> tuple[tuple[tuple[str, Any], ...], ...] | None:
        """The guards (when and requires clauses) of every edge whose effect meets the clause; None when a
        rule or the program's end may meet it too."""
        hag = self.sim.hag
        sets = [rule.effects for rule in hag.rules]
        if any(comp in effects.touched() - set(effects.set) - set(effects.clear) for effects in sets):
            return None  # arithmetic in a rule
        free = [self._set_value(effects, comp) for effects in sets]
        program = hag.program
        if program is not None:
            free.append(self._set_value(program.on_finish, comp))
            if comp == program.status and comp not in program.on_finish.set:
                free.append("finished")
        if any(value is not None and _matches(value, spec) for value in free):
            return None  # a rule or the program's end may meet it without a press of its own
        out = []
        for part in hag.parts:
            for edge in part.edges:
                value = edge.target if part.stateful and part.id == comp else edge.effects.set.get(comp)
                if comp in edge.effects.clear:
                    value = self.sim.variables[comp].initial if comp in self.sim.variables else ""
                if value is not None and _matches(value, spec):
                    out.append(tuple(edge.when.items()) + tuple(edge.requires.items()))
        return tuple(out)

    def _set_value(self, effects: Any, comp: str) -> Any:
        if comp in effects.clear:
            return self.sim.variables[comp].initial if comp in self.sim.variables else ""
        return effects.set.get(comp)

    @lru_cache(maxsize=256)
    def _outside_only(self, comp: str, goal: tuple[str, ...]) -> bool:
        """Whether every edge that changes `comp` changes no goal component (and no rule changes it)."""
        hag = self.sim.hag
        if any(comp in rule.effects.touched() for rule in hag.rules):
            return False
        if hag.program is not None and comp in hag.program.on_finish.touched() | {hag.program.status}:
            return False
        for part in hag.parts:
            for edge in part.edges:
                touched = edge.effects.touched() | ({part.id} if part.stateful else set())
                if comp in touched and touched & set(goal):
                    return False
        return True

    @lru_cache(maxsize=256)
    def _owns_all(self, comp: str, group: tuple[tuple[str, Hashable], ...], key: Hashable, spec: Spec) -> bool:
        """Whether every press that can meet `comp`'s clause (the last change before it holds) is charged to
        `comp`, and no rule meets it for free (the program's end is charged to its status clause)."""
        hag = self.sim.hag
        for rule in hag.rules:
            if comp in rule.effects.touched():
                value = self._set_value(rule.effects, comp)
                if value is None or _matches(value, spec):
                    return False
        program = hag.program
        if program is not None and comp != program.status and comp in program.on_finish.touched():
            value = self._set_value(program.on_finish, comp)
            if value is None or _matches(value, spec):
                return False
        for part in hag.parts:
            for edge in part.edges:
                if part.stateful and part.id == comp:
                    value = edge.target
                elif comp in edge.effects.touched():
                    value = self._set_value(edge.effects, comp)
                else:
                    continue
                if (value is None or _matches(value, spec)) and self._owner(part, edge, group) != comp:
                    return False
        return True

    @lru_cache(maxsize=256)
    def _charged(self, comp: str, group: tuple[tuple[str, Hashable], ...]) -> frozenset[int]:
        """The operations on `comp` that cost a press when `comp`'s clause is bounded inside `group`: those
        every edge of which `comp` owns (see `_owner`)."""
        pairs = self._pairs(comp)
        free: set[int] = set()
        charged: set[int] = set()
        for part in self.sim.hag.parts:
            for edge in part.edges:
                effects = edge.effects
                ops = _ops_of(effects, comp, self.sim)
                if not ops:
                    continue
                owner = self._owner(part, edge, group)
                for pair in ops:
                    (charged if owner == comp else free).add(pairs.index(pair))
        return frozenset(charged - free)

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
        if edge is None:
            return
        effects = sim.resolved_effects(state, edge.effects)  # v2 focus: the field it edits now
        if not (effects.shift or effects.add):
            return
        counts: set[int] = set()
        for comp in sorted({*effects.shift, *effects.add}):
            specs = self.targets(comp, goal)
            if specs:
                key = (comp, state[sim.index[comp]], effects.shift.get(comp), effects.add.get(comp),
                       spec_key(goal.get(comp)))
                found = self._jumps.get(key)
                if found is None:
                    if len(self._jumps) > 200_000:
                        self._jumps.clear()
                    found = self._jumps[key] = self._landings(comp, key[1], key[2], key[3], specs)
                counts.update(found)
        yield from sorted(counts)

    def _landings(self, comp: str, start: Any, shift: int | None, add: Any, specs: Sequence[Spec]) -> tuple[int, ...]:
        """Press counts N >= 2 after which `shift`/`add` per press first land `comp` on a value of each spec."""
        numeric = self.numerics[comp]
        cycle = int(round((numeric.max - numeric.min) / numeric.step)) + 2
        value, found, counts = start, [False] * len(specs), set()
        for n in range(1, cycle + 1):
            new = value
            if shift is not None:
                new = numeric.shift(new, shift)
            if add is not None:
                new = numeric.add(new, add)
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
        return tuple(sorted(counts))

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
                memo = (comp, typed, spec_key(spec), tuple(sorted(keys)))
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


def _touch_steps(part: Any, edge: Any) -> tuple[int, ...]:
    """The steps the touch that begins a hold-to-repeat adds (the part's press edge fires first): none
    without a press edge, one when every press edge has the repeat's effects and one of them always
    fires (no `when`), else either."""
    presses_ = [e for e in part.edges if e.action == "press"]
    if not presses_:
        return (0,)
    if all(e.effects == edge.effects for e in presses_) and any(not e.when for e in presses_):
        return (1,)
    return (0, 1)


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
    low = max([numeric.lowest] + [v for k, v in want.items() if k in ("ge", "gt")])
    high = min([numeric.max] + [v for k, v in want.items() if k in ("le", "lt")])
    if numeric.entry != "number" or numeric.type != "number":
        low, high = int(low), int(high)
    if "not" not in want and "in" not in want and high - low <= 600:
        # a narrow range (a few minutes, a few degrees): the shortest entry among its values
        best: str | None = None
        for number in range(int(low), int(high) + 1):
            if not _matches(number, want) or not numeric.holds_value(number):
                continue
            full = numeric.digits_of(number)
            if full.startswith(typed) and len(full) > len(typed) and set(full[len(typed):]) <= set(digits):
                try:
                    if numeric.from_digits(full) != number:
                        continue
                except NumericValueError:
                    continue
                if best is None or len(full) < len(typed) + len(best):
                    best = full[len(typed):]
        return best
    frontier = [""]
    for _ in range(min(numeric.max_digits, 3)):  # a wide range: the shortest entry, searched up to 3 digits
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


GRAPH_LIMIT = 40_000  # values (grid and partial entries) a variable's value graph may hold


@lru_cache(maxsize=32)
def _value_graph(numeric: Numeric, ops: tuple[tuple[str, Any], ...]) -> dict[Any, list[tuple[Any, int]]] | None:
    """Every value of a numeric variable (its grid, the empty field, partial keypad entries reached) with
    the values one operation leads from: value -> (predecessor, index of the operation in `ops`), the graph
    reversed, for backward search.
    A pure function of the declaration and the operations, so fresh simulators of one HAG share it."""
    if any(kind == "repeat" for kind, _ in ops):
        return None  # a hold-to-repeat does many steps in one action: no one-step graph (callers bound it 0)
    seeds = list(numeric.grid()) + [numeric.lowest] + [arg for kind, arg in ops if kind == "const"]
    preds: dict[Any, list[tuple[Any, int]]] = {v: [] for v in seeds}
    queue = list(preds)
    for value in queue:
        for index, (kind, arg) in enumerate(ops):
            try:
                new = numeric.move(value, kind, arg)
            except NumericValueError:
                continue
            if new == value:
                continue
            if new not in preds:
                if len(preds) >= GRAPH_LIMIT:
                    return None
                preds[new] = []
                queue.append(new)
            preds[new].append((value, index))
    return preds


def _distances_to(preds: Mapping[Any, list[tuple[Any, int]]], spec: Spec, allowed: frozenset[int] | None) -> dict[Any, int]:
    """Fewest operations (those `allowed`, or all) from each value to one meeting `spec` (values that cannot
    are left out)."""
    dist = {v: 0 for v in preds if _matches(v, spec)}
    layer = list(dist)
    depth = 0
    while layer:
        depth += 1
        nxt = []
        for value in layer:
            for prev, op in preds[value]:
                if prev not in dist and (allowed is None or op in allowed):
                    dist[prev] = depth
                    nxt.append(prev)
        layer = nxt
    return dist


def _ops_of(effects: Any, comp: str, sim: Simulator) -> list[tuple[str, Any]]:
    """The (kind, argument) operations one effect has on a numeric variable, as NumericPlanner lists them."""
    ops: list[tuple[str, Any]] = []
    if comp in effects.set:
        ops.append(("const", effects.set[comp]))
    if comp in effects.shift:
        ops.append(("shift", effects.shift[comp]))
    if comp in effects.add:
        ops.append(("add", effects.add[comp]))
    if comp in effects.append:
        ops.append(("digit", effects.append[comp]))
    if comp in effects.clear:
        ops.append(("const", sim.variables[comp].initial))
    return ops


def _zero_one_distances(preds: Mapping[Any, list[tuple[Any, int]]], spec: Spec, charged: frozenset[int],
                        free_values: Sequence[Any]) -> dict[Any, int]:
    """Fewest charged operations from each value to one meeting `spec`, the others free (a 0-1 breadth-first
    search backwards); a value some rule or the program's end sets for free is one step from anywhere at no
    cost, so nothing is further than it."""
    from collections import deque

    dist = {v: 0 for v in preds if _matches(v, spec)}
    queue = deque(dist)
    while queue:
        value = queue.popleft()
        here = dist[value]
        for prev, op in preds[value]:
            cost = here + (op in charged)
            if cost < dist.get(prev, BIG):
                dist[prev] = cost
                if op in charged:
                    queue.append(prev)
                else:
                    queue.appendleft(prev)
    cap = min((dist.get(v, BIG) for v in free_values), default=BIG)
    if cap < BIG:
        dist = {v: min(d, cap) for v, d in dist.items()}
        dist.update({v: cap for v in preds if v not in dist})
    return dist


def _touch_sets(sim: Simulator) -> list[frozenset[str]]:
    """What one press (or one other action) can change at once: each edge's effects with its part's own
    state; a rotation walks several edges, so a part's rotate edges together; a rule changes what it sets
    in the same step as what it reads (the action that fires it changed one of those); the program's end
    changes its status and effects together. An object action moves one object."""
    out: set[frozenset[str]] = set()
    for part in sim.parts.values():  # with v2 chords
        own = {part.id} if part.stateful else set()
        rotate: set[str] = set()
        for edge in part.edges:
            touched = own | edge.effects.touched()
            if edge.action == "rotate":
                rotate |= touched
            else:
                out.add(frozenset(touched))
        if rotate:
            out.add(frozenset(rotate))
    for rule in sim.hag.rules:
        out.add(frozenset(rule.effects.touched() | set(rule.when)))
    program = sim.hag.program
    if program is not None:
        out.add(frozenset(program.on_finish.touched() | {program.status}))
    if sim.wait_touches():  # one wait may run through several events (stages, keep-warm, timers) at once
        out.add(frozenset(sim.wait_touches() | ({program.status} if program is not None else set())))
    return sorted(out, key=sorted)


def independent_groups(touch: Sequence[frozenset[str]], goal: Mapping[str, Any]) -> list[dict[str, Any]]:
    """The goal's clauses split into groups such that no single press changes components of two groups
    (their bounds then add up)."""
    comps = list(goal)
    parent = {c: c for c in comps}

    def find(c: str) -> str:
        while parent[c] != c:
            c = parent[c]
        return c

    for changed in touch:
        hit = [c for c in comps if c in changed]
        for other in hit[1:]:
            parent[find(other)] = find(hit[0])
    groups: dict[str, dict[str, Any]] = {}
    for comp in comps:
        groups.setdefault(find(comp), {})[comp] = goal[comp]
    return list(groups.values())


@lru_cache(maxsize=64)
def numeric_planner(sim: Simulator) -> NumericPlanner:
    """The (cached) NumericPlanner of a simulator."""
    return NumericPlanner(sim)


def shortest_plan_in_presses(sim: Simulator, start: State, goal: Mapping[str, Spec], *, max_expansions: int,
                             lines_bound: _Heuristic,
                             abstract: Callable[[State], Hashable], deadline: float | None = None,
                             checkpoint: tuple[float, Callable[[], None]] | None = None) -> list[Action]:
    """A plan from `start` meeting `goal` with the fewest presses (then the fewest lines); deterministic.
    `deadline` and `checkpoint` are `best_first`'s."""
    if sim.satisfies(start, goal):
        return []
    planner = numeric_planner(sim)
    relevant = sim.relevance(goal)
    groups = independent_groups(planner.touch, goal)

    def h(state: State) -> int:
        return press_bound(planner, lines_bound, state, groups, goal)

    built: list[Callable[[State], int]] = []  # the pattern bounds so far: each stage adds to the last

    def stronger(clauses: bool) -> Callable[[], Callable[[State], int] | None]:
        def build() -> Callable[[State], int] | None:
            pattern = pattern_bound(sim, start, goal, clauses=clauses)
            if pattern is None:
                return None
            built.append(pattern)
            bounds = list(built)
            return lambda state: press_bound(planner, lines_bound, state, groups, goal,
                                             lambda s: max(bound(s) for bound in bounds))
        return build

    # the clause patterns cost more than the full unreachability proof: it runs first, if still pending
    stages = [(PATTERN_AFTER, False, stronger(False)), (CLAUSE_PATTERNS_AFTER, True, stronger(True))]
    steps = best_first(sim, start, lambda state: sim.satisfies(state, goal), h, lambda state: _successors(sim, planner, state, relevant, goal),
                       abstract, max_expansions, deadline=deadline, checkpoint=checkpoint, refine=stages)
    return _merge_presses(sim, start, [action for step in steps for action in step])


def press_bound(planner: NumericPlanner, lines_bound: _Heuristic, state: State,
                groups: Sequence[Mapping[str, Spec]], goal: Mapping[str, Spec],
                pattern: Callable[[State], int] | None = None) -> int:
    """Admissible bound on the cost (PRESS per press, plus one per line) still needed to meet the goal's
    `groups` (`independent_groups`) from `state`. No action changes components of two groups, so the
    groups' bounds add up; within a group one action may serve several clauses, so the max."""
    total_presses = total_lines = 0
    landmark = landmarks_for(planner.sim).count(state, goal, planner.achiever_presses)
    for part in groups:
        plain = {c: v for c, v in part.items() if c not in planner.numerics}
        lines = lines_bound(state, plain) if plain else 0
        need = max(planner.bound(state, part), lines_bound.presses(state, plain) if plain else 0)
        if len(part) > 1:  # a key that resets several clauses at once (Stop/Clear) merged them
            need = max(need, planner.partitioned_bound(state, part, goal))
        total_presses += max(lines, need)
        total_lines += max(lines, 1 if need else 0)
    total_presses = max(total_presses, math.ceil(landmark - 1e-9))
    if pattern is not None:  # the whole goal's presses in the abstraction (it may count a press two groups share)
        total_presses = max(total_presses, pattern(state))
    return PRESS * total_presses + max(total_lines, 1 if total_presses else 0)


def numeric_moves(sim: Simulator, planner: NumericPlanner, state: State, relevant: Relevance,
                  goal: Mapping[str, Spec]) -> Iterator[tuple[tuple[Action, ...], State]]:
    """The v2 shortcuts from `state` toward `goal`, applied: `press(key, N)` jumps and typed keypad entries
    (actions, next state), besides the single candidate actions every search tries."""
    for part_id in sorted(relevant.parts):
        if sim.parts[part_id].stateful:
            continue
        for count in planner.jumps(state, part_id, goal):
            action = Action("press", (sim.parts[part_id].name, count))
            result = sim.apply(state, action)
            if result.ok:
                yield (action,), result.state
    for actions in planner.entries(state, relevant.parts, goal):
        path = sim.trajectory(state, actions)
        if path.ok:
            yield actions, path.end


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
    for actions, nxt in numeric_moves(sim, planner, state, relevant, goal):
        offer(actions, nxt)
    for nxt, (cost, actions) in best.items():
        yield actions, nxt, cost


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
