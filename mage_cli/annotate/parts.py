"""The part layer from a manual's page texts: numbered callout legends, kinds from each part's description.

A legend is a run of at least `MIN_LEGEND` lines numbered 1, 2, 3, ... in order ("1 oven door", "2: power
button", "3. drip tray", "(4) lid", "5 - start button"), or the same items run together on one line, as
column-order text extraction gives them. The first legend of the product-overview pages names the parts
(any page when none of those has one). A part's kind comes from the words that describe it ("The time dial
(4) is a rotary dial ...") where a page has them, else from its name; its pages are those that mention it.
Every proposal keeps its evidence: the page, the character span of its legend line and the text there.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from typing import Sequence

MIN_LEGEND = 3
PART_KINDS = ("door", "lid", "button", "knob", "dial", "switch", "lever", "slider", "drawer", "handle", "key",
              "display", "tray", "other")
# Words that name a part kind.
_KIND_WORDS: tuple[tuple[str, str], ...] = (
    ("handle", "handle"), ("drawer", "drawer"), ("tray", "tray"), ("lid", "lid"), ("door", "door"),
    ("display", "display"), ("dial", "dial"), ("selector", "dial"), ("knob", "knob"), ("switch", "switch"),
    ("lever", "lever"), ("slider", "slider"), ("slide", "slider"), ("key", "key"), ("button", "button"),
    ("control", "dial"),
)
_ITEM = re.compile(r"^\s*\(?(\d{1,2})\)?(?:[.:)\-–]|\s-)?\s+(?P<name>\S.*?)\s*$")
_INLINE = re.compile(r"(?:(?<=\s)|^)\(?(\d{1,2})\)?[.:)]?\s+(?=[A-Za-z])")
_WHERE = re.compile(r"\s*\((?:top|side|front|back|rear|inside|left|right|bottom|underneath)[^)]*\)\s*$", re.I)


@dataclass(frozen=True)
class Evidence:
    """Where a proposal was read: 1-based page, [start, end) characters of the page text, and that text."""

    page: int
    span: tuple[int, int]
    text: str


@dataclass(frozen=True)
class ProposedPart:
    """A part read from the manual: id, name, kind, callout number, mentioning pages and evidence."""

    id: str
    name: str
    kind: str
    number: int
    pages: tuple[int, ...]
    evidence: Evidence
    kind_evidence: Evidence | None = None
    aliases: tuple[str, ...] = field(default_factory=tuple)


def _clean_name(raw: str) -> str:
    name = _WHERE.sub("", raw).strip(" .;:")
    return " ".join(name.split())


def _lines_with_spans(text: str) -> list[tuple[str, int, int]]:
    out, start = [], 0
    for line in text.split("\n"):
        out.append((line, start, start + len(line)))
        start += len(line) + 1
    return out


def _plausible(name: str) -> bool:
    words = name.split()
    return (0 < len(words) <= 6 and len(name) <= 48 and (name[0].isalnum() or name[0] in "+-–°")
            and any(c.isalpha() for c in name) and not name.endswith("."))


def find_legend(text: str, page: int) -> list[tuple[int, str, Evidence]]:
    """The longest numbered legend of one page text: (number, name, evidence) from 1 up, or []."""
    best: list[tuple[int, str, Evidence]] = []
    run: list[tuple[int, str, Evidence]] = []
    for line, start, end in _lines_with_spans(text):
        items = _inline_items(line, start, page)
        if len(items) < 2:
            match = _ITEM.match(line)
            items = [(int(match.group(1)), _clean_name(match.group("name")), Evidence(page, (start, end), line.strip()))] \
                if match and _plausible(_clean_name(match.group("name"))) else []
        for item in items:
            if item[0] == (run[-1][0] + 1 if run else 1):
                run.append(item)
            elif item[0] == 1:
                run = [item]
            else:
                run = []
            if len(run) > len(best):
                best = list(run)
    return best if len(best) >= MIN_LEGEND else []


def _inline_items(line: str, start: int, page: int) -> list[tuple[int, str, Evidence]]:
    """Numbered items run together on one line ("1 Cup tray 2 Drip tray 3 Lid"), when they count up."""
    marks = list(_INLINE.finditer(line))
    if len(marks) < 2:
        return []
    items = []
    for i, mark in enumerate(marks):
        stop = marks[i + 1].start() if i + 1 < len(marks) else len(line)
        name = _clean_name(line[mark.end():stop])
        if not _plausible(name):
            return []
        items.append((int(mark.group(1)), name, Evidence(page, (start + mark.start(), start + stop), line[mark.start():stop].strip())))
    numbers = [n for n, _, _ in items]
    return items if numbers == list(range(numbers[0], numbers[0] + len(numbers))) else []


def _kinds_in(text: str) -> list[str]:
    words = re.findall(r"[a-z0-9]+", text.lower())
    kinds = dict(_KIND_WORDS)
    out = []
    for i, word in enumerate(words):
        kind = kinds.get(word) or kinds.get(word.rstrip("s"))
        if kind == "switch" and "rotary" in words[max(0, i - 2):i]:
            kind = "dial"  # a rotary switch turns through positions
        elif kind == "key" and not any(w.isdigit() or w in ("number", "digit") for w in words[max(0, i - 2):i]):
            kind = "button"  # "start/pause key" is a button; keypad keys carry their digit
        if kind:
            out.append(kind)
    return out


def kind_of(name: str, description: str = "") -> str:
    """The HAG part kind that `description` (the words after "is a": its first kind word, "a push button
    under the door") or else `name` (its last kind word: "door handle") says."""
    described = _kinds_in(description)
    if described:
        return described[0]
    named = _kinds_in(name)
    return named[-1] if named else "other"


def part_id(name: str, taken: set[str]) -> str:
    """A HAG id (lowercase letters, digits, _) for `name`, unique among `taken`."""
    base = re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_") or "part"
    if base[0].isdigit():
        base = "part_" + base
    candidate, n = base, 2
    while candidate in taken:
        candidate, n = f"{base}_{n}", n + 1
    taken.add(candidate)
    return candidate


def _description(name: str, number: int, texts: Sequence[str]) -> Evidence | None:
    """The first "<name> (<number>) is a ..." (or "<name> is a ...") phrase of the pages."""
    pattern = re.compile(r"\b" + re.escape(name) + r"(?:\s*\(\s*(?:item\s*)?" + str(number) + r"\s*\))?\s+is\s+an?\s+([^.;:]{2,80})", re.I)
    for index, text in enumerate(texts):
        match = pattern.search(text)
        if match:
            return Evidence(index + 1, (match.start(1), match.end(1)), match.group(1))
    return None


def _mentions(name: str, texts: Sequence[str]) -> tuple[int, ...]:
    pattern = re.compile(r"\b" + re.escape(name).replace(r"\ ", r"\s+") + r"\b", re.I)
    return tuple(i + 1 for i, text in enumerate(texts) if pattern.search(text))


def propose_parts(texts: Sequence[str], page_types: Sequence[str] | None = None) -> list[ProposedPart]:
    """The parts the manual's legend names, in callout order. `texts[i]` is page i+1's text; `page_types`
    (the collect step's) says where to look first (product_overview pages)."""
    order = list(range(len(texts)))
    if page_types is not None:
        order.sort(key=lambda i: (page_types[i] != "product_overview", i))
    legend: list[tuple[int, str, Evidence]] = []
    for i in order:
        legend = find_legend(texts[i], i + 1)
        if legend:
            break
    taken: set[str] = set()
    parts = []
    for number, name, evidence in legend:
        described = _description(name, number, texts)
        kind = kind_of(name, described.text if described else "")
        parts.append(ProposedPart(part_id(name, taken), name, kind, number, _mentions(name, texts) or (evidence.page,),
                                  evidence, described))
    return parts
