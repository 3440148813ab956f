"""The logic layer from a manual's sentences: the activity's status, guards on a part's moves, what a
momentary button does, interlocks ("While the child lock is on, every control except ... does not
respond"), and automatic behaviour ("If the door is open and cooking is in progress, cooking pauses").

Conditions and effects are read clause by clause against the draft's own vocabulary: part names with their
setting labels ("the time dial is not at 0min"), the status of the activity the manual names most often
("cooking is neither in progress nor paused", "cooking starts", "the oven returns to standby"), and on/off
settings that are no part ("the child lock is on" becomes a variable). A sentence is used only when every
clause of its condition is understood; an effect keeps the clauses that are. Each proposal keeps the
sentence it was read from (page, span, quote).
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass, field
from typing import Any, Sequence

from mage_cli.annotate.sections import Section, fold, is_heading
from mage_cli.annotate.states import VERB_FORMS
from mage_cli.collect.draft import slug

STATUS = "status"
STATUS_VALUES = ["idle", "running", "paused", "finished"]
_NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
                 "nine": 9, "ten": 10}
_SENTENCE_END = re.compile(r"(?<=[.!?])\s+(?=[A-Z0-9(\-•*])|(?<=:)\s+(?=-\s)|\s+[-*•]\s+(?=[A-Z])|\s+(?=\d[.)]\s+[A-Z])")
_MARKER = re.compile(r"^(?:[-•*]\s*|\d{1,2}[.)]\s+|note:\s+|safety feature:\s+|tip:\s+)", re.IGNORECASE)
_ACTIVITY = re.compile(r"\b((?:the )?[a-z]+(?: [a-z]+)?) is (?:not |neither )?in progress\b")
# the activity's noun: 'toasting', 'operation', 'the wash cycle', 'the programme'
_ACTIVITY_CHANGES = re.compile(r"\b((?:the )?(?:[a-z]+ )?(?:[a-z]+ing|[a-z]+ion|cycle|programme|program|process)) "
                               r"(?:starts|stops|pauses|resumes|has finished|ends)\b")
_APPLIANCE = re.compile(r"\bthe ([a-z]+(?: [a-z]+)?) (?:is idle|is not idle|returns to standby)\b")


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


def _low(text: str) -> str:
    return " ".join(text.lower().split()).strip(" .;:")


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
                self.names.append((_low(name), pid))
        self.names.sort(key=lambda item: -len(item[0]))

    def node(self, pid: str, label: str) -> str | None:
        """The node of part `pid` whose label is `label` (case and spacing aside)."""
        wanted = _low(label)
        for node in (self.parts[pid].get("states") or {}).get("nodes", []) or []:
            if _low(str(node.get("label", node["id"]))) == wanted or str(node["id"]) == wanted:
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
            name = _low(var["name"])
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


def _learn_variables(vocab: "Vocabulary", texts: Sequence[str]) -> None:
    """Enum variables from 'the fan motor changes to running' and numbers from 'The target temperature can be
    set from 70°C to 100°C in steps of 5°C' (units as the manual writes them)."""
    for text in texts:
        low = " ".join(text.lower().split())
        for match in _RANGE.finditer(low):
            name = match.group(1)
            if vocab.part_at(name) is not None:
                continue
            vid = slug(name)
            unit = {"°c": "°C", "°f": "°F"}.get(match.group(3), match.group(3))
            var = {"id": vid, "name": name, "type": "number", "min": _plain(float(match.group(2))),
                   "max": _plain(float(match.group(4))), "step": _plain(float(match.group(5))), "at_end": "clamp",
                   "initial": _plain(float(match.group(2)))}
            if unit:
                var["unit"] = unit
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
                var["initial"] = _plain(float(value))
    for text in texts:  # values an enum variable is only ever tested for ('the water in reservoir is filled')
        low = " ".join(text.lower().split())
        for var in vocab.variables.values():
            if var["type"] != "enum" or var["values"] == ["off", "on"]:
                continue
            for match in re.finditer(rf"\bthe {re.escape(var['name'])} is (?:not )?([a-z0-9]+)\b", low):
                if match.group(1) not in var["values"] and match.group(1) not in ("set", "at", "in", "on", "a", "the"):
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


