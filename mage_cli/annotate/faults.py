"""Guards read from a troubleshooting table: a row 'The pulse key does not respond | The power head is raised |
Lower the power head' says the pulse key is locked while the head is raised.

A table's text layer runs its cells together ('The pulse key does not respond The power head is raised Lower
the power head'), so the cause is the longest run of words after the fault that the vocabulary understands as
a condition and that ends where a cell starts (a capital letter, or the end of the row).
"""

from __future__ import annotations

import re
from typing import Any, Sequence

from mage_cli.annotate.logic import Proposal
from mage_cli.annotate.vocabulary import Sentence, Vocabulary, lowered, parse_condition

FAULT_PAGE_TYPES = frozenset({"troubleshooting"})


# the longest cause this reads, in words ('the espresso cup is in the cup grid and the door is open')
_MAX_CAUSE_WORDS = 16


_FAULT = re.compile(r"\s(?:does|do)\s+not\s+(?:respond|work|move|turn)\b\s*", re.IGNORECASE)


# the most words a part's name takes before its fault ('the temperature - button')
_MAX_NAME_WORDS = 6


def _faulty_part(text: str, at: int, vocab: Vocabulary) -> tuple[str, int] | None:
    """The part named just before `text[at:]` ('... circuit breaker The pulse key' -> pulse_key) and where
    its name starts."""
    words = list(re.finditer(r"\S+", text[max(0, at - 80):at]))[-_MAX_NAME_WORDS:]
    base = max(0, at - 80)
    for word in words:  # the longest name first
        found = vocab.part_at(lowered(text[base + word.start():at]))
        if found is not None and not found[1]:
            return found[0], base + word.start()
    return None


def _cause(text: str, at: int, stop: int, vocab: Vocabulary) -> tuple[dict[str, Any], int] | None:
    """The condition told from `text[at:stop]` on, and where its words end; None when none is understood."""
    words = list(re.finditer(r"\S+", text[at:stop]))[:_MAX_CAUSE_WORDS + 1]
    best = None
    for k in range(1, min(len(words), _MAX_CAUSE_WORDS) + 1):
        ends_cell = k == len(words) or words[k].group()[:1].isupper()
        if not ends_cell:
            continue
        end = at + words[k - 1].end()
        cond = parse_condition(text[at:end], vocab)
        if cond:
            best = (cond, end)
    return best


_PUT = re.compile(r"^(?:place|put|fit|insert|lock|return|set|stand) (?:the )?(?P<o>.+?) (?:back )?"
                  r"(?:on|in|into|onto|at|under) (?:the )?(?P<p>[a-z][a-z -]*?)(?: first)?(?: \(.*)?$")


def _needed_place(cause: dict[str, Any], remedy: str, vocab: Vocabulary) -> dict[str, Any] | None:
    """'The portafilter is on the counter | Place the portafilter on the group head': the part needs the
    object at the remedy's place, not merely away from the cause's (a held portafilter is neither)."""
    if len(cause) != 1:
        return None
    oid = next(iter(cause))
    if oid not in vocab.objects:
        return None
    match = _PUT.match(lowered(remedy.split(";")[0]))
    if not match or lowered(match.group("o")) != lowered(vocab.objects[oid]["name"]):
        return None
    place = vocab.places.get(lowered(match.group("p")))
    return {oid: {"not": place}} if place is not None else None


def fault_locks(vocab: Vocabulary, texts: Sequence[str], types: Sequence[str],
                numbers: Sequence[int]) -> list[Proposal]:
    """Interlocks {when, blocks: {parts}} from the rows of the troubleshooting pages whose fault is a part
    that does not respond and whose cause the vocabulary reads as a condition."""
    out: list[Proposal] = []
    for text, kind, number in zip(texts, types, numbers):
        if kind not in FAULT_PAGE_TYPES:
            continue
        flat = re.sub(r"\s", " ", text)  # same length: offsets stay those of the page text
        faults = list(_FAULT.finditer(flat))
        for k, fault in enumerate(faults):
            found = _faulty_part(flat, fault.start(), vocab)
            if found is None:
                continue
            stop = faults[k + 1].start() if k + 1 < len(faults) else len(flat)
            cause = _cause(flat, fault.end(), stop, vocab)
            if cause is None:
                continue
            cond, end = cause
            if found[0] in cond:
                continue  # 'the door does not respond: the door is locked' is the part's own state
            cond = _needed_place(cond, flat[end:stop], vocab) or cond
            start = found[1]
            out.append(Proposal("interlock", {"when": cond, "blocks": {"parts": [found[0]]}},
                                Sentence(number, start, end, " ".join(flat[start:end].split()))))
    return out


def new_locks(locks: Sequence[Proposal], guards: dict[str, list[Proposal]],
              known: Sequence[Proposal]) -> list[Proposal]:
    """The fault-table locks that tell something the operating pages did not: a part whose own guards or
    interlocks already name the cause's components was described there, and more precisely."""
    out = []
    for lock in locks:
        pid = lock.data["blocks"]["parts"][0]
        named = set(lock.data["when"])
        told = any(named & set(g.data["requires"]) for g in guards.get(pid, []))
        told = told or any(named & set(i.data["when"]) and pid in i.data["blocks"].get("parts", [pid])
                           for i in known)
        if not told:
            out.append(lock)
    return out
