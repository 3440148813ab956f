"""HAG semantics in words: names, state labels, conditions, effects and how to bring a condition about.

Everything here is deterministic and free of randomness; `text.py` picks among phrasings.
"""

from __future__ import annotations

from typing import Any, Iterable, Sequence

from mage_cli.hag.numeric import Numeric, numeric_from_dict
from mage_cli.library.manual.catalog import category_text
from mage_cli.plan.values import format_degrees, parse_duration

VERB = {"open": "open", "close": "close", "lift": "lift", "lower": "lower", "push": "push", "pull": "pull",
        "toggle": "flip", "press": "press", "hold": "press and hold", "rotate": "turn", "set": "set"}
GERUND = {"open": "opening", "close": "closing", "lift": "lifting", "lower": "lowering", "push": "pushing",
          "pull": "pulling", "toggle": "flipping", "press": "pressing", "hold": "holding down",
          "rotate": "turning", "set": "setting"}
PARTICIPLE = {"open": "opened", "close": "closed", "lift": "lifted", "lower": "lowered", "push": "pushed",
              "pull": "pulled", "toggle": "flipped", "press": "pressed", "hold": "held down", "rotate": "turned",
              "set": "set"}
KIND_NOUN = {"door": "hinged door", "lid": "lid", "button": "push button", "knob": "rotary knob",
             "dial": "rotary dial", "switch": "switch", "lever": "lever", "slider": "slide control",
             "drawer": "drawer", "handle": "handle", "key": "key", "display": "display", "other": "component"}
UNIT_WORDS = {"min": ("minute", "minutes"), "s": ("second", "seconds"), "sec": ("second", "seconds"),
              "h": ("hour", "hours"), "W": ("watt", "watts"), "rpm": ("rpm", "rpm"), "L": ("litre", "litres"),
              "ml": ("ml", "ml"), "g": ("gram", "grams"), "kg": ("kg", "kg"), "cups": ("cup", "cups"),
              "cup": ("cup", "cups")}
IN_WORDS = ("basket", "drum", "bowl", "jar", "tank", "cavity", "compartment", "drawer", "pot", "pan", "chamber",
            "slot", "tray", "reservoir", "container", "cup", "carafe", "jug", "tub", "freezer", "fridge", "rack")


def cap(text: str) -> str:
    """Capitalise the first letter only."""
    return text[:1].upper() + text[1:] if text else text


def join_words(words: Sequence[str], conj: str = "and") -> str:
    """'a', 'a and b', 'a, b and c'."""
    words = list(words)
    if not words:
        return ""
    if len(words) == 1:
        return words[0]
    return ", ".join(words[:-1]) + f" {conj} " + words[-1]


def num(value: Any) -> str:
    """A number without a trailing '.0'."""
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    if isinstance(value, (int, float)):
        return f"{value:g}"
    return str(value)


def value_words(value: Any) -> str:
    """A variable value as words: 'long_coffee' -> 'long coffee', 2.0 -> '2'."""
    if isinstance(value, str):
        return value.replace("_", " ")
    return num(value)


def duration_words(text: str) -> str:
    """'3s' -> '3 seconds', '1min30s' -> '1 minute 30 seconds'."""
    try:
        seconds = parse_duration(str(text))
    except Exception:  # noqa: BLE001 - fall back to the raw text for an unparsable duration
        return str(text)
    minutes, secs = divmod(seconds, 60)
    out = []
    if minutes:
        out.append(f"{minutes} minute" + ("s" if minutes != 1 else ""))
    if secs or not minutes:
        out.append(f"{secs} second" + ("s" if secs != 1 else ""))
    return " ".join(out)


def seconds_words(seconds: int) -> str:
    """A length of time in words: 0 -> '0 seconds', 5400 -> '1 hour 30 minutes', 90 -> '1 minute 30 seconds'."""
    hours, rest = divmod(int(seconds), 3600)
    minutes, secs = divmod(rest, 60)
    out = [f"{n} {unit}" + ("s" if n != 1 else "") for n, unit in ((hours, "hour"), (minutes, "minute"), (secs, "second"))
           if n]
    return " ".join(out) or "0 seconds"