# ----- conditions --------------------------------------------------------------------------------------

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
    low = _low(text)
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
        match = re.match(r"^(?:is |are )?(not )?(?:set to |at |in the |in )?(.+)$", rest)  # 'with the door open'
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
        name = _low(obj["name"])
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


def _pieces(text: str, joiner: str) -> list[list[str]]:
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
    low = _low(text)
    for pieces in _pieces(low, r",?\s+and\s+|\s+while\s+"):
        atoms = [parse_atom(p, vocab) or _alternatives(p, vocab) for p in pieces]
        if atoms and None not in atoms:
            out: dict[str, Any] = {}
            for comp, spec in atoms:  # type: ignore[misc]
                if comp in out:
                    return None
                out[comp] = spec
            return out
    return None


# ----- effects -----------------------------------------------------------------------------------------

def parse_effect(text: str, vocab: Vocabulary) -> tuple[str, Any] | None | bool:
    """One effect clause as (component, value); True for 'nothing else changes'; None when not understood."""
    low = _low(text)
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
    known = vocab.named_variable(low)
    if known is not None:
        var = vocab.variables[known[0]]
        change = re.match(r"^(?:changes|switches) to (.+)$", known[1])
        if change and var["type"] == "enum" and change.group(1) in var["values"]:
            return known[0], change.group(1)
        step = re.match(r"^goes (up|down) by (one|\d+) steps?\b", known[1])
        if step and var["type"] == "number":
            count = 1 if step.group(2) == "one" else int(step.group(2))
            return ("@inc" if step.group(1) == "up" else "@dec") + known[0], count
    return None


def parse_effects(text: str, vocab: Vocabulary) -> dict[str, Any] | None:
    """'cooking starts and the timer returns to 0min' as {component: value}; None when no clause is
    understood ('nothing else changes' is understood: an empty dict)."""
    low = _low(text)
    best: dict[str, Any] | None = None
    for pieces in _pieces(low, r",\s+and\s+|,\s+|\s+and\s+"):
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


# ----- readings ----------------------------------------------------------------------------------------

@dataclass
class Proposal:
    """One logic proposal (an edge of a part, a requires, an interlock or a rule) and its sentence."""

    what: str
    data: dict[str, Any]
    sentence: Sentence
    part: str | None = None


def _duration(match: re.Match[str]) -> str | None:
    raw = match.groupdict().get("dur")
    if not raw:
        return None
    seconds = int(raw) if raw.isdigit() else _NUMBER_WORDS.get(raw.lower())
    return f"{seconds}s" if seconds else None


def _press_forms(name: str) -> list[re.Pattern[str]]:
    """The sentence shapes that say what pressing (or holding) the part called `name` does."""
    n = re.escape(name)
    phrase = rf"(?P<verb>press and hold|press|hold down|hold|touch) (?:the )?{n}(?: for (?P<dur>\w+) seconds?)?"
    passive = rf"(?:the )?{n} is (?P<verb>pressed|held|touched)(?: down)?(?: for (?P<dur>\w+) seconds?)?"
    return [re.compile(p) for p in (
        rf"^(?:(?:while|when|if) (?P<w>.+?), )?{phrase}(?:: | and | to )(?P<e>.+)$",
        rf"^{phrase} while (?P<w>.+?)[;:] (?P<e>.+)$",
        rf"^when you {phrase}, (?P<e>.+)$",
        rf"^if you {phrase}(?: while (?P<w>.+?))?, (?P<e>.+)$",
        rf"^while (?P<w>.+?), (?P<e>.+?) as soon as {passive}$",
        rf"^(?P<e>.+?) when {passive}(?: while (?P<w>.+))?$",
    )]


