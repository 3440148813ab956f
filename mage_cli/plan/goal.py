"""Goals, one language everywhere (`mage plan --goal`, `mage sim --goal`, task records, the eval scorers).

A goal is one or more **alternatives**; it is met when any alternative is. An alternative has:

- **conditions** on the end state: component -> spec, where a spec is a value (equals), a list (one
  of), `{not: spec}`, or for numeric variables a comparison mapping (`{ge: 60, le: 120}`, `{eq: 90}`,
  `{in: [60, 90]}`), exactly as HAG conditions read them;
- **free** components: explicitly any value (`power=*`); they are named, so a reader knows the goal does
  not care, and never checked;
- **ordering constraints** `A before B` (A and B are condition sets): B must hold somewhere along the
  trajectory, and in the *first* state where it holds, A holds too. So "the soup is inside before the
  start" is `soup=turntable before status=running`, and "the power level is set before cooking starts,
  not after it finishes" is `power=7 before status=running`: setting the power after the program ended
  comes too late, because the first running state did not have it. When B already holds in the start
  state, A must hold there.

The trajectory is every state the appliance passes through: the start, then the state after each action,
where `press(key, N)` passes through N states (one per press, as the user presses them; so how presses
are grouped into lines never changes whether a goal is met). Other actions (a rotation to a detent, a
wait) are one move each.

JSON form (what records store): a plain mapping component -> spec is a goal with one alternative and
only end conditions, read exactly as before. The extended form carries the key `"$goal": 2` (no
component id can start with `$`):

    {"$goal": 2, "all": {...}, "free": ["power"], "order": [{"holds": {...}, "before": {...}}]}
    {"$goal": 2, "any_of": [{"all": {...}}, {"all": {...}, "order": [...]}]}

`Goal.to_json` writes the plain form whenever the goal has one alternative without order, free
components or value lists (`[a, b]`; one of several numbers reads `{in: [a, b]}`, which is plain), so
existing records are written as they were.

Text form (`--goal`, one or more; all of them must hold): clauses joined by `;`, alternatives by `||`
(`;` binds tighter), each clause `name=value`, `name=a|b` (one of), `name=*` (free), on numeric
variables `name>=v`, `name>v`, `name<=v`, `name<v`, `name=a..b`, and `A before B` with one clause on
each side. Names and values may be double-quoted when they hold a separator.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, Iterable, Iterator, Mapping, Sequence

from mage_cli.errors import MageError
from mage_cli.hag.conditions import value_matches
from mage_cli.plan.action import Action

if TYPE_CHECKING:  # the simulator imports plan modules; keep this module importable on its own
    from mage_cli.sim.symbolic.engine import Simulator, State, Trajectory

GOAL_KEY = "$goal"
GOAL_VERSION = 2
MAX_ALTERNATIVES = 64  # distributing `||` over several --goal values multiplies alternatives
Spec = Any
Conditions = Mapping[str, Spec]

PENDING, DONE, BROKEN = 0, 1, 2  # the monitor's flag per ordering constraint


class GoalError(MageError):
    """A goal (text or JSON) is malformed or names what the appliance does not have."""


def matches(actual: Any, spec: Spec) -> bool:
    """Whether one component value meets a goal spec (a value compares equal, as `Simulator.satisfies`)."""
    cls = spec.__class__
    if cls is dict or cls is list or cls is tuple:
        return value_matches(actual, list(spec) if cls is tuple else spec)
    return actual == spec


@dataclass(frozen=True)
class Order:
    """`holds before before`: in the first visited state where `before` holds, `holds` holds too."""

    holds: Conditions
    before: Conditions

    def to_json(self) -> dict[str, Any]:
        """The JSON form: {"holds": {...}, "before": {...}}."""
        return {"holds": dict(self.holds), "before": dict(self.before)}


@dataclass(frozen=True)
class Alternative:
    """One way to meet a goal: end conditions, free components and ordering constraints."""

    conditions: Conditions = field(default_factory=dict)
    free: tuple[str, ...] = ()
    order: tuple[Order, ...] = ()

    def components(self) -> list[str]:
        """Every component this alternative names, in order of appearance."""
        names = list(self.conditions) + list(self.free)
        for item in self.order:
            names += list(item.holds) + list(item.before)
        return list(dict.fromkeys(names))

    def to_json(self) -> dict[str, Any]:
        """The JSON form of one alternative: {"all": ..., "free": ..., "order": ...} (empty parts left out)."""
        out: dict[str, Any] = {"all": dict(self.conditions)}
        if self.free:
            out["free"] = list(self.free)
        if self.order:
            out["order"] = [o.to_json() for o in self.order]
        return out


@dataclass(frozen=True)
class Goal:
    """A goal: met when any of its alternatives is met (see the module docstring for the semantics)."""

    alternatives: tuple[Alternative, ...]

    # ----- construction
    @classmethod
    def of(cls, conditions: Conditions) -> "Goal":
        """The goal of a plain condition mapping (one alternative, end conditions only)."""
        return cls((Alternative(dict(conditions)),))

    @classmethod
    def from_json(cls, data: Any, *, where: str | None = None) -> "Goal":
        """A goal from its JSON form: a plain mapping, or the extended form with `"$goal": 2`."""
        if isinstance(data, Goal):
            return data
        if not isinstance(data, Mapping):
            raise GoalError(f"a goal is a JSON object, not {type(data).__name__}", where=where,
                            fix='write {"component": "value", ...} or {"$goal": 2, ...}')
        if GOAL_KEY not in data:
            return cls((Alternative(_conditions(data, where, "goal")),))
        version = data[GOAL_KEY]
        if version != GOAL_VERSION:
            raise GoalError(f"unknown goal version {version!r}", where=where,
                            fix=f'write "{GOAL_KEY}": {GOAL_VERSION}, or upgrade mage for a newer goal form')
        rest = {k: v for k, v in data.items() if k != GOAL_KEY}
        if "any_of" in rest:
            extra = sorted(set(rest) - {"any_of"})
            if extra:
                raise GoalError(f"'any_of' cannot be combined with {', '.join(map(repr, extra))}", where=where,
                                fix="put all, free and order inside each alternative of any_of")
            alts = rest["any_of"]
            if not isinstance(alts, list) or not alts:
                raise GoalError("'any_of' must be a non-empty list of alternatives", where=where,
                                fix='write "any_of": [{"all": {...}}, ...]')
            return cls(tuple(_alternative(a, where) for a in alts))
        return cls((_alternative(rest, where),))

    # ----- reading
    @property
    def plain(self) -> dict[str, Spec] | None:
        """The condition mapping when the goal is one that `Simulator.satisfies` reads as it is (one
        alternative, no ordering, no free components, no value lists), else None."""
        if len(self.alternatives) != 1:
            return None
        alt = self.alternatives[0]
        if alt.order or alt.free or any(isinstance(v, (list, tuple)) for v in alt.conditions.values()):
            return None
        return dict(alt.conditions)

    def components(self) -> list[str]:
        """Every component the goal names, in order of appearance."""
        return list(dict.fromkeys(c for alt in self.alternatives for c in alt.components()))

    def to_json(self) -> dict[str, Any]:
        """The JSON form: the plain mapping where the goal is plain, else `{"$goal": 2, ...}`."""
        plain = self.plain
        if plain is not None:
            return plain
        if len(self.alternatives) == 1:
            return {GOAL_KEY: GOAL_VERSION, **self.alternatives[0].to_json()}
        return {GOAL_KEY: GOAL_VERSION, "any_of": [a.to_json() for a in self.alternatives]}

    def validate(self, sim: "Simulator") -> "Goal":
        """Check that every component the goal names is one of the simulator's (raises GoalError)."""
        for comp in self.components():
            if comp not in sim.index:
                raise GoalError(f"the goal names unknown component {comp!r}", where=sim.hag.id,
                                fix=f"use one of: {', '.join(sim.components)}")
        return self

    # ----- combining
    def conjoin(self, other: "Goal") -> "Goal":
        """Both goals (alternatives distributed: (a || b) and c is a;c || b;c)."""
        alts = tuple(_merge_alternatives(a, b) for a in self.alternatives for b in other.alternatives)
        if len(alts) > MAX_ALTERNATIVES:
            raise GoalError(f"the goal has {len(alts)} alternatives (at most {MAX_ALTERNATIVES})",
                            fix="state fewer alternatives, or use value lists (name=a|b) inside one")
        return Goal(alts)

    # ----- judging
    def holds(self, sim: "Simulator", state: "State") -> bool:
        """Whether the goal is met by `state` taken as a whole trajectory of one state (an ordering
        constraint then needs both its sides to hold in it)."""
        return self.met_by(sim, (state,))

    def met_by(self, sim: "Simulator", trajectory: "Trajectory | Sequence[State]") -> bool:
        """Whether a trajectory (a `Simulator.trajectory` replay, or the visited states themselves) meets
        the goal. A replay that stopped at a refusal is judged on the states it reached."""
        monitor = Monitor(sim, self)
        flags = monitor.run(visited_states(sim, trajectory))
        return monitor.accepts(flags, _last(sim, trajectory))

    def progress(self, sim: "Simulator", trajectory: "Trajectory | Sequence[State]") -> float:
        """Share of an alternative's clauses (end conditions and ordering constraints) met, best
        alternative (1.0 when met; for a plain goal, `Simulator.goal_progress` of the end state)."""
        monitor = Monitor(sim, self)
        flags = monitor.run(visited_states(sim, trajectory))
        end = _last(sim, trajectory)
        return max(monitor.share(i, flags, end) for i in range(len(self.alternatives)))

    def explain(self, sim: "Simulator", trajectory: "Trajectory | Sequence[State]") -> str:
        """What the closest alternative still lacks, in words (empty when the goal is met)."""
        monitor = Monitor(sim, self)
        flags = monitor.run(visited_states(sim, trajectory))
        end = _last(sim, trajectory)
        if monitor.accepts(flags, end):
            return ""
        best = max(range(len(self.alternatives)), key=lambda i: (monitor.share(i, flags, end), -i))
        return monitor.missing(best, flags, end)


