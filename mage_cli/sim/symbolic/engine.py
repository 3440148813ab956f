"""The symbolic simulator: a HAG's state, actions applied with typed refusals, goals, successors."""

from __future__ import annotations

import difflib
import math
import random
from dataclasses import dataclass
from typing import Any, Iterable, Iterator, Mapping

from mage_cli.errors import ResolveError
from mage_cli.hag.conditions import first_failing, holds, value_matches
from mage_cli.hag.model import (NO_FOCUS, Edge, Effects, Event, Hag, Part, chord_names, duration_seconds,
                                normalise_condition)
from mage_cli.hag.numeric import NumericValueError
from mage_cli.hag.program import components as program_components
from mage_cli.plan.action import Action
from mage_cli.plan.text import parse_action
from mage_cli.plan.values import Rotation, parse_duration
from mage_cli.sim.symbolic.clock import ELAPSED, Clock, EventLoopError, clock_components

State = tuple  # one value per component, in Simulator.components order
HELD = "held:"
MEMO_SIZE = 200_000

UNKNOWN_PART = "unknown_part"
UNKNOWN_OBJECT = "unknown_object"
UNKNOWN_LOCATION = "unknown_location"
UNKNOWN_STATE = "unknown_state"
ILLEGAL_TRANSITION = "illegal_transition"
GUARD_VIOLATED = "guard_violated"
NOT_REACHABLE = "not_reachable"
BAD_PARAMETER = "bad_parameter"
REPEAT_LIMIT = 1000  # hold durations one hold-to-repeat key offers at most (a range of up to this many values)
REFUSAL_KINDS = (UNKNOWN_PART, UNKNOWN_OBJECT, UNKNOWN_LOCATION, UNKNOWN_STATE, ILLEGAL_TRANSITION,
                 GUARD_VIOLATED, NOT_REACHABLE, BAD_PARAMETER)


@dataclass(frozen=True)
class Refusal:
    """Why an action was not applied."""

    kind: str
    message: str
    needs: tuple[str, Any] | None = None  # (component, condition spec) that would lift a guard or access refusal


@dataclass(frozen=True)
class Relevance:
    """What can influence a goal: part ids, whether object actions and waiting matter, and the components
    whose values decide anything a plan for the goal needs (`reads`, the goal's own among them)."""

    parts: frozenset[str]
    objects: bool
    wait: bool
    reads: frozenset[str] = frozenset()


@dataclass(frozen=True)
class StepResult:
    """The outcome of applying one action: the next state, or the unchanged state and a refusal."""

    state: State
    refusal: Refusal | None = None

    @property
    def ok(self) -> bool:
        """True when the action was applied."""
        return self.refusal is None


@dataclass(frozen=True)
class Trajectory:
    """A plan replayed from a start state: every state visited, up to the first refusal.

    `states[0]` is the start and `states[k]` the state after `actions[k - 1]`; when the replay stopped
    early, `refused` is the action that was refused and `refusal` why (`states[-1]` is then the state
    it was refused in).
    """

    states: tuple[State, ...]
    actions: tuple[Action, ...]
    refusal: Refusal | None = None
    refused: Action | None = None

    @property
    def ok(self) -> bool:
        """True when every action was applied."""
        return self.refusal is None

    @property
    def end(self) -> State:
        """The last state reached."""
        return self.states[-1]

    @property
    def steps(self) -> int:
        """How many actions were applied."""
        return len(self.actions)


class _Refused(Exception):
    def __init__(self, kind: str, message: str, needs: tuple[str, Any] | None = None) -> None:
        super().__init__(message)
        self.refusal = Refusal(kind, message, needs)


def _key(name: str) -> str:
    return " ".join(str(name).lower().split())


def _squash(name: str) -> str:
    return "".join(str(name).lower().split())