def press_edges(pid: str, vocab: Vocabulary, found: Sequence[Sentence]) -> list[Proposal]:
    """The momentary edges a part's sentences describe: action, hold time, when, effects."""
    out: list[Proposal] = []
    names = [name for name, owner in vocab.names if owner == pid]
    for sentence in found:
        low = _low(sentence.text)
        for name in names:
            edge = _press_edge(low, name, vocab)
            if edge is not None:
                out.append(Proposal("edge", edge, sentence, pid))
                break
    return out


def _press_edge(low: str, name: str, vocab: Vocabulary) -> dict[str, Any] | None:
    for form in _press_forms(name):
        match = form.match(low)
        if not match:
            continue
        effects = parse_effects(match.group("e"), vocab)
        when = parse_condition(match.group("w"), vocab) if match.groupdict().get("w") else {}
        if effects is None or when is None:
            continue
        verb = match.group("verb")
        edge: dict[str, Any] = {"action": "hold" if "hold" in verb or verb == "held" else "press"}
        duration = _duration(match)
        if edge["action"] == "hold":
            edge["duration"] = duration or "3s"
        if when:
            edge["when"] = when
        if effects:
            edge["effects"] = effects_record(effects)
        return edge
    return None


def effects_record(effects: dict[str, Any]) -> dict[str, Any]:
    """HAG effects from parsed ones: settings to `set`, numeric steps ('@inc'/'@dec' + id) to `inc`/`dec`."""
    out: dict[str, Any] = {}
    for key, value in effects.items():
        if key.startswith("@inc") or key.startswith("@dec"):
            out.setdefault(key[1:4], {})[key[4:]] = value
        else:
            out.setdefault("set", {})[key] = value
    return out


_PART_GUARD = re.compile(r"^(?:it only responds while|it only works while|(?:the )?.+? can only be (?:used|operated|"
                         r"pressed|turned|opened) (?:when|while|if)|it can only be used (?:when|while|if)) (?P<c>.+)$")
_EDGE_GUARD = re.compile(r"^(?:this only works when|this is only possible if|this only works if|make sure that) "
                         r"(?P<c>.+?)(?: first)?$")
_MESSAGE = re.compile(r"^(?:otherwise the appliance does not respond \((?P<m1>.+)\)|if not: (?P<m2>.+)|"
                      r"if nothing happens: (?P<m3>.+))$")


def guards(pid: str, vocab: Vocabulary, found: Sequence[Sentence]) -> list[Proposal]:
    """The conditions a part's moves need: for all its moves ('It only responds while ...') or for the
    move the sentence before told ('This only works when ...'); `data`: {requires, message?, after?}."""
    out: list[Proposal] = []
    for k, sentence in enumerate(found):
        low = _low(sentence.text)
        match = _PART_GUARD.match(low)
        scope = "all"
        if not match:
            match = _EDGE_GUARD.match(low)
            scope = "previous"
        if not match:
            continue
        cond = parse_condition(match.group("c"), vocab)
        if not cond:
            continue
        data: dict[str, Any] = {"requires": cond, "scope": scope}
        if k > 0:
            data["after"], data["after_at"] = _low(found[k - 1].text), found[k - 1].start
        if k + 1 < len(found):
            message = _MESSAGE.match(_low(found[k + 1].text))
            if message:
                data["message"] = next(g for g in message.groups() if g)
        out.append(Proposal("requires", data, sentence, pid))
    return out


_LOCKS = tuple(re.compile(p) for p in (
    r"^while (?P<c>.+?), (?P<b>.+?) (?:is locked|are locked|does not respond|do not respond|cannot be operated)"
    r"(?:[:;].*)?$",
    r"^(?P<b>.+?) (?:does|do) not respond while (?P<c>.+)$",
))


# 'The appliance will not start with the door open': what cannot start is each part that starts it.
_WONT_START = re.compile(r"^(?:the )?[a-z ]+? (?:will not|does not|cannot|won't|can not) (?:start|operate|run) "
                         r"(?:with|while|when|if|unless) (?P<c>.+)$")


def _starters(vocab: Vocabulary) -> list[str]:
    return [pid for pid, part in vocab.parts.items() if re.search(r"\bstart", _low(part["name"]))]