# ----- JSON helpers
def _conditions(data: Any, where: str | None, what: str) -> dict[str, Spec]:
    if not isinstance(data, Mapping):
        raise GoalError(f"{what} must be an object mapping components to values", where=where,
                        fix='write {"door": "closed", ...}')
    for comp, spec in data.items():
        if not isinstance(comp, str) or comp.startswith("$"):
            raise GoalError(f"{what}: {comp!r} is not a component id", where=where,
                            fix='use component ids as keys; "$goal" marks the extended form at the top only')
        if not _is_spec(spec):
            raise GoalError(f"{what}: {comp}: {spec!r} is not a value, a list of values or a comparison",
                            where=where, fix='write a value, ["a", "b"], or {"ge": 60, "le": 120}')
    return dict(data)


def _is_spec(spec: Any) -> bool:
    if isinstance(spec, (str, int, float)) and not isinstance(spec, bool):
        return True
    if isinstance(spec, list):
        return bool(spec) and all(isinstance(v, (str, int, float)) and not isinstance(v, bool) for v in spec)
    if isinstance(spec, dict):
        if set(spec) == {"not"}:
            return _is_spec(spec["not"])
        return bool(spec) and set(spec) <= {"eq", "in", "ge", "gt", "le", "lt"}
    return False


def _alternative(data: Any, where: str | None) -> Alternative:
    if not isinstance(data, Mapping):
        raise GoalError("an alternative must be an object", where=where, fix='write {"all": {...}}')
    unknown = sorted(set(data) - {"all", "free", "order"})
    if unknown:
        raise GoalError(f"unknown goal key {unknown[0]!r}", where=where, fix="use all, free, order (or any_of)")
    conditions = _conditions(data.get("all", {}), where, "all")
    free = data.get("free", [])
    if not isinstance(free, list) or not all(isinstance(c, str) for c in free):
        raise GoalError("'free' must be a list of component ids", where=where, fix='write "free": ["power"]')
    order = data.get("order", [])
    if not isinstance(order, list):
        raise GoalError("'order' must be a list", where=where, fix='write "order": [{"holds": {...}, "before": {...}}]')
    items = []
    for entry in order:
        if not isinstance(entry, Mapping) or set(entry) != {"holds", "before"}:
            raise GoalError(f"an ordering constraint needs exactly 'holds' and 'before', not {entry!r}", where=where,
                            fix='write {"holds": {"soup": "turntable"}, "before": {"status": "running"}}')
        holds, before = _conditions(entry["holds"], where, "holds"), _conditions(entry["before"], where, "before")
        if not holds or not before:
            raise GoalError("both sides of an ordering constraint need a condition", where=where,
                            fix='write {"holds": {"soup": "turntable"}, "before": {"status": "running"}}')
        items.append(Order(holds, before))
    return _checked(Alternative(conditions, tuple(dict.fromkeys(free)), tuple(items)), where)


