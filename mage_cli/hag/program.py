"""Programs and timers of schema_version 2 HAGs: computed durations, stages, delayed start, keep-warm
and timers, as typed values with pure time arithmetic.

A duration expression says how long something lasts, read from the appliance's settings:

- `{value: 3h}` a constant, `{part: timer}` a knob's node value, `{variable: cook_time}` a duration
  (or v1 digits) variable;
- `{sum: [expr, ...]}` the terms added up (Hr/Min fields, a sum of phases);
- `{table: {by: menu, values: {basic: 3h, quick: 1h30min}}}` one value per setting of an enum
  variable or a part; `by: [menu, size]` with nested `values` is a table by two keys; `default:`
  covers the settings the table does not list;
- `{per: {variable: weight, each: 100 g, takes: 2min}}` proportional to a number (defrost by weight:
  `weight / each * takes`, rounded to whole seconds);
- `{infinite: true}` never ends by itself (a fan that stays on until stopped).

Everything here is a pure function of the declarations and of a `read(component) -> value` callable;
the simulator, the validator's probes and the display share it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Callable, Iterator, Mapping, Union

from mage_cli.hag.numeric import Numeric
from mage_cli.plan.values import parse_duration

EXPR_KINDS = ("value", "part", "variable", "sum", "table", "per", "infinite")
PAUSED = "paused"  # the status value that freezes the program's clock (and keeps it for the resume)
DELAYED = "delayed"  # default status while a delayed start counts down
KEEP_WARM = "keep_warm"  # default status while the appliance keeps warm after the program
RESTART_ANY = "any"  # a timer restarts on every applied part action
RESTART_NONE = "none"  # a timer counts from when its condition became true, whatever is pressed

Reader = Callable[[str], Any]
SecondsOf = Callable[[str, Any, "str | None"], int]  # (component, value, format) -> seconds


@dataclass(frozen=True)
class Const:
    """A fixed duration."""

    seconds: int


@dataclass(frozen=True)
class Infinite:
    """A run that never ends by itself."""


@dataclass(frozen=True)
class Read:
    """The duration a part's node value or a variable holds."""

    comp: str
    kind: str  # part | variable
    format: str | None = None  # v1 digits variables: mmss | minutes | seconds


@dataclass(frozen=True)
class Sum:
    """Terms added up."""

    terms: tuple["Expr", ...]


@dataclass(frozen=True)
class Table:
    """One duration per setting of `by` (one key or two: menu x loaf size)."""

    by: tuple[str, ...]
    values: Mapping[tuple[str, ...], "Expr"]
    default: "Expr | None" = None


@dataclass(frozen=True)
class Per:
    """`takes` for every `each` of a number variable (by weight), proportionally."""

    variable: str
    each: float
    takes: int


Expr = Union[Const, Infinite, Read, Sum, Table, Per]


def parse_expr(raw: Any, numerics: Mapping[str, Numeric], parts: frozenset[str] = frozenset()) -> Expr:
    """A duration expression of a validated HAG (`3h` stands for `{value: 3h}`); `parts` names the parts
    (a table key may be a part or a variable)."""
    if isinstance(raw, str):
        return Const(parse_duration(raw))
    if "value" in raw:
        return Const(parse_duration(raw["value"]))
    if "infinite" in raw:
        return Infinite()
    if "part" in raw:
        return Read(raw["part"], "part")
    if "variable" in raw:
        return Read(raw["variable"], "variable", raw.get("format"))
    if "sum" in raw:
        return Sum(tuple(parse_expr(term, numerics, parts) for term in raw["sum"]))
    if "table" in raw:
        spec = raw["table"]
        by = (spec["by"],) if isinstance(spec["by"], str) else tuple(spec["by"])
        values = {key: parse_expr(leaf, numerics, parts) for key, leaf in table_leaves(spec["values"], len(by))}
        default = parse_expr(spec["default"], numerics, parts) if "default" in spec else None
        return Table(by, values, default)
    spec = raw["per"]
    numeric = numerics[spec["variable"]]
    return Per(spec["variable"], float(numeric.parse(spec["each"], amount=True)), parse_duration(spec["takes"]))


def table_leaves(values: Mapping[str, Any], depth: int) -> Iterator[tuple[tuple[str, ...], Any]]:
    """(key tuple, leaf) of a table's nested `values`, `depth` keys deep, in the order written."""
    for key, inner in values.items():
        if depth == 1:
            yield (str(key),), inner
        elif isinstance(inner, Mapping):
            for rest, leaf in table_leaves(inner, depth - 1):
                yield (str(key),) + rest, leaf


