"""The in-memory HAG: typed, read-only views over a validated HAG document."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from decimal import Decimal
from typing import Any, Iterator, Mapping

from mage_cli.hag.numeric import COMPARISONS, Numeric, numeric_from_dict
from mage_cli.hag.program import DELAYED, KEEP_WARM, Delay, Expr, KeepWarm, Stage, Timer, parse_expr, parse_timer
from mage_cli.plan.values import parse_duration

PAGE_TYPES = ("cover", "safety", "product_overview", "installation", "operating_instructions",
              "programs_settings", "cleaning_maintenance", "troubleshooting", "specifications")
STATEFUL_TYPES = ("binary", "discrete", "continuous")
DISPLAY = "display"  # the state-graph type (and part kind) of a display: it shows state, nothing operates it
UNIT_SECONDS = {"s": 1, "sec": 1, "min": 60, "h": 3600}
FOCUS = "focus"  # v2: the variable type of a "current field": its value is the id of the field +/- keys edit now
NO_FOCUS = "none"  # the value of a focus variable while no field is focused
FOCUS_REF = "@"  # `inc: "@field"`: the variable the focus variable `field` points at now
_MILLIS_PART = re.compile(r"(\d+(?:\.\d+)?)\s*(h|min|s)")

Condition = Mapping[str, Any]


@dataclass(frozen=True)
class Effects:
    """What an edge, a rule or the end of a program changes, applied in this order: set, shift (inc/dec),
    add, append (keypad digits), clear; then (v2) the effects on focused fields and `next`."""

    set: Mapping[str, Any] = field(default_factory=dict)
    append: Mapping[str, str] = field(default_factory=dict)
    clear: tuple[str, ...] = ()
    shift: Mapping[str, int] = field(default_factory=dict)  # numeric variable -> steps (inc: +N, dec: -N)
    add: Mapping[str, Any] = field(default_factory=dict)  # numeric variable -> signed amount, in its values' units
    # v2 focus: keyed by the focus variable; they act on the field it points at when they apply
    focus_shift: Mapping[str, int] = field(default_factory=dict)  # `inc: "@field"` -> {"field": 1}
    focus_append: Mapping[str, str] = field(default_factory=dict)  # `append: {"@field": "7"}`
    focus_clear: tuple[str, ...] = ()  # `clear: ["@field"]`
    next: tuple[str, ...] = ()  # `next: field`: focus moves to the next of its fields (cyclic)
    focus_fields: Mapping[str, tuple[str, ...]] = field(default_factory=dict, compare=False)  # focus -> its fields
    focus: bool = field(init=False, default=False, compare=False)
    """Whether these effects act on a focused field or move a focus (v2); fixed at construction, so the
    simulator's hot path reads one attribute."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "focus", bool(self.focus_shift or self.focus_append or self.focus_clear or self.next))

    @classmethod
    def from_dict(cls, data: Mapping[str, Any] | None,
                  numerics: Mapping[str, Numeric] | None = None,
                  focuses: Mapping[str, tuple[str, ...]] | None = None) -> "Effects":
        """Build from the `effects` mapping of a HAG; `numerics` (variable id -> Numeric) reads the
        literals of numeric variables ('1min30s', "8:00") as values; `focuses` (focus variable id -> its
        fields) lets `touched` name every field an `@focus` effect may change."""
        data = data or {}
        numerics = numerics or {}
        values = {comp: numerics[comp].parse(value) if comp in numerics else value
                  for comp, value in data.get("set", {}).items()}
        shift: dict[str, int] = {}
        focus_shift: dict[str, int] = {}
        for key, sign in (("inc", 1), ("dec", -1)):
            named = data.get(key)
            if named is None:
                continue
            counts = {named: 1} if isinstance(named, str) else dict(named)
            for comp, steps in counts.items():
                target, name = (focus_shift, comp[1:]) if comp.startswith(FOCUS_REF) else (shift, comp)
                target[name] = target.get(name, 0) + sign * int(steps)
        add = {comp: numerics[comp].parse(amount, amount=True) for comp, amount in data.get("add", {}).items()}
        append = {c: d for c, d in data.get("append", {}).items() if not c.startswith(FOCUS_REF)}
        focus_append = {c[1:]: d for c, d in data.get("append", {}).items() if c.startswith(FOCUS_REF)}
        clear = tuple(c for c in data.get("clear", ()) if not c.startswith(FOCUS_REF))
        focus_clear = tuple(c[1:] for c in data.get("clear", ()) if c.startswith(FOCUS_REF))
        named_next = data.get("next", ())
        moves = (named_next,) if isinstance(named_next, str) else tuple(named_next)
        used = set(focus_shift) | set(focus_append) | set(focus_clear) | set(moves)
        fields = {f: tuple((focuses or {}).get(f, ())) for f in sorted(used)}
        return cls(values, append, clear, shift, add, focus_shift, focus_append, focus_clear, moves, fields)

    def touched(self) -> set[str]:
        """Components these effects may change (for an `@focus` effect: every field of the focus)."""
        out = set(self.set) | set(self.append) | set(self.clear) | set(self.shift) | set(self.add)
        if self.focus:
            for focus in (*self.focus_shift, *self.focus_append, *self.focus_clear):
                out |= set(self.focus_fields.get(focus, ()))
            out |= set(self.next)
        return out

    def reads(self) -> set[str]:
        """Components whose value decides what these effects change: the focus variables of `@` effects."""
        return set(self.focus_shift) | set(self.focus_append) | set(self.focus_clear) | set(self.next)