def _blocked(text: str, vocab: Vocabulary) -> dict[str, list[str]] | None:
    """'every control except the door and the stop button' / 'the controls (except ...)' / part names."""
    low = _low(text)
    match = re.match(r"^(?:every control|all controls|the controls)(?: \(?except (?P<x>[^)]+)\)?)?$", low)
    if match:
        spared = _part_list(match.group("x") or "", vocab)
        return {"all_except": spared} if spared is not None else None
    listed = _part_list(low, vocab)
    return {"parts": listed} if listed else None


def _part_list(text: str, vocab: Vocabulary) -> list[str] | None:
    if not text.strip():
        return []
    out = []
    for piece in re.split(r",\s*(?:and\s+)?|\s+and\s+", text):
        found = vocab.part_at(_low(piece))
        if found is None or found[1]:
            return None
        out.append(found[0])
    return out


def interlocks(vocab: Vocabulary, found: Sequence[Sentence]) -> list[Proposal]:
    """'While C, X is locked' and the like, as interlock proposals {when, blocks}."""
    out = []
    for sentence in found:
        low = _low(sentence.text)
        for form in _LOCKS:
            match = form.match(low)
            if not match:
                continue
            cond = parse_condition(match.group("c"), vocab)
            blocks = _blocked(match.group("b"), vocab)
            if cond and blocks:
                out.append(Proposal("interlock", {"when": cond, "blocks": blocks}, sentence))
                break
        else:
            wont = _WONT_START.match(low)
            unless = wont is not None and " unless " in low[:wont.start("c")]
            cond = parse_condition(wont.group("c"), vocab) if wont and not unless else None
            if cond and _starters(vocab):
                out.append(Proposal("interlock", {"when": cond, "blocks": {"parts": _starters(vocab)}}, sentence))
    return out


def _rule_split(low: str, vocab: Vocabulary) -> tuple[dict[str, Any], dict[str, Any]] | None:
    """(condition, effects) of 'when C, E' / 'E when C', trying each place the comma or 'when' could cut
    (a condition may list settings with commas); a cut where every effect is understood wins."""
    best = None
    lead = re.match(r"^(?:when|if|as soon as) ", low)
    cuts: list[tuple[str, str]] = []
    if lead:
        body = low[lead.end():]
        cuts = [(body[:m.start()], body[m.end():]) for m in re.finditer(r", ", body)]
    else:
        cuts = [(low[m.end():], low[:m.start()]) for m in re.finditer(r" (?:automatically )?(?:when|if|as soon as) ", low)]
    for cond_text, effect_text in cuts:
        cond = parse_condition(cond_text, vocab)
        if not cond:
            continue
        effects = {k: v for k, v in (parse_effects(effect_text, vocab) or {}).items() if not k.startswith("@")}
        if not effects:
            continue
        if _fully(effect_text, vocab):
            return cond, effects
        best = best or (cond, effects)
    return best


def _fully(text: str, vocab: Vocabulary) -> bool:
    """Whether every clause of an effect text is understood."""
    return any(all(parse_effect(piece, vocab) for piece in pieces)
               for pieces in _pieces(_low(text), r",\s+and\s+|,\s+|\s+and\s+"))


def rules(vocab: Vocabulary, found: Sequence[Sentence]) -> list[Proposal]:
    """Automatic behaviour: 'If the door is open and cooking is in progress, cooking pauses'."""
    out = []
    for sentence in found:
        low = _low(sentence.text)
        if re.search(r"\b(?:you|press|turn|hold)\b", low):
            continue  # an action of the user's, not something the appliance does by itself
        found = _rule_split(low, vocab)
        if found is not None:
            out.append(Proposal("rule", {"when": found[0], "set": found[1]}, sentence))
    return out