NUMERIC_WORDS = {"ge": ("at least", "less than"), "gt": ("more than", "at most"), "le": ("at most", "more than"),
                 "lt": ("less than", "at least"), "eq": ("exactly", "not")}


def _counts(named: Any) -> dict[str, int]:
    """`inc: var` or `inc: {var: N}` as {var: N}."""
    if named is None:
        return {}
    return {str(named): 1} if isinstance(named, str) else {str(k): int(v) for k, v in dict(named).items()}


def _names(named: Any) -> set[str]:
    return set(_counts(named)) if not isinstance(named, dict) or all(isinstance(v, int) for v in named.values()) \
        else {str(k) for k in named}


def degrees(value: float) -> str:
    """'30°'."""
    return f"{format_degrees(float(value))}°"


def _matches(value: Any, spec: Any) -> bool:
    def eq(a: Any, b: Any) -> bool:
        """Equality that also matches '5' and 5."""
        return a == b or str(a) == str(b)

    if isinstance(spec, dict) and "not" in spec:
        return not _matches(value, spec["not"])
    if isinstance(spec, list):
        return any(eq(value, s) for s in spec)
    return eq(value, spec)


class Lexicon:
    """Names and phrases for one HAG's components, conditions and effects."""

    def __init__(self, hag: dict[str, Any]) -> None:
        self.hag = hag
        self.parts: dict[str, dict[str, Any]] = {p["id"]: p for p in hag.get("parts", [])}
        self.variables: dict[str, dict[str, Any]] = {v["id"]: v for v in hag.get("variables", []) or []}
        self.objects: dict[str, dict[str, Any]] = {o["id"]: o for o in hag.get("objects", []) or []}
        self.locations: dict[str, dict[str, Any]] = {loc["id"]: loc for loc in hag.get("locations", []) or []}
        self.logic: dict[str, Any] = hag.get("logic", {}) or {}
        program = self.logic.get("program") or {}
        self.status_var: str | None = program.get("status") or ("status" if "status" in self.variables else None)
        self.cat = category_text(hag.get("category", ""))
        self.activity = self.cat.activity
        instance = hag.get("instance", {}) or {}
        self.appliance = instance.get("display_name") or str(hag.get("category", "appliance")).replace("_", " ")
        self.callout = {p["id"]: k + 1 for k, p in enumerate(hag.get("parts", []))}
        self._numerics: dict[str, Numeric] = {}

    # ----- names -----------------------------------------------------------------------------------

    def name(self, cid: str) -> str:
        """The display name of a part, variable, object or location."""
        for table in (self.parts, self.variables, self.objects, self.locations):
            if cid in table:
                return str(table[cid].get("name") or cid.replace("_", " "))
        return cid.replace("_", " ")

    def the(self, cid: str) -> str:
        """'the door'."""
        return f"the {self.name(cid)}"

    def names(self, cids: Iterable[str], conj: str = "and") -> str:
        """'the door, the timer knob and the start button', grouping digit keys as 'the number keys'."""
        cids = list(cids)
        keys = [c for c in cids if self.parts.get(c, {}).get("kind") == "key"]
        out: list[str] = []
        if len(keys) >= 4:
            out.append(f"the {self.key_group(keys)}")
        for cid in cids:
            if cid in keys and len(keys) >= 4:
                continue
            out.append(self.the(cid))
        return join_words(out, conj)

    def key_group(self, keys: Sequence[str]) -> str:
        """A collective name for several keys: 'number keys' when they are digits."""
        labels = [self.name(k) for k in keys]
        if all(any(ch.isdigit() for ch in label) for label in labels):
            return "number keys"
        return "keys"

    def part_kind(self, cid: str) -> str:
        """The part's kind (door, knob, ...), or '' for non-parts."""
        return str(self.parts.get(cid, {}).get("kind", ""))

    def states(self, cid: str) -> dict[str, Any]:
        """The part's state graph (empty for non-parts)."""
        return self.parts.get(cid, {}).get("states", {}) or {}

    def nodes(self, cid: str) -> list[dict[str, Any]]:
        """The part's state nodes in file order."""
        return list(self.states(cid).get("nodes", []) or [])

    def label(self, cid: str, value: Any) -> str:
        """The label of a component value: node label for parts, location name for objects, else the value."""
        if cid in self.parts:
            for node in self.nodes(cid):
                if str(node["id"]) == str(value):
                    return str(node.get("label", node["id"]))
        if cid in self.objects:
            text = str(value)
            if text.startswith("held:"):
                return f"held at the {self.name(text[5:])}"
            return self.name(text)
        return num(value)

    def domain(self, cid: str) -> list[Any] | None:
        """Every value the component can take, in file order (None when open-ended)."""
        if cid in self.parts:
            nodes = self.nodes(cid)
            return [n["id"] for n in nodes] if nodes else None
        if cid in self.variables:
            var = self.variables[cid]
            if var.get("type") == "enum":
                return list(var.get("values", []))
            return None
        if cid in self.objects:
            locs = list(self.objects[cid].get("locations", []))
            return locs + [f"held:{loc}" for loc in locs]
        return None

    def allowed(self, cid: str, spec: Any) -> tuple[list[Any], list[Any]] | None:
        """(values meeting spec, values not meeting it) over the component's domain, or None."""
        dom = self.domain(cid)
        if dom is None:
            return None
        yes = [v for v in dom if _matches(v, spec)]
        no = [v for v in dom if not _matches(v, spec)]
        return yes, no

    def yes(self, cid: str, spec: Any) -> list[str]:
        """The values (as text) of the component's domain that meet `spec` ([] when open-ended)."""
        split = self.allowed(cid, spec)
        return [str(v) for v in split[0]] if split is not None else []

    def numeric(self, cid: str) -> Numeric | None:
        """The declaration of a HAG v2 number, duration or time variable (None for anything else)."""
        var = self.variables.get(cid)
        if var is None or var.get("type") not in ("number", "duration", "time"):
            return None
        if cid not in self._numerics:
            self._numerics[cid] = numeric_from_dict(var)
        return self._numerics[cid]

    def numeric_text(self, cid: str, raw: Any) -> str:
        """A value of a numeric variable in words: '350°F', '8 hours 30 minutes', '8:00', '1 minute 30 seconds'.
        `raw` is a literal as the HAG writes it ('30min', 100) or a value in memory (seconds)."""
        numeric = self.numeric(cid)
        assert numeric is not None
        value = numeric.parse(raw) if isinstance(raw, str) or numeric.type == "number" else raw
        if numeric.type == "number":
            unit = numeric.unit or ""
            tight = unit in ("%", "°C", "°F") or not unit
            return f"{num(value)}{unit}" if tight else f"{num(value)} {unit}"
        if numeric.type == "time":
            return numeric.text(value)
        return seconds_words(int(value))

    def step_words(self, cid: str) -> str:
        """The step of a numeric variable in words: '10 minutes', '5°C'."""
        numeric = self.numeric(cid)
        assert numeric is not None
        if numeric.type == "number":
            return self.numeric_text(cid, numeric.step)
        return seconds_words(int(numeric.step))

    def range_sentence(self, cid: str) -> str:
        """'The timer delay can be set from 0 seconds to 13 hours in steps of 10 minutes.' (one sentence)"""
        numeric = self.numeric(cid)
        assert numeric is not None
        text = (f"The {self.name(cid)} can be set from {self.numeric_text(cid, numeric.min)} to "
                f"{self.numeric_text(cid, numeric.max)}")
        if numeric.entry is None:
            text += f" in steps of {self.step_words(cid)}"
            if numeric.at_end == "wrap":
                text += f"; after {self.numeric_text(cid, numeric.max)} it starts again at " \
                        f"{self.numeric_text(cid, numeric.min)}"
        return text + "."

    def _numeric_atom(self, cid: str, spec: Any, negate: bool) -> str:
        numeric = self.numeric(cid)
        assert numeric is not None
        name = self.name(cid)
        if isinstance(spec, dict) and "not" in spec:
            return self._numeric_atom(cid, spec["not"], not negate)
        if isinstance(spec, dict):
            bounds = {op: numeric.parse(v) for op, v in spec.items() if op in NUMERIC_WORDS}
            if numeric.entry is not None and set(bounds) == {"ge"} and bounds["ge"] <= max(numeric.step, numeric.min):
                return f"no {name} has been entered" if negate else f"a {name} has been entered"
            words = join_words([f"{NUMERIC_WORDS[op][1 if negate else 0]} {self.numeric_text(cid, spec[op])}"
                                for op in spec if op in NUMERIC_WORDS], "or" if negate else "and")
            return f"the {name} is {words}"
        values = spec if isinstance(spec, list) else [spec]
        told = join_words([self.numeric_text(cid, v) for v in values], "or")
        return f"the {name} is {'not ' if negate else ''}{told}"

    def numeric_keys(self, cid: str) -> tuple[list[str], list[str]]:
        """(keys that step or add to the variable, keys that type digits into it)."""
        steppers, typers = [], []
        for pid in self.parts:
            for edge in self.edges(pid):
                effects = edge.get("effects") or {}
                if any(_names(effects.get(k)) & {cid} for k in ("inc", "dec", "add")) and pid not in steppers:
                    steppers.append(pid)
                if cid in (effects.get("append") or {}) and pid not in typers:
                    typers.append(pid)
        return steppers, typers

    def is_digits(self, cid: str) -> bool:
        """True for a digit-entry variable."""
        return self.variables.get(cid, {}).get("type") == "digits"

    # ----- conditions ------------------------------------------------------------------------------

    def status_phrase(self, value: Any, negate: bool = False) -> str:
        """'cooking is in progress', 'the appliance is idle', ... for a status value."""
        act = self.activity
        table = {
            "running": (f"{act} is in progress", f"{act} is not in progress"),
            "paused": (f"{act} is paused", f"{act} is not paused"),
            "idle": (f"the {self.appliance} is idle", f"the {self.appliance} is not idle"),
            "finished": (f"{act} has finished", f"{act} has not finished"),
        }
        key = str(value)
        if key in table:
            return table[key][1 if negate else 0]
        name = self.name(self.status_var or "status")
        return f"the {name} is {'not ' if negate else ''}{key}"

    def _status_clause(self, yes: list[Any], no: list[Any]) -> str:
        if not no:
            return ""
        if len(yes) == 1:
            return self.status_phrase(yes[0])
        if len(no) == 1:
            return self.status_phrase(no[0], negate=True)
        if {str(v) for v in no} == {"running", "paused"}:
            return f"{self.activity} is neither in progress nor paused"
        if {str(v) for v in yes} == {"running", "paused"}:
            return f"{self.activity} is in progress or paused"
        return join_words([self.status_phrase(v) for v in yes], "or")

    def atom(self, cid: str, spec: Any, negate: bool = False) -> str:
        """One condition `component -> spec` (or its negation) as a clause."""
        if self.numeric(cid) is not None:
            return self._numeric_atom(cid, spec, negate)
        if negate:
            spec = {"not": spec}
        split = self.allowed(cid, spec)
        if cid == self.status_var and split is not None:
            return self._status_clause(*split)
        if self.is_digits(cid):
            empty = _matches("", spec)
            nonempty_ok = _matches("1", spec)
            name = self.name(cid)
            if empty and not nonempty_ok:
                return f"no {name} has been entered"
            if nonempty_ok and not empty:
                return f"a {name} has been entered"
            return f"the {name} is {num(spec)}"
        if split is None:
            return f"the {self.name(cid)} is {num(spec)}"
        yes, no = split
        if not no:
            return ""
        if cid in self.objects:
            return self._object_clause(cid, yes, no)
        the = self.the(cid)
        if cid in self.parts:
            gtype = self.states(cid).get("type")
            labels_yes = [self.label(cid, v) for v in yes]
            rotary = self.part_kind(cid) in ("knob", "dial", "lever", "slider")
            if gtype == "binary" or (not rotary and len(yes) == 1 and
                                     labels_yes[0].lower() in ("on", "off", "open", "closed")):
                return f"{the} is {join_words(labels_yes, 'or')}"
            prep = "at" if self.part_kind(cid) in ("knob", "dial", "lever", "slider") else "set to"
            if len(yes) == 1:
                return f"{the} is {prep} {labels_yes[0]}"
            if len(no) == 1:
                return f"{the} is not {prep} {self.label(cid, no[0])}"
            return f"{the} is {prep} {join_words(labels_yes, 'or')}"
        if len(yes) == 1:
            return f"{the} is {value_words(yes[0])}"
        if len(no) == 1:
            return f"{the} is not {value_words(no[0])}"
        return f"{the} is {join_words([value_words(v) for v in yes], 'or')}"

    def _object_clause(self, oid: str, yes: list[Any], no: list[Any]) -> str:
        placed_yes = [str(v) for v in yes if not str(v).startswith("held:")]
        placed_no = [str(v) for v in no if not str(v).startswith("held:")]
        held_yes = [str(v) for v in yes if str(v).startswith("held:")]
        name = self.name(oid)
        held_no = [str(v) for v in no if str(v).startswith("held:")]
        if placed_no and (len(placed_no) < len(placed_yes) or (held_yes and not held_no)):  # held counts as 'not in X'
            where = join_words([f"{self.prep(v)} the {self.name(v)}" for v in placed_no], "or")
            return f"the {name} is not {where}"
        if placed_yes:
            where = join_words([f"{self.prep(v)} the {self.name(v)}" for v in placed_yes], "or")
            return f"the {name} is {where}"
        if held_yes:
            return join_words([self._object_at(oid, v) for v in held_yes], "or")
        return ""

    def _object_at(self, oid: str, value: Any) -> str:
        text = str(value)
        if text.startswith("held:"):
            return f"the {self.name(oid)} is being held at the {self.name(text[5:])}"
        return f"the {self.name(oid)} is {self.prep(text)} the {self.name(text)}"

    def prep(self, lid: str) -> str:
        """'in' or 'on' for a location."""
        name = self.name(lid).lower()
        return "in" if any(word in name for word in IN_WORDS) else "on"

    def atoms(self, cond: dict[str, Any] | None, negate: bool = False) -> list[str]:
        """Each conjunct of a condition as a clause (empty clauses dropped)."""
        out = []
        for cid, spec in (cond or {}).items():
            clause = self.atom(cid, spec, negate)
            if clause:
                out.append(clause)
        return out

    def condition(self, cond: dict[str, Any] | None, negate: bool = False) -> str:
        """A whole condition as one clause ('a and b'; negated: 'not a or not b')."""
        return join_words(self.atoms(cond, negate), "or" if negate else "and")

    # ----- effects ---------------------------------------------------------------------------------

    def effect_clauses(self, effects: dict[str, Any] | None, when: dict[str, Any] | None = None) -> list[str]:
        """What an edge's or rule's effects do, one clause each ('cooking starts')."""
        out: list[str] = []
        effects = effects or {}
        for cid, value in (effects.get("set") or {}).items():
            out.append(self.set_clause(cid, value, when))
        for cid, digit in (effects.get("append") or {}).items():
            if str(digit).isdigit() and len(str(digit)) == 1:
                out.append(f"the digit {digit} is added to the {self.name(cid)}")
            else:
                out.append(f"{digit} is added to the {self.name(cid)}")
        for key, verb in (("inc", "goes up"), ("dec", "goes down")):
            for cid, steps in _counts(effects.get(key)).items():
                if self.numeric(cid) is None:
                    continue
                by = "one step" if steps == 1 else f"{steps} steps"
                out.append(f"the {self.name(cid)} {verb} by {by} ({self._step_amount(cid, steps)})")
        for cid, amount in (effects.get("add") or {}).items():
            numeric = self.numeric(cid)
            if numeric is None:
                continue
            value = numeric.parse(amount, amount=True)
            what = self.numeric_text(cid, abs(value)) if numeric.type == "number" else seconds_words(abs(int(value)))
            out.append(f"{what} {'is added to' if value > 0 else 'is taken off'} the {self.name(cid)}")
        for cid in effects.get("clear") or []:
            out.append(f"the {self.name(cid)} is cleared")
        return out

    def _step_amount(self, cid: str, steps: int) -> str:
        numeric = self.numeric(cid)
        assert numeric is not None
        if numeric.type == "number":
            return self.numeric_text(cid, numeric.step * steps)
        return seconds_words(int(numeric.step * steps))

    def set_clause(self, cid: str, value: Any, when: dict[str, Any] | None = None) -> str:
        """The clause for `set: {cid: value}`."""
        act = self.activity
        if self.numeric(cid) is not None:
            return f"the {self.name(cid)} goes back to {self.numeric_text(cid, value)}"
        if cid == self.status_var:
            value = str(value)
            was = (when or {}).get(cid)
            was_paused = was is not None and self.yes(cid, was) == ["paused"]
            if value == "running":
                return f"{act} resumes" if was_paused else f"{act} starts"
            if value == "paused":
                return f"{act} pauses"
            if value == "idle":
                before = self.yes(cid, was) if was is not None else []
                if "running" in before:
                    return f"{act} stops"
                if "paused" in before:
                    return f"{act} is cancelled"
                return f"the {self.appliance} returns to standby"
            if value == "finished":
                return f"{act} ends"
            return f"the {self.name(cid)} changes to {value}"
        if cid in self.parts:
            label = self.label(cid, value)
            if str(value) == str(self.states(cid).get("initial")):
                return f"{self.the(cid)} returns to {label}"
            return f"{self.the(cid)} moves to {label}"
        if cid in self.objects:
            return f"the {self.name(cid)} moves to the {self.name(str(value))}"
        if str(value) in ("on", "off"):
            return f"the {self.name(cid)} is switched {value}"
        return f"the {self.name(cid)} changes to {value_words(value)}"

    # ----- actions and how to make a condition true ----------------------------------------------

    def edges(self, cid: str) -> list[dict[str, Any]]:
        """The part's edges in file order."""
        return list(self.states(cid).get("edges", []) or [])

    def action_phrase(self, cid: str, edge: dict[str, Any]) -> str:
        """Imperative phrase for doing one edge: 'press and hold the stop button for 3 seconds'."""
        action = str(edge.get("action", "press"))
        the = self.the(cid)
        if action == "hold":
            return f"press and hold {the} for {duration_words(edge.get('duration', '3s'))}"
        if action == "rotate":
            text = f"turn {the} {edge.get('direction', 'clockwise')}"
            if edge.get("to") is not None:
                text += f" to {self.label(cid, edge['to'])}"
            return text
        if action == "set" and edge.get("to") is not None:
            return f"set {the} to {self.label(cid, edge['to'])}"
        if action == "press" and edge.get("to") is not None and self.states(cid).get("type") == "discrete":
            return f"press {the} until it shows {self.label(cid, edge['to'])}"
        verb = VERB.get(action, action)
        text = f"{verb} {the}"
        if action in ("press", "toggle") and self.states(cid).get("type") == "binary" and edge.get("to") is not None:
            label = self.label(cid, edge["to"])
            if label.lower() in ("on", "off"):
                text += f" to switch it {label.lower()}"
        return text

    def setters(self, cid: str, values: Sequence[Any]) -> list[tuple[str, dict[str, Any]]]:
        """(part, edge) pairs whose effects set component `cid` to one of `values`."""
        wanted = {str(v) for v in values}
        out = []
        for pid in self.parts:
            for edge in self.edges(pid):
                value = ((edge.get("effects") or {}).get("set") or {}).get(cid)
                if value is not None and str(value) in wanted:
                    out.append((pid, edge))
        return out

    def fix(self, cid: str, spec: Any) -> str:
        """An imperative phrase that makes `cid -> spec` true ('close the door'), or ''."""
        split = self.allowed(cid, spec)
        if cid in self.parts and split is not None:
            yes, no = split
            if not no:
                return ""
            gtype = self.states(cid).get("type")
            if gtype in ("discrete", "continuous") and self.edges(cid) and \
                    str(self.edges(cid)[0].get("action")) == "rotate":
                if len(no) == 1 and len(yes) > 1:
                    return f"turn {self.the(cid)} away from {self.label(cid, no[0])}"
                return f"turn {self.the(cid)} to {join_words([self.label(cid, v) for v in yes], 'or')}"
            for edge in self.edges(cid):
                if str(edge.get("to")) in {str(v) for v in yes} and str(edge.get("from")) not in {str(v) for v in yes}:
                    return self.action_phrase(cid, edge)
            return f"make sure {self.atom(cid, spec)}"
        if cid == self.status_var and split is not None:
            yes, no = split
            need = [str(v) for v in yes]
            if "running" in [str(v) for v in no]:
                text = f"wait until {self.activity} has finished"
                pause = self._status_changer(cid, "running", ["paused"] if "paused" in need else need)
                if pause:
                    verb = "pause" if "paused" in need else "stop"
                    text += f", or {verb} it with {self.the(pause)}"
                elif "paused" not in need:
                    pause = self._status_changer(cid, "running", ["paused"])
                    if pause:
                        text += f", or pause it with {self.the(pause)}"
                        cancel = self._status_changer(cid, "paused", need)
                        if cancel:
                            text += f" and then {cancel}"
                return text
            starts = self.setters(cid, yes)
            if starts:
                return f"start {self._bare_activity()} with {self.the(starts[0][0])}"
            return f"make sure {self.atom(cid, spec)}"
        if self.numeric(cid) is not None:
            steppers, typers = self.numeric_keys(cid)
            if typers and len(typers) >= 4:
                return f"enter the {self.name(cid)} with the {self.key_group(typers)}"
            if typers or steppers:
                return f"set the {self.name(cid)} with {self.names(typers or steppers, 'or')}"
            return ""
        if self.is_digits(cid):
            if _matches("1", spec):
                keys = [pid for pid in self.parts
                        if any(cid in ((e.get("effects") or {}).get("append") or {}) for e in self.edges(pid))]
                if len(keys) >= 4:
                    return f"enter a {self.name(cid)} with the {self.key_group(keys)}"
                if keys:
                    return f"enter a {self.name(cid)} with {self.names(keys)}"
                return f"enter a {self.name(cid)}"
            clearers = [pid for pid in self.parts
                        if any(cid in ((e.get("effects") or {}).get("clear") or []) for e in self.edges(pid))]
            if clearers:
                return f"press {self.the(clearers[0])} to clear the {self.name(cid)}"
            return ""
        if cid in self.objects and split is not None:
            yes = split[0]
            places = [str(v) for v in yes if not str(v).startswith("held:")]
            if places:
                return f"place the {self.name(cid)} {self.prep(places[0])} the {self.name(places[0])}"
            return ""
        if split is not None:
            yes, no = split
            if not no:
                return ""
            found = self.setters(cid, yes)
            if found:
                pid, edge = found[0]
                return self.action_phrase(pid, edge)
        return f"make sure {self.atom(cid, spec)}" if self.atom(cid, spec) else ""

    def _status_changer(self, cid: str, before: str, after: Sequence[str]) -> str:
        """A part whose edge takes the status from `before` into `after` ('' if none).

        From 'paused' the answer is a phrase ('press the stop button', 'turn the dial to Off'),
        since rules may do the cancelling; otherwise it is a part id.
        """
        for pid, edge in self.setters(cid, after):
            when = (edge.get("when") or {}).get(cid)
            ok = when is None or before in self.yes(cid, when)
            if ok:
                return self.action_phrase(pid, edge) if before == "paused" else pid
        if before == "paused":
            for rule in self.rules():
                value = (rule.get("set") or {}).get(cid)
                when = rule.get("when") or {}
                if value is None or str(value) not in after or cid not in when:
                    continue
                if before in self.yes(cid, when[cid]):
                    fixes = [self.fix(c, spec) for c, spec in when.items() if c in self.parts]
                    fixes = [f for f in fixes if f]
                    if fixes:
                        return join_words(fixes)
        return ""

    def _bare_activity(self) -> str:
        act = self.activity
        return act[4:] if act.startswith("the ") else act

    # ----- interlocks ------------------------------------------------------------------------------

    def interlocks(self) -> list[dict[str, Any]]:
        """The HAG's interlocks."""
        return list(self.logic.get("interlocks", []) or [])

    def rules(self) -> list[dict[str, Any]]:
        """The HAG's reactive rules."""
        return list(self.logic.get("rules", []) or [])

    def blocked(self, lock: dict[str, Any]) -> list[str]:
        """The controls an interlock blocks, in part order (a display is no control, so never blocked)."""
        blocks = lock.get("blocks") or {}
        controls = [pid for pid, part in self.parts.items() if part.get("kind") != "display"]
        if "parts" in blocks:
            listed = set(blocks.get("parts") or [])
            return [pid for pid in controls if pid in listed]
        if "all_except" in blocks:
            spared = set(blocks.get("all_except") or [])
            return [pid for pid in controls if pid not in spared]
        return []

    def blocked_phrase(self, lock: dict[str, Any]) -> str:
        """'every control except the stop button and the door' or 'the start button'."""
        blocks = lock.get("blocks") or {}
        if "all_except" in blocks:
            spared = [pid for pid in self.parts if pid in set(blocks.get("all_except") or [])]
            return "every control" + (f" except {self.names(spared)}" if spared else "")
        return self.names(self.blocked(lock))

    def blocked_subject(self, lock: dict[str, Any]) -> tuple[str, bool]:
        """(subject, plural) naming what an interlock blocks: 'the controls (except ...)'."""
        blocks = lock.get("blocks") or {}
        if "all_except" in blocks:
            spared = [pid for pid in self.parts if pid in set(blocks.get("all_except") or [])]
            return "the controls" + (f" (except {self.names(spared)})" if spared else ""), True
        blocked = self.blocked(lock)
        return self.names(blocked), len(blocked) > 1

    # ----- knobs -----------------------------------------------------------------------------------

    def unit_words(self, cid: str, plural: bool = True) -> str:
        """'minutes' for a knob in min, '°C' for degrees, '' when unitless."""
        unit = str(self.states(cid).get("unit", "") or "")
        if unit in UNIT_WORDS:
            return UNIT_WORDS[unit][1 if plural else 0]
        return unit

    def value_text(self, cid: str, value: Any) -> str:
        """'5 minutes', '180 °C', '50%'."""
        unit = str(self.states(cid).get("unit", "") or "")
        if unit in UNIT_WORDS:
            single = float(value) == 1.0 if isinstance(value, (int, float)) else False
            return f"{num(value)} {UNIT_WORDS[unit][0 if single else 1]}"
        if unit in ("%",):
            return f"{num(value)}%"
        if unit:
            return f"{num(value)} {unit}"
        return num(value)

    def step_text(self, cid: str, step: float) -> str:
        """'in 5-minute steps' / 'in steps of 10 °C'."""
        unit = str(self.states(cid).get("unit", "") or "")
        if unit in UNIT_WORDS and unit not in ("rpm", "ml", "kg"):
            return f"in {num(step)}-{UNIT_WORDS[unit][0]} steps"
        return f"in steps of {self.value_text(cid, step)}"
