"""Proofs that a goal is unreachable, with the condition that blocks it, in words.

A sound over-approximation of what an appliance can reach from a start state (it may call an unreachable
goal "unknown", never a reachable one "unreachable"):

1. **Relevance**: only the components the goal depends on are tracked: the goal's own, then those the
   conditions (guards, edge selectors, interlocks) of the effects that change them read, and so on, the
   same closure `Simulator.relevance` walks. Every other component is free: it may hold any value it can
   ever be given.
2. **Value sets** (no guards): a finite component (a stateful part, an enum variable) holds its start
   value or a value some effect assigns it; a numeric variable holds a value of its range, or, where the
   range is small, one of the values its effects (inc/dec with wrap or clamp, add, set, clear, keypad
   digits) reach from its start value, applied with every guard ignored.
3. **Joint values** (with guards and interlocks): the tracked components (finite ones, and numeric
   variables of a few hundred values moved by arithmetic only, their effects applied exactly) form an
   abstract state;
   an action (an edge of a part), a rule or the program's end moves it when its conditions may hold (the
   tracked components exactly, the free ones by their value sets) and no interlock surely blocks it. The
   abstract states reachable from the start's projection contain the projection of every reachable state.

The ways the state changes (sources) are every edge of a part and of a chord (a chord's pseudo-part: no
interlock blocks it, its `requires` guard it), every rule, every timer (guarded by its `when`, its effects;
when it fires is ignored) and the program's clock: its end (then keep-warm), the next stage, the delay's end
(`delayed` -> `running`), the keep-warm's end, the switch to the delay status right after a start (only
while some term of the delay's duration is above 0), and the stage's writes when the status starts or stops.
Time is abstracted away: waiting may apply any of these while its status counts. An effect on `@focus` is
one source per value of the focus variable (guarded by it), written on the field it names (`none`: no
field), and `next` gives the next field (cyclic; from `none`, the first). A hold-to-repeat key is its press
(the touch) and its hold edge applied any number of times; the interlocks checked before the touch block
the repetitions only when neither the touch, the edge nor a rule changes what they read. The program's
`remaining` (the time left, written by the clock) is never tracked: it may hold any value of its range.

Exogenous events (`Hag.events`) are deliberately ignored: a plan never contains one, so a goal only an event
reaches is unreachable for a plan (the verdict the planners need), though the appliance may get there.

A goal clause no reachable abstract state (or value set) meets is blocked; the smallest set of clauses
that cannot hold together is reported, with the actions that would establish each clause and what stops
them (a guard on another clause's component, an effect that undoes it, an interlock). Only *settled*
abstract states meet the goal: after every action or wait the engine applies the rules until nothing
changes, so a state in which a rule surely applies and changes a tracked value is passed through, never
ended in (used only where the rules provably settle: set/clear rules without a cycle; see `_rules_settle`).

The analysis models the constructs of the HAG model it knows (the `_KNOWN` field lists): a HAG that sets
any other field gets no proof (None), so a construct added later can never make it unsound.
"""

from __future__ import annotations

import dataclasses
import itertools
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Callable, Iterable, Mapping, Sequence

from mage_cli.hag.conditions import spec_key, value_matches
from mage_cli.hag.model import NO_FOCUS, Chord, Edge, Effects, Event, Hag, Interlock, Part, Program, Repeat, Rule
from mage_cli.hag.program import Const, Delay, KeepWarm, Read, Stage, Sum, Timer
from mage_cli.hag.numeric import Numeric, NumericValueError
from mage_cli.sim.symbolic.engine import Simulator, State

MAX_ABSTRACT_STATES = 50_000  # joint values explored before the analysis gives up (no proof)
MAX_PATTERN_PRODUCT = 200_000  # tracked components are added while the product of their domains stays below
QUICK_PATTERN_PRODUCT = 300  # the same, for the proof tried before every search (it must cost ~1 ms)
QUICK_ABSTRACT_STATES = 600  # the quick proof's second try: a larger pattern while its joint values stay this few
QUICK_RETRY_PRODUCT = 2_000  # and the product of its domains this small
QUICK_WORK = 6_000  # and the joint values times the sources moving them this few (a few ms)
MAX_TRACKED_RANGE = 400  # a numeric variable with at most this many values may be tracked jointly
MAX_NUMERIC_CLOSURE = 5_000  # a numeric variable's reachable values are computed when its range is this small

# The fields of the HAG model this analysis reads; a HAG using any other field is not analysed.
# `Hag.events` is read and deliberately ignored: an exogenous event is the environment's, and a plan never
# contains one, so a goal only an event reaches is unreachable *for a plan* (the verdict planners need).
_KNOWN: dict[type, frozenset[str]] = {
    Hag: frozenset({"id", "category", "split", "document", "pages", "parts", "variables", "objects", "locations",
                    "interlocks", "rules", "program", "instance", "appearance", "raw", "source", "schema_version",
                    "timers", "chords", "events"}),
    Part: frozenset({"id", "name", "aliases", "kind", "type", "initial", "nodes", "edges", "unit", "quantity",
                     "max_presses", "pages", "layout", "shows", "lit", "boxes"}),
    Edge: frozenset({"action", "source", "target", "direction", "angle", "duration", "when", "requires",
                     "message", "effects", "irreversible", "repeat"}),
    Effects: frozenset({"set", "append", "clear", "shift", "add", "focus_shift", "focus_append", "focus_clear",
                        "next", "focus_fields", "focus"}),
    Rule: frozenset({"id", "when", "effects"}),
    # durations (`expr`, stages', delay's, keep-warm's, timers' `after`) are ignored: time is abstracted away
    Program: frozenset({"status", "duration", "on_finish", "expr", "stages", "stage", "remaining", "delay",
                        "keep_warm"}),
    Interlock: frozenset({"id", "when", "parts", "all_except", "message"}),
    Timer: frozenset({"id", "when", "after", "effects", "restart", "restart_parts"}),
    Chord: frozenset({"id", "name", "keys", "part"}),
    Event: frozenset({"id", "name", "when", "effects"}),
    Stage: frozenset({"id", "duration"}),
    Delay: frozenset({"duration", "status", "until"}),
    KeepWarm: frozenset({"duration", "status", "on_end"}),
    Repeat: frozenset({"every_ms"}),
}

