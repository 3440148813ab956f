"""A draft under review: the document as changed so far, every change in order, and undo.

`Review` holds the draft as loaded and one snapshot per change; each change is a record of
`changes.py`, applied to a copy of the last snapshot so a refused change leaves nothing behind. The
convenience methods (accept, reject, edit_part, add_part, set_box, ...) build those records; the page
and the history file see only records.
"""

from __future__ import annotations

import copy
from typing import Any, Iterable

from mage_cli.errors import ReviewError
from mage_cli.fileio import parse_yaml_with_lines
from mage_cli.hag.validate import check_hag
from mage_cli.review.changes import STATES_BY_KIND, Change, apply_change, part_kinds, slug, verified
from mage_cli.review.items import Item, find, items, proposed
from mage_cli.review.outcome import Outcome, describe, outcome


class Review:
    """The review of one draft by one reviewer (`by`: the provenance `by:` of what they verify)."""

    def __init__(self, draft: dict[str, Any], *, by: str) -> None:
        if not by:
            raise ReviewError("no reviewer named", where="--by", fix="pass --by NAME")
        self.by = by
        self._snapshots: list[dict[str, Any]] = [copy.deepcopy(draft)]
        self._changes: list[Change] = []

    # ----- state
    @property
    def data(self) -> dict[str, Any]:
        """The document as changed so far (read it; change it only through `apply`)."""
        return self._snapshots[-1]

    @property
    def draft(self) -> dict[str, Any]:
        """The document as loaded."""
        return self._snapshots[0]

    @property
    def changes(self) -> list[Change]:
        """The changes made, oldest first."""
        return list(self._changes)

    def items(self) -> list[Item]:
        """Every reviewable item of the current document."""
        return items(self.data)

    def proposed(self) -> list[Item]:
        """The items still proposed."""
        return proposed(self.data)

    def item(self, key: str) -> Item:
        """The item with `key`; ReviewError when there is none."""
        found = find(self.data, key)
        if found is None:
            raise ReviewError(f"no item {key!r} in the draft", where=key, fix="reload the page: the list may be out of date")
        return found

    def problems(self) -> tuple[str, ...]:
        """`where: message` for each validation problem of the current document (as the draft it is)."""
        return describe(self.data, check_hag(self.data))

    def outcome(self) -> Outcome:
        """What a save writes now (`outcome.outcome`)."""
        return outcome(self.data)

    # ----- changing
    def apply(self, change: Change) -> None:
        """Apply a change record and push it on the undo stack; ReviewError (nothing changed) when it cannot."""
        work = copy.deepcopy(self.data)
        apply_change(work, change)
        self._snapshots.append(work)
        self._changes.append(copy.deepcopy(change))

    def replay(self, changes: Iterable[Change]) -> None:
        """Apply recorded changes in order (a resumed session)."""
        for change in changes:
            self.apply(change)

    def undo(self) -> Change:
        """Take back the last change and return it; ReviewError when there is none."""
        if not self._changes:
            raise ReviewError("nothing to undo", where="undo", fix="make a change first")
        self._snapshots.pop()
        return self._changes.pop()

    def _record(self, op: str, **fields: Any) -> Change:
        change: Change = {"op": op, **fields, "by": self.by}
        self.apply(change)
        return change

    def accept(self, *keys: str) -> Change:
        """Mark items verified as they are."""
        return self._record("accept", keys=list(keys))

    def accept_layer(self, layer: str) -> Change:
        """Accept every proposed item of a layer."""
        keys = [it.key for it in self.proposed() if it.layer == layer]
        if not keys:
            raise ReviewError(f"nothing proposed in layer {layer!r}", where=layer, fix="pick a layer with proposals")
        return self.accept(*keys)

    def reject(self, key: str) -> Change:
        """Remove an item (a part the manual does not have, a wrong edge ...)."""
        return self._record("reject", key=key)

    def edit(self, key: str, item: dict[str, Any]) -> Change:
        """Replace an item by `item`, marked verified (its page, span and quote kept)."""
        return self._record("edit", key=key, item=item)

    def edit_yaml(self, key: str, text: str) -> Change:
        """Replace an item by the mapping written as YAML `text`."""
        self.item(key)
        return self.edit(key, _mapping(text, f"edit of {key}"))

    def edit_part(self, key: str, *, name: str, kind: str, aliases: Iterable[str] = (),
                  states: dict[str, Any] | str | None = None, other: dict[str, Any] | str | None = None) -> Change:
        """Edit a part's name, kind, aliases, states and other fields (pages, description, shows, layout ...),
        the last two as mappings or YAML text; None leaves them as they are. Its id, boxes and provenance
        are kept (boxes are drawn, provenance is the review's)."""
        it = self.item(key)
        if not it.is_part:
            raise ReviewError(f"{key!r} is not a part", where=key, fix="edit it as YAML")
        part = _with_fields(copy.deepcopy(self.data["parts"][it.path[1]]), _part_fields(name, kind, aliases))
        if isinstance(other, str):
            other = _mapping(other, f"other fields of {name}") if other.strip() else {}
        if other is not None:
            part = _with_other(part, other, key)
        if isinstance(states, str):
            states = _mapping(states, f"states of {name}") if states.strip() else None
        if states is not None:
            part["states"] = states
        return self.edit(key, part)

    def add_part(self, name: str, kind: str, *, page: int | None = None, aliases: Iterable[str] = (),
                 states: dict[str, Any] | str | None = None) -> str:
        """Add a part the draft missed, verified by the reviewer; returns its id."""
        fields = _part_fields(name, kind, aliases)
        taken = {str(p.get("id")) for p in self.data["parts"]} | {str(v.get("id")) for v in self.data.get("variables") or ()}
        taken |= {str(o.get("id")) for o in self.data.get("objects") or ()}
        part: dict[str, Any] = {"id": slug(fields["name"], taken), **fields}
        if not part.get("aliases"):
            part.pop("aliases")
        numbers = {p.get("number") for p in self.data.get("pages") or ()}
        if page is not None:
            if page not in numbers:
                raise ReviewError(f"the draft has no page {page}", where="add part", fix="pick a page the draft lists")
            part["pages"] = [page]
        if isinstance(states, str):
            states = _mapping(states, f"states of {name}") if states.strip() else None
        part["states"] = states if states is not None else {"type": STATES_BY_KIND.get(kind, "binary")}
        part["provenance"] = verified(None, self.by, page)
        self._record("add_part", part=part)
        return str(part["id"])

    def add(self, target: str, item: dict[str, Any] | str) -> Change:
        """Add an item the draft missed (a variable, a logic rule, the program ...: `changes.ADD_TARGETS`),
        given as a mapping or YAML text."""
        if isinstance(item, str):
            item = _mapping(item, f"new item of {target}")
        return self._record("add", target=target, item=item)

    def set_box(self, part: str, page: int, box: list[float]) -> Change:
        """Set a part's box on a page image, `[x1, y1, x2, y2]` in fractions of the image."""
        return self._record("box", part=part, page=page, box=list(box))

    def set_meta(self, **fields: Any) -> Change:
        """Set the appliance's `category` and/or `split` (None or "" removes the split)."""
        unknown = set(fields) - {"category", "split"}
        if unknown:
            raise ReviewError(f"cannot set {', '.join(sorted(unknown))}", where="meta", fix="set category or split")
        return self._record("meta", **fields)