def parse_millis(text: str) -> int:
    """A duration literal with fractions ('0.5s', '1min', '1.5s') as whole milliseconds (repeat rates)."""
    total = Decimal(0)
    for number, unit in _MILLIS_PART.findall(str(text)):
        total += Decimal(number) * UNIT_SECONDS[unit] * 1000
    return int(total)


def normalise_condition(cond: Mapping[str, Any] | None, numerics: Mapping[str, Numeric]) -> dict[str, Any]:
    """A condition with the literals of numeric variables read as values, so the one evaluator compares
    numbers ({ge: 1min} becomes {ge: 60}); clauses on other components are kept as written."""
    out: dict[str, Any] = {}
    for comp, spec in (cond or {}).items():
        out[comp] = _normalise_spec(spec, numerics[comp]) if comp in numerics else spec
    return out


def _normalise_spec(spec: Any, numeric: Numeric) -> dict[str, Any]:
    # Always a comparison mapping ({eq: 90}, {in: (60, 90)}, {ge: 60, le: 120}): a plain 90 would be
    # compared as text, and a partial keypad entry '90' must not equal the value 90.
    if isinstance(spec, dict):
        if "not" in spec:
            return {"not": _normalise_spec(spec["not"], numeric)}
        return {op: numeric.parse(bound) for op, bound in spec.items() if op in COMPARISONS}
    if isinstance(spec, list):
        return {"in": tuple(numeric.parse(v) for v in spec)}
    return {"eq": numeric.parse(spec)}


@dataclass(frozen=True)
class Node:
    """A state of a part."""

    id: str
    label: str
    value: float | None = None
    angle: float | None = None
    display: str | None = None


@dataclass(frozen=True)
class Edge:
    """A typed action edge of a part's state graph."""

    action: str
    source: str | None = None
    target: str | None = None
    direction: str | None = None
    angle: float | None = None
    duration: int | None = None  # seconds, hold edges
    when: Condition = field(default_factory=dict)
    requires: Condition = field(default_factory=dict)
    message: str | None = None
    effects: Effects = field(default_factory=Effects)
    irreversible: bool = False
    repeat: "Repeat | None" = None  # v2 hold edges: auto-repeat while held