Clause = tuple[str, Any]  # (component, condition spec)


@dataclass(frozen=True)
class Blocked:
    """Why a goal is unreachable: the goal components whose clauses cannot hold (together), the condition
    as text ("child lock=on and status=running") and the reason in words."""

    components: tuple[str, ...]
    condition: str
    why: str


@dataclass(frozen=True)
class _Source:
    """One way the state changes: an edge of a part, a rule, or the program's end."""

    label: str  # "hold(stop/clear)", "rule door_pauses", "the program's end"
    part: str | None
    guard: tuple[Clause, ...]  # every clause that must hold (node, when, requires)
    assigns: tuple[tuple[str, Any], ...]  # finite components given a value (set, clear, the edge's target)
    moves: tuple[tuple[str, str, Any], ...]  # numeric (variable, kind, argument): kind shift | add | digit | const
    locks: tuple[Interlock, ...]
    # what it costs a plan (`pattern_distances`): "action" (one press or other action each time), "touch"
    # (a press of a part that also repeats while held: it may begin a hold), "repeat" (a hold-to-repeat's
    # firings: one hold, with its touch), "rotate" (a rotation walks several edges of its part in one
    # action), "wait" (one wait may apply several) or "free" (a rule, the clock's writes when the status
    # changes)
    step: str = "action"


@dataclass(frozen=True)
class Move:
    """One source compiled onto a pattern's positions: the checks its guard makes there, the interlocks
    that surely block it (their clauses there), its writes and numeric moves."""

    checks: tuple[tuple[int, Any], ...]
    locks: tuple[tuple[tuple[int, Any], ...], ...]
    writes: tuple[tuple[int, Any], ...]
    moves: tuple[tuple[int, str, Any, Numeric], ...]
    source: _Source


class Explorer:
    """The abstract moves from one joint value, fast: per position and value, the moves whose checks there
    pass (a bit mask), and the distinct interlocks with the moves they block."""

    def __init__(self, moves: list[Move], *, memo: bool = True) -> None:
        self.moves = moves
        self.full = (1 << len(moves)) - 1
        self.checks: dict[int, list[tuple[int, Any]]] = {}  # position -> (move bit, spec)
        locks: dict[tuple, tuple[tuple[tuple[int, Any], ...], int]] = {}  # key -> (clauses, moves it blocks)
        for k, move in enumerate(moves):
            for i, spec in move.checks:
                self.checks.setdefault(i, []).append((1 << k, spec))
            for lock in move.locks:
                key = tuple((i, spec_key(spec)) for i, spec in lock)
                clauses, mask = locks.get(key, (lock, 0))
                locks[key] = (clauses, mask | (1 << k))
        self.locks = list(locks.values())
        self._ok: dict[tuple[int, Any], int] = {}
        self._succ: dict[tuple, list[tuple[tuple, int]]] | None = {} if memo else None

    def _passing(self, i: int, value: Any) -> int:
        key = (i, value)
        mask = self._ok.get(key)
        if mask is None:
            mask = self.full
            for bit, spec in self.checks.get(i, ()):
                if not _clause_holds(value, spec):
                    mask &= ~bit
            self._ok[key] = mask
        return mask

    def successors(self, values: tuple) -> list[tuple[tuple, int]]:
        """(joint values after, move index) for every move that applies to `values`."""
        found = self._succ.get(values) if self._succ is not None else None
        if found is not None:
            return found
        mask = self.full
        for i in self.checks:
            mask &= self._passing(i, values[i])
            if not mask:
                break
        for lock, blocked in self.locks:
            if mask & blocked and all(_clause_holds(values[i], spec) for i, spec in lock):
                mask &= ~blocked
        out = []
        while mask:
            low = mask & -mask
            k = low.bit_length() - 1
            mask ^= low
            move = self.moves[k]
            new = list(values)
            for i, v in move.writes:
                new[i] = v
            for i, kind, arg, numeric in move.moves:
                new[i] = arg if kind == "const" else numeric.shift(new[i], arg) if kind == "shift" \
                    else numeric.add(new[i], arg)
            out.append((tuple(new), k))
        if self._succ is not None:
            self._succ[values] = out
        return out


def _clause_holds(value: Any, spec: Any) -> bool:
    """One clause on one value, as `conditions.holds` reads it."""
    if spec.__class__ is str:
        return (value if value.__class__ is str else str(value)) == spec
    return value_matches(value, spec)