def _with_fields(part: dict[str, Any], fields: dict[str, Any]) -> dict[str, Any]:
    """`part` with name, kind and aliases replaced, keys in the order the format writes them (aliases after
    the name; none when the list is empty)."""
    out: dict[str, Any] = {}
    for key, value in part.items():
        if key in ("aliases",):
            continue
        out[key] = fields.get(key, value)
        if key == "name" and fields["aliases"]:
            out["aliases"] = fields["aliases"]
    return out


# A part's fields that the edit form has its own place for, or that the review keeps.
OWN_FIELDS = ("id", "name", "aliases", "kind", "states", "boxes", "provenance")


def other_fields(part: dict[str, Any]) -> dict[str, Any]:
    """A part's fields besides OWN_FIELDS (pages, description, layout, shows, lit ...)."""
    return {k: v for k, v in part.items() if k not in OWN_FIELDS}


def _with_other(part: dict[str, Any], other: dict[str, Any], key: str) -> dict[str, Any]:
    """`part` with its other fields replaced by `other`, after its id, name, aliases and kind."""
    clash = [k for k in other if k in OWN_FIELDS]
    if clash:
        raise ReviewError(f"{', '.join(clash)} cannot be set among the other fields", where=key,
                          fix="use the part's own fields (name, kind, aliases, states); boxes are drawn on the page")
    head = {k: part[k] for k in ("id", "name", "aliases", "kind") if k in part}
    tail = {k: part[k] for k in part if k in OWN_FIELDS and k not in head}
    return {**head, **other, **tail}


def _part_fields(name: str, kind: str, aliases: Iterable[str]) -> dict[str, Any]:
    name = " ".join(str(name).split())
    if not name:
        raise ReviewError("a part needs a name", where="name", fix="write the name the manual uses")
    if kind not in part_kinds():
        raise ReviewError(f"{kind!r} is not a part kind", where="kind", fix=f"use one of: {', '.join(part_kinds())}")
    clean = [" ".join(str(a).split()) for a in aliases]
    return {"name": name, "kind": kind, "aliases": list(dict.fromkeys(a for a in clean if a))}


def _mapping(text: str, source: str) -> dict[str, Any]:
    """A YAML mapping from text; one-line errors name `source` and the line."""
    from mage_cli.errors import HagError

    try:
        data, _ = parse_yaml_with_lines(text, source)
    except HagError as err:
        raise ReviewError(err.message, where=err.where or source, fix=err.fix) from None
    if not isinstance(data, dict):
        raise ReviewError(f"is not a mapping ({type(data).__name__})", where=source,
                          fix="write `key: value` lines, e.g. `type: binary`")
    return data
