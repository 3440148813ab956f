"""Numeric HAG variables (schema_version 2): numbers, durations and clock times with a range, a step,
wrap or clamp at the ends, and keypad entry.

Values are held as Python numbers: durations and clock times as whole seconds (a clock time counts from
midnight), numbers as ints where they are whole, else floats rounded to the declaration's decimals.
Arithmetic runs on integer ticks (value x 10**decimals) so that ``0.1 + 0.2`` steps never drift.

Everything here is a pure function of the declaration; the validator, the simulator, the display and
the planner share it so they read a value, a step and a typed digit the same way.
"""

from __future__ import annotations

import re
from functools import lru_cache
from dataclasses import dataclass, field
from decimal import Decimal, InvalidOperation
from typing import Any, Iterator, Mapping

from mage_cli.errors import PlanSyntaxError
from mage_cli.plan.values import parse_duration

NUMERIC_TYPES = ("number", "duration", "time")
AT_END = ("clamp", "wrap")
ENTRY_FORMATS = ("number", "mmss", "hhmm", "minutes", "seconds")
DISPLAY_FORMATS = ("number", "mmss", "hmm", "clock", "minutes", "seconds")
COMPARISONS = ("ge", "gt", "le", "lt")
DEFAULT_STEP: dict[str, Any] = {"number": 1, "duration": "1s", "time": "1min"}
ENTRY_TYPES = {"number": ("number",), "mmss": ("duration",), "minutes": ("duration",), "seconds": ("duration",),
               "hhmm": ("time", "duration")}
FORMAT_TYPES = {"number": ("number",), "mmss": ("duration",), "hmm": ("duration",), "minutes": ("duration",),
                "seconds": ("duration",), "clock": ("time",)}
_CLOCK = re.compile(r"^\s*(\d{1,2}):(\d{2})(?::(\d{2}))?\s*$")
_NUMBER_WITH_UNIT = re.compile(r"^\s*([+-]?\d+(?:\.\d+)?)\s*(.*?)\s*$")


class NumericValueError(ValueError):
    """A literal that does not read as a value of a numeric variable; the message says how to write it."""


def _decimals(value: float | int) -> int:
    text = format(Decimal(str(value)).normalize(), "f")
    return len(text.split(".")[1]) if "." in text else 0


def canonical(value: float | int, decimals: int) -> int | float:
    """`value` as an int when whole, else a float rounded to `decimals` (one spelling per value)."""
    rounded = round(float(value), decimals)
    return int(rounded) if float(rounded).is_integer() else rounded


def parse_signed_duration(text: str) -> int:
    """'30s', '-30s', '1min30s' as signed whole seconds."""
    stripped = text.strip()
    sign = -1 if stripped.startswith("-") else 1
    return sign * parse_duration(stripped.lstrip("+-"))


def parse_clock(text: str) -> int:
    """'8:00', '08:00', '23:59:30' as seconds after midnight."""
    match = _CLOCK.match(text)
    if not match:
        raise NumericValueError(f"bad clock time {text!r}; write it as \"8:00\" (quoted)")
    hours, minutes, seconds = int(match.group(1)), int(match.group(2)), int(match.group(3) or 0)
    if minutes >= 60 or seconds >= 60:
        raise NumericValueError(f"bad clock time {text!r}: minutes and seconds go up to 59")
    return hours * 3600 + minutes * 60 + seconds


def format_clock(seconds: int) -> str:
    """Seconds after midnight as 'H:MM' (or 'H:MM:SS' when not on a minute)."""
    hours, rest = divmod(int(seconds), 3600)
    minutes, secs = divmod(rest, 60)
    return f"{hours}:{minutes:02d}" + (f":{secs:02d}" if secs else "")