def seconds(expr: Expr, read: Reader, seconds_of: SecondsOf) -> int | None:
    """How long `expr` lasts in the state `read` reads; None for an infinite run."""
    if expr.__class__ is Const:
        return expr.seconds
    if expr.__class__ is Read:
        return seconds_of(expr.comp, read(expr.comp), expr.format)
    if expr.__class__ is Sum:
        total = 0
        for term in expr.terms:
            part = seconds(term, read, seconds_of)
            if part is None:
                return None
            total += part
        return total
    if expr.__class__ is Table:
        leaf = expr.values.get(tuple(str(read(comp)) for comp in expr.by), expr.default)
        return 0 if leaf is None else seconds(leaf, read, seconds_of)
    if expr.__class__ is Per:
        value = read(expr.variable)
        return 0 if isinstance(value, str) else int(round(float(value) / expr.each * expr.takes))
    return None  # Infinite


def components(expr: Expr | None) -> set[str]:
    """The components a duration expression reads."""
    if expr is None or expr.__class__ in (Const, Infinite):
        return set()
    if expr.__class__ is Read:
        return {expr.comp}
    if expr.__class__ is Per:
        return {expr.variable}
    if expr.__class__ is Sum:
        return set().union(*(components(t) for t in expr.terms))
    out = set(expr.by) | components(expr.default)
    for leaf in expr.values.values():
        out |= components(leaf)
    return out


def is_infinite(expr: Expr | None) -> bool:
    """Whether the expression can never end (an infinite run somewhere in it)."""
    if expr is None:
        return False
    if expr.__class__ is Infinite:
        return True
    if expr.__class__ is Sum:
        return any(is_infinite(t) for t in expr.terms)
    if expr.__class__ is Table:
        return any(is_infinite(v) for v in expr.values.values()) or is_infinite(expr.default)
    return False


@dataclass(frozen=True)
class Stage:
    """One stage of a multi-stage program (preheat, bake), run in the order written."""

    id: str
    duration: Expr


@dataclass(frozen=True)
class Delay:
    """A delayed start: when the program starts and the delay is above zero, the status shows `status`
    while the delay counts down, then the program runs. `until: end` reads the delay as the time until
    the program ends (bread ready at 7:00), so the countdown is the delay less the program's length."""

    duration: Expr
    status: str = DELAYED
    until: str = "start"  # start | end


@dataclass(frozen=True)
class KeepWarm:
    """Keeping warm after the program finished: the status shows `status` for `duration` (infinite: until
    stopped), then `on_end` applies (default: the status goes back to idle)."""

    duration: Expr
    status: str = KEEP_WARM
    on_end: Any = None  # Effects (model.Effects; typed loosely to keep this module free of the model)


@dataclass(frozen=True)
class Timer:
    """A timer: while `when` holds it counts; after `after` seconds its `effects` apply, once.

    It (re)starts from zero when `when` becomes true, and, with `restart: any` (the default), on every
    applied part action (a key press, a turn, opening the door); `restart: none` never restarts it while
    `when` holds (an off-timer); `restart: {parts: [...]}` restarts on actions on those parts only."""

    id: str
    when: Mapping[str, Any]
    after: Expr
    effects: Any  # model.Effects
    restart: str = RESTART_ANY  # any | none | parts
    restart_parts: frozenset[str] = field(default_factory=frozenset)

    def restarts_on(self, part_id: str | None) -> bool:
        """Whether an applied action on `part_id` (None: an object action) restarts this timer."""
        if part_id is None or self.restart == RESTART_NONE:
            return False
        return self.restart == RESTART_ANY or part_id in self.restart_parts


def parse_timer(raw: Mapping[str, Any], numerics: Mapping[str, Numeric], parts: frozenset[str],
                when: Mapping[str, Any], effects: Any) -> Timer:
    """A timer of a validated HAG (`when` and `effects` already read by the model)."""
    restart = raw.get("restart", RESTART_ANY)
    if isinstance(restart, Mapping):
        return Timer(raw["id"], when, parse_expr(raw["after"], numerics, parts), effects, "parts",
                     frozenset(restart.get("parts", ())))
    return Timer(raw["id"], when, parse_expr(raw["after"], numerics, parts), effects, str(restart))