@dataclass(frozen=True)
class Repeat:
    """Hold-to-repeat (v2) on a hold edge: held for the edge's `duration`, the key fires its effects, then
    again every `every_ms` milliseconds while still held. The touch itself is a press (the part's press
    edge fires first, when one fires now)."""

    every_ms: int

    def firings(self, duration_s: int, held_s: int) -> int:
        """How often the hold edge's effects fire in a hold of `held_s` seconds (0: a shorter hold)."""
        held, start = held_s * 1000, duration_s * 1000
        return 0 if held < start else 1 + (held - start) // self.every_ms

    def hold_for(self, duration_s: int, firings: int) -> int:
        """The shortest hold in whole seconds that fires the effects at least `firings` times (>= 1)."""
        millis = duration_s * 1000 + (firings - 1) * self.every_ms
        return -(-millis // 1000)


@dataclass(frozen=True)
class Part:
    """A part node with its state graph."""

    id: str
    name: str
    aliases: tuple[str, ...]
    kind: str
    type: str
    initial: str | None
    nodes: tuple[Node, ...]
    edges: tuple[Edge, ...]
    unit: str | None = None
    quantity: str | None = None
    max_presses: int = 1
    pages: tuple[int, ...] = ()
    layout: Mapping[str, Any] = field(default_factory=dict)
    shows: tuple[str, ...] = ()  # displays: the components shown, main reading first
    lit: Condition = field(default_factory=dict)  # displays: lit while this holds
    # Exact boxes per rendered view, written by `mage annotate`: view -> {"box": [x0, y0, x1, y1], "hidden": bool}
    boxes: Mapping[str, Any] = field(default_factory=dict)

    @property
    def stateful(self) -> bool:
        """True unless the part is a momentary control or a display, without own state."""
        return self.type in STATEFUL_TYPES

    @property
    def is_display(self) -> bool:
        """True for a display: it shows other components' values and accepts no action."""
        return self.type == DISPLAY

    def node(self, node_id: str) -> Node:
        """The node with this id."""
        for node in self.nodes:
            if node.id == node_id:
                return node
        raise KeyError(node_id)

    def actions(self) -> tuple[str, ...]:
        """Action names this part accepts, in first-seen order."""
        return tuple(dict.fromkeys(e.action for e in self.edges))


@dataclass(frozen=True)
class Variable:
    """An appliance-level variable (status, child lock, an entered number)."""

    id: str
    name: str
    type: str  # enum | digits | number | duration | time
    values: tuple[str, ...]
    initial: Any  # a str for enum and digits variables, a number for numeric ones
    max_length: int = 4
    display: Mapping[str, str] = field(default_factory=dict)  # value -> what a display shows for it
    numeric: Numeric | None = None  # range, step, ends, keypad entry (numeric variables only)
    fields: tuple[str, ...] = ()  # focus variables: the fields it can point at, in `next` order

    @property
    def is_focus(self) -> bool:
        """Whether this is a focus variable (its value names the field +/- keys edit now)."""
        return self.type == FOCUS


@dataclass(frozen=True)
class Location:
    """A place objects can be at."""

    id: str
    name: str
    access: Condition = field(default_factory=dict)
    inside: bool = False


@dataclass(frozen=True)
class ObjectSpec:
    """An object that object actions move between locations."""

    id: str
    name: str
    aliases: tuple[str, ...]
    initial: str
    locations: tuple[str, ...]


@dataclass(frozen=True)
class Interlock:
    """A guard: while `when` holds, actions on the blocked parts are refused."""

    id: str
    when: Condition
    parts: tuple[str, ...] | None
    all_except: tuple[str, ...] | None
    message: str

    def blocks(self, part_id: str) -> bool:
        """Whether this interlock applies to actions on `part_id`."""
        if self.parts is not None and part_id in self.parts:
            return True
        return self.all_except is not None and part_id not in self.all_except


@dataclass(frozen=True)
class Rule:
    """A reactive rule applied after every action."""

    id: str
    when: Condition
    effects: Effects


@dataclass(frozen=True)
class Chord:
    """A two-(or more-)button gesture (v2): its keys pressed or held together. `part` is a momentary
    pseudo-part carrying the chord's id, name and edges, so the simulator runs it like a key."""

    id: str
    name: str
    keys: tuple[str, ...]
    part: "Part"


@dataclass(frozen=True)
class Event:
    """Something the environment causes (v2): the water runs low, the tank fills. It can happen while
    `when` holds; a plan cannot choose it (`Simulator.happen` applies it)."""

    id: str
    name: str
    when: Condition
    effects: Effects


@dataclass(frozen=True)
class Program:
    """What `wait` does: the running program finishes after its duration.

    schema_version 2 adds a computed duration (`expr`), stages run in order, a delayed start, keep-warm
    after finishing, and two variables the simulator keeps: `stage` (the current stage's id) and
    `remaining` (the time left in the current phase). See `mage_cli.hag.program`."""

    status: str
    duration: Mapping[str, Any]  # the `duration` mapping as written ({} with stages)
    on_finish: Effects
    expr: Expr | None = None  # v2: the parsed duration (None with stages, and in v1 files)
    stages: tuple[Stage, ...] = ()
    stage: str | None = None
    remaining: str | None = None
    delay: Delay | None = None
    keep_warm: KeepWarm | None = None

    def phases(self) -> tuple[Expr, ...]:
        """The durations of the running program, in order: its stages, or its one duration."""
        if self.stages:
            return tuple(stage.duration for stage in self.stages)
        return (self.expr,) if self.expr is not None else ()


@dataclass(frozen=True)
class Hag:
    """A whole appliance."""

    id: str
    category: str
    split: str
    document: Mapping[str, Any]
    pages: tuple[Mapping[str, Any], ...]
    parts: tuple[Part, ...]
    variables: tuple[Variable, ...]
    objects: tuple[ObjectSpec, ...]
    locations: tuple[Location, ...]
    interlocks: tuple[Interlock, ...]
    rules: tuple[Rule, ...]
    program: Program | None
    chords: tuple[Chord, ...] = ()  # v2
    events: tuple[Event, ...] = ()  # v2
    instance: Mapping[str, Any] = field(default_factory=dict)  # library instances: seed, index, style, specs
    appearance: Mapping[str, Any] = field(default_factory=dict)  # body shape, size, colour, panel (renderers)
    raw: Mapping[str, Any] = field(repr=False, compare=False, default_factory=dict)
    source: str = "<memory>"
    schema_version: int = 1  # the version the file was written in; the model itself is v2 (v1 is a subset)
    timers: tuple[Timer, ...] = ()  # v2: idle timeouts and time-driven moves

    @property
    def numerics(self) -> dict[str, Numeric]:
        """Numeric variable id -> its declaration."""
        return {v.id: v.numeric for v in self.variables if v.numeric is not None}

    @property
    def counts_presses(self) -> bool:
        """Whether plan length counts presses (v2: `press(part, N)` is N) or plan lines (v1, as before)."""
        return self.schema_version >= 2

    @property
    def display_name(self) -> str:
        """What the appliance is called in prose ('rice cooker'): the instance's display name, else the category."""
        return str(self.instance.get("display_name") or self.category.replace("_", " "))

    def conditions(self, *, with_lit: bool = False) -> Iterator[Mapping[str, Any]]:
        """Every condition the HAG states: edge guards and requirements, interlocks, rules and location
        access; with `with_lit`, also the conditions that light displays."""
        for part in self.parts:
            for edge in part.edges:
                yield edge.when
                yield edge.requires
            if with_lit:
                yield part.lit
        for chord in self.chords:
            for edge in chord.part.edges:
                yield edge.when
                yield edge.requires
        for event in self.events:
            yield event.when
        for lock in self.interlocks:
            yield lock.when
        for rule in self.rules:
            yield rule.when
        for loc in self.locations:
            yield loc.access
        for timer in self.timers:
            yield timer.when

    def part(self, part_id: str) -> Part:
        """The part with this id."""
        for part in self.parts:
            if part.id == part_id:
                return part
        raise KeyError(part_id)

    def variable(self, var_id: str) -> Variable:
        """The variable with this id."""
        for var in self.variables:
            if var.id == var_id:
                return var
        raise KeyError(var_id)

    def location(self, loc_id: str) -> Location:
        """The location with this id."""
        for loc in self.locations:
            if loc.id == loc_id:
                return loc
        raise KeyError(loc_id)

    def object(self, obj_id: str) -> ObjectSpec:
        """The object with this id."""
        for obj in self.objects:
            if obj.id == obj_id:
                return obj
        raise KeyError(obj_id)


def duration_seconds(value: float, unit: str | None) -> int:
    """A node value in `unit` as whole seconds."""
    return int(round(value * UNIT_SECONDS.get(unit or "min", 60)))


def _edge(data: Mapping[str, Any], numerics: Mapping[str, Numeric],
          focuses: Mapping[str, tuple[str, ...]] | None = None) -> Edge:
    repeat = data.get("repeat")
    return Edge(
        action=data["action"],
        source=data.get("from"),
        target=data.get("to"),
        direction=data.get("direction"),
        angle=float(data["angle"]) if "angle" in data else None,
        duration=parse_duration(data["duration"]) if "duration" in data else None,
        when=normalise_condition(data.get("when"), numerics),
        requires=normalise_condition(data.get("requires"), numerics),
        message=data.get("message"),
        effects=Effects.from_dict(data.get("effects"), numerics, focuses),
        irreversible=bool(data.get("irreversible", False)),
        repeat=Repeat(parse_millis(repeat["every"])) if repeat else None,
    )


def _part(data: Mapping[str, Any], numerics: Mapping[str, Numeric],
          focuses: Mapping[str, tuple[str, ...]] | None = None) -> Part:
    graph = data["states"]
    return Part(
        id=data["id"],
        name=data["name"],
        aliases=tuple(data.get("aliases", ())),
        kind=data["kind"],
        type=graph["type"],
        initial=graph.get("initial"),
        nodes=tuple(Node(n["id"], n["label"], n.get("value"), n.get("angle"), n.get("display"))
                    for n in graph.get("nodes", ())),
        edges=tuple(_edge(e, numerics, focuses) for e in graph.get("edges", ())),
        unit=graph.get("unit"),
        quantity=graph.get("quantity"),
        max_presses=int(graph.get("max_presses", 1)),
        pages=tuple(data.get("pages", ())),
        layout=dict(data.get("layout", {})),
        shows=tuple(data.get("shows", ())),
        lit=normalise_condition(data.get("lit"), numerics),
        boxes=dict(data.get("boxes") or {}),
    )


def _variable(v: Mapping[str, Any]) -> Variable:
    if v["type"] == FOCUS:
        fields = tuple(v["fields"])
        return Variable(v["id"], v["name"], FOCUS, fields + (NO_FOCUS,), v.get("initial", fields[0]),
                        display=dict(v.get("display", {})), fields=fields)
    if v["type"] in ("enum", "digits"):
        return Variable(v["id"], v["name"], v["type"], tuple(v.get("values", ())),
                        v.get("initial", v.get("values", [""])[0] if v["type"] == "enum" else ""),
                        int(v.get("max_length", 4)), dict(v.get("display", {})))
    numeric = numeric_from_dict(v)
    initial = numeric.parse(v["initial"]) if "initial" in v else numeric.min
    return Variable(v["id"], v["name"], v["type"], (), initial, numeric.max_digits, dict(v.get("display", {})), numeric)


def _program(data: Mapping[str, Any], numerics: Mapping[str, Numeric], parts: frozenset[str],
             version: int, focuses: Mapping[str, tuple[str, ...]]) -> Program:
    on_finish = Effects.from_dict(data.get("on_finish"), numerics, focuses)
    if version < 2:  # v1: the duration mapping as it always was read (by the simulator's v1 wait)
        return Program(data["status"], dict(data["duration"]), on_finish)
    delay = data.get("delay")
    warm = data.get("keep_warm")
    return Program(
        status=data["status"],
        duration=_duration_mapping(data.get("duration", {})),
        on_finish=on_finish,
        expr=parse_expr(data["duration"], numerics, parts) if "duration" in data else None,
        stages=tuple(Stage(s["id"], parse_expr(s["duration"], numerics, parts)) for s in data.get("stages", ())),
        stage=data.get("stage"),
        remaining=data.get("remaining"),
        delay=Delay(parse_expr(delay["duration"], numerics, parts), delay.get("status", DELAYED),
                    delay.get("until", "start")) if delay else None,
        keep_warm=KeepWarm(parse_expr(warm["for"], numerics, parts), warm.get("status", KEEP_WARM),
                           Effects.from_dict(warm.get("on_end"), numerics, focuses)) if warm else None,
    )


def _duration_mapping(raw: Any) -> dict[str, Any]:
    # readers of `Program.duration` (roles, the display) look up `part`/`variable`; `3h` is `{value: 3h}`
    return dict(raw) if isinstance(raw, Mapping) else {"value": raw}


def _timer(data: Mapping[str, Any], numerics: Mapping[str, Numeric], parts: frozenset[str],
           focuses: Mapping[str, tuple[str, ...]]) -> Timer:
    return parse_timer(data, numerics, parts, normalise_condition(data.get("when"), numerics),
                       Effects.from_dict(data.get("effects"), numerics, focuses))


CHORD_EDGE_KEYS = ("action", "duration", "when", "requires", "message", "effects", "repeat")


def chord_edges(chord: Mapping[str, Any]) -> list[Mapping[str, Any]]:
    """The edges of a chord as written: its `edges`, or the one edge its own action keys describe."""
    if "edges" in chord:
        return list(chord["edges"])
    return [{k: chord[k] for k in CHORD_EDGE_KEYS if k in chord}]


def chord_names(name: str, key_names: tuple[str, ...]) -> tuple[str, ...]:
    """What a chord answers to in plan text: its name and its key names joined by ' + ' in either order
    of two keys ('timer + power', 'power + timer')."""
    joined = [" + ".join(key_names)]
    if len(key_names) == 2:
        joined.append(" + ".join(reversed(key_names)))
    return tuple(dict.fromkeys([name, *joined]))


def _chord(data: Mapping[str, Any], numerics: Mapping[str, Numeric],
           focuses: Mapping[str, tuple[str, ...]]) -> Chord:
    part = Part(id=data["id"], name=data["name"], aliases=tuple(data.get("aliases", ())), kind="chord",
                type="momentary", initial=None, nodes=(),
                edges=tuple(_edge(e, numerics, focuses) for e in chord_edges(data)))
    return Chord(data["id"], data["name"], tuple(data["keys"]), part)


def hag_from_dict(data: Mapping[str, Any], source: str = "<memory>") -> Hag:
    """Build the typed view of a HAG document that already passed validation.

    A v1 document is read as it is: v1 is a subset of v2 (no numeric variables), so the model is the same.
    """
    logic = data.get("logic", {})
    program = logic.get("program")
    variables = tuple(_variable(v) for v in data.get("variables", ()))
    numerics = {v.id: v.numeric for v in variables if v.numeric is not None}
    focuses = {v.id: v.fields for v in variables if v.is_focus}
    return Hag(
        id=data["id"],
        category=data["category"],
        split=data["split"],
        document=dict(data["document"]),
        pages=tuple(data["pages"]),
        parts=tuple(_part(p, numerics, focuses) for p in data["parts"]),
        variables=variables,
        objects=tuple(ObjectSpec(o["id"], o["name"], tuple(o.get("aliases", ())), o["initial"], tuple(o["locations"]))
                      for o in data.get("objects", ())),
        locations=tuple(Location(l["id"], l["name"], normalise_condition(l.get("access"), numerics),
                                 bool(l.get("inside", False)))
                        for l in data.get("locations", ())),
        interlocks=tuple(
            Interlock(i["id"], normalise_condition(i["when"], numerics),
                      tuple(i["blocks"]["parts"]) if "parts" in i["blocks"] else None,
                      tuple(i["blocks"]["all_except"]) if "all_except" in i["blocks"] else None,
                      i.get("message", f"blocked by {i['id']}"))
            for i in logic.get("interlocks", ())
        ),
        rules=tuple(Rule(r["id"], normalise_condition(r["when"], numerics),
                         Effects.from_dict({"set": r["set"], "clear": r.get("clear", [])}, numerics))
                    for r in logic.get("rules", ())),
        program=_program(program, numerics, frozenset(p["id"] for p in data["parts"]),
                         int(data.get("schema_version", 1)), focuses) if program else None,
        timers=tuple(_timer(t, numerics, frozenset(p["id"] for p in data["parts"]), focuses)
                     for t in logic.get("timers", ())),
        chords=tuple(_chord(c, numerics, focuses) for c in logic.get("chords", ())),
        events=tuple(Event(e["id"], e["name"], normalise_condition(e.get("when"), numerics),
                           Effects.from_dict(e["effects"], numerics, focuses))
                     for e in logic.get("events", ())),
        instance=dict(data.get("instance") or {}),
        appearance=dict(data.get("appearance") or {}),
        raw=data,
        source=source,
        schema_version=int(data.get("schema_version", 1)),
    )