@dataclass(frozen=True)
class Numeric:
    """The declaration of one numeric variable, with its arithmetic."""

    type: str  # number | duration | time
    min: int | float
    max: int | float
    step: int | float
    unit: str | None = None
    at_end: str = "clamp"
    entry: str | None = None  # keypad reading of typed digits; None: no keypad
    max_digits: int = 4
    format: str | None = None  # display format

    def __post_init__(self) -> None:
        # Arithmetic runs millions of times in search: fix the integer scale and the ticks of the range once.
        decimals = 0 if self.type != "number" else max(_decimals(self.min), _decimals(self.max), _decimals(self.step))
        object.__setattr__(self, "decimals", decimals)
        object.__setattr__(self, "_scale", 10 ** decimals)
        scale = 10 ** decimals
        object.__setattr__(self, "_lo", int(round(float(self.min) * scale)))
        object.__setattr__(self, "_hi", int(round(float(self.max) * scale)))
        object.__setattr__(self, "_st", int(round(float(self.step) * scale)))

    decimals: int = field(init=False, repr=False, compare=False, default=0)
    """Decimals of the finest of min, max and step (0 for durations and times)."""

    def parse(self, raw: Any, *, amount: bool = False) -> int | float:
        """A literal from a HAG or a goal as a value (`amount`: a signed difference, for `add`).

        Durations and clock times are strings ('1min30s', "8:00"); a bare number is refused, since
        YAML reads an unquoted 8:00 as the number 480. Numbers may carry the variable's unit ('180 °C').
        """
        if isinstance(raw, bool):
            raise NumericValueError(f"{raw!r} is not a {self.type}")
        if self.type in ("duration", "time"):
            if not isinstance(raw, str):
                hint = "\"8:00\" in quotes" if self.type == "time" and not amount else "a duration such as 30s or 1min30s"
                raise NumericValueError(f"{raw!r} has no unit; write {hint} (YAML reads an unquoted 1:30 as a number)")
            if re.fullmatch(r"\s*[+-]?\d+(\.\d+)?\s*", raw) and not (self.type == "time" and not amount):
                raise NumericValueError(f"{raw!r} has no unit; write a duration such as {raw.strip()}s or {raw.strip()}min")
            try:
                if self.type == "time" and not amount:
                    return parse_clock(raw)
                return parse_signed_duration(raw) if amount else parse_duration(raw)
            except PlanSyntaxError as err:
                raise NumericValueError(f"{raw!r} is not a duration: {err.message}") from None
        if isinstance(raw, (int, float)):
            return canonical(raw, self.decimals)
        match = _NUMBER_WITH_UNIT.match(str(raw))
        if not match:
            raise NumericValueError(f"{raw!r} is not a number")
        unit = match.group(2)
        if unit and unit != (self.unit or ""):
            raise NumericValueError(f"{raw!r} is in {unit!r}, but the variable counts in {self.unit or 'plain numbers'!r}")
        try:
            return canonical(Decimal(match.group(1)), self.decimals)
        except InvalidOperation:
            raise NumericValueError(f"{raw!r} is not a number") from None

    def text(self, value: int | float) -> str:
        """A value as a HAG or a goal writes it: '1min30s', '8:00', '180'."""
        if self.type == "duration":
            from mage_cli.plan.values import format_duration

            return format_duration(int(value))
        if self.type == "time":
            return format_clock(int(value))
        return str(canonical(value, self.decimals))

    def amount_text(self, amount: int | float) -> str:
        """A difference (a step, an `add`) as written: '10s', '1min', '0.5'."""
        if self.type == "number":
            return str(canonical(amount, self.decimals))
        from mage_cli.plan.values import format_duration

        return ("-" if amount < 0 else "") + format_duration(abs(int(amount)))

    # ----- the range
    @property
    def lowest(self) -> int | float:
        """The lowest value the variable can hold: 0 (the empty field) for a keypad field whose min is above 0."""
        return min(self.min, 0) if self.entry else self.min

    def holds_value(self, value: Any) -> bool:
        """Whether `value` is a value this variable can hold (in range; on the step grid unless typed)."""
        if isinstance(value, str) and self.entry is not None:  # a partial keypad entry
            return value.isdigit() and not value.startswith("0") and len(value) <= self.max_digits \
                and self._completable(value)
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            return False
        if not self.lowest <= value <= self.max:
            return False
        return self.entry is not None or self.on_grid(value)

    def _ticks(self, value: float | int) -> int:
        if not self.decimals:
            return int(value)
        return int(round(float(value) * self._scale))  # type: ignore[attr-defined]

    def _value(self, ticks: int) -> int | float:
        return canonical(ticks / self._scale, self.decimals) if self.decimals else int(ticks)  # type: ignore[attr-defined]

    def on_grid(self, value: float | int) -> bool:
        """Whether `value` is min plus a whole number of steps."""
        return (self._ticks(value) - self._lo) % self._st == 0  # type: ignore[attr-defined]

    def grid(self) -> Iterator[int | float]:
        """Every value from min to max by step."""
        lo, hi, step = self._lo, self._hi, self._st  # type: ignore[attr-defined]
        for ticks in range(lo, hi + 1, step):
            yield self._value(ticks)

    # ----- arithmetic
    def add(self, value: int | float, amount: int | float) -> int | float:
        """`value + amount`, wrapped or clamped at the ends of the range.

        Wrapping treats min..max as a ring of (max - min) / step + 1 values: one step above max is min,
        one step below min is max. A value below min (a partial keypad entry) that is raised stops at min.
        """
        lo, hi, step = self._lo, self._hi, self._st  # type: ignore[attr-defined]
        value = self.lenient(value)
        delta = self._ticks(amount)
        new = self._ticks(value) + delta
        if lo <= new <= hi:
            return self._value(new)
        span = hi - lo + step
        if self.at_end == "wrap" and new > hi and delta > 0 and self._ticks(value) >= lo:
            return self._value(lo + (new - hi - step) % span)
        if self.at_end == "wrap" and new < lo and delta < 0:
            return self._value(hi - (lo - new - step) % span)
        return self._value(min(max(new, lo), hi))

    def shift(self, value: int | float, steps: int) -> int | float:
        """`steps` steps up (or down, when negative)."""
        return self.add(value, self._value(self._ticks(self.step) * steps) if self.decimals else self.step * steps)

    def move(self, value: Any, kind: str, arg: Any) -> Any:
        """One arithmetic move as the planners and the prover abstract effects: `shift` (steps), `add` (an
        amount), `digit` (a typed digit; raises NumericValueError when refused) or `const` (the value `arg`)."""
        if kind == "shift":
            return self.shift(value, arg)
        if kind == "add":
            return self.add(value, arg)
        if kind == "digit":
            return self.type_digits(value, arg)
        return arg

    # ----- keypad entry
    def digits_of(self, value: int | float | str) -> str:
        """The digits a keypad shows for `value` ('' for the empty field): a partial entry is its own digits."""
        if isinstance(value, str):
            return value
        whole = int(value)
        if self.entry == "mmss":
            number = (whole // 60) * 100 + whole % 60
        elif self.entry == "hhmm":
            number = (whole // 3600) * 100 + (whole % 3600) // 60
        elif self.entry == "minutes":
            number = whole // 60
        else:
            number = whole
        return str(number) if number else ""

    def from_digits(self, digits: str) -> int | float:
        """The value of typed digits: '130' is 1:30 (mmss), '800' and '0800' are 8:00 (hhmm); raise
        NumericValueError when a field or the range is exceeded."""
        number = int(digits) if digits else 0
        if self.entry in ("mmss", "hhmm"):
            high, low = divmod(number, 100)
            if low >= 60:
                field = "seconds" if self.entry == "mmss" else "minutes"
                raise NumericValueError(f"{digits} has {low} {field}; the last two digits go up to 59")
            value: int | float = high * 60 + low if self.entry == "mmss" else high * 3600 + low * 60
        elif self.entry == "minutes":
            value = number * 60
        else:
            value = number
        if value > self.max:
            raise NumericValueError(f"{digits} is above the maximum {self.text(self.max)}")
        return value

    def lenient(self, value: int | float | str) -> int | float:
        """A partial entry read positionally ('80' in hhmm is 80 minutes), for arithmetic on it."""
        if not isinstance(value, str):
            return value
        high, low = divmod(int(value), 100)
        if self.entry == "mmss":
            return high * 60 + low
        if self.entry == "hhmm":
            return high * 3600 + low * 60
        return self.from_digits(value)

    def _completable(self, digits: str) -> bool:
        """Whether some further digits (within max_digits) turn `digits` into a value."""
        return _completable(self, digits)

    def type_digits(self, value: int | float | str, digits: str) -> int | float | str:
        """The field after typing `digits` onto `value`: a value, or the typed digits (a str) while they
        do not read as one yet ('80' on the way to 8:00). NumericValueError when the keypad refuses a digit:
        more than max_digits, or no further digits could make a value in range."""
        typed = (self.digits_of(value) + digits).lstrip("0")  # a leading 0 shifts out: 0800 is 800
        if len(typed) > self.max_digits:
            raise NumericValueError(f"the field takes at most {self.max_digits} digits")
        try:
            return self.from_digits(typed)
        except NumericValueError as err:
            if not self._completable(typed):
                raise NumericValueError(f"{typed} cannot become a value: {err}") from None
            return typed

    # ----- display
    def display_text(self, value: int | float | str) -> str:
        """What a display shows: '1:30' (mmss), '8:00' (clock), '1:05' (hmm, hours:minutes), '180'.
        A partial keypad entry shows its digits in the field's layout ('0:80')."""
        fmt = self.format or {"duration": "mmss", "time": "clock"}.get(self.type, "number")
        if isinstance(value, str):
            high, low = divmod(int(value), 100)
            return f"{high}:{low:02d}" if self.entry in ("mmss", "hhmm") else value
        whole = int(value)
        if fmt == "mmss":
            return f"{whole // 60}:{whole % 60:02d}"
        if fmt == "hmm":
            return f"{whole // 3600}:{whole % 3600 // 60:02d}"
        if fmt == "clock":
            return f"{whole // 3600}:{whole % 3600 // 60:02d}"
        if fmt == "minutes":
            return str(whole // 60)
        if fmt == "seconds":
            return str(whole)
        return str(canonical(value, self.decimals))


def numeric_from_dict(data: Mapping[str, Any]) -> Numeric:
    """The Numeric of a variable declaration that passed validation."""
    kind = data["type"]
    probe = Numeric(kind, 0, 0, 1, data.get("unit"))
    step_raw = data.get("step", DEFAULT_STEP[kind])
    if kind == "time":
        low, high = parse_clock(str(data["min"])), parse_clock(str(data["max"]))
        step = probe.parse(step_raw, amount=True)
    elif kind == "duration":
        low, high = probe.parse(data["min"]), probe.parse(data["max"])
        step = probe.parse(step_raw, amount=True)
    else:  # plain YAML numbers; parsing them through `probe` would round them to its 0 decimals
        low, high, step = data["min"], data["max"], step_raw
    decimals = max(_decimals(v) for v in (low, high, step)) if kind == "number" else 0
    return Numeric(kind, canonical(low, decimals), canonical(high, decimals), canonical(step, decimals),
                   data.get("unit"), data.get("at_end", "clamp"), data.get("entry"),
                   int(data.get("max_digits", 4)), data.get("format"))


@lru_cache(maxsize=4096)
def _completable(spec: Numeric, digits: str) -> bool:
    room = spec.max_digits - len(digits)
    for extra in range(0, room + 1):
        for tail in range(10 ** extra):
            try:
                spec.from_digits(digits + (str(tail).zfill(extra) if extra else ""))
                return True
            except NumericValueError:
                continue
    return False


def compare(actual: Any, op: str, bound: Any) -> bool:
    """`actual OP bound` for a comparison of a numeric condition: eq, in (a tuple), ge, gt, le, lt.
    Only numbers compare: a partial keypad entry (digits that are no value yet) meets none."""
    if isinstance(actual, bool) or not isinstance(actual, (int, float)):
        return False
    if op == "eq":
        return actual == bound
    if op == "in":
        return actual in bound
    if op == "ge":
        return actual >= bound
    if op == "gt":
        return actual > bound
    if op == "le":
        return actual <= bound
    return actual < bound
