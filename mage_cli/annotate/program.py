"""The program: how long the activity runs ("The duration of cooking is set with the time dial", a settings
table's Value column, "Toasting always lasts 3 minutes 30 seconds") and what its end does ("When the time is
up, the dial returns to 0min"); the settings' durations go into the part that times it."""

from __future__ import annotations

import re
from typing import Any, Sequence

from mage_cli.annotate.sections import Section
from mage_cli.annotate.vocabulary import STATUS, Sentence, Vocabulary, lowered, plain_number, parse_effects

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
    lines = [lowered(line) for section in found for line in section.lines()]
    for node in sorted(nodes, key=lambda n: -len(str(n.get("label", n["id"])))):
        label = re.escape(lowered(str(node.get("label", node["id"]))))
        pattern = re.compile(rf"^{label}\s+(?P<n>\d+(?:\.\d+)?)\s*(?P<u>seconds?|sec|minutes?|mins?|hours?|h|s)\b")
        for line in lines:
            match = pattern.match(line)
            if match:
                rows[str(node["id"])] = (float(match.group("n")), _UNITS[match.group("u")][1])
                break
    for node in nodes:  # an Off position has no row in a programme chart: it runs for no time
        if str(node["id"]) not in rows and lowered(str(node.get("label", node["id"]))) in ("off", "0", "stop", "o"):
            rows[str(node["id"])] = (0.0, 60)
    if not nodes or len(rows) < len(nodes):
        return None
    scale = min(unit for value, unit in rows.values() if value) if any(v for v, _ in rows.values()) else 60
    unit = next(name for name, size in _UNITS.values() if size == scale)
    return unit, {nid: plain_number(value * size / scale) for nid, (value, size) in rows.items()}


def read_program(vocab: Vocabulary, found: Sequence[Sentence], sections: dict[str, list[Section]],
                 parts: Sequence[dict[str, Any]]) -> tuple[dict[str, Any], Sentence] | None:
    """The program ('The duration of cooking is set with the time dial', 'Boiling always lasts 4 minutes',
    'When the time is up, the dial returns to 0min'), with the settings' durations put into the part."""
    program: dict[str, Any] = {"status": STATUS}
    where = None
    by_id = {p["id"]: p for p in parts}
    for sentence in found:
        low = lowered(sentence.text)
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
    if "duration" not in program:
        timed = _entered_time(vocab, found)
        if timed is not None:
            program["duration"], where = {"variable": timed[0]}, timed[1]
    return (program, where) if "duration" in program and where is not None else None


def _entered_time(vocab: Vocabulary, found: Sequence[Sentence]) -> tuple[str, Sentence] | None:
    """The time typed on a keypad that the activity then runs for ('Enter the cooking time with the number
    keys, then start cooking'): the one duration variable with a keypad entry, and the sentence telling it."""
    keyed = [v for v in vocab.variables.values() if v["type"] == "duration" and v.get("entry")]
    if len(keyed) != 1:
        return None
    name = lowered(keyed[0]["name"])
    told = next((s for s in found if re.search(rf"\benter the {re.escape(name)}\b", lowered(s.text))), None)
    return (keyed[0]["id"], told) if told is not None else None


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