def _interval_meets(numeric: Numeric, spec: Mapping[str, Any]) -> bool:
    """Whether some value of the variable's range (its grid, or the empty field) meets bounds `spec`,
    by arithmetic on the grid rather than a walk over it (a keypad time field has thousands of values)."""
    if _clause_holds(numeric.lowest, spec):
        return True
    low = max([numeric.min] + [v for k, v in spec.items() if k in ("ge", "gt")])
    first = numeric.min + max(0, -(-(low - numeric.min) // numeric.step)) * numeric.step  # first grid value >= low
    for value in (first, first + numeric.step):  # `gt` may exclude the first
        if numeric.min <= value <= numeric.max and _clause_holds(value, spec):
            return True
    return False


def _unmodelled(hag: Hag) -> str | None:
    """The first model field this analysis does not know that the HAG sets (None: everything is modelled)."""
    parts = [*hag.parts, *(chord.part for chord in hag.chords)]
    objects: list[Any] = [hag, *parts, *hag.rules, *hag.interlocks, *hag.timers, *hag.chords, *hag.events]
    for part in parts:
        objects += [*part.edges, *(edge.effects for edge in part.edges), *(e.repeat for e in part.edges if e.repeat)]
    objects += [rule.effects for rule in hag.rules] + [timer.effects for timer in hag.timers]
    program = hag.program
    if program is not None:
        objects += [program, program.on_finish, *program.stages]
        objects += [x for x in (program.delay, program.keep_warm) if x is not None]
        if program.keep_warm is not None and program.keep_warm.on_end is not None:
            objects.append(program.keep_warm.on_end)
    for obj in objects:
        known = _KNOWN.get(type(obj))
        if known is None:
            return type(obj).__name__
        for f in dataclasses.fields(obj):
            if f.name in known:
                continue
            value = getattr(obj, f.name)
            if f.default is not dataclasses.MISSING:
                default = f.default
            elif f.default_factory is not dataclasses.MISSING:  # type: ignore[misc]
                default = f.default_factory()  # type: ignore[misc]
            else:
                default = None
            if value != default and value not in (None, (), {}, "", False):
                return f"{type(obj).__name__}.{f.name}"
    return None


class Reachability:
    """The unreachability prover of one simulator (tables built once, proofs cached per goal and start)."""

    def __init__(self, sim: Simulator) -> None:
        self.sim = sim
        self.unmodelled = _unmodelled(sim.hag)
        program = sim.hag.program
        # the program's `remaining` takes any value of its range while the clock counts: it is never tracked
        self._countdown = frozenset({program.remaining} if program is not None and program.remaining else ())
        self.sources = self._sources()
        self._closures: dict[tuple[str, Any], frozenset[Any] | None] = {}
        self._proofs: dict[tuple, Blocked | None] = {}
        self._settle: bool | None = None
        self._in_range: dict[tuple[str, str], bool] = {}  # (variable, spec): some value of the whole range meets it

    # ----- the model
    def _sources(self) -> list[_Source]:
        sim = self.sim
        out: list[_Source] = []
        for part in [*sim.hag.parts, *(chord.part for chord in sim.hag.chords)]:
            if part.is_display:
                continue  # a display accepts no action
            stateful = sim._stateful[part.id]
            earlier: dict[tuple[str, str | None], list[Edge]] = {}
            for edge in part.edges:
                before = earlier.setdefault((edge.action, edge.source if part.stateful else None), [])
                shadowed = self._not_selected_before(edge, before)
                before.append(edge)
                if shadowed is None:
                    continue  # an earlier edge of the same action is always selected first: this one never fires
                guard: list[Clause] = []
                if stateful and edge.source is not None:
                    guard.append((part.id, edge.source))
                guard += list(edge.when.items()) + list(edge.requires.items()) + shadowed
                target = (part.id, edge.target) if stateful and edge.target is not None else None
                # a chord's pseudo-part has no interlocks (they block parts, not chords: `Simulator._locks`)
                locks = self._repeat_locks(part, edge) if edge.repeat is not None else sim._locks[part.id]
                step = "repeat" if edge.repeat is not None else "rotate" if edge.action == "rotate" else \
                    "touch" if edge.action == "press" and any(e.repeat is not None for e in part.edges) else "action"
                out += self._expand(f"{edge.action}({part.name})", part.id, guard, edge.effects, target, locks, step)
        for rule in sim.hag.rules:
            out += self._expand(f"rule {rule.id}", None, list(rule.when.items()), rule.effects, step="free")
        for timer in sim.hag.timers:  # it fires only while its condition holds; when is ignored
            out += self._expand(f"the {timer.id} timer", None, list(timer.when.items()), timer.effects, step="wait")
        if sim.hag.program is not None:
            out += self._program_sources(sim.hag.program)
        return out

    def _not_selected_before(self, edge: Edge, before: Sequence[Edge]) -> list[Clause] | None:
        """What must hold for `edge` to be the one an action selects (`Simulator._select`: the first edge of
        the action from the current node whose `when` holds): the negation of each earlier edge's `when`
        that is a single clause (a longer one negates to an alternative, left out: weaker, still sound);
        None when an earlier edge has no `when` (it is always selected). Holds pick by duration and
        rotations and `set` by direction and target, so they get nothing."""
        if edge.action in ("hold", "rotate", "set"):
            return []
        out: list[Clause] = []
        for other in before:
            if not other.when:
                return None
            if len(other.when) == 1:
                ((comp, spec),) = other.when.items()
                out.append((comp, {"not": spec}))  # exactly `conditions.holds` negated
        return out

    def _repeat_locks(self, part: Part, edge: Edge) -> tuple[Interlock, ...]:
        """The interlocks that surely block every firing of a hold-to-repeat edge. The engine checks them once,
        before the touch; the touch (a press) and each firing (with the rules after it) may then change what
        they read, so only those reading nothing the touch, the edge or a rule writes still block a firing."""
        written: set[str] = set(edge.effects.touched()) | {part.id}
        for other in part.edges:
            if other.action == "press":
                written |= other.effects.touched()
        for rule in self.sim.hag.rules:
            written |= rule.effects.touched()
        return tuple(lock for lock in self.sim._locks[part.id] if not written & set(lock.when))

    def _program_sources(self, program: Program) -> list[_Source]:
        """Waiting, as sources guarded by the counting statuses, with every write the clock can make
        (`clock.Clock._fire` and `_status_changed`): the program's end (then keep-warm), the next stage, the
        delay's end, the keep-warm's end, and the switch to the delay status right after a start."""
        sim = self.sim
        status = program.status
        v2 = sim._clock is not None
        delay = program.delay.status if v2 and program.delay is not None else None
        warm = program.keep_warm.status if v2 and program.keep_warm is not None else None
        running = ((status, "running"),)
        written = program.on_finish.set.get(status)
        if written is None and not v2 and "status" in program.on_finish.set:
            finish = None  # the v1 engine writes no end status then
        else:
            final = "finished" if written is None else written
            if warm is not None and final == "finished":
                final = warm  # the end goes straight on into keep-warm
            finish = None if final == written else (status, final)
        out = self._expand("the program's end", None, list(running), program.on_finish, finish, step="wait")
        if not v2:
            return out
        stage = program.stage if program.stage is not None else None  # `program:stage` is never read by a goal
        if stage is not None:
            ids = [st.id for st in program.stages]
            out += [_Source("the next stage", None, running + ((stage, here),), ((stage, nxt),), (), (), "wait")
                    for here, nxt in zip(ids, ids[1:])]
            others = [v for v in (self._domain(stage) or ()) if v not in ids]
            if len(ids) > 1 and others:  # the clock reads a stage it does not know as the first one
                out.append(_Source("the next stage", None, running + ((stage, others),), ((stage, ids[1]),), (), (),
                                   "wait"))
            counting = ["running"] + ([delay] if delay else [])
            out.append(_Source("a start", None, ((status, counting),), ((stage, ids[0]),), (), (), "free"))
            domain = self._domain(status)
            idle = [v for v in domain if v not in counting + ["paused"]] if domain is not None else None
            out.append(_Source("the program's stop", None, ((status, idle),) if idle else (),
                               ((stage, sim.variables[stage].initial),), (), (), "free"))
        if delay is not None:
            # the clock delays a start only while the delay lasts more than 0 s (`Clock._status_changed`)
            out += [_Source("a delayed start", None, running + clauses, ((status, delay),), (), (), "free")
                    for clauses in self._positive(program.delay.duration)]
            out.append(_Source("the delay's end", None, ((status, delay),), ((status, "running"),), (), (), "wait"))
        if warm is not None:
            on_end = program.keep_warm.on_end or Effects()
            last = None if status in on_end.set and on_end.set[status] != warm else (status, "idle")
            out += self._expand("the keep-warm's end", None, [(status, warm)], on_end, last, step="wait")
        return out

    def _positive(self, expr: Any) -> list[tuple[Clause, ...]]:
        """Guards one of which holds whenever duration `expr` lasts more than 0 s ([()]: no constraint known):
        a sum of durations lasts while one of its terms does; a numeric variable (no keypad) while above 0."""
        if isinstance(expr, Const):
            return [()] if expr.seconds > 0 else []
        if isinstance(expr, Sum):
            out: list[tuple[Clause, ...]] = []
            for term in expr.terms:
                if isinstance(term, Read) and term.comp in self.sim.numerics \
                        and self.sim.numerics[term.comp].min < 0:
                    return [()]  # a negative term: the sum's sign says nothing of the others
                out += [g for g in self._positive(term) if g not in out]
            return out
        if isinstance(expr, Read) and expr.comp in self.sim.numerics:
            numeric = self.sim.numerics[expr.comp]
            if numeric.entry is None and numeric.min >= 0:
                return [((expr.comp, {"gt": 0}),)]
        return [()]

    def _expand(self, label: str, part: str | None, guard: list[Clause], effects: Effects,
                target: tuple[str, Any] | None = None, locks: tuple[Interlock, ...] = (),
                step: str = "action") -> list[_Source]:
        """The sources of one effect: one, or with `@focus` effects one per value of the focus variables,
        guarded by it, the effects written on the field it names (as `Simulator.resolved_effects` does)."""
        if not effects.focus:
            return [_Source(label, part, tuple(guard), self._assigns(effects, target), self._moves(effects), locks,
                            step)]
        sim = self.sim
        foci = sorted(set(effects.focus_shift) | set(effects.focus_append) | set(effects.focus_clear)
                      | set(effects.next))
        out = []
        for values in itertools.product(*(self._focus_values(f, effects) for f in foci)):
            now = dict(zip(foci, values))
            extra = [(f, v) for f, v in now.items() if f not in effects.set and f not in effects.clear]
            fields = {f: v for f, v in now.items() if v in sim.variables[f].fields}
            moves = list(self._moves(effects))  # the engine's order: the plain effects, then the focused ones
            for f, steps in effects.focus_shift.items():
                if f in fields:
                    moves.append((fields[f], "shift", steps))
            for f, digits in effects.focus_append.items():
                if f in fields:
                    moves.append((fields[f], "digit", digits))
            for f in effects.focus_clear:
                if f in fields:
                    moves.append((fields[f], "const", sim.variables[fields[f]].initial))
            moves = [m for m in moves if m[0] in sim.numerics] + \
                [m for m in moves if m[0] not in sim.numerics]
            assigns = dict(self._assigns(effects))
            for f, kind, arg in [m for m in moves if m[0] not in sim.numerics]:
                assigns[f] = arg if kind == "const" else None  # typed digits: an open variable, never tracked
            moves = [m for m in moves if m[0] in sim.numerics]
            for f in effects.next:
                order = sim.variables[f].fields
                v = now[f]
                assigns[f] = order[(order.index(v) + 1) % len(order)] if v in order else order[0]
            if target is not None:
                assigns[target[0]] = target[1]
            text = ", ".join(f"{f}={v}" for f, v in now.items())
            out.append(_Source(f"{label} [{text}]", part, tuple(guard) + tuple(extra),
                               tuple((c, v) for c, v in assigns.items() if v is not None), tuple(moves), locks,
                               step))
        return out

    def _focus_values(self, focus: str, effects: Effects) -> tuple[Any, ...]:
        """The values a focus variable may have when the effects on its field apply: the one the same effects
        set or clear it to (they apply first), else any of its domain (its fields and `none`)."""
        sim = self.sim
        if focus in effects.set:
            return (effects.set[focus],)
        if focus in effects.clear:
            return (sim.variables[focus].initial,)
        return self._domain(focus) or ()

    def _assigns(self, effects: Effects, last: tuple[str, Any] | None = None) -> tuple[tuple[str, Any], ...]:
        """Finite components an effect gives a value, in the engine's order (set, then clear, then the target)."""
        sim = self.sim
        values: dict[str, Any] = {}
        for comp, value in effects.set.items():
            if comp not in sim.numerics:
                values[comp] = value
        for comp in effects.clear:
            if comp not in sim.numerics:
                values[comp] = sim.variables[comp].initial if comp in sim.variables else ""
        if last is not None:
            values[last[0]] = last[1]
        return tuple(values.items())

    def _moves(self, effects: Effects) -> tuple[tuple[str, str, Any], ...]:
        sim = self.sim
        moves: list[tuple[str, str, Any]] = [(c, "const", v) for c, v in effects.set.items() if c in sim.numerics]
        moves += [(c, "shift", n) for c, n in effects.shift.items()]
        moves += [(c, "add", a) for c, a in effects.add.items()]
        moves += [(c, "digit", d) for c, d in effects.append.items() if c in sim.numerics]
        moves += [(c, "const", sim.variables[c].initial) for c in effects.clear if c in sim.numerics]
        return tuple(moves)

    def _trackable(self, comp: str) -> bool:
        """Whether a component can be tracked jointly: a finite one, or a numeric variable with a small range
        moved by arithmetic only (a keypad's partial entries are not enumerated)."""
        if self._finite(comp):
            return True
        if comp in self._countdown:
            return False
        numeric = self.sim.numerics.get(comp)
        return numeric is not None and self._size(comp) <= MAX_TRACKED_RANGE and not any(
            c == comp and kind == "digit" for src in self.sources for c, kind, _ in src.moves)

    def _size(self, comp: str) -> int:
        numeric = self.sim.numerics.get(comp)
        if numeric is not None:
            return int(round((numeric.max - numeric.min) / numeric.step)) + 2
        return len(self._domain(comp) or ())

    def _finite(self, comp: str) -> bool:
        sim = self.sim
        return comp in sim.parts or (comp in sim.variables and sim.variables[comp].type in ("enum", "focus"))

    def _domain(self, comp: str) -> tuple[Any, ...] | None:
        """The simulator's domain, and a focus variable's: its fields and `none`."""
        var = self.sim.variables.get(comp)
        if var is not None and var.type == "focus":
            return tuple(var.fields) + (NO_FOCUS,)
        return self.sim.domain(comp)

    # ----- value sets (no guards)
    def values(self, comp: str, start: State) -> frozenset[Any] | None:
        """The values `comp` may hold from `start`, guards ignored (None: any value it can hold)."""
        sim = self.sim
        have = start[sim.index[comp]]
        if self._finite(comp):
            given = {value for src in self.sources for c, value in src.assigns if c == comp}
            return frozenset({have} | given)
        numeric = sim.numerics.get(comp)
        if numeric is None or comp in self._countdown:
            return None  # digits variables, objects, the program's countdown (the clock writes it): any value
        key = (comp, have)
        if key not in self._closures:
            self._closures[key] = self._closure(comp, numeric, have)
        return self._closures[key]

    def _closure(self, comp: str, numeric: Numeric, have: Any) -> frozenset[Any] | None:
        """Every value the variable's own effects reach from `have` and from the constants effects set."""
        size = int(round((numeric.max - numeric.min) / numeric.step)) + 1
        if size > MAX_NUMERIC_CLOSURE:
            return None
        moves = [(kind, arg) for src in self.sources for c, kind, arg in src.moves if c == comp]
        if any(kind == "digit" for kind, _ in moves):
            return None  # a keypad reaches nearly every value of its range: not worth the walk
        seen = {have} | {arg for kind, arg in moves if kind == "const"}
        queue = list(seen)
        for value in queue:
            for kind, arg in moves:
                if kind == "const":
                    continue  # constants are seeds already
                try:
                    new = numeric.move(value, kind, arg)
                except NumericValueError:
                    continue  # the keypad refuses the digit: no new value
                if new not in seen:
                    seen.add(new)
                    queue.append(new)
                    if len(seen) > 4 * MAX_NUMERIC_CLOSURE:
                        return None
        return frozenset(seen)

    def may_hold(self, comp: str, spec: Any, values: frozenset[Any] | None) -> bool:
        """Whether some value of the set meets the clause (None: any value the component can hold)."""
        if values is not None:
            return any(_clause_holds(v, spec) for v in values)
        numeric = self.sim.numerics.get(comp)
        if numeric is None:
            return True
        if numeric.entry is not None and (spec.__class__ is not dict or "not" in spec):
            return True  # a partial keypad entry compares as text: do not try to rule it out
        key = (comp, repr(spec))
        if key not in self._in_range:
            self._in_range[key] = _interval_meets(numeric, spec) if spec.__class__ is dict and \
                set(spec) <= {"ge", "gt", "le", "lt"} else \
                any(_clause_holds(v, spec) for v in itertools.chain(numeric.grid(), (numeric.lowest,)))
        return self._in_range[key]

    def must_hold(self, spec: Any, values: frozenset[Any] | None) -> bool:
        """Whether every value of the set meets the clause (never for an unknown set)."""
        return values is not None and all(_clause_holds(v, spec) for v in values)

    # ----- the proof
    def prove(self, start: State, goal: Mapping[str, Any], limit: int = MAX_PATTERN_PRODUCT,
              states: int = MAX_ABSTRACT_STATES) -> Blocked | None:
        """Why `goal` cannot be reached from `start`, or None when the abstraction finds a way (the goal may
        still be unreachable: only the search can tell then). `limit` bounds the product of the tracked
        components' domains, `states` the joint values explored: smaller ones are quicker and prove less."""
        if self.unmodelled is not None or not goal:
            return None
        pattern = self._pattern(goal, limit)
        key = (limit, states, tuple(sorted((c, repr(s)) for c, s in goal.items())),
               tuple(start[self.sim.index[c]] for c in self._watched(goal, pattern)))
        if key not in self._proofs:
            if len(self._proofs) > 10_000:
                self._proofs.clear()
            self._proofs[key] = self._prove(start, goal, pattern, states)
        return self._proofs[key]

    def leaves_out(self, goal: Mapping[str, Any], limit: int) -> bool:
        """Whether the pattern for `limit` leaves out a goal component that could be tracked."""
        pattern = self._pattern(goal, limit)
        return any(c in self.sim.index and c not in pattern and self._trackable(c) for c in goal)

    def _watched(self, goal: Mapping[str, Any], pattern: Sequence[str]) -> list[str]:
        """The components whose start value the proof depends on: tracked ones, and every numeric or finite
        component read by a guard or the goal (their value sets start from it)."""
        comps = set(pattern) | set(goal)
        for src in self.sources:
            comps |= {c for c, _ in src.guard} | {c for lock in src.locks for c in lock.when}
        return sorted(c for c in comps if c in self.sim.index)

    def _pattern(self, goal: Mapping[str, Any], limit: int) -> list[str]:
        """The finite components tracked jointly: the goal's, then those read by the conditions of what
        changes them, breadth first, while the product of their domains stays small."""
        sim = self.sim
        pattern: list[str] = []
        size = 1
        layer = [c for c in sim.components if c in goal and self._trackable(c)]
        while layer:
            nxt: list[str] = []
            for comp in layer:
                if comp in pattern:
                    continue
                domain = self._size(comp)
                if size * domain > limit:
                    continue
                pattern.append(comp)
                size *= domain
                for src in self.sources:
                    if any(c == comp for c, _ in src.assigns) or any(c == comp for c, _, _ in src.moves):
                        reads = [c for c, _ in src.guard] + [c for lock in src.locks for c in lock.when]
                        nxt += [c for c in sim.components if c in reads and self._trackable(c) and c not in pattern]
            layer = list(dict.fromkeys(nxt))
        return pattern

    def value_sets(self, start: State) -> Callable[[str], frozenset[Any] | None]:
        """`values(comp, start)` memoised for one walk (None for a component the simulator does not have)."""
        sets: dict[str, frozenset[Any] | None] = {}

        def value_set(comp: str) -> frozenset[Any] | None:
            if comp not in sets:
                sets[comp] = self.values(comp, start) if comp in self.sim.index else None
            return sets[comp]

        return value_set

    def compile(self, pattern: Sequence[str], value_set: Callable[[str], frozenset[Any] | None]) -> list[Move]:
        """The sources that may move the joint values of `pattern` (their guards on free components may hold
        for some value of their sets), each with its checks, interlocks and writes on pattern positions."""
        sim = self.sim
        at = {c: i for i, c in enumerate(pattern)}
        compiled = []
        for src in self.sources:
            if not all(self.may_hold(c, s, value_set(c)) for c, s in src.guard if c not in at):
                continue
            checks = tuple((at[c], s) for c, s in src.guard if c in at)
            locks = tuple(tuple((at[c], s) for c, s in lock.when.items() if c in at) for lock in src.locks
                          if all(c in at or self.must_hold(s, value_set(c)) for c, s in lock.when.items()))
            writes = tuple((at[c], v) for c, v in src.assigns if c in at)
            moves = tuple((at[c], kind, arg, sim.numerics[c]) for c, kind, arg in src.moves if c in at)
            if writes or moves:  # a source that changes nothing tracked moves no abstract state
                compiled.append(Move(checks, locks, writes, moves, src))
        return compiled

    def _prove(self, start: State, goal: Mapping[str, Any], pattern: list[str], states: int) -> Blocked | None:
        sim = self.sim
        at = {c: i for i, c in enumerate(pattern)}
        value_set = self.value_sets(start)

        # 1. a clause on a free component that no value of its set meets
        for comp, spec in goal.items():
            if comp not in at and not self.may_hold(comp, spec, value_set(comp)):
                return Blocked((comp,), self.clause_text(comp, spec), self._set_words(comp, value_set(comp)))
        # 2. the joint values of the tracked components
        compiled = self.compile(pattern, value_set)
        if states < MAX_ABSTRACT_STATES:  # a quick try: bound its work (joint values times sources), not its states
            states = min(states, QUICK_WORK // max(1, len(compiled)))
        first = tuple(start[sim.index[c]] for c in pattern)
        seen = {first}
        queue = [first]
        explorer = Explorer(compiled, memo=False)
        tracked = [(c, s) for c, s in goal.items() if c in at]
        checks = [(at[c], s) for c, s in tracked]
        for state in queue:
            for nxt, _ in explorer.successors(state):
                if nxt not in seen:
                    seen.add(nxt)
                    queue.append(nxt)
                    if len(seen) > states:
                        return None
                    if all(_clause_holds(nxt[i], s) for i, s in checks) and self.settled([first, nxt], at, value_set)[1:]:
                        return None  # a joint value the goal accepts, and one a step may end in: no proof
        settled = self.settled(queue, at, value_set)
        if any(all(_clause_holds(state[at[c]], s) for c, s in tracked) for state in settled):
            return None
        return self._explain(tracked, settled, at)

    def settled(self, reached: list[tuple], at: Mapping[str, int], value_set: Any) -> list[tuple]:
        """The reached joint values an action or a wait can end in: the start, and those in which no rule
        surely applies and changes a tracked component (after every step the engine applies the rules until
        nothing changes). Only where the rules surely settle so (`_rules_settle`)."""
        if not self._rules_settle():
            return reached
        checks = []
        for rule in self.sim.hag.rules:
            if not all(c in at or self.must_hold(s, value_set(c)) for c, s in rule.when.items()):
                continue
            writes = tuple((at[c], v) for c, v in self._assigns(rule.effects) + tuple(
                (c, a) for c, _, a in self._moves(rule.effects)) if c in at)
            if writes:
                checks.append((tuple((at[c], s) for c, s in rule.when.items() if c in at), writes))
        if not checks:
            return reached

        def unsettled(state: tuple) -> bool:
            return any(all(_clause_holds(state[i], s) for i, s in when) and any(state[i] != v for i, v in writes)
                       for when, writes in checks)

        return reached[:1] + [state for state in reached[1:] if not unsettled(state)]

    def _rules_settle(self) -> bool:
        """Whether the engine's rule loop (8 rounds at most) always ends with no rule changing anything: every
        rule only sets or clears (applying it twice changes nothing more), no rule writes what a rule reads or
        writes through a cycle, there are at most 6 rules, and none reads what the clock writes after the rules
        (the stage, the time left)."""
        if self._settle is None:
            self._settle = self._compute_rules_settle()
        return self._settle

    def _compute_rules_settle(self) -> bool:
        rules = self.sim.hag.rules
        if not rules or len(rules) > 6:
            return False
        program = self.sim.hag.program
        late = {c for c in (program.stage, program.remaining) if c} if program is not None else set()
        writes, reads = [], []
        for rule in rules:
            e = rule.effects
            if e.shift or e.add or e.append or e.focus:
                return False
            writes.append(set(e.set) | set(e.clear))
            reads.append(set(rule.when))
            if reads[-1] & late:
                return False
        edges = {i: [j for j in range(len(rules)) if j != i and writes[i] & (reads[j] | writes[j])]
                 for i in range(len(rules))}
        state: dict[int, int] = {}  # 1: on the path, 2: done

        def cyclic(i: int) -> bool:
            state[i] = 1
            for j in edges[i]:
                if state.get(j) == 1 or (j not in state and cyclic(j)):
                    return True
            state[i] = 2
            return False

        return not any(i not in state and cyclic(i) for i in range(len(rules)))

    # ----- the words
    def _explain(self, tracked: list[Clause], reached: list[tuple], at: Mapping[str, int]) -> Blocked:
        """The smallest set of tracked clauses no reached joint value meets, and why."""
        for size in range(1, len(tracked) + 1):
            for core in itertools.combinations(tracked, size):
                if not any(all(_clause_holds(state[at[c]], s) for c, s in core) for state in reached):
                    return Blocked(tuple(c for c, _ in core), " and ".join(self.clause_text(c, s) for c, s in core),
                                   self._core_words(list(core), reached, at))
        raise AssertionError("a blocked goal has a blocked core")  # the whole goal is the last candidate

    def _core_words(self, core: list[Clause], reached: list[tuple], at: Mapping[str, int]) -> str:
        together = len(core) > 1
        parts = []
        for comp, spec in core:
            others = [(c, s) for c, s in core if c != comp]
            makers = [src for src in self.sources
                      if any(c == comp and _clause_holds(v, spec) for c, v in src.assigns)
                      or any(c == comp and (kind != "const" or _clause_holds(arg, spec)) for c, kind, arg in src.moves)]
            text = self.clause_text(comp, spec)
            if not makers:
                parts.append(f"nothing makes {text}" + ("" if together else " from this start"))
                continue
            reasons = []
            for src in makers:
                reasons.append(f"{src.label} {self._stopper(src, others if together else [], reached, at)}")
            parts.append(f"{text} comes only from " + "; ".join(dict.fromkeys(reasons)))
        lead = "these never hold together: " if together else ""
        return lead + "; ".join(parts)

    def _stopper(self, src: _Source, others: list[Clause], reached: list[tuple], at: Mapping[str, int]) -> str:
        """What keeps one source from producing the core: a guard against another clause, an effect that
        undoes it, an interlock, or (alone) guards no reached state meets."""
        for comp, spec in others:
            for c, s in src.guard:
                if c == comp and not self._compatible(comp, s, spec):
                    return f"(which needs {self.clause_text(c, s)})"
            for c, v in list(src.assigns) + [(c, a) for c, kind, a in src.moves if kind == "const"]:
                if c == comp and not _clause_holds(v, spec):
                    return f"(which also makes {self.clause_text(c, v)})"
            for lock in src.locks:
                if comp in lock.when and self._compatible(comp, lock.when[comp], spec):
                    return f"(blocked while {self.clause_text(comp, lock.when[comp])}: {lock.message})"
        failing = [(c, s) for c, s in src.guard if c in at
                   and not any(_clause_holds(state[at[c]], s) for state in reached)]
        if failing:
            return "(which needs " + " and ".join(self.clause_text(c, s) for c, s in failing) + ", never reached)"
        return "(its conditions never hold " + ("with the others" if others else "together") + ")"

    def _compatible(self, comp: str, a: Any, b: Any) -> bool:
        numeric = self.sim.numerics.get(comp)
        domain = tuple(numeric.grid()) + (numeric.lowest,) if numeric is not None else self._domain(comp)
        if domain is None:
            return True
        return any(_clause_holds(v, a) and _clause_holds(v, b) for v in domain)

    def clause_text(self, comp: str, spec: Any) -> str:
        """A goal clause as `mage plan --goal` writes it: 'status=running', 'cook time at least 100min'."""
        sim = self.sim
        name = sim.parts[comp].name if comp in sim.parts else sim.variables[comp].name if comp in sim.variables \
            else sim.objects[comp].name if comp in sim.objects else comp
        numeric = sim.numerics.get(comp)
        if numeric is not None and spec.__class__ is dict:
            return f"{name} {sim._numeric_words(comp, spec)}"
        if numeric is not None and not isinstance(spec, str):
            return f"{name}={numeric.text(spec)}"
        if spec.__class__ is dict and "not" in spec:
            return f"{name} not {self._value_text(comp, spec['not'])}"
        if isinstance(spec, list):
            return f"{name} one of {', '.join(self._value_text(comp, v) for v in spec)}"
        return f"{name}={self._value_text(comp, spec)}"

    def _value_text(self, comp: str, value: Any) -> str:
        if comp in self.sim.parts and isinstance(value, str):
            try:
                return self.sim.parts[comp].node(value).label
            except KeyError:
                return value
        return str(value)

    def _set_words(self, comp: str, values: Iterable[Any] | None) -> str:
        sim = self.sim
        numeric = sim.numerics.get(comp)
        name = sim.variables[comp].name if comp in sim.variables else sim.parts[comp].name if comp in sim.parts else comp
        if values is None and numeric is not None:
            return (f"{name} holds values from {numeric.text(numeric.lowest)} to {numeric.text(numeric.max)} "
                    f"in steps of {numeric.amount_text(numeric.step)}")
        shown = sorted((v for v in values or () if not isinstance(v, str) or numeric is None), key=repr)
        if numeric is not None:
            numbers = sorted(v for v in values or () if not isinstance(v, str))
            if len(numbers) > 8:
                return (f"from this start {name} only reaches {len(numbers)} values from {numeric.text(numbers[0])} "
                        f"to {numeric.text(numbers[-1])}")
            return f"from this start {name} only reaches {', '.join(numeric.text(v) for v in numbers)}"
        return f"{name} is only ever {', '.join(self._value_text(comp, v) for v in shown)}"


@lru_cache(maxsize=64)
def prover(sim: Simulator) -> Reachability:
    """The (cached) prover of a simulator."""
    return Reachability(sim)


def prove_unreachable(sim: Simulator, start: State, goal: Mapping[str, Any], *, quick: bool = False) -> Blocked | None:
    """Why `goal` is unreachable from `start` (sound: never for a reachable goal), or None (no proof).
    `quick` tracks fewer components jointly, or more while their joint values stay few (the check tried
    before every search: a few ms at most)."""
    proofs = prover(sim)
    if not quick:
        return proofs.prove(start, goal)
    blocked = proofs.prove(start, goal, QUICK_PATTERN_PRODUCT)
    if blocked is None and proofs.leaves_out(goal, QUICK_PATTERN_PRODUCT):  # a goal clause was not tracked
        blocked = proofs.prove(start, goal, QUICK_RETRY_PRODUCT, QUICK_ABSTRACT_STATES)
    return blocked
