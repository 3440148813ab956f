"""The part layer from a manual's page texts: callout legends, kinds from each part's description.

A legend is a run of at least `MIN_LEGEND` lines keyed 1, 2, 3, ... or A, B, C, ... in order ("1 oven door",
"2: power button", "3. drip tray", "(4) lid", "5 - start button", "11)Ground coffee button", "A. Cup tray"),
or the same items run together on one line, as column-order text extraction gives them; an item whose
parenthesis is still open when its line ends goes on on the next line. A trailing parenthesis ("(removable)",
"(side)", "(short, normal or long)") is the item's note, not its name. Legends come from the product-overview
pages (all of theirs, in order: a manual often has one for the appliance and one for its control panel), else
from the first page that has one. Items named as lights or indicators are the state layer's (what a panel
shows), not parts. A part's kind comes from the words that describe it ("The time dial (4) is a rotary
dial ...") where a page has them, else from its name; its pages are those that mention it. Every proposal
keeps its evidence: the page, the character span of its legend line(s) and the text there.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field, replace
from typing import Sequence

from mage_cli.collect.draft import slug

MIN_LEGEND = 3
OVERVIEW_LEGEND = 2
# Words that name a part kind.
_KIND_WORDS: tuple[tuple[str, str], ...] = (
    ("handle", "handle"), ("drawer", "drawer"), ("tray", "tray"), ("lid", "lid"), ("door", "door"),
    ("display", "display"), ("dial", "dial"), ("selector", "dial"), ("knob", "knob"), ("switch", "switch"),
    ("lever", "lever"), ("slider", "slider"), ("slide", "slider"), ("key", "key"), ("button", "button"),
    ("control", "dial"),
)
_KEY = r"(?:\d{1,2}|[A-Z])"
_ITEM = re.compile(r"^\s*\(?(" + _KEY + r")\)?(?:[.:)\-–]\s*|\s-\s+|\s+)(?P<name>\S.*?)\s*$")
_INLINE = re.compile(r"(?:(?<=\s)|^)\(?(\d{1,2})\)?[.:)]?\s+(?=[A-Za-z])")
_NOTE = re.compile(r"\s*\([^()]*\)\s*$")
_INDICATOR_WORDS = frozenset({"light", "lights", "lamp", "indicator", "indicators", "led", "leds", "symbol", "icon"})


def _key_value(key: str) -> int:
    """Callout keys in order: 1, 2, ... and A=1, B=2, ... (each kind counts on its own)."""
    return int(key) if key.isdigit() else ord(key) - ord("A") + 1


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
    name = " ".join(raw.split()).strip(" .;:")
    while _NOTE.search(name) and _NOTE.sub("", name):
        name = _NOTE.sub("", name).strip(" .;:,")
    return name


def is_indicator(name: str) -> bool:
    """Whether a legend item names a light or indicator (a thing the panel shows, not a part one works)."""
    words = re.findall(r"[a-z]+", name.lower())
    return bool(words) and words[-1] in _INDICATOR_WORDS


def _lines_with_spans(text: str) -> list[tuple[str, int, int]]:
    out, start = [], 0
    for line in text.split("\n"):
        out.append((line, start, start + len(line)))
        start += len(line) + 1
    return out


def _plausible(name: str) -> bool:
    """Whether a legend item's text can be a part's name: short, with a real word, not a sentence."""
    words = name.split()
    return (0 < len(words) <= 9 and len(name) <= 64 and (name[0].isalnum() or name[0] in "+-–°")
            and any(sum(c.isalpha() for c in w) >= 2 for w in words) and not name.endswith(".")
            and not re.search(r"\b(?:is|are|was|can|will|should|must)\b", name.lower()))


def _items_of_page(text: str, page: int) -> list[tuple[str, str, Evidence]]:
    """Every keyed item line of a page (key, raw name, evidence), continuation lines joined."""
    items: list[tuple[str, str, Evidence]] = []
    lines = _lines_with_spans(text)
    index = 0
    while index < len(lines):
        line, start, end = lines[index]
        index += 1
        inline = _inline_items(line, start, page)
        if len(inline) >= 2:
            items.extend((str(n), name, ev) for n, name, ev in inline)
            continue
        match = _ITEM.match(line)
        if not match:
            items.append(("", "", Evidence(page, (start, end), line)))  # breaks a run
            continue
        raw = match.group("name")
        while raw.count("(") > raw.count(")") and index < len(lines) and len(raw) < 120:
            raw += " " + lines[index][0].strip()  # "(Milk" goes on with "Frother)"
            end = lines[index][2]
            index += 1
        items.append((match.group(1), raw, Evidence(page, (start, end), text[start:end].strip())))
    return items


# Controls read from a key-by-key panel description carry no callout number: their `number` is a negative
# code for the kind the description gave (-1 button, -2 dial, -3 other).
_CONTROL_KINDS = {-1: "button", -2: "dial", -3: "other"}


def _controls(texts: Sequence[str]) -> list[tuple[int, str, Evidence]]:
    """The controls every page describes key by key, as legend items numbered by kind code."""
    from mage_cli.annotate.labels import control_names

    codes = {kind: code for code, kind in _CONTROL_KINDS.items()}
    return [(codes[kind], name, ev) for i, text in enumerate(texts) for name, kind, ev in control_names(text, i + 1)]


def find_legends(text: str, page: int, shortest: int = MIN_LEGEND) -> list[list[tuple[int, str, Evidence]]]:
    """The legends of one page text, in order: each a list of (number, name, evidence) keyed from 1 (A), of
    at least `shortest` items."""
    legends: list[list[tuple[int, str, Evidence]]] = []
    run: list[tuple[int, str, Evidence]] = []
    letters = False

    def close() -> None:
        # a run whose items mostly end in a page number is a table of contents, not a legend
        contents = sum(bool(re.search(r"\s\d{1,3}$", name)) for _, name, _ in run) * 2 >= len(run)
        if len(run) >= shortest and not contents:
            legends.append(list(run))

    for key, raw, evidence in _items_of_page(text, page):
        name = _clean_name(raw) if key else ""
        if not key or not _plausible(name):
            continue  # a line that is no item (a figure's lone callout numbers, a note) does not end a legend
        value, is_letter = _key_value(key), not key.isdigit()
        if run and is_letter == letters and value == run[-1][0] + 1:
            run.append((value, name, evidence))
        elif value == 1:
            close()
            run, letters = [(value, name, evidence)], is_letter
    close()
    return legends


def find_legend(text: str, page: int) -> list[tuple[int, str, Evidence]]:
    """The longest legend of one page text, or []."""
    return max(find_legends(text, page), key=len, default=[])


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
    base = slug(name) or "part"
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


def _aliases(line: str, name: str) -> tuple[str, ...]:
    """Names in the item's parenthesis that read as another name for the part ("Frother (Milk Frother)"),
    not as a note ("(removable)", "(short, normal or long)")."""
    out = []
    for note in re.findall(r"\(([^()]*)\)", " ".join(line.split())):
        words = note.split()
        if 2 <= len(words) <= 4 and not re.search(r"[,;/\d]", note) and all(w[0].isupper() for w in words):
            out.append(note)
    return tuple(a for a in out if a.lower() != name.lower())


def _renumbered(part: ProposedPart, numbers: Sequence[int]) -> ProposedPart:
    def moved(ev: Evidence | None) -> Evidence | None:
        return Evidence(numbers[ev.page - 1], ev.span, ev.text) if ev else None

    return replace(part, pages=tuple(numbers[p - 1] for p in part.pages), evidence=moved(part.evidence),
                   kind_evidence=moved(part.kind_evidence))


def propose_parts(texts: Sequence[str], page_types: Sequence[str] | None = None,
                  numbers: Sequence[int] | None = None) -> list[ProposedPart]:
    """The parts the manual's legends name, in callout order. `texts[i]` is the text of page `numbers[i]`
    (default i+1: a collected manual may keep only some pages); `page_types` (the collect step's) say where
    the legends are (every legend of the product_overview pages)."""
    if numbers is not None:
        return [_renumbered(p, numbers) for p in propose_parts(texts, page_types)]
    overview = [i for i, t in enumerate(page_types or []) if t == "product_overview"]
    # an overview page's legend may be short (a kettle: lid, switch); elsewhere three items make a legend
    legends = [leg for i in overview for leg in find_legends(texts[i], i + 1, OVERVIEW_LEGEND)]
    if page_types is None:  # untyped pages: the first legend anywhere (typed, a step list elsewhere is none)
        for i in range(len(texts)):
            found = find_legend(texts[i], i + 1)
            if found:
                legends = [found]
                break
    if not any(legends) and page_types is not None:
        # no overview page with a legend: a legend under a parts heading anywhere ('PRODUCT DIAGRAM' in a
        # manual typed otherwise), else a labelled figure's bare names (numbered 0: no callouts)
        from mage_cli.annotate.labels import figure_labels, under_parts_heading

        legends = [leg for i in range(len(texts)) for leg in find_legends(texts[i], i + 1)
                   if under_parts_heading(texts[i], leg[0][2].span[0])]
        if not legends:
            legends = [[(0, name, ev) for name, ev in figure_labels(texts[i], i + 1)] for i in range(len(texts))]
    legends = legends + [_controls(texts)]
    taken: set[str] = set()
    seen: set[str] = set()
    parts = []
    for legend in legends:
        for number, name, evidence in legend:
            aliases = _aliases(evidence.text, name)
            mentions = tuple(sorted(set().union(*(_mentions(n, texts) for n in (name, *aliases)))))
            if is_indicator(name) or name.lower() in seen:
                continue
            if kind_of(name) == "other" and not set(mentions) - {evidence.page} and len(texts) > 1 and number > 0:
                continue  # a feature list's item: named nowhere else and no kind of part in its name
            seen.add(name.lower())
            described = _description(name, number, texts) if number > 0 else None
            kind = kind_of(name, described.text if described else "") if number >= 0 else _CONTROL_KINDS[number]
            parts.append(ProposedPart(part_id(name, taken), name, kind, number, mentions or (evidence.page,),
                                      evidence, described, aliases))
    return parts