def _checked(alt: Alternative, where: str | None) -> Alternative:
    both = [c for c in alt.free if c in alt.conditions]
    if both:
        raise GoalError(f"{both[0]!r} is both free and constrained", where=where,
                        fix=f"drop {both[0]}=* or its condition")
    return alt


# ----- combining helpers
def merge_specs(comp: str, a: Spec, b: Spec) -> Spec:
    """One spec meeting both: equal specs, or comparison mappings with different bounds (a range)."""
    if a == b:
        return a
    if isinstance(a, dict) and isinstance(b, dict) and "not" not in a and "not" not in b:
        if all(a[k] == b[k] for k in set(a) & set(b)):
            return {**a, **b}
    raise GoalError(f"two conditions on {comp!r}: {a!r} and {b!r}",
                    fix="state one condition per component (a range is name=a..b)")


def merge_conditions(a: Conditions, b: Conditions) -> dict[str, Spec]:
    """Both condition sets in one (raises GoalError when they cannot both hold as written)."""
    out = dict(a)
    for comp, spec in b.items():
        out[comp] = merge_specs(comp, out[comp], spec) if comp in out else spec
    return out


def _merge_alternatives(a: Alternative, b: Alternative) -> Alternative:
    return _checked(Alternative(merge_conditions(a.conditions, b.conditions),
                                tuple(dict.fromkeys(a.free + b.free)), a.order + b.order), None)


