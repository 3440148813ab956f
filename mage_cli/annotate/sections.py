"""Where a manual talks about each part: the run of text under a heading that names it.

Operating pages give each control its own section ("Power level button - item 3", "The timer knob"); the
section runs to the next heading-like line, over a page break when it does not end on its page (a running
header and a page footer in between are skipped). Text keeps its page offsets: a line break is replaced by
a space, one character for one, so a match's span in the folded text is its span on the page.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

SECTION_PAGE_TYPES = frozenset({"operating_instructions", "control_panel", "programs_settings", "product_overview"})
_FOOTER = re.compile(r"^\s*(page\s+\d+(\s+of\s+\d+)?\b.*|\d{1,3}\s*)$", re.IGNORECASE)
_HEADING = re.compile(r"^[A-Z][^.!?:;]*$")
# Pages whose sections hold tables: a column header ('Setting Value How to select') looks like a heading, so
# only the next part's heading ends a section there.
TABLE_PAGE_TYPES = frozenset({"programs_settings"})
_TABLE_ROW = re.compile(r"(?:^|\s)\d+(?:[.,]\d+)?\s*(?:min|minutes?|hours?|h|s|sec|seconds?|°c?|%|kg|g|ml|l)(?:\s|$)",
                        re.IGNORECASE)  # 'Eco 3 hours', not 'Start/+30s button'
_NUMBERING = re.compile(r"^(?:\(?\d{1,2}[.)]?|[A-Za-z][.)])\s+")  # numbered headings: '1. Door', 'A) Lid'



@dataclass(frozen=True)
class Section:
    """The text about one part: the page, [start, end) characters of that page's text, and the text with
    line breaks as spaces (same length)."""

    part_id: str
    page: int
    start: int
    end: int
    text: str
    raw: str = ""

    def lines(self) -> list[str]:
        """The section's lines as the page has them (table rows stay rows)."""
        return [line.strip("\r") for line in (self.raw or self.text).split("\n") if line.strip()]


def fold(text: str) -> str:
    """Line breaks as spaces, one for one (offsets stay those of the page)."""
    return text.replace("\r", " ").replace("\n", " ")


def _lines(text: str) -> list[tuple[int, int, str]]:
    out, start = [], 0
    for line in text.split("\n"):
        out.append((start, start + len(line), line))
        start += len(line) + 1
    return out


def is_heading(line: str, following: str = "") -> bool:
    """A short line that does not end or carry a sentence: the shape of a section heading (and not a line
    whose sentence goes on in `following`, the next line, in lower case: 'changes it from pushed' / 'in to ...')."""
    if following.strip()[:1].islower():
        return False
    stripped = _NUMBERING.sub("", " ".join(line.split()))
    if _TABLE_ROW.search(stripped) or re.search(r"\S {2,}\S.*\S {2,}\S", line.strip()):
        return False  # a table row, or options set apart by spaces ('Cold  Cold & Hot  Hot')
    words = stripped.split()
    if words and words[-1].lower() in _GOES_ON:
        return False  # a line broken mid-sentence ('The shelf can only be reached when the')
    return 2 < len(stripped) <= 60 and len(words) <= 10 and bool(_HEADING.match(stripped))


# words a heading does not end with but a wrapped line of a sentence does
_GOES_ON = frozenset({"the", "a", "an", "and", "or", "of", "to", "when", "while", "if", "with", "for", "at", "by",
                      "from", "is", "are", "be", "that", "than", "your", "its", "until", "unless"})


def heading_part(line: str, names: Sequence[tuple[str, str]]) -> str | None:
    """The part whose name (or alias) a heading line starts with, the longest name first."""
    whole = " ".join(line.lower().split())
    for low in (_NUMBERING.sub("", whole), whole):  # '1 pad - item 6': a name may start with a digit
        low = re.sub(r"^(the|your)\s+", "", low)
        for name, pid in names:
            if low.startswith(name) and (len(low) == len(name) or not low[len(name)].isalnum()):
                return pid
    return None


def _caps_heading(line: str, following: str, names: Sequence[tuple[str, str]]) -> str | None:
    """The part a control-panel entry in capitals starts with: its name in capitals opening the line, the
    description after it ('POWER BUTTON Press ...'), or over two lines ('WATER SUPPLY' / 'BUTTON')."""
    stripped = line.strip()
    if not stripped[:3].isupper():
        return None
    for joined in (stripped, stripped + " " + following.strip()):
        low = " ".join(joined.split())
        for name, pid in names:
            if low.lower().startswith(name) and low[:len(name)].isupper() and \
                    (len(low) == len(name) or not low[len(name)].isalnum()):
                return pid
    return None


def part_sections(texts: Sequence[str], types: Sequence[str], numbers: Sequence[int],
                  names: Sequence[tuple[str, str]]) -> dict[str, list[Section]]:
    """Each part's sections on the operating pages; `names`: (lowercase name or alias, part id) pairs."""
    ordered = sorted(names, key=lambda item: -len(item[0]))
    out: dict[str, list[Section]] = {}
    current: str | None = None
    for text, page_type, number in zip(texts, types, numbers):
        if page_type not in SECTION_PAGE_TYPES:
            current = None
            continue
        lines = _lines(text)
        start = None
        first_text_line = next((i for i, (_, _, line) in enumerate(lines) if line.strip()), None)
        skip = -1
        for index, (begin, end, line) in enumerate(lines):
            if not line.strip() or _FOOTER.match(line) or index == skip:
                continue
            caps = _caps_heading(line, lines[index + 1][2] if index + 1 < len(lines) else "", ordered) \
                if line[:1].isupper() and line.strip()[:3].isupper() else None
            if caps is not None:  # 'POWER BUTTON Press this button ...', 'START/PAUSE' + 'BUTTON'
                if current is not None and start is not None:
                    out.setdefault(current, []).append(_section(current, number, text, start, begin))
                current, start = caps, begin
                if _caps_heading(line, "", ordered) is None:
                    skip = index + 1  # the name's second line is no heading of its own
                continue
            # the page's first line may be a running header over the last page's sentence going on
            following = lines[index + 1][2] if index + 1 < len(lines) and index != first_text_line else ""
            if not is_heading(line, following) and not _digit_named(line, ordered):
                if current is not None and start is None:
                    start = begin
                continue
            pid = heading_part(line, ordered)
            if pid is None and index == first_text_line and current is not None:
                continue  # a running header: the section goes on from the last page
            if pid is None and page_type in TABLE_PAGE_TYPES and current is not None:
                continue
            if current is not None and start is not None:
                out.setdefault(current, []).append(_section(current, number, text, start, begin))
            current, start = pid, (begin if pid is not None else None)
        if current is not None and start is not None:
            out.setdefault(current, []).append(_section(current, number, text, start, len(text)))
    return out


def _digit_named(line: str, names: Sequence[tuple[str, str]]) -> bool:
    """A heading naming a part whose name starts with a digit ('1 pad - item 6'), which the numbering rule of
    `is_heading` would read as '1' + 'pad - item 6'."""
    stripped = " ".join(line.split())
    return bool(re.match(r"^\d+ [a-z]", stripped)) and not re.search(r"[.!?;]", stripped) and \
        len(stripped.split()) <= 8 and heading_part(stripped, names) is not None


def _section(pid: str, page: int, text: str, start: int, end: int) -> Section:
    return Section(pid, page, start, end, fold(text[start:end]), text[start:end])