_TAKE = re.compile(r"^(?:pick up|take|remove) the (?P<obj>.+?) from the (?P<loc>.+)$")
_PLACE = re.compile(r"^(?:place|put|set) the (?P<obj>.+?) (?:in|on|into|onto) the (?P<loc>.+?)(?P<inside> inside the appliance)?$")
_REACH = tuple(re.compile(p) for p in (r"^the (?P<loc>.+?) can only be reached (?:when|while|if) (?P<c>.+)$",
                                        r"^you can (?:only )?reach the (?P<loc>.+?) only (?:when|while|if) (?P<c>.+)$",
                                        r"^you can reach the (?P<loc>.+?) only (?:when|while|if) (?P<c>.+)$"))


@dataclass
class Objects:
    """Things the manual has the user move ('Take the plate from the counter', 'Place the plate on the
    turntable') and the places, with the condition a place can be reached under."""

    objects: dict[str, dict[str, Any]] = field(default_factory=dict)
    locations: dict[str, dict[str, Any]] = field(default_factory=dict)


def read_objects(found: Sequence[Sentence], vocab: Vocabulary) -> Objects:
    """The objects and locations of a manual's loading steps."""
    out = Objects()

    def place(name: str) -> str:
        lid = slug(name)
        out.locations.setdefault(lid, {"id": lid, "name": name})
        return lid

    reach: list[tuple[str, str]] = []
    for sentence in found:
        low = _low(sentence.text)
        taken = _TAKE.match(low)
        placed = _PLACE.match(low)
        if taken and vocab.part_at(taken.group("obj")) is None:
            oid = slug(taken.group("obj"))
            start = place(taken.group("loc"))
            obj = out.objects.setdefault(oid, {"id": oid, "name": taken.group("obj"), "initial": start,
                                               "locations": [start]})
            if start not in obj["locations"]:
                obj["locations"].append(start)
        elif placed and slug(placed.group("obj")) in out.objects:
            obj = out.objects[slug(placed.group("obj"))]
            lid = place(placed.group("loc"))
            if placed.group("inside"):
                out.locations[lid]["inside"] = True
            if lid not in obj["locations"]:
                obj["locations"].append(lid)
        for form in _REACH:
            match = form.match(low)
            if match:
                reach.append((match.group("loc"), match.group("c")))
                break
    for name, cond in reach:
        parsed = parse_condition(cond, vocab)
        if parsed and slug(name) in out.locations:
            out.locations[slug(name)]["access"] = parsed
    return out


_DURATION_BY_PART = tuple(re.compile(p) for p in (
    r"\bthe duration of .+? is set with (?:the )?(?P<p>.+)$",
    r"\bset the time with (?:the )?(?P<p>.+?); .+$",
    r"\bhow long .+? lasts depends on the (?:setting|position) of (?:the )?(?P<p>.+?)(?: \(.*\))?$",
    r"\bthe duration of .+? follows from the (?:setting|position) of (?:the )?(?P<p>.+)$",
))
_DURATION_FIXED = re.compile(r"^.+? (?:always )?(?:lasts|takes) (?:about )?(?P<d>(?:\d+(?:\.\d+)? (?:seconds?|minutes?|hours?)"
                             r"(?:,? (?:and )?)?)+)$")
_DURATION_PIECE = re.compile(r"(\d+(?:\.\d+)?) (seconds?|minutes?|hours?)")
_FINISH = re.compile(r"^when the time is up, (?P<e>.+)$")
_UNITS = {"second": ("s", 1), "seconds": ("s", 1), "s": ("s", 1), "sec": ("s", 1), "minute": ("min", 60),
          "minutes": ("min", 60), "min": ("min", 60), "mins": ("min", 60), "hour": ("h", 3600), "hours": ("h", 3600),
          "h": ("h", 3600)}