# ----- trajectories
def step_states(sim: "Simulator", state: "State", action: Action, end: "State | None" = None) -> list["State"]:
    """The states an applied action passes through, last one its result: N for `press(key, N)` (one per
    press), one for any other action. `end` is the action's known result (saves applying it again)."""
    if action.name == "press" and int(action.args[1]) > 1:
        one = Action("press", (action.args[0], 1))
        out, current = [], state
        for _ in range(int(action.args[1])):
            result = sim.apply(current, one)
            if not result.ok:
                break
            current = result.state
            out.append(current)
        final = end if end is not None else sim.apply(state, action).state
        if not out or out[-1] != final:  # a press the macro allows but a lone press does not: its result
            out.append(final)
        return out
    return [end if end is not None else sim.apply(state, action).state]


def visited_states(sim: "Simulator", trajectory: "Trajectory | Sequence[State]") -> Iterator["State"]:
    """Every state a trajectory passes through, presses expanded (see `step_states`)."""
    states = getattr(trajectory, "states", None)
    if states is None:
        yield from trajectory
        return
    yield states[0]
    for k, action in enumerate(trajectory.actions):
        yield from step_states(sim, states[k], action, states[k + 1])


def _last(sim: "Simulator", trajectory: "Trajectory | Sequence[State]") -> "State":
    states = getattr(trajectory, "states", trajectory)
    return states[-1]


Compiled = tuple[tuple[int, Spec], ...]


