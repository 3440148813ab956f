"""Part names a manual gives without callout numbers: a control panel described key by key ("POWER/CLOCK" then
"Press to select microwave power level."), and a figure labelled with bare names under a heading such as
"Description of parts" ("Lid", "Detergent box", "Fabric softener / dispenser" wrapped over two lines).

A control is a short capitalised name (one line, or two when the name wraps: "START/PAUSE / BUTTON"), with
its description right after it on the same or the next line, in a control-panel section (from a heading that
says so to the next heading that is no control), or anywhere when the name itself says it is a button, key,
knob, dial or switch. A figure label is a short noun phrase line in a labelled-figure section that is not
part of a sentence. Both keep the line(s) read as evidence.
"""

from __future__ import annotations

import re
from typing import Iterator

from mage_cli.annotate.parts import Evidence

_CONTROL_SECTION = re.compile(r"^\s*(?:the\s+)?(?:control\s+panel|controls|operating\s+panel|control\s+buttons|"
                              r"buttons\s+and\s+controls|keys)\s*:?\s*$", re.IGNORECASE)
_FIGURE_SECTION = re.compile(r"^\s*(?:\d+\s+)?(?:description\s+of\s+(?:the\s+)?parts?|parts?\s+description|product\s+description|"
                             r"parts\s+and\s+features|parts\s+identification|names\s+of\s+parts|appliance\s+description|"
                             r"product\s+diagram|product\s+overview|overview)\s*:?\s*$", re.IGNORECASE)
_CAPS_NAME = re.compile(r"^(?P<name>[A-Z0-9][A-Z0-9/+&.\-’' ]{1,38}?)(?:\s*\((?P<note>[^)]*)\))?(?:\s+(?P<rest>[A-Z][a-z].*))?$")
_VERB_START = re.compile(r"^(?:press|turn|use|touch|hold|select|set|rotate|push|slide|pull|switch|lift|open|close|"
                         r"start|stop)\b", re.IGNORECASE)
_CONTROL_WORD = re.compile(r"\b(?:BUTTON|KEY|KNOB|DIAL|SWITCH|SELECTOR|LEVER)S?\b")
_SHOWN_WORD = re.compile(r"\b(?:DISPLAY|LAMP|LAMPS|INDICATOR|INDICATORS|LIGHT|LIGHTS|CHECK|FUNCTION|MODE|SYMBOL|ICON)\b")


def _lines(text: str) -> list[tuple[str, int, int]]:
    out, start = [], 0
    for line in text.split("\n"):
        out.append((line.rstrip("\r"), start, start + len(line.rstrip("\r"))))
        start += len(line) + 1
    return out


def _caps(line: str) -> re.Match[str] | None:
    stripped = line.strip()
    match = _CAPS_NAME.match(stripped)
    if not match or sum(c.isalpha() for c in match.group("name")) < 3:
        return None
    return match


def control_names(text: str, page: int) -> Iterator[tuple[str, str, Evidence]]:
    """(name as printed, a kind hint, evidence) for each control a page describes key by key."""
    lines = _lines(text)
    in_panel = False
    index = 0
    while index < len(lines):
        line, start, end = lines[index]
        if _CONTROL_SECTION.match(line):
            in_panel, index = True, index + 1
            continue
        match = _caps(line)
        if match is None:
            index += 1
            continue
        name, rest = match.group("name").strip(), match.group("rest")
        stop, used = end, 1
        nxt = lines[index + 1][0].strip() if index + 1 < len(lines) else ""
        if not rest and _caps(nxt) is not None and _caps(nxt).group("rest") is None and \
                _CONTROL_WORD.fullmatch(_caps(nxt).group("name").strip()):
            name += " " + _caps(nxt).group("name").strip()  # 'START/PAUSE' wrapped before 'BUTTON'
            stop, used = lines[index + 1][2], 2
            nxt = lines[index + used][0].strip() if index + used < len(lines) else ""
        description = rest or nxt
        named_control = bool(_CONTROL_WORD.search(name))
        verb = bool(_VERB_START.match(description or ""))
        if _SHOWN_WORD.search(name) and not named_control:
            index += used  # a display or lamp: what the panel shows is the state layer's
            continue
        if (in_panel and verb) or (named_control and description and not description.isupper()):
            kind = "dial" if re.search(r"dial|knob", f"{name} {match.group('note') or ''}", re.IGNORECASE) else \
                "button" if named_control or verb else "other"
            yield _title(name), kind, Evidence(page, (start, stop), text[start:stop].strip())
        elif in_panel and not verb:
            in_panel = False  # a heading that is no control ends the panel's section
        index += used


def _title(name: str) -> str:
    """'PROGRAMS SELECTION BUTTON' -> 'Programs selection button'; names with a slash stay as printed."""
    name = " ".join(name.split()).strip(" .")
    if "/" in name or not re.search(r"[A-Z]{2}", name):
        return name
    return name[:1] + name[1:].lower()


def figure_labels(text: str, page: int) -> Iterator[tuple[str, Evidence]]:
    """(label, evidence) for each bare name of a labelled figure under a parts heading."""
    lines = _lines(text)
    section = next((i for i, (line, _, _) in enumerate(lines) if _FIGURE_SECTION.match(line)), None)
    if section is None:
        return
    index = section + 1
    while index < len(lines):
        line, start, end = lines[index]
        block, stop = line.strip(), end
        index += 1
        while index < len(lines) and lines[index][0].strip()[:1].islower():
            block += " " + lines[index][0].strip()  # a label or a sentence wrapped onto the next line
            stop = lines[index][2]
            index += 1
        if _is_label(block):
            yield " ".join(block.split()), Evidence(page, (start, stop), text[start:stop].strip())


def under_parts_heading(text: str, offset: int, lines_back: int = 3) -> bool:
    """Whether one of the few lines before `offset` is a parts heading ('PRODUCT DIAGRAM', 'Parts')."""
    before = [line for line in text[:offset].split("\n")[:-1] if line.strip()][-lines_back:]
    return any(_FIGURE_SECTION.match(line) for line in before)


_NOT_LABELS = frozenset({"legend", "key", "parts", "parts and controls", "controls", "figure", "fig", "diagram",
                         "description", "overview", "components", "accessories", "front", "back", "top", "side"})


def _is_label(block: str) -> bool:
    words = block.split()
    if " ".join(words).lower().strip(" :") in _NOT_LABELS or re.match(r"^(?:fig\.?|figure)\s", block, re.IGNORECASE):
        return False  # the figure's own caption words
    return (0 < len(words) <= 5 and block[:1].isupper() and not block.isupper() and not block.endswith((".", ":", "!"))
            and not _VERB_START.match(block) and not re.search(r"\d{2,}|_|\.indd|©", block)
            and not re.search(r"\b(?:is|are|be|will|can|must|should|make|see)\b", block.lower()))
