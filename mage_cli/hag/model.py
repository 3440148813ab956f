"""The in-memory HAG: typed, read-only views over a validated HAG document."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

from mage_cli.plan.values import parse_duration

PAGE_TYPES = ("cover", "safety", "product_overview", "installation", "operating_instructions",
              "programs_settings", "cleaning_maintenance", "troubleshooting", "specifications")
STATEFUL_TYPES = ("binary", "discrete", "continuous")
DISPLAY = "display"  # the state-graph type (and part kind) of a display: it shows state, nothing operates it
UNIT_SECONDS = {"s": 1, "sec": 1, "min": 60, "h": 3600}

Condition = Mapping[str, Any]


@dataclass(frozen=True)
class Effects:
    """What an edge, a rule or the end of a program changes."""

    set: Mapping[str, Any] = field(default_factory=dict)
    append: Mapping[str, str] = field(default_factory=dict)
    clear: tuple[str, ...] = ()

    @classmethod
    def from_dict(cls, data: Mapping[str, Any] | None) -> "Effects":
        """Build from the `effects` mapping of a HAG."""
        data = data or {}
        return cls(dict(data.get("set", {})), dict(data.get("append", {})), tuple(data.get("clear", ())))

    def touched(self) -> set[str]:
        """Components these effects may change."""
        return set(self.set) | set(self.append) | set(self.clear)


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
    type: str  # enum | digits
    values: tuple[str, ...]
    initial: str
    max_length: int = 4
    display: Mapping[str, str] = field(default_factory=dict)  # value -> what a display shows for it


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
class Program:
    """What `wait` does: the running program finishes after its duration."""

    status: str
    duration: Mapping[str, Any]
    on_finish: Effects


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
    instance: Mapping[str, Any] = field(default_factory=dict)  # library instances: seed, index, style, specs
    appearance: Mapping[str, Any] = field(default_factory=dict)  # body shape, size, colour, panel (renderers)
    raw: Mapping[str, Any] = field(repr=False, compare=False, default_factory=dict)
    source: str = "<memory>"

    @property
    def display_name(self) -> str:
        """What the appliance is called in prose ('rice cooker'): the instance's display name, else the category."""
        return str(self.instance.get("display_name") or self.category.replace("_", " "))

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


def _edge(data: Mapping[str, Any]) -> Edge:
    return Edge(
        action=data["action"],
        source=data.get("from"),
        target=data.get("to"),
        direction=data.get("direction"),
        angle=float(data["angle"]) if "angle" in data else None,
        duration=parse_duration(data["duration"]) if "duration" in data else None,
        when=dict(data.get("when", {})),
        requires=dict(data.get("requires", {})),
        message=data.get("message"),
        effects=Effects.from_dict(data.get("effects")),
        irreversible=bool(data.get("irreversible", False)),
    )


def _part(data: Mapping[str, Any]) -> Part:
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
        edges=tuple(_edge(e) for e in graph.get("edges", ())),
        unit=graph.get("unit"),
        quantity=graph.get("quantity"),
        max_presses=int(graph.get("max_presses", 1)),
        pages=tuple(data.get("pages", ())),
        layout=dict(data.get("layout", {})),
        shows=tuple(data.get("shows", ())),
        lit=dict(data.get("lit", {})),
        boxes=dict(data.get("boxes") or {}),
    )


def hag_from_dict(data: Mapping[str, Any], source: str = "<memory>") -> Hag:
    """Build the typed view of a HAG document that already passed validation."""
    logic = data.get("logic", {})
    program = logic.get("program")
    return Hag(
        id=data["id"],
        category=data["category"],
        split=data["split"],
        document=dict(data["document"]),
        pages=tuple(data["pages"]),
        parts=tuple(_part(p) for p in data["parts"]),
        variables=tuple(
            Variable(v["id"], v["name"], v["type"], tuple(v.get("values", ())),
                     v.get("initial", v.get("values", [""])[0] if v["type"] == "enum" else ""),
                     int(v.get("max_length", 4)), dict(v.get("display", {})))
            for v in data.get("variables", ())
        ),
        objects=tuple(ObjectSpec(o["id"], o["name"], tuple(o.get("aliases", ())), o["initial"], tuple(o["locations"]))
                      for o in data.get("objects", ())),
        locations=tuple(Location(l["id"], l["name"], dict(l.get("access", {})), bool(l.get("inside", False)))
                        for l in data.get("locations", ())),
        interlocks=tuple(
            Interlock(i["id"], dict(i["when"]),
                      tuple(i["blocks"]["parts"]) if "parts" in i["blocks"] else None,
                      tuple(i["blocks"]["all_except"]) if "all_except" in i["blocks"] else None,
                      i.get("message", f"blocked by {i['id']}"))
            for i in logic.get("interlocks", ())
        ),
        rules=tuple(Rule(r["id"], dict(r["when"]), Effects(dict(r["set"]), {}, tuple(r.get("clear", ()))))
                    for r in logic.get("rules", ())),
        program=Program(program["status"], dict(program["duration"]), Effects.from_dict(program.get("on_finish")))
        if program else None,
        instance=dict(data.get("instance") or {}),
        appearance=dict(data.get("appearance") or {}),
        raw=data,
        source=source,
    )