class Monitor:
    """A goal compiled against one simulator: tracks its ordering constraints along a trajectory.

    Flags are a tuple with one entry per ordering constraint (all alternatives in a row): PENDING (B has
    not held yet), DONE (B first held with A) or BROKEN (B first held without A)."""

    def __init__(self, sim: "Simulator", goal: Goal) -> None:
        goal.validate(sim)
        self.sim, self.goal = sim, goal
        index = sim.index
        compile_ = lambda conds: tuple((index[c], s) for c, s in conds.items())  # noqa: E731
        self.conditions: list[Compiled] = [compile_(a.conditions) for a in goal.alternatives]
        self.orders: list[tuple[int, Compiled, Compiled]] = []  # (alternative, A, B)
        self.slots: list[list[int]] = [[] for _ in goal.alternatives]  # alternative -> its flag positions
        for i, alt in enumerate(goal.alternatives):
            for item in alt.order:
                self.slots[i].append(len(self.orders))
                self.orders.append((i, compile_(item.holds), compile_(item.before)))
        self.none_pending = (PENDING,) * len(self.orders)

    @staticmethod
    def _holds(compiled: Compiled, state: "State") -> bool:
        for i, spec in compiled:
            if not matches(state[i], spec):
                return False
        return True

    def step(self, flags: tuple[int, ...], state: "State") -> tuple[int, ...]:
        """The flags after the trajectory reaches `state`."""
        if PENDING not in flags:
            return flags
        out = list(flags)
        for k, (_, first, then) in enumerate(self.orders):
            if out[k] == PENDING and self._holds(then, state):
                out[k] = DONE if self._holds(first, state) else BROKEN
        return tuple(out)

    def run(self, states: Iterable["State"]) -> tuple[int, ...]:
        """The flags after a whole trajectory (its first state is the start)."""
        flags = self.none_pending
        for state in states:
            flags = self.step(flags, state)
        return flags

    def alive(self, flags: tuple[int, ...]) -> list[int]:
        """The alternatives no ordering constraint has broken yet."""
        return [i for i, slots in enumerate(self.slots) if all(flags[k] != BROKEN for k in slots)]

    def accepts(self, flags: tuple[int, ...], state: "State") -> bool:
        """Whether a trajectory with these flags ending in `state` meets the goal."""
        for i, slots in enumerate(self.slots):
            if all(flags[k] == DONE for k in slots) and self._holds(self.conditions[i], state):
                return True
        return False

    def share(self, i: int, flags: tuple[int, ...], state: "State") -> float:
        """Share of alternative i's clauses met (its end conditions and ordering constraints)."""
        total = len(self.conditions[i]) + len(self.slots[i])
        if not total:
            return 1.0
        met = sum(matches(state[c], s) for c, s in self.conditions[i]) + sum(flags[k] == DONE for k in self.slots[i])
        return met / total

    def missing(self, i: int, flags: tuple[int, ...], state: "State") -> str:
        """Alternative i's unmet clauses, in words."""
        comps = self.sim.components
        words = [f"{comps[c]}={_spec_text(s)} (is {state[c]!r})" for c, s in self.conditions[i]
                 if not matches(state[c], s)]
        for k in self.slots[i]:
            _, first, then = self.orders[k]
            text = f"{_side_text(comps, first)} before {_side_text(comps, then)}"
            if flags[k] == BROKEN:
                words.append(f"{text} (the latter held first without the former)")
            elif flags[k] == PENDING:
                words.append(f"{text} (the latter never held)")
        return "; ".join(words)


def _spec_text(spec: Spec) -> str:
    if isinstance(spec, (list, tuple)):
        return "|".join(map(str, spec))
    if isinstance(spec, dict):
        return ",".join(f"{k} {v}" for k, v in spec.items())
    return str(spec)


def _side_text(comps: Sequence[str], compiled: Compiled) -> str:
    return " & ".join(f"{comps[c]}={_spec_text(s)}" for c, s in compiled)


# ----- the text form
_BEFORE = re.compile(r"\s+before\s+")


