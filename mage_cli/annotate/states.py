"""The state layer of one part from what its section says: the settings in order, the first one, how the
part moves between them (press to cycle, turn by clicks, open/close, slide to), with the words read.

Settings are read from the list a manual gives ("You can choose between 100%, 90% and 70%", "The scale
reads 0min, 1min, 2min", "It has two positions, closed and open", "Each time you press ..., the next setting
is selected: A, B, C, and then back to A"), the first setting from "default", "initially", "selected at
first", "when delivered" and the like, else the first listed. A button that cycles wraps when the text says
it goes back to the first; a knob's steps are its clicks ("Each click is 45 degrees"), both ways unless it
"turns clockwise only", round when it has "no end stop". A part with no settings of its own is momentary.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Any, Sequence

from mage_cli.annotate.sections import Section, fold
from mage_cli.collect.draft import slug
from mage_cli.errors import PlanSyntaxError
from mage_cli.plan.values import parse_duration

def _rx(pattern: str) -> re.Pattern[str]:
    """Compiled, case-insensitive, a space outside brackets matching any run of whitespace (PDF text keeps
    the line breaks' spaces)."""
    out, depth = [], 0
    for ch in pattern:
        depth += ch == "[" and not (out and out[-1] == "\\")
        depth -= ch == "]" and depth > 0 and not (out and out[-1] == "\\")
        out.append(r"\s+" if ch == " " and depth == 0 else ch)
    return re.compile("".join(out), re.IGNORECASE)


_END = r"(?=\.(?:\s|$)|;|\s\(default|$)"
_LIST = r"(?P<list>[^;()]+?)"
# (pattern, what it reads); a list pattern's `back` group marks a cycle that wraps.
_LIST_PATTERNS: tuple[tuple[re.Pattern[str], str], ...] = tuple((_rx(p), kind) for p, kind in (
    (r"in this order:\s+" + _LIST + r"(?:,\s+and then back to (?P<back>[^;]+?))?" + _END, "cycle"),
    (r"the next setting is selected:\s+" + _LIST + r"(?:,\s+and then back to (?P<back>[^;]+?))?" + _END, "cycle"),
    (r"selects the next setting \((?P<list>[^)]+)\)(?P<back>,\s+and then back to [^.;]+?)?" + _END, "cycle"),
    (r"in the order\s+" + _LIST + r"(?:,\s+and then back to (?P<back>[^;]+?))?" + _END, "cycle"),
    (r"(?:has|with) two positions,?\s+(?P<list>[^;.]+?\s+and\s+[^;.]+?)" + _END, "binary"),
    (r"two states are\s+(?P<list>[^;.(]+?\s+and\s+[^;.(]+?)\s*(?:\(|" + _END + ")", "binary"),
    (r"it is either\s+(?P<list>[^;.]+?\s+or\s+[^;.]+?)" + _END, "binary"),
    (r"offers \w+ settings:\s+" + _LIST + _END, "settings"),
    (r"available settings are\s+" + _LIST + r"\s*(?:\(|" + _END + ")", "settings"),
    (r"choose between\s+" + _LIST + _END, "settings"),
    (r"positions are marked\s+" + _LIST + _END, "scale"),
    (r"markings:\s+" + _LIST + _END, "scale"),
    (r"(?:the )?scale (?:reads|shows|is marked)\s+" + _LIST + _END, "scale"),
    (r"(?:directly )?to the position you want:\s+" + _LIST + _END, "set"),
    (r"\bmove (?:the [^.;]+? )?to\s+(?P<list>[^.;]+?\s+or\s+[^.;]+?)" + _END, "set"),
    (r"(?:select|choose|set)\s+(?:between\s+|from\s+)?" + _LIST + _END, "loose"),
))
_INITIAL = tuple(_rx(p) for p in (
    r"it is (?P<v>[^.;,()]+?) when the appliance is delivered",
    r"\(initially (?P<v>[^)]+)\)",
    r"the starting position is (?P<v>[^.;]+?)" + _END,
    r"the default setting is (?P<v>[^.;]+?)" + _END,
    r"\(default:\s*(?P<v>[^)]+)\)",
    r";\s*(?P<v>[^;]+?) is selected at first",
    r"it starts at (?P<v>[^.;]+?)" + _END,
    r"its initial position is (?P<v>[^.;]+?)" + _END,
    r"when delivered it is at (?P<v>[^.;]+?)" + _END,
    r"(?:factory|default) setting:?\s+(?:is\s+)?(?P<v>[^.;]+?)" + _END,
))
_ANGLE = _rx(r"(?:each click is|positions are|rotation of)\s+(?P<deg>\d+(?:\.\d+)?)\s*(?:°|degrees?)")
_DIRECTION = _rx(r"\b(?P<dir>anti-?clockwise|counter-?clockwise|clockwise)\b")
_ONE_WAY = _rx(r"\b(?:clockwise|counter-?clockwise|anti-?clockwise) only\b|can only be turned")
_WRAPS = _rx(r"all the way round|no end stop|(?:and )?then back to|continues with|is followed by")
_LOOSE_ITEM = re.compile(r"^(?!(?:a|an|the|to|your|it|press|close|open|turn|push|pull|select|set)\b)\S+(?: \S+){0,2}$",
                         re.IGNORECASE)
_SET_PHRASE = _rx(r"directly to the position you want|\bmove (?:the [^.;]+? )?to [^.;]+? or |\bslide (?:the )?[^.;]+? to ")
_ROUND = _rx(r"all the way round|no end stop|continues with|is followed by")
_NO_WRAP = _rx(r"further presses have no effect")
_NUMBER = re.compile(r"-?\d+(?:\.\d+)?")
_RANGE = _rx(r"(?:can be set|sets the [a-z ]+?|range is)\s*from\s+(?P<lo>-?\d+(?:\.\d+)?)\s+to\s+(?P<hi>-?\d+(?:\.\d+)?)")
# Action verbs a manual uses for each pair of binary positions, and the kinds that move that way.
_BINARY_VERBS: tuple[tuple[frozenset[str], tuple[str, str]], ...] = (
    (frozenset({"closed", "open"}), ("open", "close")),
    (frozenset({"down", "up"}), ("lift", "lower")),
    (frozenset({"in", "out"}), ("pull", "push")),
)
_VERB_PAIRS = (("open", "close"), ("lift", "lower"), ("pull", "push"), ("lift", "push"), ("raise", "lower"))
_BY_KIND = {"door": ("open", "close"), "lid": ("open", "close"), "drawer": ("pull", "push"), "tray": ("pull", "push"),
            "lever": ("pull", "push"), "handle": ("lift", "lower"), "switch": ("toggle", "toggle"),
            "button": ("press", "press"), "key": ("press", "press")}


VERB_FORMS = {"opened": "open", "opening": "open", "closed": "close", "closing": "close", "lifted": "lift",
               "lifting": "lift", "raised": "lift", "raising": "lift", "raise": "lift", "lowered": "lower",
               "lowering": "lower", "pulled": "pull", "pulling": "pull", "pushed": "push", "pushing": "push",
               "pressed": "press", "pressing": "press", "toggled": "toggle", "toggling": "toggle",
               "flipped": "toggle", "flip": "toggle", "slid": "set", "sliding": "set", "slide": "set"}
_VERBS = ("open", "close", "lift", "lower", "pull", "push", "press", "toggle")
_MOVES = tuple(_rx(p) for p in (
    r"(?P<verb>\w+ing) (?:the )?[^.;]*? changes it from (?P<a>[^.;,]+?) to (?P<b>[^.;,()]+?)(?=[.;,]|\s\(|$)",
    r"goes from (?P<a>[^.;,]+?) to (?P<b>[^.;,]+?) when it is (?P<verb>\w+)",
    r"can be (?P<verb>\w+) \((?P<a>[^()]+?) to (?P<b>[^()]+?)\)",
    r"(?:^|[.;:]\s+|\d[.)]\s+)(?P<verb>open|close|lift|lower|pull|push|press|toggle|raise|flip|slide) (?:the )?[^.;()]*?"
    r"\(position: (?P<b>[^)]+)\)",
))
# 'Open the door. Close the door.': the verbs in the order the text gives them, each move's target implied.
_IMPERATIVE = _rx(r"(?:^|[.;:]\s+|\d[.)]\s+)(?P<verb>open|close|lift|lower|pull|push|toggle|raise|flip) the ")


def _verb(word: str) -> str | None:
    word = word.lower()
    verb = VERB_FORMS.get(word, word)
    return verb if verb in _VERBS or verb == "set" else None


def read_moves(text: str, values: Sequence[str]) -> dict[tuple[str | None, str], str]:
    """{(from or None, to): verb} read from sentences such as 'Lifting the lever changes it from lowered to
    raised' or 'Press the light button (position: on)'."""
    by_key = {_key(v): v for v in values}
    out: dict[tuple[str | None, str], str] = {}
    for pattern in _MOVES:
        for match in pattern.finditer(text):
            verb = _verb(match.group("verb"))
            to = by_key.get(_key(match.group("b")))
            start = by_key.get(_key(match.group("a"))) if "a" in match.groupdict() else None
            if verb and to:
                out.setdefault((start, to), verb)
    return out


@dataclass(frozen=True)
class Reading:
    """One thing read from a section: what, the text matched, and its page and span."""

    what: str
    page: int
    span: tuple[int, int]
    text: str


@dataclass
class ProposedStates:
    """A part's proposed state graph and the readings it came from."""

    graph: dict[str, Any]
    readings: list[Reading] = field(default_factory=list)


def split_list(text: str) -> list[str]:
    """'A, B, C and D' / 'A, then B, then C' / 'A or B' -> ['A', 'B', 'C', 'D']; an item's own 'and' stays
    ('top and bottom heat, grill and defrost': the list's conjunction is the last one)."""
    text = " ".join(text.split()).strip(" .:")
    items = [item.strip(" .") for item in re.split(r",\s*(?:(?:and|or|then)\s+)?", text)]
    conjunctions = list(re.finditer(r"\s+(?:and|or|then)\s+(?=\S)", items[-1])) if items else []
    if conjunctions:
        cut = conjunctions[-1]
        items[-1:] = [items[-1][:cut.start()], items[-1][cut.end():]]
    return [item for item in items if item]


def _reading(section: Section, what: str, match: re.Match[str]) -> Reading:
    start, end = match.span()
    return Reading(what, section.page, (section.start + start, section.start + end), match.group(0))


# 'Press this button repeatedly to cycle through the water options:' with the options on the line after,
# apart by two spaces or more ('Cold  Cold & Hot  Hot  Cold'): read on the page's lines, where they end.
_SPACED = re.compile(r"(?:cycle|step|toggle|switch)\s+(?:through|between)\s+(?:the\s+)?[^:.\n]{0,40}?:[ \t]*\r?\n?"
                     r"[ \t]*\[?(?P<list>[^\n\]]+?)\]?[ \t\r]*(?:\n|$)", re.IGNORECASE)


# Between options: two spaces or more, a tab, or an arrow (PDF symbol fonts give private-use code points).
_OPTION_GAP = re.compile(r"\s*[\ue000-\uf8ff→➔➜➝▶►▸]\s*|\s{2,}|\t")


def _spaced_values(sections: Sequence[Section]) -> tuple[list[str], str, Reading] | None:
    for section in sections:
        raw = section.raw or section.text
        for match in _SPACED.finditer(raw):
            values = [v.strip() for v in _OPTION_GAP.split(match.group("list").strip()) if v.strip()]
            wraps = len(values) > 2 and values[-1] == values[0]
            values = values[:-1] if wraps else values
            if len(values) >= 2 and all(len(v) <= 30 for v in values) and len(set(values)) == len(values):
                start, end = match.span()
                reading = Reading("values", section.page, (section.start + start, section.start + end),
                                  fold(raw[start:end]).strip())
                return values, "cycle-wrap" if wraps else "cycle", reading
    return None


def read_values(sections: Sequence[Section]) -> tuple[list[str], str | None, Reading | None]:
    """(the settings in order, how they were listed, the reading) from the first pattern that matches."""
    spaced = _spaced_values(sections)
    if spaced is not None:
        return spaced
    for pattern, kind in _LIST_PATTERNS:
        for section in sections:
            match = pattern.search(section.text)
            if match:
                values = split_list(match.group("list"))
                if kind == "loose" and not all(_LOOSE_ITEM.match(v) for v in values):
                    continue  # 'select a programme, close the door and ...' is a list of steps, not settings
                if len(values) >= 2 and all(len(v) <= 30 for v in values):
                    wraps = kind == "cycle" and bool(match.groupdict().get("back"))
                    return values, ("cycle-wrap" if wraps else kind), _reading(section, "values", match)
    return [], None, None


def read_initial(sections: Sequence[Section], values: Sequence[str]) -> tuple[str | None, Reading | None]:
    """The first setting, when the text names one of `values`."""
    by_key = {_key(v): v for v in values}
    for pattern in _INITIAL:
        for section in sections:
            for match in pattern.finditer(section.text):
                value = by_key.get(_key(match.group("v")))
                if value is not None:
                    return value, _reading(section, "initial", match)
    return None, None


def _key(text: str) -> str:
    return " ".join(text.lower().replace("the ", "").split()).strip(" .")


def _node_ids(values: Sequence[str]) -> list[str]:
    ids: list[str] = []
    for value in values:
        base = slug(value) or "setting"
        candidate, n = base, 2
        while candidate in ids:
            candidate, n = f"{base}_{n}", n + 1
        ids.append(candidate)
    return ids


def _number(label: str) -> float | None:
    found = _NUMBER.search(label)
    return float(found.group(0)) if found else None


_LEADING_UNIT = re.compile(r"^\s*\d+(?:\.\d+)?\s*(h|min|s)(?![a-z])")


_SECONDS = {"h": 3600, "min": 60, "s": 1}


def _duration_unit(label: str) -> str:
    """The unit a time label leads with ('1min30s' -> 'min')."""
    match = _LEADING_UNIT.match(label.lower())
    return match.group(1) if match else "s"


def _durations(values: Sequence[str]) -> list[float] | None:
    """A time scale's settings in the unit of its last one ('0min', '30s', '1min30s' -> 0, 0.5, 1.5 min); None
    unless every setting is a time and one holds two units or a unit other than the last's."""
    if not values or not all(_LEADING_UNIT.match(v.lower()) for v in values):
        return None
    try:
        seconds = [parse_duration(v) for v in values]
    except PlanSyntaxError:
        return None
    compound = any(len(re.findall(r"\d+(?:\.\d+)?\s*[a-z]+", v.lower())) > 1 for v in values)
    if len({_duration_unit(v) for v in values}) == 1 and not compound:
        return None  # one plain unit: the numbers are the values already
    factor = _SECONDS[_duration_unit(values[-1])]
    return [round(x / factor, 6) for x in seconds]


def propose_states(kind: str, sections: Sequence[Section], initial_hint: str | None = None) -> ProposedStates:
    """The proposed `states` of a part of `kind` from its sections (momentary when no settings are read)."""
    values, how, reading = read_values(sections)
    text = " ".join(s.text for s in sections)
    readings = [reading] if reading else []
    if len(values) < 2 or (how == "loose" and kind not in ("dial", "knob", "slider", "button", "switch")):
        return ProposedStates({"type": "momentary"}, readings[:0])
    initial, init_reading = read_initial(sections, values)
    if initial is None and initial_hint is not None:
        initial = next((v for v in values if _key(v) == _key(initial_hint)), None)
    if init_reading:
        readings.append(init_reading)
    ids = _node_ids(values)
    first = ids[values.index(initial)] if initial is not None else ids[0]
    rotary = kind in ("dial", "knob") or bool(re.search(r"\bturn", text, re.IGNORECASE)) and kind not in ("button", "key")
    if how == "set" or kind == "slider" or _SET_PHRASE.search(text):
        graph = _set_graph(values, ids, first)
    elif len(values) == 2 and (how == "binary" or kind in _BY_KIND and not rotary):
        graph = _binary(kind, values, ids, first, text)
    elif rotary:
        graph = _rotary(values, ids, first, text, how == "scale")
    elif kind not in ("button", "key") and _LADDER.search(text):
        graph = _ladder(values, ids, first)
    else:
        wraps = how == "cycle-wrap" or (bool(_WRAPS.search(text)) and not _NO_WRAP.search(text))
        graph = _cycle(values, ids, first, wraps or first != ids[0])  # a cycle that starts midway comes round
    return ProposedStates(graph, readings)


def _nodes(values: Sequence[str], ids: Sequence[str]) -> list[dict[str, Any]]:
    return [{"id": i, "label": v} for i, v in zip(ids, values)]


def _binary(kind: str, values: Sequence[str], ids: Sequence[str], first: str, text: str) -> dict[str, Any]:
    forward: str
    back: str | None
    low = [_key(v) for v in values]
    words = {w for v in low for w in v.split()}
    forward, back = _BY_KIND.get(kind, ("press", "press"))
    a, b = 0, 1
    for pair, verbs in _BINARY_VERBS:
        hit = [next((k for k, v in enumerate(low) if w in v.split()), None) for w in sorted(pair)]
        if pair <= words and None not in hit:
            forward, back = verbs
            # the position the first verb leaves: closed before open, down before up, in before out
            a = hit[0] if verbs[0] in ("open", "lift", "pull") else hit[1]
            b = 1 - a
            break
    else:
        found = [pair for pair in _VERB_PAIRS if re.search(rf"\b{pair[0]}", text, re.I) and re.search(rf"\b{pair[1]}", text, re.I)]
        if found and kind not in ("switch", "button", "key"):
            forward, back = found[0]
        if any(w in ("on",) for w in low[0].split()):
            a, b = 1, 0  # 'on' first in the list: the press from off reaches it
    moves = read_moves(text, values)
    said = [v for v in (_verb(m.group("verb")) for m in _IMPERATIVE.finditer(text)) if v]
    if not moves and said:
        a = ids.index(first)  # the first move a manual tells is the one away from the delivered position
        b = 1 - a
        forward = said[0]
        back = next((v for v in said[1:] if v != forward), back if len(said) > 1 else None)
        if back is None and _reaches(forward, values[a]):  # 'Close the lid.' only: the one move is back to it
            a, b = b, a
    for there, here in ((a, b), (b, a)):
        verb = moves.get((values[there], values[here])) or moves.get((None, values[here]))
        if verb and here == b:
            forward = verb
        elif verb:
            back = verb
    two_way = set(moves.values()) <= {"toggle", "press"}  # one verb both ways: one sentence tells both moves
    if moves and not two_way and all(key[1] == values[b] for key in moves):
        back = None  # the manual tells one move only ('Closing the lid changes it from open to closed')
    if moves and not two_way and all(key[1] == values[a] for key in moves):
        a, b, forward, back = b, a, moves[next(iter(moves))], None
    nodes = _nodes(values, ids)
    edges = [{"from": ids[a], "to": ids[b], "action": forward}]
    if back is not None:
        edges.append({"from": ids[b], "to": ids[a], "action": back})
    return {"type": "binary", "initial": first, "nodes": nodes, "edges": edges}


# The position each verb leaves a part in, by the words of its label.
_TARGET_WORDS = {"open": {"open", "opened"}, "close": {"closed", "shut"}, "lift": {"up", "raised", "lifted", "off"},
                 "lower": {"down", "lowered", "on"}, "pull": {"out", "pulled"}, "push": {"in", "pushed"}}


def _reaches(verb: str, label: str) -> bool:
    """Whether `verb` is the move that ends at the position `label`."""
    return bool(_TARGET_WORDS.get(verb, set()) & set(_key(label).split()))


def _set_graph(values: Sequence[str], ids: Sequence[str], first: str) -> dict[str, Any]:
    edges = [{"from": x, "to": y, "action": "set"} for x in ids for y in ids if x != y]
    return {"type": "discrete", "initial": first, "nodes": _nodes(values, ids), "edges": edges}


_LADDER = _rx(r"\b(?:lift|raise|lower|tilt)")


def _ladder(values: Sequence[str], ids: Sequence[str], first: str) -> dict[str, Any]:
    """Positions one above the other ('tilted down', 'level', 'tilted up'): lift moves up a step, lower down."""
    up_last = any(w in _key(values[-1]).split() for w in ("up", "raised", "high", "top", "open"))
    rise, fall = ("lift", "lower") if up_last else ("lower", "lift")
    edges = []
    for x, y in zip(ids, ids[1:]):
        edges += [{"from": x, "to": y, "action": rise}, {"from": y, "to": x, "action": fall}]
    return {"type": "discrete", "initial": first, "nodes": _nodes(values, ids), "edges": edges}


def _cycle(values: Sequence[str], ids: Sequence[str], first: str, wraps: bool) -> dict[str, Any]:
    pairs = list(zip(ids, ids[1:])) + ([(ids[-1], ids[0])] if wraps else [])
    edges = [{"from": x, "to": y, "action": "press"} for x, y in pairs]
    return {"type": "discrete", "initial": first, "nodes": _nodes(values, ids), "edges": edges}


_TABLE_ANGLE = _rx(r"\bangle\b")


def _table_angles(values: Sequence[str], text: str) -> list[float] | None:
    """Each setting's angle from a settings table with a dial-angle column ('off 0° default oven lamp 36° turn
    36° clockwise ...'): the first angle after each label, in the table's order; None unless every setting has
    one and they rise."""
    header = _TABLE_ANGLE.search(text)
    if not header:
        return None
    cursor, out = header.end(), []
    for label in values:
        match = re.compile(rf"(?<![\w]){re.escape(label)}(?![\w°])(?:[^°]|°[CF]){{0,24}}?(?P<deg>\d+(?:\.\d+)?)\s*°(?![CF])",
                           re.IGNORECASE).search(text, cursor)
        if not match:
            return None
        out.append(float(match.group("deg")))
        cursor = match.end()
    rising = all(b > a for a, b in zip(out, out[1:]))
    return out if rising and out[0] == 0 else None


def _plain(number: float) -> float | int:
    return int(number) if number == int(number) else number


def _rotary(values: Sequence[str], ids: Sequence[str], first: str, text: str, scale: bool) -> dict[str, Any]:
    angle_match = _ANGLE.search(text)
    step = float(angle_match.group("deg")) if angle_match else round(270.0 / max(1, len(values) - 1), 3)
    step = int(step) if step == int(step) else step
    told = _table_angles(values, text)
    angles = [_plain(a) for a in told] if told else [_plain(round(step * k, 3)) for k in range(len(values))]
    directions = [d.group("dir").lower().replace("-", "") for d in _DIRECTION.finditer(text)]
    inc = "counterclockwise" if directions[:1] and directions[0] in ("anticlockwise", "counterclockwise") else "clockwise"
    dec = "clockwise" if inc == "counterclockwise" else "counterclockwise"
    one_way = bool(_ONE_WAY.search(text))
    wraps = bool(_ROUND.search(text))
    durations = _durations(values)  # a time scale in mixed units, read in the last one's
    numbers = durations or [_number(v) for v in values]
    nodes = []
    for k, (node_id, label) in enumerate(zip(ids, values)):
        node: dict[str, Any] = {"id": node_id, "label": label, "angle": angles[k]}
        if scale and None not in numbers:
            node["value"] = int(numbers[k]) if float(numbers[k]).is_integer() else numbers[k]
        nodes.append(node)
    pairs = [(k, k + 1) for k in range(len(ids) - 1)] + ([(len(ids) - 1, 0)] if wraps else [])
    edges = []
    for x, y in pairs:
        turn = _plain(round(angles[y] - angles[x], 3)) if y > x else step
        edges.append({"from": ids[x], "to": ids[y], "action": "rotate", "direction": inc, "angle": turn})
        if not one_way:
            edges.append({"from": ids[y], "to": ids[x], "action": "rotate", "direction": dec, "angle": turn})
    numeric = scale and None not in numbers
    graph: dict[str, Any] = {"type": "continuous" if numeric else "discrete"}
    if numeric:
        unit = _duration_unit(values[-1]) if durations else re.sub(r"[-\d.\s]+", "", values[-1]) or None
        if unit:
            graph["unit"] = unit
    graph.update({"initial": first, "nodes": nodes, "edges": edges})
    return graph