def _table_values(part: dict[str, Any], found: Sequence[Section]) -> tuple[str, dict[str, float]] | None:
    """(unit, {node id: value}) from a settings table's rows ('fries 18 minutes default'), every node's."""
    nodes = (part.get("states") or {}).get("nodes", []) or []
    rows: dict[str, tuple[float, int]] = {}
    lines = [_low(line) for section in found for line in section.lines()]
    for node in sorted(nodes, key=lambda n: -len(str(n.get("label", n["id"])))):
        label = re.escape(_low(str(node.get("label", node["id"]))))
        pattern = re.compile(rf"^{label}\s+(?P<n>\d+(?:\.\d+)?)\s*(?P<u>seconds?|sec|minutes?|mins?|hours?|h|s)\b")
        for line in lines:
            match = pattern.match(line)
            if match:
                rows[str(node["id"])] = (float(match.group("n")), _UNITS[match.group("u")][1])
                break
    for node in nodes:  # an Off position has no row in a programme chart: it runs for no time
        if str(node["id"]) not in rows and _low(str(node.get("label", node["id"]))) in ("off", "0", "stop", "o"):
            rows[str(node["id"])] = (0.0, 60)
    if not nodes or len(rows) < len(nodes):
        return None
    scale = min(unit for value, unit in rows.values() if value) if any(v for v, _ in rows.values()) else 60
    unit = next(name for name, size in _UNITS.values() if size == scale)
    return unit, {nid: _plain(value * size / scale) for nid, (value, size) in rows.items()}


def _plain(value: float) -> float | int:
    return int(value) if float(value).is_integer() else round(value, 3)


def read_program(vocab: Vocabulary, found: Sequence[Sentence], sections: dict[str, list[Section]],
                 parts: Sequence[dict[str, Any]]) -> tuple[dict[str, Any], Sentence] | None:
    """The program ('The duration of cooking is set with the time dial', 'Boiling always lasts 4 minutes',
    'When the time is up, the dial returns to 0min'), with the settings' durations put into the part."""
    program: dict[str, Any] = {"status": STATUS}
    where = None
    by_id = {p["id"]: p for p in parts}
    for sentence in found:
        low = _low(sentence.text)
        if "duration" not in program:
            for form in _DURATION_BY_PART:
                match = form.search(low)
                hit = vocab.part_at(match.group("p")) if match else None
                if hit and not hit[1] and _has_durations(by_id[hit[0]], sections.get(hit[0], [])):
                    program["duration"], where = {"part": hit[0]}, sentence
                    break
            fixed = _DURATION_FIXED.match(low)
            if "duration" not in program and fixed:
                pieces = _DURATION_PIECE.findall(fixed.group("d"))
                program["duration"] = {"value": "".join(f"{n}{_UNITS[u][0]}" for n, u in pieces)}
                where = sentence
        finish = _FINISH.match(low)
        if finish and "on_finish" not in program:
            effects = {k: v for k, v in (parse_effects(finish.group("e"), vocab) or {}).items() if not k.startswith("@")}
            if effects:
                program["on_finish"] = {"set": effects}
    return (program, where) if "duration" in program and where is not None else None


def _has_durations(part: dict[str, Any], found: Sequence[Section]) -> bool:
    """Whether the part's settings carry durations (a time scale, or a settings table's values), putting a
    table's values into the part when it has them."""
    states = part.get("states") or {}
    nodes = states.get("nodes", []) or []
    if nodes and all("value" in n for n in nodes) and states.get("unit") in ("s", "min", "h"):
        return True
    table = _table_values(part, found)
    if table is None:
        return False
    unit, values = table
    states["unit"] = unit
    for node in nodes:
        node["value"] = values[str(node["id"])]
    return True


def page_sentences(number: int, text: str, offset: int = 0) -> list[Sentence]:
    """The sentences of a page (or of its text from `offset` on), a heading line standing alone ('Programme
    chart' is no part of the sentence under it)."""
    out: list[Sentence] = []
    start = 0
    block_start = 0
    for line in text.split("\n") + [None]:  # type: ignore[list-item]
        end = start + (len(line) if line is not None else 0)
        if line is None or is_heading(line):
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


# ----- assembly ----------------------------------------------------------------------------------------

LOGIC_PAGE_TYPES = frozenset({"operating_instructions", "control_panel", "programs_settings", "safety",
                              "product_overview"})
_HOLD_ANYWHERE = r"(?:press and hold|hold down|hold) (?:the )?{name} for (?P<dur>\w+) seconds?"