def split_outside_quotes(text: str, sep: str) -> list[str]:
    """`text` split at `sep` where it is not inside double quotes."""
    parts, current, quoted, i = [], [], False, 0
    while i < len(text):
        if text[i] == '"':
            quoted = not quoted
        if not quoted and text.startswith(sep, i):
            parts.append("".join(current))
            current, i = [], i + len(sep)
            continue
        current.append(text[i])
        i += 1
    parts.append("".join(current))
    return parts


def parse_goal(sim: "Simulator", texts: Sequence[str] | str) -> Goal:
    """A goal from its text form (one string or several `--goal` values, all of which must hold)."""
    texts = [texts] if isinstance(texts, str) else list(texts)
    if not texts:
        raise GoalError("no goal given", fix="give --goal name=value")
    goal: Goal | None = None
    for text in texts:
        part = Goal(tuple(_parse_alternative(sim, alt, text) for alt in split_outside_quotes(text, "||")))
        goal = part if goal is None else goal.conjoin(part)
    assert goal is not None
    return goal


def _parse_alternative(sim: "Simulator", text: str, whole: str) -> Alternative:
    conditions: dict[str, Spec] = {}
    free: list[str] = []
    order: list[Order] = []
    clauses = [c.strip() for c in split_outside_quotes(text, ";")]
    if not any(clauses):
        raise GoalError(f"empty goal in {whole!r}", fix="write name=value between the separators ; and ||")
    for clause in clauses:
        if not clause:
            continue
        item = _parse_order(sim, clause)
        if item is not None:
            order.append(item)
            continue
        comp, spec = _parse_clause(sim, clause)
        if spec is _FREE:
            free.append(comp)
        else:
            conditions[comp] = merge_specs(comp, conditions[comp], spec) if comp in conditions else spec
    return _checked(Alternative(conditions, tuple(dict.fromkeys(free)), tuple(order)), whole)


_FREE = object()


def _parse_order(sim: "Simulator", clause: str) -> Order | None:
    """`A before B`, trying each ` before ` in turn (a label may hold the word); None when there is none."""
    cuts = [m for m in _BEFORE.finditer(clause) if clause[:m.start()].count('"') % 2 == 0]
    if not cuts:
        return None
    error: MageError | None = None
    for cut in cuts:
        try:
            first = _parse_clause(sim, clause[:cut.start()].strip())
            then = _parse_clause(sim, clause[cut.end():].strip())
        except MageError as err:
            error = error or err
            continue
        if first[1] is _FREE or then[1] is _FREE:
            raise GoalError(f"'*' has no place in an ordering constraint: {clause!r}",
                            fix="name a value on both sides of before")
        return Order({first[0]: first[1]}, {then[0]: then[1]})
    try:  # no reading as an ordering: maybe a plain clause whose label holds the word
        _parse_clause(sim, clause)
        return None
    except MageError:
        assert error is not None
        raise GoalError(f"cannot read {clause!r} as 'A before B': {error.message}", where=error.where,
                        fix=error.fix or "write name=value before name=value") from None


def _parse_clause(sim: "Simulator", clause: str) -> tuple[str, Any]:
    """(component, spec) of one condition clause; spec is _FREE for `name=*`."""
    if not clause:
        raise GoalError("an empty condition", fix="write name=value")
    name, op, value = split_condition(clause)
    if op == "=" and value.strip() == "*":
        return sim.resolve_component(unquote(name)), _FREE
    return sim.resolve_clause(name, op, value)


def split_condition(clause: str) -> tuple[str, str, str]:
    """(name, operator, value) of a condition clause: the first `>=`, `<=`, `>`, `<` or `=` outside quotes."""
    quoted = False
    for i, ch in enumerate(clause):
        if ch == '"':
            quoted = not quoted
        elif not quoted and ch in "<>=":
            op = clause[i:i + 2] if clause[i:i + 2] in (">=", "<=") else ch
            return clause[:i], op, clause[i + len(op):]
    raise GoalError(f"not a condition: {clause!r}", fix="write name=value, name>=value or A before B")


def unquote(text: str) -> str:
    """`text` stripped, without the double quotes around it if it has them."""
    text = text.strip()
    return text[1:-1] if len(text) >= 2 and text[0] == text[-1] == '"' else text