class Simulator:
    """Reference semantics of one HAG. States are tuples; use to_dict/from_dict at the edges."""

    def __init__(self, hag: Hag) -> None:
        self.hag = hag
        self.parts = {p.id: p for p in hag.parts}
        self.variables = {v.id: v for v in hag.variables}
        self.objects = {o.id: o for o in hag.objects}
        self.locations = {loc.id: loc for loc in hag.locations}
        self._clock_components = clock_components(hag)  # v2: the program's clock and the timers (none in v1)
        self.components: tuple[str, ...] = (
            tuple(p.id for p in hag.parts if p.stateful) + tuple(self.variables) + tuple(self.objects)
            + self._clock_components
        )
        self.index = {c: i for i, c in enumerate(self.components)}
        self.numerics = hag.numerics  # numeric variable id -> declaration (schema_version 2)
        self._clock = Clock(self, _Refused) if self._clock_components else None  # None: v1 semantics, no overhead
        self._part_names = self._name_index([(p.id, p.name, p.aliases) for p in hag.parts])
        self._object_names = self._name_index([(o.id, o.name, o.aliases) for o in hag.objects])
        self._location_names = self._name_index([(l.id, l.name, ()) for l in hag.locations])
        self._labels = {p.id: self._label_index(p) for p in hag.parts if p.stateful}
        self._initial = tuple(self._initial_value(c) for c in self.components)
        if self._clock is not None:
            self._initial = self._clock.settle_initial(self._initial)
        self._relevance: dict[frozenset[str], Relevance] = {}
        self._memo: dict[tuple[State, Action], StepResult] = {}
        self._candidates: dict[State, tuple[Action, ...]] = {}
        # Lookup tables for the hot path (search applies actions millions of times); pure functions of the HAG.
        self._stateful = {p.id: p.stateful for p in hag.parts}
        self._locks = {p.id: tuple(lock for lock in hag.interlocks if lock.blocks(p.id)) for p in hag.parts}
        # v2 chords act like momentary keys of their own: their pseudo-parts join the parts a plan operates
        # (resolved by name like a part, e.g. `hold(timer + power, 3s)`); interlocks block parts, not chords
        self._operables: tuple[Part, ...] = hag.parts + tuple(c.part for c in hag.chords)
        for chord in hag.chords:
            self.parts[chord.id] = chord.part
            self._stateful[chord.id] = False
            self._locks[chord.id] = ()
            keys = tuple(self.parts[k].name for k in chord.keys)
            for text in (*chord_names(chord.name, keys), *chord.part.aliases, chord.id):
                self._part_names.setdefault(_key(text), chord.id)
        self._edges: dict[tuple[str, str, str | None], tuple[Edge, ...]] = {}
        for part in self._operables:
            for edge in part.edges:
                key = (part.id, edge.action, edge.source if part.stateful else None)
                self._edges[key] = self._edges.get(key, ()) + (edge,)
        self._v2_holds = hag.schema_version >= 2  # v2: a shorter hold is a press; hold-to-repeat
        self._repeating = frozenset(p.id for p in self._operables if any(e.repeat for e in p.edges))
        self.events_by_id: dict[str, Event] = {e.id: e for e in hag.events}
        self._event_names = self._name_index([(e.id, e.name, ()) for e in hag.events])
        self._repeat_memo: dict[tuple[State, str], tuple[Action, ...]] = {}

    # ----- construction helpers
    @staticmethod
    def _name_index(entries: list[tuple[str, str, tuple[str, ...]]]) -> dict[str, str]:
        index: dict[str, str] = {}
        for ident, name, aliases in entries:
            for text in (name, *aliases, ident, ident.replace("_", " ")):
                index.setdefault(_key(text), ident)
        return index

    @staticmethod
    def _label_index(part: Part) -> dict[str, str]:
        index: dict[str, str] = {}
        for node in part.nodes:  # labels first: a label must never be shadowed by another state's id
            index.setdefault(_squash(node.label), node.id)
        for node in part.nodes:
            index.setdefault(_squash(node.id), node.id)
        return index

    def _initial_value(self, comp: str) -> Any:
        if comp in self.parts:
            return self.parts[comp].initial
        if comp in self.variables:
            return self.variables[comp].initial
        if comp in self.objects:
            return self.objects[comp].initial
        return 0 if comp == ELAPSED else None  # v2 clock components: nothing counted yet

    # ----- states
    def initial_state(self) -> State:
        """The state given by the HAG's initial values."""
        return self._initial

    def to_dict(self, state: State) -> dict[str, Any]:
        """State as a mapping component -> value."""
        return dict(zip(self.components, state))

    def to_record(self, state: State) -> dict[str, Any]:
        """State as datasets store it: `to_dict` without the v2 clock's own components while they hold
        their power-up value (`from_dict` gives them that value back), so a record names only what the
        HAG declares unless time is actually counting."""
        values = self.to_dict(state)
        for comp in self._clock_components:
            if values[comp] == self._initial[self.index[comp]]:
                del values[comp]
        return values

    def from_dict(self, values: Mapping[str, Any], base: State | None = None) -> State:
        """A state from a (possibly partial) mapping; missing components come from `base` or the initial state."""
        work = list(base if base is not None else self._initial)
        for comp, value in values.items():
            if comp not in self.index:
                raise ResolveError(f"unknown component {comp!r}", where=self.hag.source,
                                   fix=f"use one of: {', '.join(self.components)}")
            numeric = self.numerics.get(comp)
            if numeric is not None:
                if not numeric.holds_value(value):
                    raise ResolveError(f"{comp!r} cannot hold {value!r}", where=self.hag.source,
                                       fix=f"use a value from {numeric.text(numeric.min)} to {numeric.text(numeric.max)}"
                                           f" in steps of {numeric.amount_text(numeric.step)}")
                work[self.index[comp]] = value
                continue
            allowed = self.domain(comp)
            if allowed is not None and value not in allowed:
                raise ResolveError(f"{comp!r} has no value {value!r}", where=self.hag.source,
                                   fix=f"use one of: {', '.join(map(str, allowed))}")
            work[self.index[comp]] = value
        return tuple(work)

    def domain(self, comp: str) -> tuple[Any, ...] | None:
        """All values of a component (None for an open digits variable or a numeric one)."""
        if comp in self.parts:
            return tuple(n.id for n in self.parts[comp].nodes)
        if comp in self.variables:
            var = self.variables[comp]
            return var.values if var.type == "enum" else None  # digits and numeric variables: open
        if comp not in self.objects:
            return None  # v2 clock components count seconds
        locs = self.objects[comp].locations
        return tuple(locs) + tuple(HELD + loc for loc in locs)

    def satisfies(self, state: State, goal: Mapping[str, Any]) -> bool:
        """Whether `state` meets every component of a (full or partial) goal. A goal value is a value
        (equals) or, for numeric variables, a comparison mapping such as {"ge": 60, "le": 120}."""
        return all(state[self.index[c]] == v if v.__class__ is not dict else value_matches(state[self.index[c]], v)
                   for c, v in goal.items())

    def goal_progress(self, state: State, goal: Mapping[str, Any]) -> float:
        """Share of the goal's conditions met in `state` (1.0 for an empty goal)."""
        if not goal:
            return 1.0
        return sum(state[self.index[c]] == v if v.__class__ is not dict else value_matches(state[self.index[c]], v)
                   for c, v in goal.items()) / len(goal)

    def diff(self, a: State, b: State) -> dict[str, Any]:
        """Components whose value differs, with their value in `b`."""
        return {c: vb for c, va, vb in zip(self.components, a, b) if va != vb}

    # ----- resolution
    def _resolve(self, index: dict[str, str], name: str, what: str, kind: str) -> str:
        ident = index.get(_key(name))
        if ident is None:
            close = difflib.get_close_matches(_key(name), list(index), n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise _Refused(kind, f"no {what} called {name!r}{hint}")
        return ident

    def resolve_part(self, name: str) -> Part:
        """The part called `name` (name, alias or id, any case); raises ResolveError."""
        try:
            return self.parts[self._resolve(self._part_names, name, "part", UNKNOWN_PART)]
        except _Refused as err:
            raise ResolveError(err.refusal.message, where=self.hag.id) from None

    def _label(self, part: Part, label: str) -> str:
        node = self._labels[part.id].get(_squash(label))
        if node is None:
            labels = [n.label for n in part.nodes]
            close = difflib.get_close_matches(str(label), labels, n=1)
            hint = f"; did you mean {close[0]!r}?" if close else ""
            raise _Refused(UNKNOWN_STATE, f"{part.name} has no position {label!r}{hint}")
        return node

    def resolve_assignment(self, text: str) -> tuple[str, Any]:
        """`door=open`, `timer knob=10min`, `cook_time=130`: (component id, value) by name or id, any case."""
        name, sep, value = text.partition("=")
        if not sep:
            raise ResolveError(f"not an assignment: {text!r}", fix="write component=value, e.g. door=open")
        name, value = name.strip(), value.strip()
        comp = self.resolve_component(name)
        if comp in self.parts:
            node = self._labels[comp].get(_squash(value))
            if node is None:
                labels = ", ".join(n.label for n in self.parts[comp].nodes)
                raise ResolveError(f"{self.parts[comp].name} has no position {value!r}", where=self.hag.id,
                                   fix=f"use one of: {labels}")
            return comp, node
        if comp in self.objects:
            held = value.startswith(HELD)
            loc = value[len(HELD):] if held else value
            loc_id = self._location_names.get(_key(loc))
            if loc_id is None or loc_id not in self.objects[comp].locations:
                raise ResolveError(f"{self.objects[comp].name} cannot be at {loc!r}", where=self.hag.id,
                                   fix=f"use one of: {', '.join(self.objects[comp].locations)} (or held:<location>)")
            return comp, (HELD + loc_id) if held else loc_id
        numeric = self.numerics.get(comp)
        if numeric is not None:
            try:
                number = numeric.parse(value)
            except NumericValueError as err:
                raise ResolveError(f"{self.variables[comp].name}: {err}", where=self.hag.id,
                                   fix=f"write a value such as {numeric.text(numeric.max)}") from None
            return comp, self.from_dict({comp: number})[self.index[comp]]
        state = self.from_dict({comp: value})
        return comp, state[self.index[comp]]

    def resolve_condition(self, text: str) -> tuple[str, Any]:
        """A goal clause: `door=open` as resolve_assignment reads it, `program=a|b` (one of), and for
        numeric variables also `cook time>=1min`, `temp<200`, `temp=150..200` (a range): (component id,
        value or spec). The operator is the first `>=`, `<=`, `>`, `<` or `=` outside double quotes."""
        from mage_cli.plan.goal import GoalError, split_condition

        try:
            name, op, value = split_condition(text)
        except GoalError as err:
            raise ResolveError(err.message, where=self.hag.id, fix=err.fix) from None
        return self.resolve_clause(name, op, value)

    def resolve_clause(self, name: str, op: str, value: str) -> tuple[str, Any]:
        """(component id, spec) of a goal clause given as its name, operator and value text (quotes allowed)."""
        from mage_cli.plan.goal import split_outside_quotes, unquote

        name, value = unquote(name), value.strip()
        key = {">=": "ge", "<=": "le", ">": "gt", "<": "lt"}.get(op)
        if key is not None:
            comp, _ = self._numeric_clause(name)
            return comp, normalise_condition({comp: {key: unquote(value)}}, self.numerics)[comp]
        if ".." in value and not value.startswith('"') and self._numeric_named(name) is not None:
            comp, _ = self._numeric_clause(name)
            low, _, high = value.partition("..")
            return comp, normalise_condition({comp: {"ge": low.strip(), "le": high.strip()}}, self.numerics)[comp]
        options = [unquote(v) for v in split_outside_quotes(value, "|")]
        if len(options) == 1:
            return self.resolve_assignment(f"{name}={options[0]}")
        resolved = [self.resolve_assignment(f"{name}={v}") for v in options]
        comp = resolved[0][0]
        values = list(dict.fromkeys(v for _, v in resolved))
        if comp in self.numerics:
            return comp, {"in": values}
        return comp, values if len(values) > 1 else values[0]

    def resolve_component(self, name: str) -> str:
        """The component id called `name` (id, part name or alias, variable or object name, any case)."""
        key = _key(name)
        comp = next((c for c in self.components if c == name.strip() or _key(c.replace("_", " ")) == key), None)
        if comp is None and key in self._part_names:
            comp = self._part_names[key]
        if comp is None:
            for table in (self.variables, self.objects):
                comp = next((c for c, item in table.items() if _key(item.name) == key), comp)
        if comp is None or comp not in self.index:
            close = difflib.get_close_matches(key, [_key(c) for c in self.components], n=1)
            raise ResolveError(f"no stateful part, variable or object called {name.strip()!r}", where=self.hag.id,
                               fix=f"did you mean {close[0]!r}?" if close else f"use one of: {', '.join(self.components)}")
        return comp

    def _numeric_named(self, name: str) -> str | None:
        key = _key(name)
        return next((c for c, var in self.variables.items() if var.numeric is not None and (
            c == name.strip() or _key(c.replace("_", " ")) == key or _key(var.name) == key)), None)

    def _numeric_clause(self, name: str) -> tuple[str, Any]:
        key = _key(name)
        for comp, var in self.variables.items():
            if comp == name.strip() or _key(comp.replace("_", " ")) == key or _key(var.name) == key:
                if var.numeric is None:
                    raise ResolveError(f"{var.name} is not a numeric variable; comparisons need one", where=self.hag.id,
                                       fix=f"write {var.name}=value")
                return comp, var.numeric
        try:
            comp = self.resolve_component(name)
        except ResolveError:
            raise ResolveError(f"no numeric variable called {name.strip()!r}", where=self.hag.id,
                               fix=f"use one of: {', '.join(self.numerics) or '(this HAG has none)'}") from None
        raise ResolveError(f"{comp!r} is not a numeric variable; comparisons (>=, <=, >, <, a..b) need one",
                           where=self.hag.id, fix=f"write {name.strip()}=value, or name=a|b for one of several")

    # ----- applying actions
    def apply(self, state: State, action: Action | str) -> StepResult:
        """Apply one action; a refused action returns the unchanged state and the reason."""
        if isinstance(action, str):
            action = parse_action(action)
        key = (state, action)
        cached = self._memo.get(key)
        if cached is not None:
            return cached
        try:
            work = list(state)
            self._execute(work, action)
            result = StepResult(tuple(work))
        except _Refused as err:
            result = StepResult(state, err.refusal)
        if len(self._memo) >= MEMO_SIZE:  # the semantics are pure, so a bounded memo is safe
            self._memo.clear()
        self._memo[key] = result
        return result

    def trajectory(self, state: State, actions: Iterable[Action | str | Mapping[str, Any]]) -> Trajectory:
        """Replay actions in order from `state`, stopping at the first refusal; the states visited.

        Actions may be `Action`s, action text or JSON actions as records store them (`{"name", "args"}`);
        each is parsed when it is reached, so nothing after a refusal is looked at.
        """
        states = [state]
        applied: list[Action] = []
        for action in actions:
            if isinstance(action, Mapping):
                action = Action.from_json(dict(action))
            elif isinstance(action, str):
                action = parse_action(action)
            result = self.apply(states[-1], action)
            if not result.ok:
                return Trajectory(tuple(states), tuple(applied), result.refusal, action)
            states.append(result.state)
            applied.append(action)
        return Trajectory(tuple(states), tuple(applied))

    def run(self, state: State, actions: Iterable[Action | str]) -> tuple[State, int, Refusal | None]:
        """Execute actions in order, stopping at the first refusal: (state, steps applied, refusal)."""
        path = self.trajectory(state, actions)
        return path.end, path.steps, path.refusal

    def _get(self, work: list[Any]):
        index = self.index
        return lambda comp: work[index[comp]]

    def _execute(self, work: list[Any], action: Action) -> None:
        name = action.name
        before = tuple(work) if self._clock is not None else None
        part_id = None
        if name == "wait":
            self._wait(work, int(action.args[0]))
        elif name in ("pick", "move", "place"):
            self._object_action(work, action)
        else:
            part = self.parts[self._resolve(self._part_names, str(action.args[0]), "part", UNKNOWN_PART)]
            part_id = part.id
            self._part_action(work, part, action)
            self._check_gripper_clear(work, part)
        self._apply_rules(work)
        if before is not None and name != "wait":  # v2: start/stop the program's clock, restart timers
            self._clock.sync(before, work, part_id)

    def _check_gripper_clear(self, work: list[Any], part: Part) -> None:
        """A door or lid cannot shut on the gripper: refuse a part action that closes off a held object's place."""
        holder = self.held_object(tuple(work))
        if holder is None:
            return
        where = work[self.index[holder]][len(HELD):]
        failing = first_failing(self.locations[where].access, self._get(work))
        if failing is not None:
            raise _Refused(ILLEGAL_TRANSITION, f"{part.name} cannot do that while the gripper holds "
                                               f"{self.objects[holder].name} at the {self.locations[where].name}")

    def _check_interlocks(self, work: list[Any], part: Part) -> None:
        get = self._get(work)
        for lock in self._locks[part.id]:
            if holds(lock.when, get):
                comp, spec = next(iter(lock.when.items()))
                raise _Refused(GUARD_VIOLATED, f"{part.name}: {lock.message}", (comp, {"not": spec}))

    def _current(self, work: list[Any], part: Part) -> str | None:
        return work[self.index[part.id]] if self._stateful[part.id] else None

    def _select(self, work: list[Any], part: Part, action: str, *, direction: str | None = None,
                target: str | None = None) -> Edge | None:
        current = self._current(work, part)
        get = self._get(work)
        for edge in self._edges.get((part.id, action, current), ()):  # this action's edges from the current node
            if direction is not None and edge.direction != direction:
                continue
            if target is not None and edge.target != target:
                continue
            if holds(edge.when, get):
                return edge
        return None

    def _fire(self, work: list[Any], part: Part, edge: Edge) -> None:
        get = self._get(work)
        failing = first_failing(edge.requires, get)
        if failing is not None:
            comp, spec = failing
            reason = edge.message or f"needs {self._describe(comp, spec)}"
            raise _Refused(GUARD_VIOLATED, f"{part.name}: {reason}", failing)
        self._apply_effects(work, edge.effects)
        if part.stateful and edge.target is not None:
            work[self.index[part.id]] = edge.target
        self._apply_rules(work)

    def _describe(self, comp: str, spec: Any) -> str:
        label = comp
        if comp in self.parts:
            label = self.parts[comp].name
            part = self.parts[comp]
            if not isinstance(spec, (dict, list)):
                spec = part.node(str(spec)).label
        elif comp in self.variables:
            label = self.variables[comp].name
        elif comp in self.objects:
            label = self.objects[comp].name
        if comp in self.numerics and isinstance(spec, dict):
            return f"{label} {self._numeric_words(comp, spec)}"
        if isinstance(spec, dict):
            return f"{label} not {spec['not']}"
        if isinstance(spec, list):
            return f"{label} one of {', '.join(map(str, spec))}"
        return f"{label} {spec}"

    def _numeric_words(self, comp: str, spec: Mapping[str, Any]) -> str:
        """A numeric condition in words: 'at least 1min', 'not 0s', 'one of 1min, 2min'."""
        numeric = self.numerics[comp]
        if "not" in spec:
            negated = spec["not"]
            if isinstance(negated, list):
                return "not one of " + ", ".join(numeric.text(v) if not isinstance(v, str) else v for v in negated)
            if not isinstance(negated, dict):
                return "not " + (numeric.text(negated) if not isinstance(negated, str) else repr(negated))
            return "not " + self._numeric_words(comp, negated)
        words = {"eq": "", "ge": "at least ", "gt": "above ", "le": "at most ", "lt": "below "}
        parts = [f"one of {', '.join(numeric.text(v) for v in bound)}" if op == "in" else words[op] + numeric.text(bound)
                 for op, bound in spec.items()]
        return " and ".join(parts)

    def _apply_effects(self, work: list[Any], effects: Effects) -> None:
        for comp, value in effects.set.items():
            work[self.index[comp]] = value
        if effects.shift or effects.add:  # schema_version 2 arithmetic; v1 effects never get here
            for comp, steps in effects.shift.items():
                work[self.index[comp]] = self.numerics[comp].shift(work[self.index[comp]], steps)
            for comp, amount in effects.add.items():
                work[self.index[comp]] = self.numerics[comp].add(work[self.index[comp]], amount)
        for comp, digits in effects.append.items():
            self._type_into(work, comp, digits)
        for comp in effects.clear:
            work[self.index[comp]] = self._initial_value(comp) if comp in self.variables else ""
        if effects.focus:  # schema_version 2 focus; effects without one never get here
            self._apply_focus(work, effects)

    def _type_into(self, work: list[Any], comp: str, digits: str) -> None:
        var = self.variables[comp]
        current = work[self.index[comp]]
        if var.numeric is not None:
            try:
                work[self.index[comp]] = var.numeric.type_digits(current, digits)
            except NumericValueError as err:  # the panel beeps and ignores the key: the plan wasted a press
                raise _Refused(BAD_PARAMETER, f"{var.name} does not take {digits}: {err}") from None
        elif len(current) + len(digits) <= var.max_length:
            work[self.index[comp]] = current + digits

    def _apply_focus(self, work: list[Any], effects: Effects) -> None:
        """Effects on the focused field (`inc: "@field"` acts on the variable `field` names now; nothing
        while the focus is `none`), then `next` (the focus moves on to its next field, cyclic)."""
        index = self.index
        for focus, steps in effects.focus_shift.items():
            target = work[index[focus]]
            if target != NO_FOCUS:
                work[index[target]] = self.numerics[target].shift(work[index[target]], steps)
        for focus, digits in effects.focus_append.items():
            target = work[index[focus]]
            if target != NO_FOCUS:
                self._type_into(work, target, digits)
        for focus in effects.focus_clear:
            target = work[index[focus]]
            if target != NO_FOCUS:
                work[index[target]] = self._initial_value(target)
        for focus in effects.next:
            fields = self.variables[focus].fields
            current = work[index[focus]]
            work[index[focus]] = fields[(fields.index(current) + 1) % len(fields)] if current in fields else fields[0]

    def resolved_effects(self, state: State, effects: Effects) -> Effects:
        """`effects` with every `@focus` effect written on the field the focus names in `state` (what a
        press does now, as plain inc/dec/append/clear: for planners that compute jumps); `next` stays."""
        if not effects.focus:
            return effects
        shift, append, clear = dict(effects.shift), dict(effects.append), list(effects.clear)
        for focus, steps in effects.focus_shift.items():
            target = state[self.index[focus]]
            if target != NO_FOCUS:
                shift[target] = shift.get(target, 0) + steps
        for focus, digits in effects.focus_append.items():
            target = state[self.index[focus]]
            if target != NO_FOCUS:
                append[target] = append.get(target, "") + digits
        for focus in effects.focus_clear:
            target = state[self.index[focus]]
            if target != NO_FOCUS:
                clear.append(target)
        return Effects(effects.set, append, tuple(clear), shift, effects.add, next=effects.next,
                       focus_fields={f: effects.focus_fields.get(f, ()) for f in effects.next})

    def focus_moves(self, effects: Effects) -> Iterator[tuple[str, str, str, Any]]:
        """(focus, field, kind, argument) for each way `effects` may move a field through a focus: kind
        "shift" (steps), "digit" (typed digits) or "const" (a clear, to the field's initial value)."""
        for focus, steps in effects.focus_shift.items():
            for fld in effects.focus_fields.get(focus, ()):
                yield focus, fld, "shift", steps
        for focus, digits in effects.focus_append.items():
            for fld in effects.focus_fields.get(focus, ()):
                yield focus, fld, "digit", digits
        for focus in effects.focus_clear:
            for fld in effects.focus_fields.get(focus, ()):
                yield focus, fld, "const", self.variables[fld].initial

    # ----- exogenous events (v2): the environment causes them, a plan cannot choose them
    def events(self, state: State) -> tuple[str, ...]:
        """The ids of the events that can happen in `state` (their `when` holds), in file order."""
        get = lambda comp: state[self.index[comp]]  # noqa: E731
        return tuple(e.id for e in self.hag.events if holds(e.when, get))

    def resolve_event(self, name: str) -> str:
        """The id of the event called `name` (id or name, any case); raises ResolveError."""
        ident = self._event_names.get(_key(name))
        if ident is None:
            known = ", ".join(self.events_by_id) or "(this HAG declares no events)"
            raise ResolveError(f"no event called {name!r}", where=self.hag.source, fix=f"use one of: {known}")
        return ident

    def happen(self, state: State, event_id: str) -> StepResult:
        """The state after event `event_id` happens (its effects, then the rules); refused (guard_violated)
        when its `when` does not hold in `state`."""
        event = self.events_by_id[self.resolve_event(event_id)]
        work = list(state)
        failing = first_failing(event.when, self._get(work))
        if failing is not None:
            return StepResult(state, Refusal(GUARD_VIOLATED, f"{event.name} cannot happen now: needs "
                                                             f"{self._describe(*failing)}", failing))
        try:
            self._apply_effects(work, event.effects)
            self._apply_rules(work)
        except _Refused as err:
            return StepResult(state, err.refusal)
        return StepResult(tuple(work))

    def settle(self, state: State) -> State:
        """The state after the appliance's rules react to a change made outside any action (a disturbance)."""
        work = list(state)
        self._apply_rules(work)
        return tuple(work)

    def _apply_rules(self, work: list[Any]) -> None:
        if not self.hag.rules:
            return
        get = self._get(work)
        for _ in range(8):
            changed = False
            for rule in self.hag.rules:
                if holds(rule.when, get):
                    before = list(work)
                    self._apply_effects(work, rule.effects)
                    changed |= before != work
            if not changed:
                return

    def _illegal(self, work: list[Any], part: Part, verb: str) -> _Refused:
        current = self._current(work, part)
        if current is None:
            return _Refused(ILLEGAL_TRANSITION, f"{verb} has no effect on {part.name} now")
        label = part.node(current).label
        return _Refused(ILLEGAL_TRANSITION, f"cannot {verb} {part.name} while it is at {label}")

    def _part_action(self, work: list[Any], part: Part, action: Action) -> None:
        name = action.name
        if part.is_display:  # before the interlocks: a display is never a control, locked or not
            raise _Refused(ILLEGAL_TRANSITION, f"{part.name} only shows the appliance's state; nothing operates it")
        self._check_interlocks(work, part)
        if name == "press":
            count = int(action.args[1])
            for _ in range(count):
                edge = self._select(work, part, "press")
                if edge is None:
                    raise self._illegal(work, part, "press")
                self._check_interlocks(work, part)
                self._fire(work, part, edge)
        elif name == "hold":
            if self._v2_holds:
                self._hold(work, part, int(action.args[1]))
                return
            edge = self._select(work, part, "hold")
            if edge is None:
                raise self._illegal(work, part, "hold")
            held = int(action.args[1])
            if edge.duration is not None and held < edge.duration:
                raise _Refused(BAD_PARAMETER, f"{part.name} must be held at least {edge.duration}s, not {held}s")
            self._fire(work, part, edge)
        elif name == "rotate":
            self._rotate(work, part, str(action.args[1]), action.args[2])
        elif name == "set":
            if not part.stateful:
                raise self._illegal(work, part, "set")
            target = self._label(part, str(action.args[1]))
            edge = self._select(work, part, "set", target=target)
            if edge is None:
                if work[self.index[part.id]] == target:
                    raise _Refused(ILLEGAL_TRANSITION, f"{part.name} is already at {part.node(target).label}")
                raise self._illegal(work, part, "set")
            self._fire(work, part, edge)
        else:
            edge = self._select(work, part, name)
            if edge is None:
                raise self._illegal(work, part, name)
            self._fire(work, part, edge)

    def _hold(self, work: list[Any], part: Part, held: int) -> None:
        """A v2 hold of `held` seconds: the hold edge (whose `when` holds) with the longest duration up to
        `held` fires; a hold shorter than every such edge is a press (the panel reads it on release).
        A hold-to-repeat edge is a touch first (the press edge fires, when one fires now), then the edge's
        effects at its duration and every `repeat.every` after, while its `requires` still holds."""
        edges = self._hold_edges(work, part)
        if not edges:
            raise self._illegal(work, part, "hold")
        edge = self._pick_hold(edges, held)
        if edge is None:
            press = self._select(work, part, "press")
            if press is None:
                shortest = min(e.duration or 0 for e in edges)
                raise _Refused(BAD_PARAMETER, f"{part.name} must be held at least {shortest}s, not {held}s")
            self._fire(work, part, press)
        elif edge.repeat is None:
            self._fire(work, part, edge)
        else:
            for _ in self._repeat_firings(work, part, edge, edge.repeat.firings(edge.duration or 0, held)):
                pass

    def _hold_edges(self, work: list[Any], part: Part) -> list[Edge]:
        get = self._get(work)
        return [e for e in self._edges.get((part.id, "hold", self._current(work, part)), ()) if holds(e.when, get)]

    @staticmethod
    def _pick_hold(edges: list[Edge], held: int) -> Edge | None:
        """The edge a hold of `held` seconds fires: the longest duration up to `held`, first listed on a tie."""
        best: Edge | None = None
        for edge in edges:
            if (edge.duration or 0) <= held and (best is None or (edge.duration or 0) > (best.duration or 0)):
                best = edge
        return best

    def _repeat_firings(self, work: list[Any], part: Part, edge: Edge, limit: int) -> Iterator[int]:
        """Run a hold-to-repeat on `work`: the touch (a press), then up to `limit` firings of `edge`,
        yielding the count after each; it ends early once the edge's `requires` fails."""
        touch = self._select(work, part, "press")
        if touch is not None:
            self._fire(work, part, touch)
        for count in range(limit):
            if count and first_failing(edge.requires, self._get(work)) is not None:
                return  # the key stops repeating once its requirement fails
            self._fire(work, part, edge)
            yield count + 1

    def repeat_holds(self, state: State, part: Part) -> tuple[Action, ...]:
        """Holds of a hold-to-repeat key that land on distinct states, shortest first: the whole seconds
        after which the key has fired 1, 2, 3, ... times, until the value stops moving (a clamped end) or
        comes round again (a wrapping range). Search offers these, so one hold reaches any state a hold
        can reach (the v2 planner gets them through `candidate_actions`)."""
        key = (state, part.id)
        cached = self._repeat_memo.get(key)
        if cached is None:
            if len(self._repeat_memo) >= MEMO_SIZE:
                self._repeat_memo.clear()
            try:
                cached = tuple(self._repeat_walk(state, part))
            except _Refused:
                cached = ()
            self._repeat_memo[key] = cached
        return cached

    def _repeat_walk(self, state: State, part: Part) -> Iterator[Action]:
        """One run of the repeat, snapshotting the state `apply` gives for each whole-second hold (the
        same steps as `_execute`: interlocks, the hold, the gripper check, the rules), in linear time.

        The state after k firings is a function of the state after k - 1, so once one repeats (a clamped
        end, a ring gone round, a requirement that stopped the key) the sequence is periodic; the walk
        then reads states off the cycle and stops after a whole period of held seconds."""
        if part.is_display:
            return
        work = list(state)
        self._check_interlocks(work, part)
        edges = self._hold_edges(work, part)
        edge = next((e for e in edges if e.repeat is not None), None)
        if edge is None:
            return
        start, every = edge.duration or 0, edge.repeat.every_ms
        firings = self._repeat_firings(work, part, edge, REPEAT_LIMIT)
        after: list[State] = []  # after[k - 1]: the work state after k firings
        first_seen: dict[State, int] = {}
        cycle: tuple[int, int] | None = None  # (first index of the cycle, its length)
        landings, wanted, until = {state}, 0, start + REPEAT_LIMIT
        for held in range(start, start + REPEAT_LIMIT):
            if held > until or self._pick_hold(edges, held) is not edge:
                return  # a whole period walked, or a longer gesture on this key takes over
            want = edge.repeat.firings(start, held)
            if want == wanted:
                continue  # a repeat slower than a second: this hold lands where the last one did
            wanted = want
            try:  # a refusal ends the walk; the holds found so far stand (apply refuses the longer ones)
                while cycle is None and len(after) < want:
                    if next(firings, None) is None:  # the requirement failed: the key stays put from here
                        cycle = (len(after) - 1, 1)
                        break
                    now = tuple(work)
                    if now in first_seen:
                        cycle = (first_seen[now], len(after) - first_seen[now])
                        break
                    first_seen[now] = len(after)
                    after.append(now)
                if cycle is not None and until == start + REPEAT_LIMIT:
                    # held seconds T such that T * 1000 ms is a whole number of periods of `every` ms
                    span = cycle[1] * every
                    until = held + span // math.gcd(span, 1000)
                k = want - 1
                if cycle is not None and k >= len(after):
                    k = cycle[0] + (k - cycle[0]) % cycle[1]
                snapshot = list(after[k])
                self._check_gripper_clear(snapshot, part)
                self._apply_rules(snapshot)
            except _Refused:
                return
            landing = tuple(snapshot)
            if landing in landings:
                continue
            landings.add(landing)
            action = Action("hold", (part.name, held))
            if len(self._memo) < MEMO_SIZE:  # what apply would compute for this hold, found in one run
                self._memo[(state, action)] = StepResult(landing)
            yield action

    def _rotate(self, work: list[Any], part: Part, label: str, rotation: Any) -> None:
        if not isinstance(rotation, Rotation):
            raise _Refused(BAD_PARAMETER, f"bad rotation {rotation!r}")
        if not part.stateful or not any(e.action == "rotate" for e in part.edges):
            raise _Refused(ILLEGAL_TRANSITION, f"{part.name} does not rotate")
        target = self._label(part, label)
        start = work[self.index[part.id]]
        remaining = rotation.degrees
        last_angle = None
        for _ in range(4 * len(part.nodes) + 4):
            edge = self._select(work, part, "rotate", direction=rotation.direction)
            if edge is None or edge.angle is None or remaining < edge.angle / 2:
                if edge is None and remaining > (last_angle or 30.0) / 2:
                    here = part.node(work[self.index[part.id]]).label
                    raise _Refused(BAD_PARAMETER,
                                   f"{part.name} stops at {here}; it cannot turn {rotation} from {part.node(start).label}")
                break
            self._fire(work, part, edge)
            remaining -= edge.angle
            last_angle = edge.angle
        landed = work[self.index[part.id]]
        if landed == start:
            raise _Refused(BAD_PARAMETER, f"turning {part.name} {rotation} does not reach another position")
        if landed != target:
            raise _Refused(BAD_PARAMETER, f"turning {part.name} {rotation} from {part.node(start).label} "
                                          f"reaches {part.node(landed).label}, not {part.node(target).label}")

    def _object_action(self, work: list[Any], action: Action) -> None:
        obj = self.objects[self._resolve(self._object_names, str(action.args[0]), "object", UNKNOWN_OBJECT)]
        locs = [self._resolve(self._location_names, str(a), "location", UNKNOWN_LOCATION) for a in action.args[1:]]
        value = work[self.index[obj.id]]
        held = value.startswith(HELD)
        where = value[len(HELD):] if held else value
        if action.name == "pick":
            if held:
                raise _Refused(ILLEGAL_TRANSITION, f"{obj.name} is already held")
            other = self.held_object(tuple(work))
            if other is not None:
                raise _Refused(ILLEGAL_TRANSITION, f"the gripper already holds {self.objects[other].name}")
            self._check_access(work, obj.name, where)
            work[self.index[obj.id]] = HELD + where
            return
        destination = locs[-1]
        if not held:
            raise _Refused(ILLEGAL_TRANSITION, f"{obj.name} is not held; pick it first")
        if action.name == "move":
            if where != locs[0]:
                raise _Refused(ILLEGAL_TRANSITION, f"{obj.name} is at {self.locations[where].name}, not {self.locations[locs[0]].name}")
            if destination not in obj.locations:
                raise _Refused(ILLEGAL_TRANSITION, f"{obj.name} cannot go to {self.locations[destination].name}")
            if destination == where:
                raise _Refused(ILLEGAL_TRANSITION, f"{obj.name} is already at {self.locations[where].name}")
            self._check_access(work, obj.name, destination)
            work[self.index[obj.id]] = HELD + destination
        else:
            if destination != where:
                raise _Refused(ILLEGAL_TRANSITION, f"{obj.name} is held at {self.locations[where].name}, not {self.locations[destination].name}; move it first")
            self._check_access(work, obj.name, destination)
            work[self.index[obj.id]] = destination

    def _check_access(self, work: list[Any], what: str, loc_id: str) -> None:
        location = self.locations[loc_id]
        failing = first_failing(location.access, self._get(work))
        if failing is not None:
            raise _Refused(NOT_REACHABLE, f"{location.name} is not reachable for {what}: needs {self._describe(*failing)}",
                           failing)

    def held_object(self, state: State) -> str | None:
        """The id of the object in the gripper, if any."""
        for obj in self.objects:
            if str(state[self.index[obj]]).startswith(HELD):
                return obj
        return None

    def program_duration(self, state: State) -> int | None:
        """Seconds the current program runs for (None without a program). In v2, the whole program as
        the settings say now: its stages added up (None for an infinite run); see `time_left` for what
        is left of a running one."""
        program = self.hag.program
        if program is None:
            return None
        if self._clock is not None:
            return self._clock.total(state)
        spec = program.duration
        if "value" in spec:
            return parse_duration(spec["value"])
        if "part" in spec:
            part = self.parts[spec["part"]]
            node = part.node(state[self.index[part.id]])
            return duration_seconds(node.value or 0, part.unit)
        if spec["variable"] in self.numerics:  # a duration variable counts seconds; a partial entry none
            value = state[self.index[spec["variable"]]]
            return int(value) if not isinstance(value, str) else 0
        digits = state[self.index[spec["variable"]]] or "0"
        fmt = spec.get("format", "mmss")
        if fmt == "minutes":
            return int(digits) * 60
        if fmt == "seconds":
            return int(digits)
        return int(digits[:-2] or "0") * 60 + int(digits[-2:])

    def time_left(self, state: State) -> int | None:
        """v2: seconds left in the program's current phase (the delay, the current stage, the keep-warm);
        None while nothing counts down (idle, paused, an infinite run) and for v1 HAGs."""
        return self._clock.time_left(state) if self._clock is not None and self.hag.program is not None else None

    def wait_effects(self) -> tuple[Effects, ...]:
        """Every effect waiting may apply (for the planners' relaxations): the program's end in v1; in v2
        also keep-warm, timers and the clock's own writes (status, stage, time left)."""
        if self._clock is not None:
            return self._clock.effects()
        return (self.hag.program.on_finish,) if self.hag.program is not None else ()

    def wait_touches(self) -> set[str]:
        """Components one wait may change."""
        touched: set[str] = set()
        for effects in self.wait_effects():
            touched |= effects.touched()
        return touched

    def _wait(self, work: list[Any], seconds: int) -> None:
        if self._clock is not None:  # v2: everything advances by `seconds`, events in time order
            try:
                self._clock.wait(work, seconds)
            except EventLoopError as err:
                raise _Refused(BAD_PARAMETER, f"{err}; check that the timers' effects end their conditions") from None
            return
        program = self.hag.program
        if program is None or work[self.index[program.status]] != "running":
            return
        duration = self.program_duration(tuple(work)) or 0
        if seconds >= duration:
            self._apply_effects(work, program.on_finish)
            if "status" not in program.on_finish.set and program.status not in program.on_finish.set:
                work[self.index[program.status]] = "finished"

    # ----- successors, for search and sampling
    def candidate_actions(self, state: State, relevant: "Relevance | None" = None) -> Iterator[Action]:
        """Every action worth trying in `state` (macro actions: press N, rotate to any detent).

        With `relevant`, only actions that can matter for a goal (see `relevance`)."""
        if relevant is None:
            cached = self._candidates.get(state)
            if cached is None:
                if len(self._candidates) >= MEMO_SIZE:
                    self._candidates.clear()
                cached = self._candidates[state] = tuple(self._all_candidates(state, None))
            yield from cached
            return
        yield from self._all_candidates(state, relevant)

    def _all_candidates(self, state: State, relevant: "Relevance | None") -> Iterator[Action]:
        for part in self._operables:
            if relevant is None or part.id in relevant.parts:
                yield from self._part_candidates(state, part)
        for obj in (self.hag.objects if relevant is None or relevant.objects else ()):
            value = state[self.index[obj.id]]
            if value.startswith(HELD):
                where = value[len(HELD):]
                for loc in obj.locations:
                    if loc != where:
                        yield Action("move", (obj.name, self.locations[where].name, self.locations[loc].name))
                yield Action("place", (obj.name, self.locations[where].name))
            else:
                yield Action("pick", (obj.name,))
        if self._clock is not None:  # v2: a wait to each coming instant something happens by itself
            if relevant is None or relevant.wait:
                for seconds in self._clock.event_times(state):
                    yield Action("wait", (seconds,))
            return
        program = self.hag.program
        if program is not None and state[self.index[program.status]] == "running" and (
                relevant is None or relevant.wait):
            yield Action("wait", (self.program_duration(state) or 0,))

    def relevance(self, goal_components: Iterable[str]) -> "Relevance":
        """The parts, objects and waiting that can influence `goal_components`, directly or through the
        conditions (guards, edge selectors, interlocks, rules, access) that govern them. Actions outside
        this set change nothing a plan for the goal needs, so search may skip them without losing optimality."""
        key = frozenset(goal_components)
        if key in self._relevance:
            return self._relevance[key]
        needed, parts, objects, wait = set(key), set(), False, False
        changed = True
        while changed:
            changed = False
            for part in self._operables:
                if part.id in parts:
                    continue
                if (part.stateful and part.id in needed) or any(e.effects.touched() & needed for e in part.edges):
                    parts.add(part.id)
                    needed |= {part.id} if part.stateful else set()
                    for edge in part.edges:
                        needed |= set(edge.when) | set(edge.requires) | edge.effects.reads()
                    for lock in self.hag.interlocks:
                        if lock.blocks(part.id):
                            needed |= set(lock.when)
                    changed = True
            for rule in self.hag.rules:
                rule_reads = set(rule.when) | rule.effects.reads()
                if rule.effects.touched() & needed and not rule_reads <= needed:
                    needed |= rule_reads
                    changed = True
            program = self.hag.program
            if self._clock is not None:
                if not wait and self._wait_matters(needed):
                    wait = True
                    needed |= self._wait_reads()
                    changed = True
            elif program is not None and not wait and (program.status in needed or program.on_finish.touched() & needed):
                wait = True
                needed |= {program.status} | {v for k, v in program.duration.items() if k in ("part", "variable")}
                changed = True
            if not objects and needed & set(self.objects):
                objects = True  # the gripper holds one object at a time, so every object matters
                for loc in self.locations.values():
                    needed |= set(loc.access)
                changed = True
        result = Relevance(frozenset(parts), objects, wait, frozenset(needed | self._refusal_reads(parts, objects, wait)))
        self._relevance[key] = result
        return result

    def _refusal_reads(self, parts: set[str], objects: bool, wait: bool) -> set[str]:
        """Components that decide whether a relevant action is refused, beyond its guards: a keypad field
        that refuses a digit (the whole press is refused, its other effects with it), every object while
        objects matter (the gripper holds one), and the clock while waiting matters."""
        reads = set(self._clock_components) if wait else set()
        if objects:
            reads |= set(self.objects)
        for part in self._operables:
            if part.id not in parts:
                continue
            for edge in part.edges:
                typed = set(edge.effects.append)
                for focus in edge.effects.focus_append:
                    typed |= set(self.variables[focus].fields or ()) | {focus}
                reads |= {comp for comp in typed if comp in self.numerics}
        return reads

    def _wait_matters(self, needed: set[str]) -> bool:
        """v2: whether waiting can change a needed component (the program's status or clock, what its end,
        keep-warm or a timer writes)."""
        program = self.hag.program
        if program is not None and program.status in needed:
            return True
        return bool(self.wait_touches() & needed)

    def _wait_reads(self) -> set[str]:
        """v2: what decides what waiting does: the status, every duration, the timers' conditions."""
        program = self.hag.program
        reads: set[str] = set()
        if program is not None:
            reads.add(program.status)
            for expr in program.phases():
                reads |= program_components(expr)
            if program.delay is not None:
                reads |= program_components(program.delay.duration)
            if program.keep_warm is not None:
                reads |= program_components(program.keep_warm.duration)
        for timer in self.hag.timers:
            reads |= set(timer.when) | program_components(timer.after)
        return reads

    def _part_candidates(self, state: State, part: Part) -> Iterator[Action]:
        current = state[self.index[part.id]] if part.stateful else None
        edges = [e for e in part.edges if not part.stateful or e.source == current]
        actions = dict.fromkeys(e.action for e in edges)
        for action in actions:
            if action == "press":
                limit = max(1, len(part.nodes) - 1) if part.stateful else part.max_presses
                for count in range(1, limit + 1):
                    yield Action("press", (part.name, count))
            elif action == "hold":
                durations = tuple(dict.fromkeys(e.duration or 0 for e in edges if e.action == "hold"))
                for duration in durations:
                    yield Action("hold", (part.name, duration))
                if part.id in self._repeating:  # hold-to-repeat: every distinct landing (v2)
                    offered = {Action("hold", (part.name, d)) for d in durations}
                    yield from (a for a in self.repeat_holds(state, part) if a not in offered)
            elif action == "rotate":
                yield from self._rotate_candidates(part, current)
            elif action == "set":
                for edge in edges:
                    if edge.action == "set" and edge.target is not None:
                        yield Action("set", (part.name, part.node(edge.target).label))
            else:
                yield Action(action, (part.name,))

    def _rotate_candidates(self, part: Part, start: str | None) -> Iterator[Action]:
        """Turns to every reachable detent, smallest angle first (so an endless dial turns the short way)."""
        found = list(self._rotate_walks(part, start))
        yield from sorted(found, key=lambda a: a.args[2].degrees)

    def _rotate_walks(self, part: Part, start: str | None) -> Iterator[Action]:
        for direction in ("clockwise", "counterclockwise"):
            node, total, seen = start, 0.0, {start}
            while True:
                edge = next((e for e in part.edges if e.action == "rotate" and e.source == node
                             and e.direction == direction), None)
                if edge is None or edge.target in seen or edge.angle is None:
                    break
                total += edge.angle
                node = edge.target
                seen.add(node)
                yield Action("rotate", (part.name, part.node(node).label, Rotation(direction, total)))

    def successors(self, state: State, relevant: "Relevance | None" = None) -> Iterator[tuple[Action, State]]:
        """(action, next state) for every applicable action that changes the state; first action per state."""
        seen = {state}
        for action in self.candidate_actions(state, relevant):
            result = self.apply(state, action)
            if result.ok and result.state not in seen:
                seen.add(result.state)
                yield action, result.state

    def random_steps(self, rng: random.Random, steps: int, start: State | None = None) -> State:
        """Like `random_walk`, but draws candidate actions and keeps the first that applies (much cheaper:
        it does not enumerate every successor)."""
        state = start if start is not None else self._initial
        for _ in range(steps):
            options = list(self.candidate_actions(state))
            for _ in range(8):
                if not options:
                    break
                result = self.apply(state, options.pop(rng.randrange(len(options))))
                if result.ok and result.state != state:
                    state = result.state
                    break
        return state

    def random_walk(self, rng: random.Random, steps: int, start: State | None = None) -> State:
        """A reachable state: `steps` random applicable actions from `start` (default: initial)."""
        state = start if start is not None else self._initial
        for _ in range(steps):
            options = list(self.successors(state))
            if not options:
                break
            state = options[rng.randrange(len(options))][1]
        return state