@dataclass
class Logic:
    """The logic layer of a draft: edges and guards per part id, variables, interlocks and rules, each with
    the sentence it came from."""

    edges: dict[str, list[Proposal]] = field(default_factory=dict)
    guards: dict[str, list[Proposal]] = field(default_factory=dict)
    interlocks: list[Proposal] = field(default_factory=list)
    rules: list[Proposal] = field(default_factory=list)
    vocabulary: Vocabulary | None = None
    objects: Objects = field(default_factory=Objects)
    program: tuple[dict[str, Any], Sentence] | None = None


def _unique(proposals: Sequence[Proposal]) -> list[Proposal]:
    seen, out = set(), []
    for proposal in proposals:
        key = repr(sorted(proposal.data.items(), key=str)) + str(proposal.part)
        if key not in seen:
            seen.add(key)
            out.append(proposal)
    return out


def read_logic(parts: Sequence[dict[str, Any]], sections: dict[str, list[Section]], texts: Sequence[str],
               types: Sequence[str], numbers: Sequence[int]) -> Logic:
    """Everything the logic layer reads, before it is put into the draft."""
    logic_pages = [(t, n) for t, kind, n in zip(texts, types, numbers) if kind in LOGIC_PAGE_TYPES]
    vocab = find_vocabulary(parts, [t for t, _ in logic_pages])
    out = Logic(vocabulary=vocab)
    everything = [s for text, number in logic_pages for s in page_sentences(number, text)]
    out.objects = read_objects(everything, vocab)
    vocab.objects = out.objects.objects
    vocab.places = {_low(loc["name"]): lid for lid, loc in out.objects.locations.items()}
    for part in parts:
        found = section_sentences(sections.get(part["id"], []))
        if (part.get("states") or {}).get("type") == "momentary":
            out.edges[part["id"]] = _unique(press_edges(part["id"], vocab, found))
        out.guards[part["id"]] = guards(part["id"], vocab, found)
    out.program = read_program(vocab, everything, sections, parts)
    out.interlocks = _unique(interlocks(vocab, everything))
    out.rules = _unique(rules(vocab, everything))
    return out


def _provenance(sentence: Sentence, by: str) -> dict[str, Any]:
    return {"page": sentence.page, "status": "proposed", "by": by, "span": [sentence.start, sentence.end],
            "quote": sentence.text}


def _fallback_edge(part: dict[str, Any], texts: Sequence[str]) -> dict[str, Any]:
    """A momentary part whose effects were not understood is still pressed (or held, where the manual says
    how long)."""
    for name in (part["name"], *part.get("aliases", [])):
        pattern = re.compile(_HOLD_ANYWHERE.format(name=re.escape(_low(name))))
        for text in texts:
            match = pattern.search(" ".join(text.lower().split()))
            if match:
                return {"action": "hold", "duration": _duration(match) or "3s"}
    return {"action": "press"}


def _verbs_in(text: str) -> set[str]:
    """The edge actions a sentence's verbs name ('The door can be closed (open to closed)': close)."""
    words = set(re.findall(r"[a-z]+", text))
    forms = {**VERB_FORMS, "turning": "rotate", "turn": "rotate", "turned": "rotate", "holding": "hold",
             "held": "hold"}
    return {forms.get(w, w) for w in words}


