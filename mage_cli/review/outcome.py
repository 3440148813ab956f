"""What saving a review writes: a finished HAG when nothing is left to review, else the draft, and why.

The `draft:` block goes only when no item is still proposed, the category is known, and the document without the block validates as a finished HAG; otherwise the draft is kept
(with the reviewed items marked verified) and the reasons say what is left. A document that fails
validation as what it would be saved as is never written (`problems`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from mage_cli.hag.validate import Problem, check_hag
from mage_cli.review.address import key_of
from mage_cli.review.items import proposed


@dataclass(frozen=True)
class Outcome:
    """The document a save would write, whether it is finished, why not, and its validation problems."""

    data: dict[str, Any]
    finished: bool
    reasons: tuple[str, ...]
    problems: tuple[str, ...]


def where(data: Any, path: tuple[Any, ...]) -> str:
    """A problem's place as an item key (`parts/door/states`), as far as the path exists in `data`."""
    node, known = data, 0
    for step in path:
        try:
            node = node[step]
        except (KeyError, IndexError, TypeError):
            break
        known += 1
    head = key_of(data, path[:known]) if known else ""
    rest = "/".join(str(s) for s in path[known:])
    return "/".join(s for s in (head, rest) if s) or "top"


def describe(data: Any, problems: list[Problem]) -> tuple[str, ...]:
    """`where: message` for each problem."""
    return tuple(f"{where(data, p.path)}: {p.message}" for p in problems)


def outcome(data: dict[str, Any]) -> Outcome:
    """What a save of `data` (a document under review) writes; see the module docstring."""
    if "draft" not in data:  # a finished HAG under review stays one (its proposals are notes, as in the library)
        return Outcome(data, True, (), describe(data, check_hag(data)))
    reasons: list[str] = []
    left = proposed(data)
    if left:
        reasons.append(f"{len(left)} item(s) still proposed (first: {left[0].title})")
    if data.get("category") == "unknown":
        reasons.append("the category is still unknown")
    finished = {k: v for k, v in data.items() if k != "draft"}
    as_finished = check_hag(finished)
    if as_finished:
        first = describe(finished, as_finished[:1])[0]
        more = f" (and {len(as_finished) - 1} more)" if len(as_finished) > 1 else ""
        reasons.append(f"as a finished HAG: {first}{more}")
    if not reasons:
        return Outcome(finished, True, (), ())
    return Outcome(data, False, tuple(reasons), describe(data, check_hag(data)))
