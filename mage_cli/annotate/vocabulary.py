"""The language the logic layer reads a manual in: sentences with their page offsets, and the draft's
vocabulary (part names and their setting labels, the activity's status, the variables and objects the
manual names), with conditions and effects read clause by clause against it.

Conditions: a part and its label ("the time dial is not at 0min", "the door is opened": where the open
move leads), the status ("cooking is neither in progress nor paused", "the status is keep_warm"), on/off
and enum variables ("the child lock is on", "the fan motor is running"), an object at a place, and one
component's alternatives ("the oven is idle, cooking has finished or cooking is paused"). A condition is
understood only when every clause is; an effect keeps the clauses that are.
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass, field
from typing import Any, Sequence

from mage_cli.annotate.sections import Section, fold, is_heading
from mage_cli.annotate.states import VERB_FORMS
from mage_cli.collect.draft import slug
from mage_cli.plan.values import format_duration, parse_duration

STATUS = "status"


STATUS_VALUES = ["idle", "running", "paused", "finished"]


_SENTENCE_END = re.compile(r"(?<=[.!?])\s+(?=[A-Z0-9(\-•*])|(?<=:)\s+(?=-\s)|\s+[-*•]\s+(?=[A-Z])|\s+(?=[1-9]\d?[.)]\s+[A-Z])")


_MARKER = re.compile(r"^(?:[-•*]\s*|\d{1,2}[.)]\s+|note:\s+|safety feature:\s+|tip:\s+)", re.IGNORECASE)


_ACTIVITY = re.compile(r"\b((?:the )?[a-z]+(?: [a-z]+)?) is (?:not |neither )?in progress\b")


# the activity's noun: 'toasting', 'operation', 'the wash cycle', 'the programme'
_ACTIVITY_CHANGES = re.compile(r"\b((?:the )?(?:[a-z]+ )?(?:[a-z]+ing|[a-z]+ion|cycle|programme|program|process)) "
                               r"(?:starts|stops|pauses|resumes|has finished|ends)\b")


_APPLIANCE = re.compile(r"\bthe ([a-z][a-z-]*(?: [a-z][a-z-]*)?) (?:is idle|is not idle|returns to standby)\b")


@dataclass(frozen=True)
class Sentence:
    """A sentence of a page: page, [start, end) of the page text, and the text (markers stripped)."""

    page: int
    start: int
    end: int
    text: str


def sentences(page: int, text: str, start: int = 0) -> list[Sentence]:
    """The sentences of folded `text` whose first character is at `start` of the page text."""
    out, cursor = [], 0
    for match in list(_SENTENCE_END.finditer(text)) + [None]:
        end = match.start() if match else len(text)
        raw = text[cursor:end]
        lead = len(raw) - len(raw.lstrip())
        body = raw.strip()
        marker = _MARKER.match(body)
        if marker:
            lead, body = lead + marker.end(), body[marker.end():]
        if body:
            out.append(Sentence(page, start + cursor + lead, start + cursor + lead + len(body), body))
        cursor = match.end() if match else len(text)
    return out


def page_sentences(number: int, text: str, offset: int = 0) -> list[Sentence]:
    """The sentences of a page (or of its text from `offset` on), a heading line standing alone ('Programme
    chart' is no part of the sentence under it)."""
    out: list[Sentence] = []
    start = 0
    block_start = 0
    lines = text.split("\n")
    for k, line in enumerate(lines + [None]):  # type: ignore[list-item]
        end = start + (len(line) if line is not None else 0)
        if line is None or is_heading(line, lines[k + 1] if 0 < k < len(lines) - 1 else ""):
            if start > block_start:
                out += sentences(number, fold(text[block_start:start]), offset + block_start)
            if line is not None:
                out += sentences(number, fold(line), offset + start)
            block_start = end + 1
        start = end + 1
    return out


def section_sentences(found: Sequence[Section]) -> list[Sentence]:
    """The sentences of a part's sections."""
    out: list[Sentence] = []
    for section in found:
        out += page_sentences(section.page, section.raw or section.text, section.start)
    return out


def lowered(text: str) -> str:
    """Lowercase, whitespace folded, end punctuation off: the form every pattern here reads."""
    return " ".join(text.lower().split()).strip(" .;:")


def plain_number(value: float) -> float | int:
    """7.0 as 7, other values to three decimals, as a HAG writes numbers."""
    return int(value) if float(value).is_integer() else round(value, 3)


@dataclass
class Vocabulary:
    """What conditions and effects can name: parts (name -> id, labels -> node ids), the activity and the
    appliance (for the status), and the on/off variables found on the way."""

    parts: dict[str, dict[str, Any]]
    activity: str | None = None
    appliance: str | None = None
    variables: dict[str, dict[str, Any]] = field(default_factory=dict)
    names: list[tuple[str, str]] = field(default_factory=list)
    objects: dict[str, dict[str, Any]] = field(default_factory=dict)
    places: dict[str, str] = field(default_factory=dict)  # location name -> id
    status_values: list[str] = field(default_factory=lambda: list(STATUS_VALUES))

    def __post_init__(self) -> None:
        for pid, part in self.parts.items():
            for name in (part["name"], *part.get("aliases", [])):
                self.names.append((lowered(name), pid))
        self.names.sort(key=lambda item: -len(item[0]))

    def node(self, pid: str, label: str) -> str | None:
        """The node of part `pid` whose label is `label` (case and spacing aside)."""
        wanted = lowered(label)
        for node in (self.parts[pid].get("states") or {}).get("nodes", []) or []:
            if lowered(str(node.get("label", node["id"]))) == wanted or str(node["id"]) == wanted:
                return str(node["id"])
        return None

    def part_at(self, text: str) -> tuple[str, str] | None:
        """(part id, rest of the text) when `text` starts with a part's name ('the ' optional)."""
        low = re.sub(r"^the ", "", text)
        for name, pid in self.names:
            if low.startswith(name) and (len(low) == len(name) or not low[len(name)].isalnum()):
                return pid, low[len(name):].strip()
        return None

    def named_variable(self, text: str) -> tuple[str, str] | None:
        """(variable id, rest) when `text` starts with a known variable's name ('the fan motor is running')."""
        low = re.sub(r"^the ", "", text)
        for vid, var in sorted(self.variables.items(), key=lambda item: -len(item[1]["name"])):
            name = lowered(var["name"])
            if low.startswith(name + " "):
                return vid, low[len(name):].strip()
        return None

    def variable(self, name: str) -> str:
        """The id of the on/off variable named `name`, made on first use."""
        vid = slug(name)
        if vid not in self.variables and vid not in self.parts and vid != STATUS:
            self.variables[vid] = {"id": vid, "name": name, "type": "enum", "values": ["off", "on"], "initial": "off"}
        return vid


_LEAD_WORDS = frozenset({"if", "when", "while", "whilst", "and", "that", "as", "unless", "once", "until", "before",
                         "after", "or", "but", "so", "not", "no", "is", "whether"})


def _best_phrase(found: Counter[str]) -> str | None:
    """The most frequent phrase once leading conjunctions are dropped ('if cooking' is 'cooking')."""
    cleaned: Counter[str] = Counter()
    for phrase, n in found.items():
        words = phrase.split()
        while words and words[0] in _LEAD_WORDS:
            words = words[1:]
        if words and words[-1] not in _LEAD_WORDS:
            cleaned[" ".join(words)] += n
    return cleaned.most_common(1)[0][0] if cleaned else None


_CHANGES = re.compile(r"\bthe ([a-z][a-z /-]{2,30}?) (?:changes|switches) to ([a-z0-9][a-z0-9 -]{0,20}?)"
                      r"(?=[,.;]| and | automatically| when | if |$)")


# one unit throughout ('from 0 seconds to 13 hours in steps of 10 minutes' is a duration, not a number)
_RANGE = re.compile(r"\bthe ([a-z][a-z /-]{2,30}?) can be set from (-?\d+(?:\.\d+)?) ?(°c|°f|%|[a-z]*) to (-?\d+(?:\.\d+)?) ?"
                    r"\3 in steps of (\d+(?:\.\d+)?) ?\3\b")


_NUMERIC_START = re.compile(r"\bthe ([a-z][a-z /-]{2,30}?) is (-?\d+(?:\.\d+)?) ?(?:°c|°f|%|[a-z]*)(?= when| at first|[.;]|$)|"
                            r"when the appliance is switched on, the ([a-z][a-z /-]{2,30}?) is (-?\d+(?:\.\d+)?)")


_TIME_WORDS = r"\d+ (?:hours?|minutes?|seconds?)(?: \d+ (?:hours?|minutes?|seconds?)){0,2}"


# a time range ('The cooking time can be set from 0 seconds to 9 minutes 59 seconds [in steps of 10 seconds]')
_TIME_RANGE = re.compile(rf"\bthe ([a-z][a-z /-]{{2,30}}?) can be set from ({_TIME_WORDS}) to ({_TIME_WORDS})"
                         rf"(?: in steps of ({_TIME_WORDS}))?")


# keypad entry ('Enter the cooking time as minutes and seconds (up to 3 digits)')
_NAME_NO_THE = r"[a-z](?:(?!\bthe\b)[a-z /-]){2,30}?"  # a name run into a heading holds no 'the'


_ENTRY = re.compile(rf"\b(?:(?:enter|type) the ({_NAME_NO_THE}) (?:as|in)|the ({_NAME_NO_THE}) is "
                    r"(?:typed|entered|keyed) (?:in|as)) (minutes and seconds|hours and minutes|minutes|seconds)"
                    r"(?: \(up to (\d+) digits\))?")


_ENTRY_KINDS = {"minutes and seconds": ("mmss", "mmss"), "hours and minutes": ("hhmm", "hmm"),
                "minutes": ("minutes", "minutes"), "seconds": ("seconds", "seconds")}


def time_literal(words: str) -> str:
    """'9 minutes 59 seconds' as the HAG's '9min59s'."""
    return format_duration(parse_duration(words))


def _learn_time_variables(vocab: "Vocabulary", low: str) -> None:
    """Duration variables from a time range, with the keypad entry the manual tells for them."""
    for match in _TIME_RANGE.finditer(low):
        name = match.group(1)
        if vocab.part_at(name) is not None:
            continue
        vid = slug(name)
        step = time_literal(match.group(4)) if match.group(4) else "1s"
        vocab.variables.setdefault(vid, {"id": vid, "name": name, "type": "duration", "min": time_literal(match.group(2)),
                                         "max": time_literal(match.group(3)), "step": step, "at_end": "clamp",
                                         "initial": time_literal(match.group(2))})
    for match in _ENTRY.finditer(low):
        var = vocab.variables.get(slug(match.group(1) or match.group(2)))
        if var is not None and var["type"] == "duration":
            var["entry"], var["format"] = _ENTRY_KINDS[match.group(3)]
            if match.group(4):
                var["max_digits"] = int(match.group(4))


# a setting stepped by a key ('raise the set temperature by 10 °C (up to 200 °C)', 'the set temperature goes
# down by 10 °C (down to 80 °C)'): the step, the unit and one end of the range
_STEPPED = re.compile(r"\b(?:(?:raise|lower|increase|reduce) the ([a-z][a-z /-]{2,30}?)|the ([a-z][a-z /-]{2,30}?) goes (?:up|down))"
                      r" by (\d+(?:\.\d+)?) ?(°c|°f|%|[a-z]*) \((up|down) to (-?\d+(?:\.\d+)?) ?\4\)")


def _stepped(match: re.Match[str]) -> tuple[str, float, str, str, float]:
    """(name, step, unit, 'up'|'down', end) of a _STEPPED match."""
    name = match.group(1) or match.group(2)
    return name, float(match.group(3)), match.group(4), match.group(5), float(match.group(6))


# a range with no step ('The set temperature can be set from 170°F to 550°F'): whole units
_PLAIN_RANGE = re.compile(r"\bthe ([a-z][a-z /-]{2,30}?) can be set from (-?\d+(?:\.\d+)?) ?(°c|°f|%|[a-z]*) to "
                          r"(-?\d+(?:\.\d+)?) ?\3(?! ?in steps)\b")


_TYPED = re.compile(r"\bthe digit \d is (?:added|appended) to the ([a-z][a-z /-]{2,30}?)(?= when|[.;,]|$)")


def _number_variable(name: str, low: float, high: float, step: float, unit: str) -> dict[str, Any]:
    """A number variable from low to high by step, clamped at the ends, in the manual's unit ('°c' -> '°C')."""
    var: dict[str, Any] = {"id": slug(name), "name": name, "type": "number", "min": plain_number(low),
                           "max": plain_number(high), "step": plain_number(step), "at_end": "clamp",
                           "initial": plain_number(low)}
    unit = {"°c": "°C", "°f": "°F"}.get(unit, unit)
    if unit:
        var["unit"] = unit
    return var


def _learn_typed_numbers(vocab: "Vocabulary", low: str) -> None:
    """Number variables from a range with no step, and keypad entry for a number digits are added to."""
    for match in _PLAIN_RANGE.finditer(low):
        name = match.group(1)
        if vocab.part_at(name) is not None or slug(name) in vocab.variables:
            continue
        var = _number_variable(name, float(match.group(2)), float(match.group(4)), 1, match.group(3))
        vocab.variables[var["id"]] = var
    for match in _TYPED.finditer(low):
        var = vocab.variables.get(slug(match.group(1)))
        if var is not None and var["type"] == "number" and "entry" not in var:
            var["entry"] = "number"
            var["max_digits"] = len(str(int(abs(float(var["max"])))))
            var["initial"] = 0  # nothing typed yet (a clear goes back to it), not the range's low end


def _learn_stepped_variables(vocab: "Vocabulary", low: str) -> None:
    """Number variables from both ends of a setting stepped by keys, when the manual gives no range."""
    ends: dict[str, dict[str, Any]] = {}
    for match in _STEPPED.finditer(low):
        name, step, unit, way, end = _stepped(match)
        if vocab.part_at(name) is not None or slug(name) in vocab.variables:
            continue
        seen = ends.setdefault(name, {"step": step, "unit": unit})
        seen["max" if way == "up" else "min"] = end
    for name, seen in ends.items():
        if "max" in seen and "min" in seen and seen["min"] < seen["max"]:
            var = _number_variable(name, seen["min"], seen["max"], seen["step"], seen["unit"])
            vocab.variables[var["id"]] = var


def _learn_variables(vocab: "Vocabulary", texts: Sequence[str]) -> None:
    """Enum variables from 'the fan motor changes to running' and numbers from 'The target temperature can be
    set from 70°C to 100°C in steps of 5°C' (units as the manual writes them)."""
    for text in texts:
        low = " ".join(text.lower().split())
        _learn_time_variables(vocab, low)
        _learn_stepped_variables(vocab, low)
        _learn_typed_numbers(vocab, low)
        for match in _RANGE.finditer(low):
            name = match.group(1)
            if vocab.part_at(name) is not None:
                continue
            vid = slug(name)
            var = _number_variable(name, float(match.group(2)), float(match.group(4)), float(match.group(5)),
                                   match.group(3))
            if re.match(r"[;,]? (?:and )?after [^.;]+? it (?:starts again|goes back|begins again|returns) (?:at|to)",
                        low[match.end():match.end() + 80]):
                var["at_end"] = "wrap"  # 'after 1600 rpm it starts again at 1200 rpm'
            vocab.variables.setdefault(vid, var)
        for match in _CHANGES.finditer(low):
            name, value = match.group(1), match.group(2).strip()
            if vocab.part_at(name) is not None or name.endswith("status"):
                continue
            vid = slug(name)
            var = vocab.variables.setdefault(vid, {"id": vid, "name": name, "type": "enum", "values": []})
            if var.get("type") == "enum" and value not in var["values"]:
                var["values"].append(value)
        for match in _NUMERIC_START.finditer(low):
            name, value = (match.group(1), match.group(2)) if match.group(1) else (match.group(3), match.group(4))
            var = vocab.variables.get(slug(name))
            if var is not None and var["type"] == "number":
                var["initial"] = plain_number(float(value))
    for text in texts:  # values an enum variable is only ever tested for ('the water in reservoir is filled')
        low = " ".join(text.lower().split())
        for var in vocab.variables.values():
            if var["type"] != "enum" or var["values"] == ["off", "on"]:
                continue
            for match in re.finditer(rf"\bthe {re.escape(var['name'])} is (?:not )?([a-z0-9]+)\b", low):
                if match.group(1) not in var["values"] and match.group(1) not in ("set", "at", "in", "on", "a", "the",
                                                                                    "switched"):
                    var["values"].append(match.group(1))
            for match in re.finditer(rf"\bthe {re.escape(var['name'])} is switched (off|on)\b", low):
                if match.group(1) not in var["values"]:  # 'the motor speed is switched off': one of its values
                    var["values"].append(match.group(1))
    for var in vocab.variables.values():
        if var["type"] == "enum" and "initial" not in var and var["values"]:
            var["initial"] = var["values"][-1]  # 'changes to running' is told first; the last told is the rest


def find_vocabulary(parts: Sequence[dict[str, Any]], texts: Sequence[str]) -> Vocabulary:
    """The vocabulary of a draft: its parts, the activity and appliance words its manual uses most, and the
    variables it names."""
    activities: Counter[str] = Counter()
    appliances: Counter[str] = Counter()
    for text in texts:
        low = " ".join(text.lower().split())
        activities.update(m.group(1) for m in _ACTIVITY.finditer(low))
        appliances.update(m.group(1) for m in _APPLIANCE.finditer(low))
    activity = _best_phrase(activities)
    if activity is None:  # a manual that never says 'is in progress': the -ing word that starts and stops
        changes: Counter[str] = Counter()
        for text in texts:
            low = " ".join(text.lower().split())
            changes.update(m.group(1) for m in _ACTIVITY_CHANGES.finditer(low))
        activity = _best_phrase(changes)
    appliance = _best_phrase(appliances)
    vocab = Vocabulary({p["id"]: p for p in parts}, activity, appliance)
    _learn_variables(vocab, texts)
    return vocab


def _status_atoms(vocab: Vocabulary) -> list[tuple[str, Any]]:
    act, app = vocab.activity, vocab.appliance
    out: list[tuple[str, Any]] = []
    if act:
        out += [(f"{act} is neither in progress nor paused", {"not": ["running", "paused"]}),
                (f"{act} is in progress or paused", ["running", "paused"]),
                (f"{act} is not in progress", {"not": "running"}), (f"{act} is in progress", "running"),
                (f"{act} is not paused", {"not": "paused"}), (f"{act} is paused", "paused"),
                (f"{act} has not finished", {"not": "finished"}), (f"{act} has finished", "finished")]
    if app:
        out += [(f"the {app} is not idle", {"not": "idle"}), (f"the {app} is idle", "idle")]
    return out


def parse_atom(text: str, vocab: Vocabulary) -> tuple[str, Any] | None:
    """One clause ('the door is closed', 'cooking is in progress') as (component, spec), or None."""
    low = lowered(text)
    for phrase, spec in _status_atoms(vocab):
        if low == phrase:
            return STATUS, spec
    named = re.match(r"^the (?:status|(?:programme|program|cycle) status) is (not )?([a-z][a-z_]{1,20})$", low)
    if named:  # 'the status is keep_warm': a status the activity words do not name
        value = named.group(2)
        if value not in vocab.status_values:
            vocab.status_values.append(value)
        return STATUS, ({"not": value} if named.group(1) else value)
    found = vocab.part_at(low)
    if found is not None:
        pid, rest = found
        moved = re.match(r"^(?:is|are|has been) (not )?(\w+ed)$", rest)  # 'the door is opened': where 'open' leads
        target = _moved_to(vocab, pid, moved.group(2)) if moved else None
        if target is not None:
            return pid, ({"not": target} if moved.group(1) else target)
        # 'with the door open', 'is set to Eco', 'is in place' (a label may start with 'in')
        for form in (r"^(?:is |are )?(not )?(?:set to |at |in the |in )?(.+)$", r"^(?:is |are )?(not )?(.+)$"):
            match = re.match(form, rest)
            if match:
                labels = re.split(r",\s*|\s+or\s+", match.group(2))
                nodes = [vocab.node(pid, label) for label in labels]
                if nodes and None not in nodes:
                    spec: Any = nodes[0] if len(nodes) == 1 else nodes
                    return pid, ({"not": spec} if match.group(1) else spec)
        return None
    placed = _object_atom(low, vocab)
    if placed is not None:
        return placed
    entered = re.match(r"^(?:a|an|the) ([a-z][a-z /-]{2,30}?) (?:has been|is) (?:entered|set)$", low)
    if entered:
        var = vocab.variables.get(slug(entered.group(1)))
        if var is not None and var["type"] in ("duration", "number"):
            return var["id"], {"ge": var["step"]}
    known = vocab.named_variable(low)
    if known is not None and vocab.variables[known[0]]["type"] == "enum":
        match = re.match(r"^(?:is|has) (not )?(.+)$", known[1])
        values = vocab.variables[known[0]]["values"]
        if match and match.group(2) in values:
            return known[0], ({"not": match.group(2)} if match.group(1) else match.group(2))
    match = re.match(r"^the ([a-z][a-z /-]{2,30}?) is (not )?(on|off)$", low)
    if match:
        value = match.group(3)
        if match.group(2):
            value = "off" if value == "on" else "on"
        return vocab.variable(match.group(1)), value
    return None


def _moved_to(vocab: Vocabulary, pid: str, participle: str) -> str | None:
    """The node an action ends at when the text says the part 'is <participle>' (opened -> open's target)."""
    verb = VERB_FORMS.get(participle)
    targets = {str(e["to"]) for e in (vocab.parts[pid].get("states") or {}).get("edges", []) or []
               if e.get("action") == verb and "to" in e}
    return targets.pop() if len(targets) == 1 else None


def _object_atom(low: str, vocab: Vocabulary) -> tuple[str, Any] | None:
    """'the bread pan is in the baking chamber' / '... is on the counter or in the pot' for a known object."""
    for oid, obj in vocab.objects.items():
        name = lowered(obj["name"])
        for prefix in (f"the {name} is ", f"{name} is "):
            if low.startswith(prefix):
                rest = low[len(prefix):]
                negate = rest.startswith("not ")
                places = [re.sub(r"^(?:not )?(?:in|on|inside|at) (?:the )?", "", p)
                          for p in re.split(r",\s*|\s+or\s+", rest)]
                ids = [vocab.places.get(p) for p in places]
                if ids and None not in ids:
                    spec: Any = ids[0] if len(ids) == 1 else ids
                    return oid, ({"not": spec} if negate else spec)
    return None


def cuts(text: str, joiner: str) -> list[list[str]]:
    """The ways to cut `text` at `joiner`: at every one, then with each pair of neighbours kept together
    (a label may hold the joiner itself: 'top and bottom heat')."""
    tokens = re.split(f"({joiner})", text)
    parts, seps = tokens[0::2], tokens[1::2]
    out = [[p for p in parts if p]]
    for k in range(len(parts) - 1):
        merged = parts[:k] + [parts[k] + seps[k] + parts[k + 1]] + parts[k + 2:]
        out.append([p for p in merged if p])
    return out


def _alternatives(text: str, vocab: Vocabulary) -> tuple[str, Any] | None:
    """'the oven is idle, cooking has finished or cooking is paused': one component, any of its values."""
    pieces = re.split(r",\s*(?:or\s+)?|\s+or\s+", text)
    if len(pieces) < 2:
        return None
    atoms = [parse_atom(p, vocab) for p in pieces]
    if None in atoms or len({a[0] for a in atoms}) != 1 or any(not isinstance(a[1], str) for a in atoms):  # type: ignore[index]
        return None
    return atoms[0][0], [a[1] for a in atoms]  # type: ignore[index]


def parse_condition(text: str, vocab: Vocabulary) -> dict[str, Any] | None:
    """'the door is closed and cooking is in progress' as a HAG condition, or None unless every clause is
    understood."""
    low = lowered(text)
    # a list of settings ('at grill, fan or defrost') first, then a list of clauses apart by commas
    for pieces in cuts(low, r",?\s+and\s+|\s+while\s+") + cuts(low, r",?\s+and\s+|,\s+|\s+while\s+"):
        atoms = [parse_atom(p, vocab) or _alternatives(p, vocab) for p in pieces]
        if not atoms or None in atoms:
            continue
        out: dict[str, Any] = dict(atoms)  # type: ignore[arg-type]
        if len(out) == len(atoms):  # one clause per component ('idle, finished or paused' is one clause)
            return out
    return None


def parse_effect(text: str, vocab: Vocabulary) -> tuple[str, Any] | None | bool:
    """One effect clause as (component, value); True for 'nothing else changes'; None when not understood."""
    low = lowered(text)
    if low in ("nothing else changes", "nothing happens"):
        return True
    act = vocab.activity
    if act:
        for verb, value in (("starts", "running"), ("resumes", "running"), ("pauses", "paused"), ("stops", "idle"),
                            ("is cancelled", "idle"), ("ends", "finished"), ("has finished", "finished")):
            if low == f"{act} {verb}":
                return STATUS, value
    if re.match(r"^the [a-z ]+ returns to standby$", low):
        return STATUS, "idle"
    found = vocab.part_at(low)
    if found is not None:
        pid, rest = found
        match = re.match(r"^(?:returns|moves|goes back|changes|is set) to (.+)$", rest)
        node = vocab.node(pid, match.group(1)) if match else None
        return (pid, node) if node is not None else None
    match = re.match(r"^the ([a-z][a-z /-]{2,30}?) is switched (on|off)$", low)
    if match:
        return vocab.variable(match.group(1)), match.group(2)
    stepped = _STEPPED.fullmatch(re.sub(r"^to ", "", low))  # '(press X) to raise the Y by 10 °C (up to 200 °C)'
    if stepped:
        name, step, _, way, _ = _stepped(stepped)
        var = vocab.variables.get(slug(name))
        if var is not None and var["type"] == "number" and var.get("step"):
            count = max(1, round(step / float(var["step"])))
            return ("@inc" if way == "up" else "@dec") + var["id"], count
    digit = re.match(r"^the digit (\d) is (?:added|appended) to the (.+)$", low)
    if digit:
        var_id = slug(digit.group(2))
        if var_id in vocab.variables and vocab.variables[var_id].get("entry"):
            return "@append" + var_id, digit.group(1)
    known = vocab.named_variable(low)
    if known is not None and known[1] in ("is cleared", "is reset", "returns to zero"):
        return "@clear" + known[0], True
    back = re.match(r"^(?:goes back|returns|is reset) to (\d+ (?:hours?|minutes?|seconds?)(?: \d+ (?:hours?|minutes?|seconds?))*)$",
                    known[1]) if known is not None else None
    if known is not None and back and vocab.variables[known[0]]["type"] == "duration":
        return known[0], time_literal(back.group(1))
    if known is not None:
        var = vocab.variables[known[0]]
        change = re.match(r"^(?:changes|switches) to (.+)$", known[1])
        if change and var["type"] == "enum" and change.group(1) in var["values"]:
            return known[0], change.group(1)
        step = re.match(r"^goes (up|down) by (one|\d+) steps?\b", known[1])
        if step and var["type"] in ("number", "duration"):
            count = 1 if step.group(2) == "one" else int(step.group(2))
            return ("@inc" if step.group(1) == "up" else "@dec") + known[0], count
    return None


def parse_effects(text: str, vocab: Vocabulary) -> dict[str, Any] | None:
    """'cooking starts and the timer returns to 0min' as {component: value}; None when no clause is
    understood ('nothing else changes' is understood: an empty dict)."""
    low = lowered(text)
    best: dict[str, Any] | None = None
    for pieces in cuts(low, r",\s+and\s+|,\s+|\s+and\s+"):
        got: dict[str, Any] = {}
        understood = 0
        for piece in pieces:
            effect = parse_effect(piece, vocab)
            if effect is True:
                understood += 1
            elif effect:
                got[effect[0]] = effect[1]
                understood += 1
        if understood == len(pieces):
            return got
        if understood and (best is None or len(got) > len(best)):
            best = got
    return best


def effects_record(effects: dict[str, Any]) -> dict[str, Any]:
    """HAG effects from parsed ones: settings to `set`, numeric steps ('@inc'/'@dec' + id) to `inc`/`dec`."""
    out: dict[str, Any] = {}
    for key, value in effects.items():
        if key.startswith("@inc") or key.startswith("@dec"):
            out.setdefault(key[1:4], {})[key[4:]] = value
        elif key.startswith("@append"):
            out.setdefault("append", {})[key[len("@append"):]] = value
        elif key.startswith("@clear"):
            out.setdefault("clear", []).append(key[len("@clear"):])
        else:
            out.setdefault("set", {})[key] = value
    return out