def apply_logic(parts: list[dict[str, Any]], logic: Logic, texts: Sequence[str], by: str) -> dict[str, Any]:
    """Put the logic into the draft's parts (momentary edges, requires) and return the top-level layers:
    {variables, logic} (empty ones left out)."""
    for part in parts:
        states = part.setdefault("states", {"type": "momentary"})
        if states.get("type") == "momentary":
            read = logic.edges.get(part["id"], [])
            states["edges"] = [dict(p.data, provenance=_provenance(p.sentence, by)) for p in read] or \
                [_fallback_edge(part, texts)]
        for guard in logic.guards.get(part["id"], []):
            edges = states.get("edges", [])
            chosen = edges
            if guard.data["scope"] == "previous" and "after" in guard.data:
                told = [e for e in edges if (e.get("provenance") or {}).get("span", [None])[0] == guard.data["after_at"]
                        and (e.get("provenance") or {}).get("page") == guard.sentence.page]
                verbs = _verbs_in(guard.data["after"])
                chosen = told or [e for e in edges if e.get("action") in verbs] or edges
            for edge in chosen:
                edge["requires"] = {**edge.get("requires", {}), **guard.data["requires"]}
                if guard.data.get("message"):
                    edge.setdefault("message", guard.data["message"])
    vocab = logic.vocabulary
    out: dict[str, Any] = {}
    layers: dict[str, Any] = {}
    if logic.interlocks:
        layers["interlocks"] = [_interlock(k, p, by) for k, p in enumerate(_merge_locks(logic.interlocks))]
    if logic.rules:
        layers["rules"] = [{"id": f"rule_{k + 1}", "when": p.data["when"], "set": p.data["set"],
                            "provenance": _provenance(p.sentence, by)} for k, p in enumerate(logic.rules)]
    if logic.program is not None:
        layers["program"] = logic.program[0]
        finishing = [r for r in layers.get("rules", []) if r["when"] == {STATUS: "finished"}]
        if finishing and "on_finish" not in layers["program"]:
            # 'When toasting has finished, the lever returns to raised' is what the program's end does (as a
            # rule it would race the rule that starts toasting again while the lever is still down)
            layers["program"]["on_finish"] = {"set": dict(finishing[0]["set"])}
            layers["rules"] = [r for r in layers["rules"] if r is not finishing[0]]
            if not layers["rules"]:
                del layers["rules"]
    used = _used_components(parts, layers)
    variables = []
    if STATUS in used:
        values = vocab.status_values if vocab is not None else STATUS_VALUES
        variables.append({"id": STATUS, "name": STATUS, "type": "enum", "values": list(values), "initial": "idle"})
    if vocab is not None:
        variables += [v for vid, v in vocab.variables.items() if vid in used]
    if variables:
        out["variables"] = variables
    if logic.objects.objects:
        out["objects"] = list(logic.objects.objects.values())
        out["locations"] = list(logic.objects.locations.values())
    if layers:
        out["logic"] = layers
    return out


def _merge_locks(locks: Sequence[Proposal]) -> list[Proposal]:
    """Interlocks with the same condition that each name some parts, as one (a manual tells each part's)."""
    merged: dict[str, Proposal] = {}
    for lock in locks:
        key = repr(sorted(lock.data["when"].items(), key=str)) + ("parts" if "parts" in lock.data["blocks"] else repr(lock.data["blocks"]))
        if key in merged and "parts" in lock.data["blocks"]:
            have = merged[key].data["blocks"]["parts"]
            have += [p for p in lock.data["blocks"]["parts"] if p not in have]
        elif key not in merged:
            merged[key] = Proposal(lock.what, {"when": lock.data["when"], "blocks": {
                k: list(v) for k, v in lock.data["blocks"].items()}}, lock.sentence)
    return list(merged.values())


def _interlock(k: int, lock: Proposal, by: str) -> dict[str, Any]:
    return {"id": f"lock_{k + 1}", "when": lock.data["when"], "blocks": lock.data["blocks"],
            "provenance": _provenance(lock.sentence, by)}


def _used_components(parts: Sequence[dict[str, Any]], layers: dict[str, Any]) -> set[str]:
    """Every component a condition or effect of the draft names."""
    used: set[str] = set()
    for part in parts:
        for edge in (part.get("states") or {}).get("edges", []) or []:
            used |= set(edge.get("when") or {}) | set(edge.get("requires") or {})
            for kind in ("set", "inc", "dec"):
                used |= set(((edge.get("effects") or {}).get(kind) or {}))
    for lock in layers.get("interlocks", []):
        used |= set(lock["when"])
    for rule in layers.get("rules", []):
        used |= set(rule["when"]) | set(rule["set"])
    if "program" in layers:
        used |= {STATUS} | set((layers["program"].get("on_finish") or {}).get("set") or {})
    return used
