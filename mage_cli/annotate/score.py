"""Scores of proposed parts against a reference HAG's: precision, recall and F1 over a one-to-one matching
of names (exact after case and spacing, else by shared words), and kind accuracy over the matched pairs."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Sequence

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
