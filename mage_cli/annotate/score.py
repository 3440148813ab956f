"""Scores of proposed parts against a reference HAG's: precision, recall and F1 over a one-to-one matching
of names (exact after case and spacing, else by shared words), and kind accuracy over the matched pairs."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

_STOP = frozenset({"the", "a", "an", "of", "for", "and", "or", "to", "with", "in", "on"})
MIN_OVERLAP = 0.5  # Jaccard share of content words for two different names to be the same part


def _words(name: str) -> frozenset[str]:
    return frozenset(w for w in re.findall(r"[a-z0-9]+", name.lower()) if w not in _STOP)


def name_similarity(a: str, b: str) -> float:
    """1.0 for the same name (case and spacing aside), else the Jaccard share of their content words."""
    if " ".join(a.lower().split()) == " ".join(b.lower().split()):
        return 1.0
    wa, wb = _words(a), _words(b)
    return len(wa & wb) / len(wa | wb) if wa and wb else 0.0


@dataclass(frozen=True)
class PartScore:
    """How proposals compare with the reference: the matched pairs (proposed, reference) and what is left."""

    matched: tuple[tuple[str, str], ...]
    extra: tuple[str, ...]
    missed: tuple[str, ...]
    kinds_right: int

    @property
    def precision(self) -> float:
        return len(self.matched) / max(1, len(self.matched) + len(self.extra))

    @property
    def recall(self) -> float:
        return len(self.matched) / max(1, len(self.matched) + len(self.missed))

    @property
    def f1(self) -> float:
        p, r = self.precision, self.recall
        return 2 * p * r / (p + r) if p + r else 0.0


def _similarity(a: Sequence[str], b: Sequence[str]) -> float:
    """The best similarity of any name of `a` (name, kind, *aliases) with any of `b`."""
    names_a, names_b = [a[0], *a[2:]], [b[0], *b[2:]]
    return max(name_similarity(x, y) for x in names_a for y in names_b)


def score_parts(proposed: Sequence[tuple[str, ...]], reference: Sequence[tuple[str, ...]]) -> PartScore:
    """Match (name, kind, *aliases) proposals to reference (name, kind, *aliases) parts one to one, best
    pairs first (ties in list order), pairs below MIN_OVERLAP never."""
    pairs = sorted(((_similarity(p, r), -i, -j, i, j) for i, p in enumerate(proposed)
                    for j, r in enumerate(reference)), reverse=True)
    used_p: set[int] = set()
    used_r: set[int] = set()
    matched: list[tuple[int, int]] = []
    for sim, _, _, i, j in pairs:
        if sim < MIN_OVERLAP:
            break
        if i not in used_p and j not in used_r:
            used_p.add(i)
            used_r.add(j)
            matched.append((i, j))
    matched.sort()
    return PartScore(tuple((proposed[i][0], reference[j][0]) for i, j in matched),
                     tuple(p[0] for i, p in enumerate(proposed) if i not in used_p),
                     tuple(r[0] for j, r in enumerate(reference) if j not in used_r),
                     sum(proposed[i][1] == reference[j][1] for i, j in matched))


def name_key(text: Any) -> str:
    """A name or label compared case and spacing aside."""
    return " ".join(str(text).lower().split())


@dataclass(frozen=True)
class Counts:
    """True positives, false positives and false negatives of a set comparison."""

    tp: int = 0
    fp: int = 0
    fn: int = 0

    def __add__(self, other: "Counts") -> "Counts":
        return Counts(self.tp + other.tp, self.fp + other.fp, self.fn + other.fn)

    @property
    def precision(self) -> float:
        return self.tp / max(1, self.tp + self.fp)

    @property
    def recall(self) -> float:
        return self.tp / max(1, self.tp + self.fn)

    @property
    def f1(self) -> float:
        p, r = self.precision, self.recall
        return 2 * p * r / (p + r) if p + r else 0.0


def counts(proposed: set, reference: set) -> Counts:
    """Counts of two sets."""
    return Counts(len(proposed & reference), len(proposed - reference), len(reference - proposed))


def matched_parts(draft: Mapping[str, Any], truth: Mapping[str, Any]) -> list[tuple[dict, dict]]:
    """(draft part, truth part) pairs of the one-to-one name matching (truth display parts left out)."""
    ours = [p for p in draft.get("parts", []) if (p.get("states") or {}).get("type") != "display"]
    theirs = [p for p in truth.get("parts", []) if (p.get("states") or {}).get("type") != "display"]
    score = score_parts([(p["name"], p.get("kind", ""), *p.get("aliases", [])) for p in ours],
                        [(p["name"], p.get("kind", ""), *p.get("aliases", [])) for p in theirs])
    by_ours = {p["name"]: p for p in ours}
    by_theirs = {p["name"]: p for p in theirs}
    return [(by_ours[a], by_theirs[b]) for a, b in score.matched]


def _labels(states: Mapping[str, Any]) -> dict[str, str]:
    return {str(n["id"]): name_key(n.get("label", n["id"])) for n in states.get("nodes", []) or []}


def state_sets_right(pairs: Sequence[tuple[dict, dict]]) -> int:
    """How many matched parts have the reference's settings (labels, case and spacing aside); momentary
    parts (no settings) count when both have none."""
    return sum(sorted(_labels(a.get("states") or {}).values()) == sorted(_labels(b.get("states") or {}).values())
               for a, b in pairs)


def _edges(part: Mapping[str, Any]) -> set[tuple[str, ...]]:
    """A part's moves between settings as (part name, from label, to label, action); momentary parts'
    edges as (part name, action) (what they do is the logic layer's)."""
    states = part.get("states") or {}
    labels = _labels(states)
    name = name_key(part["name"])
    out: set[tuple[str, ...]] = set()
    for edge in states.get("edges", []) or []:
        if "from" in edge and "to" in edge:
            out.add((name, labels.get(str(edge["from"]), ""), labels.get(str(edge["to"]), ""), str(edge["action"])))
        else:
            out.add((name, str(edge["action"])))
    return out


def edge_counts(draft: Mapping[str, Any], truth: Mapping[str, Any]) -> Counts:
    """Edge precision/recall over all parts (an unmatched part's edges are all extra or all missed); the
    draft's part names are mapped to the reference's first."""
    pairs = matched_parts(draft, truth)
    renamed = {name_key(a["name"]): name_key(b["name"]) for a, b in pairs}
    ours: set[tuple[str, ...]] = set()
    for part in draft.get("parts", []):
        ours |= {(renamed.get(e[0], e[0]), *e[1:]) for e in _edges(part)}
    theirs: set[tuple[str, ...]] = set()
    for part in truth.get("parts", []):
        if (part.get("states") or {}).get("type") != "display":
            theirs |= _edges(part)
    return counts(ours, theirs)


def _component_names(hag: Mapping[str, Any]) -> dict[str, str]:
    names = {str(p["id"]): name_key(p["name"]) for p in hag.get("parts", [])}
    names.update({str(v["id"]): name_key(v.get("name", v["id"])) for v in hag.get("variables", []) or []})
    names.update({str(o["id"]): name_key(o.get("name", o["id"])) for o in hag.get("objects", []) or []})
    return names


def guards(hag: Mapping[str, Any], rename: Mapping[str, str] | None = None) -> set[tuple[str, str]]:
    """(part name, name of a component its use depends on) for every edge `requires` and every interlock
    that blocks the part; `rename` maps this HAG's names to the reference's."""
    names = _component_names(hag)
    rename = rename or {}

    def name(comp: str) -> str:
        plain = names.get(comp, name_key(comp))
        return rename.get(plain, plain)

    out: set[tuple[str, str]] = set()
    controls = [p for p in hag.get("parts", []) if (p.get("states") or {}).get("type") != "display"]
    for part in controls:
        for edge in (part.get("states") or {}).get("edges", []) or []:
            for comp in edge.get("requires") or {}:
                out.add((name(part["id"]), name(comp)))
    for lock in (hag.get("logic") or {}).get("interlocks", []) or []:
        blocks = lock.get("blocks") or {}
        if "parts" in blocks:
            blocked = [p for p in controls if p["id"] in set(blocks["parts"])]
        else:
            blocked = [p for p in controls if p["id"] not in set(blocks.get("all_except") or [])]
        for part in blocked:
            for comp in lock.get("when") or {}:
                out.add((name(part["id"]), name(comp)))
    return out


def guard_counts(draft: Mapping[str, Any], truth: Mapping[str, Any]) -> Counts:
    """Guards of the draft against the reference's, part names matched first."""
    rename = {name_key(a["name"]): name_key(b["name"]) for a, b in matched_parts(draft, truth)}
    return counts(guards(draft, rename), guards(truth))
